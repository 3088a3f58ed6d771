/*
 * replay.c - the message pattern of a generated partition in plain MPI,
 * with nothing else: the baseline of the exchange benchmark.
 *
 *   mpirun -np N replay STEPS STAGES [ROWS]
 *
 * Walks STEPS steps as the MPI driver does with exact coupling: STAGES
 * derivative evaluations per step (4 for rk4), each with the partition's
 * derivative exchanges, after the update's exchanges of a model with
 * memory, and, when ROWS is 1, the outputs exchanges at every step.  Each exchange moves the same messages (peers, sizes,
 * order) as the generated program, with MPI_Sendrecv between two ranks
 * that send to each other in it and MPI_Send / MPI_Recv otherwise.
 * Rank 0 prints the time of the loop per step in microseconds.
 * REPLAY_PARTITION names the brt_Partition linked in.
 */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

#include "brt_mpi.h"

extern const brt_Partition REPLAY_PARTITION;

static double buf[1 << 16], back[1 << 16];

static void
exchange(const brt_Partition *pt, int rank, int kind, int phase)
{
	int i, j;

	for (i = 0; i < pt->nmsgs; i++) {
		const brt_Msg *g = &pt->msgs[i];
		const brt_Msg *rev = NULL;
		if (g->kind != kind || g->phase != phase)
			continue;
		for (j = 0; j < pt->nmsgs; j++)
			if (pt->msgs[j].kind == kind && pt->msgs[j].phase == phase &&
			    pt->msgs[j].src == g->dst && pt->msgs[j].dst == g->src)
				rev = &pt->msgs[j];
		if (rev && rev < g)
			continue;   /* handled with its pair */
		if (rev && (g->src == rank || g->dst == rank)) {
			int peer = g->src == rank ? g->dst : g->src;
			const brt_Msg *out = g->src == rank ? g : rev;
			const brt_Msg *in = g->src == rank ? rev : g;
			MPI_Sendrecv(buf + out->offset, out->count, MPI_DOUBLE, peer, 0,
			             back + in->offset, in->count, MPI_DOUBLE, peer, 0,
			             MPI_COMM_WORLD, MPI_STATUS_IGNORE);
		} else if (g->src == rank)
			MPI_Send(buf + g->offset, g->count, MPI_DOUBLE, g->dst, 0,
			         MPI_COMM_WORLD);
		else if (g->dst == rank)
			MPI_Recv(back + g->offset, g->count, MPI_DOUBLE, g->src, 0,
			         MPI_COMM_WORLD, MPI_STATUS_IGNORE);
	}
}

int
main(int argc, char **argv)
{
	const brt_Partition *pt = &REPLAY_PARTITION;
	long long steps, k;
	int stages, rows, rank, size, s, ph;
	double t0, t1;

	MPI_Init(&argc, &argv);
	MPI_Comm_rank(MPI_COMM_WORLD, &rank);
	MPI_Comm_size(MPI_COMM_WORLD, &size);
	if (argc < 3 || size != pt->nranks || pt->nslots > (1 << 16)) {
		if (rank == 0)
			fprintf(stderr, "usage: mpirun -np %d replay STEPS STAGES "
			        "[ROWS]\n", pt->nranks);
		MPI_Finalize();
		return 2;
	}
	steps = atoll(argv[1]);
	stages = atoi(argv[2]);
	rows = argc > 3 ? atoi(argv[3]) : 1;
	MPI_Barrier(MPI_COMM_WORLD);
	t0 = MPI_Wtime();
	for (k = 0; k < steps; k++) {
		if (rows)
			for (ph = 0; ph < pt->nphases[BRT_MSG_OUTPUTS]; ph++)
				exchange(pt, rank, BRT_MSG_OUTPUTS, ph);
		for (ph = 0; ph < pt->nphases[BRT_MSG_UPDATE]; ph++)
			exchange(pt, rank, BRT_MSG_UPDATE, ph);
		for (s = 0; s < stages; s++)
			for (ph = 0; ph < pt->nphases[BRT_MSG_DERIVS]; ph++)
				exchange(pt, rank, BRT_MSG_DERIVS, ph);
	}
	t1 = MPI_Wtime();
	if (rank == 0)
		printf("%.4f\n", (t1 - t0) / (double)steps * 1e6);
	MPI_Finalize();
	return 0;
}
