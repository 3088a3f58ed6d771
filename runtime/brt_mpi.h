/*
 * brt_mpi.h - the contract between blockc's MPI target and the runtime's
 * MPI driver (runtime/mpi.c).
 *
 * `blockc --target mpi` writes, beside the single-process <m>.h and <m>.c,
 * a file <m>_mpi.c that defines `const brt_Partition <m>_partition`.  The
 * model's blocks are split between nranks ranks.  Rank r owns some blocks:
 * it computes their outputs and, for state blocks, their derivatives and
 * states.  The states of the blocks another rank owns stay at their
 * initial values in rank r's copy of the States struct and are never read
 * there.
 *
 * A signal that one rank computes and another reads "crosses the cut".
 * Each crossing signal has its own slots in the cut buffer brt_Cut.v,
 * one per element and per reading rank.  The slots of one message (one
 * evaluation kind, one phase, one sender, one receiver) are contiguous.
 *
 * An evaluation (the derivatives at one Runge-Kutta stage, the outputs at
 * a major time, or the memory update at the start of a step of a model
 * with memory) runs in phases.  In phase k a rank computes the blocks
 * whose inputs are available after k exchanges, stores the crossing
 * signals it computed into their slots, and calls
 *
 *     c->exchange(c, eval, k);
 *
 * after which it reads the slots it receives in exchange k.  eval is the
 * stage index within the step (0 for the first stage) for derivative
 * evaluations, BRT_EVAL_OUTPUTS for the outputs evaluation and
 * BRT_EVAL_UPDATE for the update, which a rank's step runs first.  Every rank
 * calls exchange for every phase of every evaluation, in the same order,
 * whether or not it sends or receives anything in it; the driver decides
 * what moves (exact coupling: the messages of that exchange, now;
 * decoupled coupling: see runtime/mpi.c).
 */
#ifndef BRT_MPI_H
#define BRT_MPI_H

#include "brt_model.h"

#define BRT_EVAL_OUTPUTS (-1)
#define BRT_EVAL_UPDATE (-2)

typedef struct brt_Cut brt_Cut;
struct brt_Cut {
	double *v;                   /* nslots doubles */
	void (*exchange)(brt_Cut *c, int eval, int phase);
	void *ctx;                   /* the driver's */
};

/* Which evaluation a message belongs to. */
enum { BRT_MSG_DERIVS, BRT_MSG_OUTPUTS, BRT_MSG_UPDATE, BRT_MSG_NKINDS };

/* One message: slots v[offset .. offset + count) go from rank src to rank
 * dst in exchange `phase` of every evaluation of kind `kind`. */
typedef struct {
	int kind;                    /* BRT_MSG_DERIVS, _OUTPUTS or _UPDATE */
	int phase;
	int src, dst;
	int offset, count;
} brt_Msg;

/* What one rank runs.  The signatures are brt_Model's with the cut
 * buffer added. */
typedef struct {
	/* The outputs evaluation; only rank 0 writes y. */
	void (*outputs)(double t, const void *x, const void *u, const void *p,
	                void *y, brt_Cut *c);
	/* One fixed-step step of this rank's states (all five methods),
	 * after the update of its memory when the model has some. */
	void (*step)(brt_Method m, double t, double h, void *x, const void *u,
	             const void *p, brt_Cut *c);
} brt_Rank;

typedef struct {
	const brt_Model *model;      /* the single-process descriptor */
	const char *hash;            /* FNV-1a of the model and its partition */
	int nranks;
	int nslots;
	int nphases[BRT_MSG_NKINDS]; /* exchanges per evaluation, by kind */
	int nmsgs;
	const brt_Msg *msgs;         /* by kind, phase, src, dst */
	const brt_Rank *ranks;       /* [nranks] (the cut report is the
	                              * comment atop <m>_mpi.c) */
} brt_Partition;

/* runtime/mpi.c: the program every MPI model executable runs. */
int brt_mpi_main(const brt_Partition *pt, int argc, char **argv);

#endif
