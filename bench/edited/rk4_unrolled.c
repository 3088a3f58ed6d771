/*
 * rk4_unrolled.c - evidence for an emitter change: blockc's RK4 step for
 * kvasnica_longitudinal, copied from the generated file and hand-edited
 * in one way only: every per-field stage loop
 *
 *     for (i = 0; i < 4; i++)
 *             xs.V_throttle[i] = x->V_throttle[i] + h * 0.5 * k1.V_throttle[i];
 *
 * is written out as one statement per element.  The derivatives function
 * is the generated one, verbatim.  The arithmetic, and so every result
 * bit, is unchanged (rk4_kvasnica checks: difference 0).
 *
 * Why it is faster: at -O2 GCC vectorises each 4-trip loop on its own,
 * two states of one TF at a time, while the inlined derivatives store
 * k1..k4 as scalars to the stack; the 16-byte loads that then read two
 * such stores at once cannot be forwarded from the store buffer
 * (`movsd %xmm8, 8(%rsp)` ... `movapd 8(%rsp), %xmm1`).  At -O3
 * -march=native each loop becomes one wide operation fed the same way.
 * Written out, the k's and stage states are scalar temporaries that GCC
 * scalarises.  bench/patches/emit-unroll.diff makes blockc emit this
 * shape.
 *
 * Regenerate by hand if the generated file changes shape; it uses the
 * generated header's types.
 */
#include "kvasnica_longitudinal.h"
#include "edited.h"

static inline BLOCKC_HOSTDEV void
derivs(double t, const kvasnica_longitudinal_States *x, const kvasnica_longitudinal_Inputs *u,
    const kvasnica_longitudinal_Params *p, kvasnica_longitudinal_States *dx)
{
	(void)t;
	/* Step 'throttle': y = t_major < time ? before : after */
	const double throttle_y = u->t0 < 0.0 ? 0.0 : 1.0;

	/* Step 'elevator': y = t_major < time ? before : after */
	const double elevator_y = u->t0 < 0.0 ? 0.0 : 1.0;

	/* TransferFcn 'V_throttle': derivatives */
	dx->V_throttle[0] = x->V_throttle[1];
	dx->V_throttle[1] = x->V_throttle[2];
	dx->V_throttle[2] = x->V_throttle[3];
	dx->V_throttle[3] = throttle_y - p->V_throttle_a[3] * x->V_throttle[0] - p->V_throttle_a[2] * x->V_throttle[1] - p->V_throttle_a[1] * x->V_throttle[2] - p->V_throttle_a[0] * x->V_throttle[3];

	/* TransferFcn 'V_elevator': derivatives */
	dx->V_elevator[0] = x->V_elevator[1];
	dx->V_elevator[1] = x->V_elevator[2];
	dx->V_elevator[2] = x->V_elevator[3];
	dx->V_elevator[3] = elevator_y - p->V_elevator_a[3] * x->V_elevator[0] - p->V_elevator_a[2] * x->V_elevator[1] - p->V_elevator_a[1] * x->V_elevator[2] - p->V_elevator_a[0] * x->V_elevator[3];

	/* TransferFcn 'alpha_throttle': derivatives */
	dx->alpha_throttle[0] = x->alpha_throttle[1];
	dx->alpha_throttle[1] = x->alpha_throttle[2];
	dx->alpha_throttle[2] = x->alpha_throttle[3];
	dx->alpha_throttle[3] = throttle_y - p->alpha_throttle_a[3] * x->alpha_throttle[0] - p->alpha_throttle_a[2] * x->alpha_throttle[1] - p->alpha_throttle_a[1] * x->alpha_throttle[2] - p->alpha_throttle_a[0] * x->alpha_throttle[3];

	/* TransferFcn 'alpha_elevator': derivatives */
	dx->alpha_elevator[0] = x->alpha_elevator[1];
	dx->alpha_elevator[1] = x->alpha_elevator[2];
	dx->alpha_elevator[2] = x->alpha_elevator[3];
	dx->alpha_elevator[3] = elevator_y - p->alpha_elevator_a[3] * x->alpha_elevator[0] - p->alpha_elevator_a[2] * x->alpha_elevator[1] - p->alpha_elevator_a[1] * x->alpha_elevator[2] - p->alpha_elevator_a[0] * x->alpha_elevator[3];
}

