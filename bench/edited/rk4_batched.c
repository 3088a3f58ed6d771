/*
 * rk4_batched.c - evidence for a larger emitter change: blockc's RK4
 * step for kvasnica_longitudinal rewritten the way an emitter could write
 * it after two analyses, keeping the generated structs and the generated
 * arithmetic (every formula below is the generated one, so the results
 * are bit for bit the same; rk4_kvasnica checks: difference 0).
 *
 *   1. Independent components.  Within a step the Steps are held at
 *      t_major, so no TF reads another's state: the 16 states split into
 *      four components, and each can take its whole RK4 step alone,
 *      component after component, instead of stage after stage over the
 *      whole model.  A component's live values fit in registers.
 *   2. Batching.  The four components have the same shape (a TransferFcn
 *      of order 4): one loop over the instances, with the instance as the
 *      innermost index of local copies of their states and coefficients,
 *      so the loop body is plain unit-stride arithmetic that GCC
 *      vectorises at -O2 (two instances per SSE2 register, four with
 *      AVX2), the way the hand-fused step of bench/hand_fused.c is.
 *
 * The gather into and the scatter out of the local copies cost 16 + 16
 * loads and 16 stores per step; the States and Params structs, and so
 * the runtime's view of the model, stay as they are.  Measured (see
 * bench/README.md): twice as fast as the generated step at -O3
 * -march=native, where the loop is one iteration of 256-bit code; at
 * -O2 the gather and scatter cost about what two-wide SIMD saves.
 */
#include "kvasnica_longitudinal.h"
#include "edited.h"

#define NB 4  /* instances in the batch */

static BLOCKC_HOSTDEV void
batched_step_rk4(double t, double h, kvasnica_longitudinal_States *x, const kvasnica_longitudinal_Inputs *u,
    const kvasnica_longitudinal_Params *p)
{
	double xb[4][NB], ab[4][NB], ub[NB];
	int b, j;

	(void)t;
	/* Step 'throttle': y = t_major < time ? before : after */
	const double throttle_y = u->t0 < 0.0 ? 0.0 : 1.0;

	/* Step 'elevator': y = t_major < time ? before : after */
	const double elevator_y = u->t0 < 0.0 ? 0.0 : 1.0;

	/* Batch of TransferFcn 'V_throttle', 'V_elevator', 'alpha_throttle',
	 * 'alpha_elevator': state j of instance b in xb[j][b] */
	for (j = 0; j < 4; j++) {
		xb[j][0] = x->V_throttle[j];
		xb[j][1] = x->V_elevator[j];
		xb[j][2] = x->alpha_throttle[j];
		xb[j][3] = x->alpha_elevator[j];
		ab[j][0] = p->V_throttle_a[j];
		ab[j][1] = p->V_elevator_a[j];
		ab[j][2] = p->alpha_throttle_a[j];
		ab[j][3] = p->alpha_elevator_a[j];
	}
	ub[0] = throttle_y;
	ub[1] = elevator_y;
	ub[2] = throttle_y;
	ub[3] = elevator_y;

	for (b = 0; b < NB; b++) {
		const double x0 = xb[0][b], x1 = xb[1][b], x2 = xb[2][b], x3 = xb[3][b];
		const double a0 = ab[0][b], a1 = ab[1][b], a2 = ab[2][b], a3 = ab[3][b];
		const double u0 = ub[b];
		double k1_0, k1_1, k1_2, k1_3, k2_0, k2_1, k2_2, k2_3;
		double k3_0, k3_1, k3_2, k3_3, k4_0, k4_1, k4_2, k4_3;
		double xs0, xs1, xs2, xs3;

		/* TransferFcn: derivatives at x */
		k1_0 = x1;
		k1_1 = x2;
		k1_2 = x3;
		k1_3 = u0 - a3 * x0 - a2 * x1 - a1 * x2 - a0 * x3;
		xs0 = x0 + h * 0.5 * k1_0;
		xs1 = x1 + h * 0.5 * k1_1;
		xs2 = x2 + h * 0.5 * k1_2;
		xs3 = x3 + h * 0.5 * k1_3;
		/* at x + h/2 k1 */
		k2_0 = xs1;
		k2_1 = xs2;
		k2_2 = xs3;
		k2_3 = u0 - a3 * xs0 - a2 * xs1 - a1 * xs2 - a0 * xs3;
		xs0 = x0 + h * 0.5 * k2_0;
		xs1 = x1 + h * 0.5 * k2_1;
		xs2 = x2 + h * 0.5 * k2_2;
		xs3 = x3 + h * 0.5 * k2_3;
		/* at x + h/2 k2 */
		k3_0 = xs1;
		k3_1 = xs2;
		k3_2 = xs3;
		k3_3 = u0 - a3 * xs0 - a2 * xs1 - a1 * xs2 - a0 * xs3;
		xs0 = x0 + h * k3_0;
		xs1 = x1 + h * k3_1;
		xs2 = x2 + h * k3_2;
		xs3 = x3 + h * k3_3;
		/* at x + h k3 */
		k4_0 = xs1;
		k4_1 = xs2;
		k4_2 = xs3;
		k4_3 = u0 - a3 * xs0 - a2 * xs1 - a1 * xs2 - a0 * xs3;
		xb[0][b] = x0 + h * ((1.0 / 6.0) * k1_0 + (1.0 / 3.0) * k2_0 + (1.0 / 3.0) * k3_0 + (1.0 / 6.0) * k4_0);
		xb[1][b] = x1 + h * ((1.0 / 6.0) * k1_1 + (1.0 / 3.0) * k2_1 + (1.0 / 3.0) * k3_1 + (1.0 / 6.0) * k4_1);
		xb[2][b] = x2 + h * ((1.0 / 6.0) * k1_2 + (1.0 / 3.0) * k2_2 + (1.0 / 3.0) * k3_2 + (1.0 / 6.0) * k4_2);
		xb[3][b] = x3 + h * ((1.0 / 6.0) * k1_3 + (1.0 / 3.0) * k2_3 + (1.0 / 3.0) * k3_3 + (1.0 / 6.0) * k4_3);
	}

	for (j = 0; j < 4; j++) {
		x->V_throttle[j] = xb[j][0];
		x->V_elevator[j] = xb[j][1];
		x->alpha_throttle[j] = xb[j][2];
		x->alpha_elevator[j] = xb[j][3];
	}
}

BLOCKC_HOSTDEV void
batched_step(brt_Method method, double t, double h, kvasnica_longitudinal_States *x,
    const kvasnica_longitudinal_Inputs *u, const kvasnica_longitudinal_Params *p)
{
	switch (method) {
	case BRT_RK4:
	default:
		batched_step_rk4(t, h, x, u, p);
		break;
	}
}
