/*
 * duo.h - two coupled integrators, written by hand the way blockc would
 * generate them, for the tests of the MPI driver:
 *
 *   x1' = w x2,   x2' = -w x1 + u,   x1(0) = x0[0], x2(0) = x0[1]
 *
 * Integrator A holds x1 and integrator B holds x2; outputs x1 and x2
 * (root Outports), input u (a root Inport feeding B).  With the defaults
 * (w = 1, x0 = [1 0], u = 0) x1 = cos t and x2 = -sin t.  duo.c is the
 * single-process program, duo_mpi.c the same model cut into two ranks
 * (A on rank 0, B on rank 1).  Both compute each state with the inline
 * functions below, so the two traces agree bit for bit.  Only euler and
 * rk4 are written out; heun, bs3 and dp5 run rk4 in both.
 */
#ifndef DUO_H
#define DUO_H

#include "brt_model.h"

typedef struct {
	double t0;
	double u, u_rate;
} duo_Inputs;

typedef struct {
	double x1, x2;
} duo_Outputs;

typedef struct {
	double A;             /* A: x1 */
	double B;             /* B: x2 */
} duo_States;

typedef struct {
	double w;             /* tunable */
	double x0[2];         /* tunable */
	double nw;            /* derived: -w */
} duo_Params;

extern const brt_Model duo_model;

/* A' = w B */
static inline double
duo_dA(double b, const duo_Params *p)
{
	return p->w * b;
}

/* B' = -w A + u(t) */
static inline double
duo_dB(double t, double a, const duo_Inputs *u, const duo_Params *p)
{
	return p->nw * a + (u->u + (t - u->t0) * u->u_rate);
}

/* The stage states and the final combinations of euler and rk4. */
static inline double
duo_half(double x, double h, double k)
{
	return x + 0.5 * h * k;
}

static inline double
duo_full(double x, double h, double k)
{
	return x + h * k;
}

static inline double
duo_rk4(double x, double h, double k1, double k2, double k3, double k4)
{
	return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

#endif