static BLOCKC_HOSTDEV void
unrolled_step_rk4(double t, double h, kvasnica_longitudinal_States *x, const kvasnica_longitudinal_Inputs *u,
    const kvasnica_longitudinal_Params *p)
{
	kvasnica_longitudinal_States k1, k2, k3, k4, xs;

	derivs(t, x, u, p, &k1);
	xs.V_throttle[0] = x->V_throttle[0] + h * 0.5 * k1.V_throttle[0];
	xs.V_throttle[1] = x->V_throttle[1] + h * 0.5 * k1.V_throttle[1];
	xs.V_throttle[2] = x->V_throttle[2] + h * 0.5 * k1.V_throttle[2];
	xs.V_throttle[3] = x->V_throttle[3] + h * 0.5 * k1.V_throttle[3];
	xs.V_elevator[0] = x->V_elevator[0] + h * 0.5 * k1.V_elevator[0];
	xs.V_elevator[1] = x->V_elevator[1] + h * 0.5 * k1.V_elevator[1];
	xs.V_elevator[2] = x->V_elevator[2] + h * 0.5 * k1.V_elevator[2];
	xs.V_elevator[3] = x->V_elevator[3] + h * 0.5 * k1.V_elevator[3];
	xs.alpha_throttle[0] = x->alpha_throttle[0] + h * 0.5 * k1.alpha_throttle[0];
	xs.alpha_throttle[1] = x->alpha_throttle[1] + h * 0.5 * k1.alpha_throttle[1];
	xs.alpha_throttle[2] = x->alpha_throttle[2] + h * 0.5 * k1.alpha_throttle[2];
	xs.alpha_throttle[3] = x->alpha_throttle[3] + h * 0.5 * k1.alpha_throttle[3];
	xs.alpha_elevator[0] = x->alpha_elevator[0] + h * 0.5 * k1.alpha_elevator[0];
	xs.alpha_elevator[1] = x->alpha_elevator[1] + h * 0.5 * k1.alpha_elevator[1];
	xs.alpha_elevator[2] = x->alpha_elevator[2] + h * 0.5 * k1.alpha_elevator[2];
	xs.alpha_elevator[3] = x->alpha_elevator[3] + h * 0.5 * k1.alpha_elevator[3];
	derivs(t + 0.5 * h, &xs, u, p, &k2);
	xs.V_throttle[0] = x->V_throttle[0] + h * 0.5 * k2.V_throttle[0];
	xs.V_throttle[1] = x->V_throttle[1] + h * 0.5 * k2.V_throttle[1];
	xs.V_throttle[2] = x->V_throttle[2] + h * 0.5 * k2.V_throttle[2];
	xs.V_throttle[3] = x->V_throttle[3] + h * 0.5 * k2.V_throttle[3];
	xs.V_elevator[0] = x->V_elevator[0] + h * 0.5 * k2.V_elevator[0];
	xs.V_elevator[1] = x->V_elevator[1] + h * 0.5 * k2.V_elevator[1];
	xs.V_elevator[2] = x->V_elevator[2] + h * 0.5 * k2.V_elevator[2];
	xs.V_elevator[3] = x->V_elevator[3] + h * 0.5 * k2.V_elevator[3];
	xs.alpha_throttle[0] = x->alpha_throttle[0] + h * 0.5 * k2.alpha_throttle[0];
	xs.alpha_throttle[1] = x->alpha_throttle[1] + h * 0.5 * k2.alpha_throttle[1];
	xs.alpha_throttle[2] = x->alpha_throttle[2] + h * 0.5 * k2.alpha_throttle[2];
	xs.alpha_throttle[3] = x->alpha_throttle[3] + h * 0.5 * k2.alpha_throttle[3];
	xs.alpha_elevator[0] = x->alpha_elevator[0] + h * 0.5 * k2.alpha_elevator[0];
	xs.alpha_elevator[1] = x->alpha_elevator[1] + h * 0.5 * k2.alpha_elevator[1];
	xs.alpha_elevator[2] = x->alpha_elevator[2] + h * 0.5 * k2.alpha_elevator[2];
	xs.alpha_elevator[3] = x->alpha_elevator[3] + h * 0.5 * k2.alpha_elevator[3];
	derivs(t + 0.5 * h, &xs, u, p, &k3);
	xs.V_throttle[0] = x->V_throttle[0] + h * k3.V_throttle[0];
	xs.V_throttle[1] = x->V_throttle[1] + h * k3.V_throttle[1];
	xs.V_throttle[2] = x->V_throttle[2] + h * k3.V_throttle[2];
	xs.V_throttle[3] = x->V_throttle[3] + h * k3.V_throttle[3];
	xs.V_elevator[0] = x->V_elevator[0] + h * k3.V_elevator[0];
	xs.V_elevator[1] = x->V_elevator[1] + h * k3.V_elevator[1];
	xs.V_elevator[2] = x->V_elevator[2] + h * k3.V_elevator[2];
	xs.V_elevator[3] = x->V_elevator[3] + h * k3.V_elevator[3];
	xs.alpha_throttle[0] = x->alpha_throttle[0] + h * k3.alpha_throttle[0];
	xs.alpha_throttle[1] = x->alpha_throttle[1] + h * k3.alpha_throttle[1];
	xs.alpha_throttle[2] = x->alpha_throttle[2] + h * k3.alpha_throttle[2];
	xs.alpha_throttle[3] = x->alpha_throttle[3] + h * k3.alpha_throttle[3];
	xs.alpha_elevator[0] = x->alpha_elevator[0] + h * k3.alpha_elevator[0];
	xs.alpha_elevator[1] = x->alpha_elevator[1] + h * k3.alpha_elevator[1];
	xs.alpha_elevator[2] = x->alpha_elevator[2] + h * k3.alpha_elevator[2];
	xs.alpha_elevator[3] = x->alpha_elevator[3] + h * k3.alpha_elevator[3];
	derivs(t + h, &xs, u, p, &k4);
	x->V_throttle[0] = x->V_throttle[0] + h * ((1.0 / 6.0) * k1.V_throttle[0] + (1.0 / 3.0) * k2.V_throttle[0] + (1.0 / 3.0) * k3.V_throttle[0] + (1.0 / 6.0) * k4.V_throttle[0]);
	x->V_throttle[1] = x->V_throttle[1] + h * ((1.0 / 6.0) * k1.V_throttle[1] + (1.0 / 3.0) * k2.V_throttle[1] + (1.0 / 3.0) * k3.V_throttle[1] + (1.0 / 6.0) * k4.V_throttle[1]);
	x->V_throttle[2] = x->V_throttle[2] + h * ((1.0 / 6.0) * k1.V_throttle[2] + (1.0 / 3.0) * k2.V_throttle[2] + (1.0 / 3.0) * k3.V_throttle[2] + (1.0 / 6.0) * k4.V_throttle[2]);
	x->V_throttle[3] = x->V_throttle[3] + h * ((1.0 / 6.0) * k1.V_throttle[3] + (1.0 / 3.0) * k2.V_throttle[3] + (1.0 / 3.0) * k3.V_throttle[3] + (1.0 / 6.0) * k4.V_throttle[3]);
	x->V_elevator[0] = x->V_elevator[0] + h * ((1.0 / 6.0) * k1.V_elevator[0] + (1.0 / 3.0) * k2.V_elevator[0] + (1.0 / 3.0) * k3.V_elevator[0] + (1.0 / 6.0) * k4.V_elevator[0]);
	x->V_elevator[1] = x->V_elevator[1] + h * ((1.0 / 6.0) * k1.V_elevator[1] + (1.0 / 3.0) * k2.V_elevator[1] + (1.0 / 3.0) * k3.V_elevator[1] + (1.0 / 6.0) * k4.V_elevator[1]);
	x->V_elevator[2] = x->V_elevator[2] + h * ((1.0 / 6.0) * k1.V_elevator[2] + (1.0 / 3.0) * k2.V_elevator[2] + (1.0 / 3.0) * k3.V_elevator[2] + (1.0 / 6.0) * k4.V_elevator[2]);
	x->V_elevator[3] = x->V_elevator[3] + h * ((1.0 / 6.0) * k1.V_elevator[3] + (1.0 / 3.0) * k2.V_elevator[3] + (1.0 / 3.0) * k3.V_elevator[3] + (1.0 / 6.0) * k4.V_elevator[3]);
	x->alpha_throttle[0] = x->alpha_throttle[0] + h * ((1.0 / 6.0) * k1.alpha_throttle[0] + (1.0 / 3.0) * k2.alpha_throttle[0] + (1.0 / 3.0) * k3.alpha_throttle[0] + (1.0 / 6.0) * k4.alpha_throttle[0]);
	x->alpha_throttle[1] = x->alpha_throttle[1] + h * ((1.0 / 6.0) * k1.alpha_throttle[1] + (1.0 / 3.0) * k2.alpha_throttle[1] + (1.0 / 3.0) * k3.alpha_throttle[1] + (1.0 / 6.0) * k4.alpha_throttle[1]);
	x->alpha_throttle[2] = x->alpha_throttle[2] + h * ((1.0 / 6.0) * k1.alpha_throttle[2] + (1.0 / 3.0) * k2.alpha_throttle[2] + (1.0 / 3.0) * k3.alpha_throttle[2] + (1.0 / 6.0) * k4.alpha_throttle[2]);
	x->alpha_throttle[3] = x->alpha_throttle[3] + h * ((1.0 / 6.0) * k1.alpha_throttle[3] + (1.0 / 3.0) * k2.alpha_throttle[3] + (1.0 / 3.0) * k3.alpha_throttle[3] + (1.0 / 6.0) * k4.alpha_throttle[3]);
	x->alpha_elevator[0] = x->alpha_elevator[0] + h * ((1.0 / 6.0) * k1.alpha_elevator[0] + (1.0 / 3.0) * k2.alpha_elevator[0] + (1.0 / 3.0) * k3.alpha_elevator[0] + (1.0 / 6.0) * k4.alpha_elevator[0]);
	x->alpha_elevator[1] = x->alpha_elevator[1] + h * ((1.0 / 6.0) * k1.alpha_elevator[1] + (1.0 / 3.0) * k2.alpha_elevator[1] + (1.0 / 3.0) * k3.alpha_elevator[1] + (1.0 / 6.0) * k4.alpha_elevator[1]);
	x->alpha_elevator[2] = x->alpha_elevator[2] + h * ((1.0 / 6.0) * k1.alpha_elevator[2] + (1.0 / 3.0) * k2.alpha_elevator[2] + (1.0 / 3.0) * k3.alpha_elevator[2] + (1.0 / 6.0) * k4.alpha_elevator[2]);
	x->alpha_elevator[3] = x->alpha_elevator[3] + h * ((1.0 / 6.0) * k1.alpha_elevator[3] + (1.0 / 3.0) * k2.alpha_elevator[3] + (1.0 / 3.0) * k3.alpha_elevator[3] + (1.0 / 6.0) * k4.alpha_elevator[3]);
}

BLOCKC_HOSTDEV void
unrolled_step(brt_Method method, double t, double h, kvasnica_longitudinal_States *x,
    const kvasnica_longitudinal_Inputs *u, const kvasnica_longitudinal_Params *p)
{
	switch (method) {
	case BRT_RK4:
	default:
		unrolled_step_rk4(t, h, x, u, p);
		break;
	}
}
