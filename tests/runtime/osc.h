/*
 * osc.h - a damped harmonic oscillator, written by hand the way blockc
 * would generate it, for the runtime's tests.
 *
 *   x'' + 2 zeta w x' + w^2 x = u + kick*(t >= tkick),   x(0) = x0
 *   area' = x, area <= cap (a limited integrator)
 *
 * Root inputs u (width 1) and d (width 2; fed straight through to din, so
 * tests can see exactly what the model was given); outputs pos, state =
 * [x x'], area, uin = u, din = d.  The Step "kick" makes events() non-empty.
 */
#ifndef OSC_H
#define OSC_H

#include "brt_model.h"

typedef struct {
	double t0;
	double u, u_rate;
	double d[2], d_rate[2];
} osc_Inputs;

typedef struct {
	double pos;
	double state[2];
	double area;
	double uin;
	double din[2];
} osc_Outputs;

typedef struct {
	double plant[2];      /* plant: position, velocity */
	double area;          /* area: integral of the position */
} osc_States;

typedef struct {
	double w, zeta;       /* tunable */
	double x0[2];
	double tkick, kick;
	double cap;
	double a0, a1;        /* derived: w^2, 2 zeta w */
} osc_Params;

extern const brt_Model osc_model;

BLOCKC_HOSTDEV void osc_default_params(osc_Params *p);
BLOCKC_HOSTDEV void osc_derive_params(osc_Params *p);
BLOCKC_HOSTDEV void osc_init(osc_States *x, const osc_Params *p);
BLOCKC_HOSTDEV void osc_outputs(double t, const osc_States *x,
	const osc_Inputs *u, const osc_Params *p, osc_Outputs *y);
BLOCKC_HOSTDEV void osc_derivatives(double t, const osc_States *x,
	const osc_Inputs *u, const osc_Params *p, osc_States *dx);
BLOCKC_HOSTDEV void osc_step(brt_Method m, double t, double h, osc_States *x,
	const osc_Inputs *u, const osc_Params *p);
BLOCKC_HOSTDEV void osc_project(osc_States *x, const osc_Params *p);
BLOCKC_HOSTDEV int osc_events(const osc_Params *p, double *times, int cap);

#endif
