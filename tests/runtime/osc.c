/*
 * osc.c - the hand-written stand-in for generated code (see osc.h): the
 * four structs, the entry points and the descriptor, following
 * brt_model.h to the letter.  Inputs are evaluated at each stage time as
 * value + (t - t0)*rate; the Step block is evaluated at the stage time
 * too ("t < tkick ? 0 : kick"), as the plainest generated code would.
 * step() is an explicit Runge-Kutta step over the Butcher tableau of
 * the method asked for, followed by the projection that clamps the
 * limited integrator.
 */
#include <math.h>
#include <stddef.h>

#include "osc.h"

void
osc_default_params(osc_Params *p)
{
	p->w = 3;
	p->zeta = 0.1;
	p->x0[0] = 1;
	p->x0[1] = 0;
	p->tkick = 1;
	p->kick = 2;
	p->cap = INFINITY;
	osc_derive_params(p);
}

void
osc_derive_params(osc_Params *p)
{
	p->a0 = p->w * p->w;
	p->a1 = 2 * p->zeta * p->w;
}

void
osc_init(osc_States *x, const osc_Params *p)
{
	x->plant[0] = p->x0[0];
	x->plant[1] = p->x0[1];
	x->area = 0;
}

void
osc_outputs(double t, const osc_States *x, const osc_Inputs *u,
            const osc_Params *p, osc_Outputs *y)
{
	(void)p;
	/* plant (StateSpace): y = C x */
	y->pos = x->plant[0];
	y->state[0] = x->plant[0];
	y->state[1] = x->plant[1];
	/* area (Integrator): y = x */
	y->area = x->area;
	/* Inports fed through */
	y->uin = u->u + (t - u->t0) * u->u_rate;
	y->din[0] = u->d[0] + (t - u->t0) * u->d_rate[0];
	y->din[1] = u->d[1] + (t - u->t0) * u->d_rate[1];
}

void
osc_derivatives(double t, const osc_States *x, const osc_Inputs *u,
                const osc_Params *p, osc_States *dx)
{
	/* u (Inport) */
	double in = u->u + (t - u->t0) * u->u_rate;
	/* kick (Step): y = t < time ? before : after */
	double kick = t < p->tkick ? 0 : p->kick;
	/* force (Sum) */
	double force = in + kick;

	/* plant (StateSpace): x' = A x + B u */
	dx->plant[0] = x->plant[1];
	dx->plant[1] = force - p->a1 * x->plant[1] - p->a0 * x->plant[0];
	/* area (Integrator, upper = cap): x' = u, held at the limit */
	dx->area = x->area >= p->cap && x->plant[0] > 0 ? 0 : x->plant[0];
}

void
osc_project(osc_States *x, const osc_Params *p)
{
	if (x->area > p->cap)
		x->area = p->cap;
}

int
osc_events(const osc_Params *p, double *times, int cap)
{
	if (cap > 0)
		times[0] = p->tkick;
	return 1;
}

/* Butcher tableaus, lower triangle of a row-major, stage count first. */
static const struct {
	int s;
	double c[6], a[6][6], b[6];
} tableau[BRT_NMETHODS] = {
	[BRT_EULER] = { 1, { 0 }, { { 0 } }, { 1 } },
	[BRT_HEUN] = { 2, { 0, 1 }, { { 0 }, { 1 } }, { 0.5, 0.5 } },
	[BRT_BS3] = { 3, { 0, 0.5, 0.75 },
		{ { 0 }, { 0.5 }, { 0, 0.75 } },
		{ 2.0 / 9, 1.0 / 3, 4.0 / 9 } },
	[BRT_RK4] = { 4, { 0, 0.5, 0.5, 1 },
		{ { 0 }, { 0.5 }, { 0, 0.5 }, { 0, 0, 1 } },
		{ 1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6 } },
	[BRT_DP5] = { 6, { 0, 0.2, 0.3, 0.8, 8.0 / 9, 1 },
		{ { 0 },
		  { 0.2 },
		  { 3.0 / 40, 9.0 / 40 },
		  { 44.0 / 45, -56.0 / 15, 32.0 / 9 },
		  { 19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729 },
		  { 9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176,
		    -5103.0 / 18656 } },
		{ 35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784,
		  11.0 / 84 } },
};

