/*
 * brt_batch.h - the contract between blockc's batch and cuda targets and
 * the runtime's batch driver (runtime/batch.c).
 *
 * `blockc --target batch` writes, beside <m>.h and <m>.c, a file
 * <m>_batch.c that includes <m>.c (so the C compiler sees, and inlines,
 * the very step functions of the single process) and defines
 * `const brt_Batch <m>_batch`.  `--target cuda` writes <m>_cuda.cu, the
 * same with a CUDA kernel: one thread per instance.  Neither has code of
 * its own for any block.
 *
 * Each instance runs the single process's loop over the same time grid:
 * at major time t_s, the inputs' t0 = t_s (root Inports are 0 in a
 * batch), the outputs when a row is due, then one step.  The step is the
 * single process's, written over scalar locals: the CPU kernel loads an
 * instance's states and parameters from the arrays below, steps, and
 * stores, in a loop over a chunk of instances that the compiler
 * vectorises; the CUDA kernel keeps them in registers for the whole run,
 * one thread per instance.
 *
 * Layouts.  States, parameters and final outputs are blocked structures
 * of arrays: the instances are cut into blocks of BRT_BATCH_BLOCK, and
 * within a block double j of every instance's struct lies side by side,
 * so double j of instance k is at brt_batch_at(k, j, nj), where nj is the
 * number of doubles of that struct.  A block's lanes step together in a
 * loop with unit-stride, constant-offset accesses, which the C compiler
 * vectorises; on a GPU, 32 threads read 4 whole blocks' lanes.  The
 * arrays hold whole blocks: the driver pads the last one (with copies of
 * the last instance) and ignores the padding's results.
 *   x        states (nx doubles per instance): in, the initial states;
 *            out, the final ones
 *   p        parameters, derived fields included (np doubles)
 *   y        final outputs at the stop time (ny doubles)
 *   trace_y  rows of the traced instances, time-major: output j of traced
 *            instance i at row r at trace_y[(r*ntrace + i)*ny + j]
 */
#ifndef BRT_BATCH_H
#define BRT_BATCH_H

#include <stddef.h>

#include "brt_model.h"

#define BRT_BATCH_BLOCK 8

/* Where double j (of nj per instance) of instance k lies. */
static BLOCKC_HOSTDEV inline size_t
brt_batch_at(size_t k, size_t j, size_t nj)
{
	return ((k / BRT_BATCH_BLOCK) * nj + j) * BRT_BATCH_BLOCK +
	       k % BRT_BATCH_BLOCK;
}

typedef struct {
	int method;               /* brt_Method, fixed-step */
	double h, stop;
	long long nsteps;         /* t_s = s*h for s < nsteps, t_nsteps = stop */
	long long decimate;       /* a row every decimate steps, and the last */
	size_t n;                 /* instances (the arrays hold whole blocks) */
	double *x;                /* in: initial states; out: final states */
	const double *p;
	double *y;
	int ntrace;
	const size_t *trace;      /* [ntrace] instance numbers, < n */
	double *trace_y;          /* [nrows*ntrace*ny] */
	long long nrows;          /* rows per traced instance */
	/* Models with StopSimulation blocks ([n], whole blocks; NULL for the
	 * others): in, -1; out, the step at which instance k stopped (its
	 * states and final outputs are those of that step; its trace rows
	 * after it NaN), or -1 if it ran to the stop time. */
	long long *stopped;
} brt_BatchRun;

typedef struct {
	const brt_Model *model;
	size_t nx, ny, np;        /* doubles in States, Outputs and Params */
	/* Runs instances [k0, k1) through the whole grid (the CPU target;
	 * the driver spreads ranges over OpenMP threads).  k0 is a multiple
	 * of BRT_BATCH_BLOCK; the block that holds k1 - 1 runs whole. */
	void (*run)(const brt_BatchRun *r, size_t k0, size_t k1);
	/* The CUDA target: runs all r->n instances on the GPU.  r's arrays
	 * are host memory; it copies them over and back.  Returns 0, or -1
	 * with a message in err (no GPU, out of memory, a failed launch). */
	int (*run_gpu)(const brt_BatchRun *r, char *err, size_t errlen);
} brt_Batch;

/* The grid, as runtime/simulate.c walks it: the same expressions, so an
 * instance sees the times and steps of the single process bit for bit. */
static BLOCKC_HOSTDEV inline double
brt_batch_time(const brt_BatchRun *r, long long s)
{
	return s >= r->nsteps ? r->stop : (double)s * r->h;
}

static BLOCKC_HOSTDEV inline double
brt_batch_step(const brt_BatchRun *r, long long s)
{
	return s + 1 < r->nsteps ? r->h : r->stop - brt_batch_time(r, s);
}

/* The row that step s writes, or -1. */
static BLOCKC_HOSTDEV inline long long
brt_batch_row(const brt_BatchRun *r, long long s)
{
	if (s == r->nsteps)
		return r->nrows - 1;
	return s % r->decimate == 0 ? s / r->decimate : -1;
}

/* Instance k's place among the traced ones, or -1. */
static BLOCKC_HOSTDEV inline int
brt_batch_traced(const brt_BatchRun *r, size_t k)
{
	int i;
	for (i = 0; i < r->ntrace; i++)
		if (r->trace[i] == k)
			return i;
	return -1;
}

/* runtime/batch.c: the program every batch or CUDA executable runs. */
int brt_batch_main(const brt_Batch *b, int argc, char **argv);

#endif
