/*
 * duo.c - the single-process model of duo.h: the structs' descriptor and
 * entry points, following brt_model.h as generated code would.
 */
#include <stddef.h>

#include "duo.h"

static void
default_params(void *pv)
{
	duo_Params *p = pv;

	p->w = 1;
	p->x0[0] = 1;
	p->x0[1] = 0;
	p->nw = -p->w;
}

static void
derive_params(void *pv)
{
	duo_Params *p = pv;

	p->nw = -p->w;
}

static void
init(void *xv, const void *pv)
{
	duo_States *x = xv;
	const duo_Params *p = pv;

	x->A = p->x0[0];
	x->B = p->x0[1];
}

static void
outputs(double t, const void *xv, const void *u, const void *p, void *yv)
{
	const duo_States *x = xv;
	duo_Outputs *y = yv;

	(void)t;
	(void)u;
	(void)p;
	y->x1 = x->A;
	y->x2 = x->B;
}

static void
derivatives(double t, const void *xv, const void *u, const void *p,
            void *dxv)
{
	const duo_States *x = xv;
	duo_States *dx = dxv;

	dx->A = duo_dA(x->B, p);
	dx->B = duo_dB(t, x->A, u, p);
}

static void
step(brt_Method m, double t, double h, void *xv, const void *uv,
     const void *pv)
{
	duo_States *x = xv;
	const duo_Inputs *u = uv;
	const duo_Params *p = pv;
	double a = x->A, b = x->B, sa, sb;
	double ka1, ka2, ka3, ka4, kb1, kb2, kb3, kb4;

	ka1 = duo_dA(b, p);
	kb1 = duo_dB(t, a, u, p);
	if (m == BRT_EULER) {
		x->A = duo_full(a, h, ka1);
		x->B = duo_full(b, h, kb1);
		return;
	}
	sa = duo_half(a, h, ka1);
	sb = duo_half(b, h, kb1);
	ka2 = duo_dA(sb, p);
	kb2 = duo_dB(t + 0.5 * h, sa, u, p);
	sa = duo_half(a, h, ka2);
	sb = duo_half(b, h, kb2);
	ka3 = duo_dA(sb, p);
	kb3 = duo_dB(t + 0.5 * h, sa, u, p);
	sa = duo_full(a, h, ka3);
	sb = duo_full(b, h, kb3);
	ka4 = duo_dA(sb, p);
	kb4 = duo_dB(t + h, sa, u, p);
	x->A = duo_rk4(a, h, ka1, ka2, ka3, ka4);
	x->B = duo_rk4(b, h, kb1, kb2, kb3, kb4);
}

static void
project(void *x, const void *p)
{
	(void)x;
	(void)p;
}

static int
events(const void *p, double *times, int cap)
{
	(void)p;
	(void)times;
	(void)cap;
	return 0;
}

static const brt_Field inputs_[] = {
	{ "u", "u", offsetof(duo_Inputs, u), offsetof(duo_Inputs, u_rate), 1 },
};

static const brt_Field outputs_[] = {
	{ "x1", "x1", offsetof(duo_Outputs, x1), 0, 1 },
	{ "x2", "x2", offsetof(duo_Outputs, x2), 0, 1 },
};

static const brt_Field states_[] = {
	{ "A", "A", offsetof(duo_States, A), 0, 1 },
	{ "B", "B", offsetof(duo_States, B), 0, 1 },
};

static const brt_Field tunable_[] = {
	{ "w", "", offsetof(duo_Params, w), 0, 1 },
	{ "x0", "", offsetof(duo_Params, x0), 0, 2 },
};

const brt_Model duo_model = {
	.name = "duo",
	.hash = "5d1c0a7e3b9f2468",
	.method = BRT_RK4,
	.step_size = 0.01,
	.stop_time = 10,
	.sizeof_inputs = sizeof(duo_Inputs),
	.sizeof_outputs = sizeof(duo_Outputs),
	.sizeof_states = sizeof(duo_States),
	.sizeof_params = sizeof(duo_Params),
	.ninputs = 1, .input_fields = inputs_,
	.noutputs = 2, .output_fields = outputs_,
	.nstates = 2, .state_fields = states_,
	.nx = 2,
	.ntunable = 2, .tunable_fields = tunable_,
	.default_params = default_params,
	.derive_params = derive_params,
	.init = init,
	.outputs = outputs,
	.derivatives = derivatives,
	.step = step,
	.project = project,
	.events = events,
};
