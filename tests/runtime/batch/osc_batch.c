/*
 * osc_batch.c - the batch descriptor of the hand-written oscillator
 * (../osc.c), written by hand the way `blockc --target batch` writes
 * <m>_batch.c: it includes the model's own source, so every instance
 * runs the very osc_outputs() and osc_step() of the single process, and
 * adds nothing but the loop over instances (runtime/brt_batch.h).
 */
#include "../osc.c"
#include "brt_batch.h"

/* The doubles of each struct: they hold nothing else. */
#define OSC_NX (sizeof(osc_States) / sizeof(double))
#define OSC_NY (sizeof(osc_Outputs) / sizeof(double))
#define OSC_NU (sizeof(osc_Inputs) / sizeof(double))
#define OSC_NP (sizeof(osc_Params) / sizeof(double))

/* Instance k through the whole grid, as brt_simulate() walks it: its
 * parameters and states gathered from the blocked structures of arrays
 * (brt_batch_at) into locals, then at each major time the inputs (t0;
 * root Inports are 0), the outputs when a traced row is due, then one
 * step. */
static void
osc_instance(const brt_BatchRun *r, size_t k)
{
	osc_Params p;
	osc_States x;
	osc_Inputs u;
	osc_Outputs y;
	double *pv = (double *)&p, *xv = (double *)&x, *uv = (double *)&u;
	const double *yv = (const double *)&y;
	const int traced = brt_batch_traced(r, k);
	long long s;
	size_t j;

	for (j = 0; j < OSC_NP; j++)
		pv[j] = r->p[brt_batch_at(k, j, OSC_NP)];
	for (j = 0; j < OSC_NX; j++)
		xv[j] = r->x[brt_batch_at(k, j, OSC_NX)];
	for (j = 0; j < OSC_NU; j++)
		uv[j] = 0.0;
	for (s = 0;; s++) {
		const double t = brt_batch_time(r, s);
		u.t0 = t;
		if (traced >= 0) {
			const long long row = brt_batch_row(r, s);
			if (row >= 0) {
				double *dst = r->trace_y + ((size_t)row *
				    (size_t)r->ntrace + (size_t)traced) * OSC_NY;
				osc_outputs(t, &x, &u, &p, &y);
				for (j = 0; j < OSC_NY; j++)
					dst[j] = yv[j];
			}
		}
		if (s == r->nsteps)
			break;
		osc_step((brt_Method)r->method, t, brt_batch_step(r, s), &x, &u,
		    &p);
	}
	/* the final outputs at the stop time (u.t0 is the stop time) */
	osc_outputs(u.t0, &x, &u, &p, &y);
	for (j = 0; j < OSC_NY; j++)
		r->y[brt_batch_at(k, j, OSC_NY)] = yv[j];
	for (j = 0; j < OSC_NX; j++)
		r->x[brt_batch_at(k, j, OSC_NX)] = xv[j];
}

/* The CPU target: instances [k0, k1), one after the other, and the rest
 * of the block that holds k1 - 1 (the driver's copies of the last
 * instance pad the last block). */
static void
osc_run(const brt_BatchRun *r, size_t k0, size_t k1)
{
	const size_t kend = (k1 + BRT_BATCH_BLOCK - 1) / BRT_BATCH_BLOCK
	                    * BRT_BATCH_BLOCK;
	size_t k;

	for (k = k0; k < kend; k++)
		osc_instance(r, k);
}

const brt_Batch osc_batch = {
	&osc_model,
	OSC_NX,
	OSC_NY,
	OSC_NP,
	osc_run,
	NULL
};
