/*
 * duo_mpi.c - duo.h cut into two ranks, written by hand the way
 * `blockc --target mpi` would write duo_mpi.c (see brt_mpi.h):
 *
 *   rank 0: integrator A (x1), the root Outports x1 and x2
 *   rank 1: integrator B (x2) and the Inport u it reads
 *
 * Two signals cross the cut, each with one slot for its one reader:
 *
 *   slot 0  A's output x1, read by rank 1 (in B' = -w x1 + u)
 *   slot 1  B's output x2, read by rank 0 (in A' = w x2, and Outport x2)
 *
 * Both are integrator outputs, known before anything is computed, so
 * every evaluation has one phase: a derivative evaluation sends x1 from
 * 0 to 1 and x2 from 1 to 0, the outputs evaluation sends x2 from 1 to 0.
 *
 * DUO_PARTITION_HASH may be set at compile time: the test builds a second
 * program with another hash to check that ranks of different programs
 * refuse to run together.
 */
#include "brt_mpi.h"
#include "duo.h"

#ifndef DUO_PARTITION_HASH
#define DUO_PARTITION_HASH "a3f19c07d25e64b8"
#endif

enum { SLOT_X1, SLOT_X2, NSLOTS };

/* ---- rank 0: A ---- */

static void
outputs0(double t, const void *xv, const void *u, const void *p, void *yv,
         brt_Cut *c)
{
	const duo_States *x = xv;
	duo_Outputs *y = yv;

	(void)t;
	(void)u;
	(void)p;
	/* phase 0 */
	y->x1 = x->A;
	c->exchange(c, BRT_EVAL_OUTPUTS, 0);
	y->x2 = c->v[SLOT_X2];
}

static void
step0(brt_Method m, double t, double h, void *xv, const void *u,
      const void *pv, brt_Cut *c)
{
	duo_States *x = xv;
	const duo_Params *p = pv;
	double *v = c->v, a = x->A, k1, k2, k3, k4;

	(void)t;
	(void)u;
	v[SLOT_X1] = a;
	c->exchange(c, 0, 0);
	k1 = duo_dA(v[SLOT_X2], p);
	if (m == BRT_EULER) {
		x->A = duo_full(a, h, k1);
		return;
	}
	v[SLOT_X1] = duo_half(a, h, k1);
	c->exchange(c, 1, 0);
	k2 = duo_dA(v[SLOT_X2], p);
	v[SLOT_X1] = duo_half(a, h, k2);
	c->exchange(c, 2, 0);
	k3 = duo_dA(v[SLOT_X2], p);
	v[SLOT_X1] = duo_full(a, h, k3);
	c->exchange(c, 3, 0);
	k4 = duo_dA(v[SLOT_X2], p);
	x->A = duo_rk4(a, h, k1, k2, k3, k4);
}

/* ---- rank 1: B ---- */

static void
outputs1(double t, const void *xv, const void *u, const void *p, void *y,
         brt_Cut *c)
{
	const duo_States *x = xv;

	(void)t;
	(void)u;
	(void)p;
	(void)y;
	/* phase 0 */
	c->v[SLOT_X2] = x->B;
	c->exchange(c, BRT_EVAL_OUTPUTS, 0);
}

static void
step1(brt_Method m, double t, double h, void *xv, const void *u,
      const void *p, brt_Cut *c)
{
	duo_States *x = xv;
	double *v = c->v, b = x->B, k1, k2, k3, k4;

	v[SLOT_X2] = b;
	c->exchange(c, 0, 0);
	k1 = duo_dB(t, v[SLOT_X1], u, p);
	if (m == BRT_EULER) {
		x->B = duo_full(b, h, k1);
		return;
	}
	v[SLOT_X2] = duo_half(b, h, k1);
	c->exchange(c, 1, 0);
	k2 = duo_dB(t + 0.5 * h, v[SLOT_X1], u, p);
	v[SLOT_X2] = duo_half(b, h, k2);
	c->exchange(c, 2, 0);
	k3 = duo_dB(t + 0.5 * h, v[SLOT_X1], u, p);
	v[SLOT_X2] = duo_full(b, h, k3);
	c->exchange(c, 3, 0);
	k4 = duo_dB(t + h, v[SLOT_X1], u, p);
	x->B = duo_rk4(b, h, k1, k2, k3, k4);
}

/* ---- the partition ---- */

static const brt_Msg msgs[] = {
	{ BRT_MSG_DERIVS, 0, 0, 1, SLOT_X1, 1 },
	{ BRT_MSG_DERIVS, 0, 1, 0, SLOT_X2, 1 },
	{ BRT_MSG_OUTPUTS, 0, 1, 0, SLOT_X2, 1 },
};

static const brt_Rank ranks[] = {
	{ outputs0, step0 },
	{ outputs1, step1 },
};

const brt_Partition duo_partition = {
	.model = &duo_model,
	.hash = DUO_PARTITION_HASH,
	.nranks = 2,
	.nslots = NSLOTS,
	.nphases = { 1, 1 },
	.nmsgs = 3,
	.msgs = msgs,
	.ranks = ranks,
};