void
osc_step(brt_Method m, double t, double h, osc_States *x,
         const osc_Inputs *u, const osc_Params *p)
{
	osc_States k[6], xs;
	const double *kv, *x0 = (const double *)x;
	double *xv = (double *)&xs, *out;
	int s, j, i, n = sizeof *x / sizeof(double);

	for (s = 0; s < tableau[m].s; s++) {
		for (i = 0; i < n; i++) {
			xv[i] = x0[i];
			for (j = 0; j < s; j++) {
				kv = (const double *)&k[j];
				xv[i] += h * tableau[m].a[s][j] * kv[i];
			}
		}
		osc_derivatives(t + tableau[m].c[s] * h, &xs, u, p, &k[s]);
	}
	out = (double *)x;
	for (i = 0; i < n; i++)
		for (s = 0; s < tableau[m].s; s++) {
			kv = (const double *)&k[s];
			out[i] += h * tableau[m].b[s] * kv[i];
		}
	osc_project(x, p);
}

/* ---- the descriptor ---- */

static void
default_params(void *p)
{
	osc_default_params(p);
}

static void
derive_params(void *p)
{
	osc_derive_params(p);
}

static void
init(void *x, const void *p)
{
	osc_init(x, p);
}

static void
outputs(double t, const void *x, const void *u, const void *p, void *y)
{
	osc_outputs(t, x, u, p, y);
}

static void
derivatives(double t, const void *x, const void *u, const void *p, void *dx)
{
	osc_derivatives(t, x, u, p, dx);
}

static void
step(brt_Method m, double t, double h, void *x, const void *u, const void *p)
{
	osc_step(m, t, h, x, u, p);
}

static void
project(void *x, const void *p)
{
	osc_project(x, p);
}

static int
events(const void *p, double *times, int cap)
{
	return osc_events(p, times, cap);
}

static const brt_Field inputs[] = {
	{ "u", "u", offsetof(osc_Inputs, u), offsetof(osc_Inputs, u_rate), 1 },
	{ "d", "d", offsetof(osc_Inputs, d), offsetof(osc_Inputs, d_rate), 2 },
};

static const brt_Field outputs_[] = {
	{ "pos", "pos", offsetof(osc_Outputs, pos), 0, 1 },
	{ "state", "state", offsetof(osc_Outputs, state), 0, 2 },
	{ "area", "area_out", offsetof(osc_Outputs, area), 0, 1 },
	{ "uin", "uin", offsetof(osc_Outputs, uin), 0, 1 },
	{ "din", "din", offsetof(osc_Outputs, din), 0, 2 },
};

static const brt_Field states[] = {
	{ "plant", "plant", offsetof(osc_States, plant), 0, 2 },
	{ "area", "area", offsetof(osc_States, area), 0, 1 },
};

static const brt_Field tunable[] = {
	{ "w", "", offsetof(osc_Params, w), 0, 1 },
	{ "zeta", "", offsetof(osc_Params, zeta), 0, 1 },
	{ "x0", "", offsetof(osc_Params, x0), 0, 2 },
	{ "tkick", "", offsetof(osc_Params, tkick), 0, 1 },
	{ "kick", "", offsetof(osc_Params, kick), 0, 1 },
	{ "cap", "", offsetof(osc_Params, cap), 0, 1 },
};

const brt_Model osc_model = {
	.name = "osc",
	.hash = "0123456789abcdef",
	.method = BRT_RK4,
	.step_size = 0.01,
	.stop_time = 5,
	.sizeof_inputs = sizeof(osc_Inputs),
	.sizeof_outputs = sizeof(osc_Outputs),
	.sizeof_states = sizeof(osc_States),
	.sizeof_params = sizeof(osc_Params),
	.ninputs = 2, .input_fields = inputs,
	.noutputs = 5, .output_fields = outputs_,
	.nstates = 2, .state_fields = states,
	.nx = 3,
	.ntunable = 6, .tunable_fields = tunable,
	.default_params = default_params,
	.derive_params = derive_params,
	.init = init,
	.outputs = outputs,
	.derivatives = derivatives,
	.step = step,
	.project = project,
	.events = events,
};
