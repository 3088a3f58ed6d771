/*
 * blocks_continuous.c - more continuous-time blocks: ZeroPole, a transfer
 * function given by its zeros, poles and gain, and Derivative, the
 * difference quotient of its input between major steps.
 *
 * ZeroPole expands gain (s - z1)...(s - zm) / ((s - p1)...(s - pn)) into
 * polynomials (bk_zp_realize, shared with DiscreteZeroPole) and is then a
 * TransferFcn: the controllable canonical form of blocks.c, with its
 * states integrated by the solver.  Derivative is a block with memory, as
 * blocks_discrete.c's RateLimiter: its output, computed at each major
 * step (or hit) from the input, the input and the time of the step
 * before, holds over the stages of a step, as Simulink's Derivative
 * block's does between its time steps.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

/* ---- ZeroPole ---------------------------------------------------------- */

static void
zp_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	bk_tf_output(e, b, b->nx, emit_x);
}

/* x1' = x2, ..., xn' = u - a_n x1 - ... - a_1 xn. */
static void
zp_deriv(Emit *e, const Block *b, int i)
{
	if (i < b->nx - 1)
		bk_put(e, emit_x(e, b, i + 1));
	else
		bk_tf_last(e, b, b->nx, emit_x);
}

/* ---- Derivative -------------------------------------------------------- */

/* y = (u - up)/(t - tp), up and tp the input and the time of the last
 * major step (or hit); 0 at the first.  Memory: up per element, tp, and
 * 1 once there was a step. */
static int
deriv_realize(Block *b)
{
	bk_allft(b);
	b->nd = b->out_width[0] + 2;
	return 1;
}

static void
deriv_output(Emit *e, const Block *b, int port, int i)
{
	int w = b->out_width[0];
	(void)port;
	buf_printf(e->b, "%s != 0.0 ? (%s - %s) / (%s - %s) : 0.0",
	           emit_mem(e, b, w + 1), emit_in(e, b, 0, i), emit_mem(e, b, i),
	           emit_time(e), emit_mem(e, b, w));
}

static void
deriv_update(Emit *e, const Block *b)
{
	int w = b->out_width[0], i;
	for (i = 0; i < w; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, i),
		           emit_in(e, b, 0, i));
	buf_printf(e->b, "\t%s = %s;\n\t%s = 1.0;\n", emit_mem(e, b, w),
	           emit_time(e), emit_mem(e, b, w + 1));
}

/* ---- the table --------------------------------------------------------- */

const BlockOps bk_ops_ZEROPOLE = {
	.ports = bk_ports_siso,
	.widths = bk_width_one,
	.realize = bk_zp_realize,
	.emit_output = zp_output,
	.emit_deriv = zp_deriv,
	.emit_init = bk_zero_init,
	.dcoefs = 1u << TF_A,
};

const BlockOps bk_ops_DERIVATIVE = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = deriv_realize,
	.emit_output = deriv_output,
	.emit_minit = bk_zero_init,
	.emit_update = deriv_update,
};
