/*
 * blocks_continuous.c - more continuous-time blocks: ZeroPole, a transfer
 * function given by its zeros, poles and gain; Derivative, the
 * difference quotient of its input between major steps; PID, the
 * parallel continuous controller with a filtered derivative and clamping
 * anti-windup; SecondOrderIntegrator, x'' = u with limits on x and x'.
 *
 * ZeroPole expands gain (s - z1)...(s - zm) / ((s - p1)...(s - pn)) into
 * polynomials (bk_zp_realize, shared with DiscreteZeroPole) and is then a
 * TransferFcn: the controllable canonical form of blocks.c, with its
 * states integrated by the solver.  Derivative is a block with memory, as
 * blocks_discrete.c's RateLimiter: its output, computed at each major
 * step (or hit) from the input, the input and the time of the step
 * before, holds over the stages of a step, as Simulink's Derivative
 * block's does between its time steps.  PID has two states, the
 * integral and the derivative filter's, and decides its clamping at every
 * stage from the unsaturated output at that stage; its ideal form is the
 * parallel one with the coefficients P I and P D.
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

/* ---- PID ---------------------------------------------------------------- */

/* Parallel form, Simulink's continuous PID Controller: v = P e + xi + d,
 * d = N (D e - xf), with states xi' = I e (0 while clamped), xf' = d;
 * y = min(max(v, lower), upper).  Clamping anti-windup: xi stops while v
 * is beyond a limit and I e would drive it further.  Both states start
 * at their ic (the filter's at 0). */
enum { PID_P, PID_I, PID_D, PID_N, PID_IC, PID_UPPER, PID_LOWER, PID_KB,
       PID_KT };

static int
coef_inf(const Block *b, int c, double v)
{
	const Term *t = b->coef[c].t[0];
	return term_is_const(t) && t->val == v;
}

static const char *const pid_forms[] = {"parallel", "ideal", NULL};
static const char *const pid_windups[] = {"clamping", "backcalc", NULL};
static const char *const pid_tracks[] = {"off", "on", NULL};

/* Back-calculation (antiwindup="backcalc"): xi' = I e + Kb (y - v); with
 * tracking="on", input 2 is the tracked signal: xi' gains Kt (u2 - y)
 * (Simulink's tracking mode, for bumpless transfer). */
static int
pid_backcalc(const Block *b)
{
	return bk_theword(b, "antiwindup", pid_windups) == 1;
}

static int
pid_tracking(const Block *b)
{
	return bk_theword(b, "tracking", pid_tracks) == 1;
}

static int
pid_ports(Block *b)
{
	int aw = bk_word(b, "antiwindup", pid_windups);
	int tr = bk_word(b, "tracking", pid_tracks);
	if (aw < 0 || tr < 0)
		return 0;
	b->nin = 1 + tr;
	b->nout = 1;
	return 1;
}

/* The ideal form P (1 + I/s + D N s/(s + N)): coefficient c (I or D)
 * becomes P times the parameter, the parallel form's gain. */
static void
pid_ideal(Block *b, int c)
{
	Term **t = xalloc(sizeof *t);
	t[0] = term_binary(TM_MUL, b->coef[PID_P].t[0], b->coef[c].t[0]);
	b->coef[c].t = t;
	b->coef[c].derived = !term_is_const(t[0]);
}

static int
pid_realize(Block *b)
{
	static const char *const n[] = {"P", "I", "D", "N", "ic", NULL};
	static const char *const lim[] = {"upper", "lower", NULL};
	const Value *lo = bk_pval(b, "lower"), *hi = bk_pval(b, "upper");
	int k, form = bk_word(b, "form", pid_forms);

	if (form < 0)
		return 0;
	for (k = 0; k < b->nin; k++)
		if (b->in[k].width != 1) {
			diag_error(b->in[k].loc, "wrong vector size: PID '%s' is "
			           "single-input, its %s has width %d", b->path,
			           k ? "tracking input" : "input", b->in[k].width);
			return 0;
		}
	if (!bk_scalars_realize(b, n))
		return 0;
	if (form == 1) {
		pid_ideal(b, PID_I);
		pid_ideal(b, PID_D);
	}
	for (k = 0; lim[k]; k++)
		if (!bk_needscalar(b, lim[k]) || isnan(bk_pval(b, lim[k])->e[0]->val)) {
			diag_error(b->loc, "parameter '%s' of PID '%s' must be a "
			           "number or inf", lim[k], b->path);
			return 0;
		}
	if (!(bk_pval(b, "N")->e[0]->val > 0)) {
		diag_error(b->loc, "parameter 'N' of PID '%s', the derivative "
		           "filter's coefficient, must be > 0", b->path);
		return 0;
	}
	if (!(lo->e[0]->val < hi->e[0]->val)) {
		diag_error(b->loc, "PID '%s' has its lower output limit at or "
		           "above its upper one", b->path);
		return 0;
	}
	bk_runtime_check(b, term_const(0.0), bk_pval(b, "N")->e[0], 1,
	                 xprintf("parameter 'N' of PID '%s' must be > 0",
	                         b->path));
	bk_runtime_check(b, lo->e[0], hi->e[0], 1, xprintf("PID '%s' has its "
	                 "lower output limit at or above its upper one",
	                 b->path));
	bk_valcoef(b, "upper");
	bk_valcoef(b, "lower");
	for (k = 0; k < 2; k++) {
		const char *g = k ? "Kt" : "Kb";
		if (!bk_needscalar(b, g) || !isfinite(bk_pval(b, g)->e[0]->val)) {
			diag_error(b->loc, "parameter '%s' of PID '%s' must be a finite "
			           "number", g, b->path);
			return 0;
		}
		bk_valcoef(b, g);
	}
	b->nx = 2;
	b->ft[0] = !(coef_inf(b, PID_P, 0) && coef_inf(b, PID_D, 0));
	if (b->nin > 1)
		b->ft[1] = 0;   /* the tracked signal only steers xi' */
	return 1;
}

static int
pid_limited(const Block *b)
{
	return !coef_inf(b, PID_UPPER, INFINITY) ||
	       !coef_inf(b, PID_LOWER, -INFINITY);
}

/* Declares d and v, for the outputs (deriv 0: "d", "v") or the
 * derivatives ("dd", "dv"); v only where it is read, d only with a D that
 * may be nonzero (else the filter state stays 0), and P u only with a P
 * that may be. */
static void
pid_pre(Emit *e, const Block *b, int deriv)
{
	const char *d = deriv ? "dd" : "d", *v = deriv ? "dv" : "v";
	int hasd = !coef_inf(b, PID_D, 0), hasp = !coef_inf(b, PID_P, 0);
	Buf t = {0};

	/* each read asked for where it is made (body.c keeps what is read) */
	if (hasd)
		bk_decl(e, b, "double", d, "%s * (%s * %s - %s)",
		        emit_coef(e, b, PID_N, 0), emit_coef(e, b, PID_D, 0),
		        emit_in(e, b, 0, 0), emit_x(e, b, 1));
	/* the derivatives read v only for an anti-windup or tracking */
	if (deriv && !pid_limited(b) && !pid_tracking(b))
		return;
	if (hasp)
		buf_printf(&t, "%s * %s + ", emit_coef(e, b, PID_P, 0),
		           emit_in(e, b, 0, 0));
	buf_puts(&t, emit_x(e, b, 0));
	if (hasd)
		buf_printf(&t, " + %s", bk_local(e, b, d));
	bk_decl(e, b, "double", v, "%s", t.s);
	free(t.s);
}

/* y = sat(v) as C, v the local named tag. */
static const char *
pid_y(Emit *e, const Block *b, const char *tag)
{
	const char *v = bk_local(e, b, tag);
	if (!pid_limited(b))
		return v;
	return xprintf("fmin(fmax(%s, %s), %s)", v, emit_coef(e, b, PID_LOWER, 0),
	               emit_coef(e, b, PID_UPPER, 0));
}

static void
pid_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	bk_put(e, pid_y(e, b, "v"));
}

static void
pid_deriv(Emit *e, const Block *b, int i)
{
	const char *ie;

	if (i == 1) {
		bk_put(e, coef_inf(b, PID_D, 0) ? "0.0" : bk_local(e, b, "dd"));
		return;
	}
	ie = xprintf("%s * %s", emit_coef(e, b, PID_I, 0), emit_in(e, b, 0, 0));
	if (pid_tracking(b))
		ie = xprintf("(%s + %s * (%s - %s))", ie, emit_coef(e, b, PID_KT, 0),
		             emit_in(e, b, 1, 0), pid_y(e, b, "dv"));
	if (!pid_limited(b)) {
		bk_put(e, ie);
		return;
	}
	if (pid_backcalc(b)) {
		const char *v = bk_local(e, b, "dv");
		buf_printf(e->b, "%s + %s * (%s - %s)", ie, emit_coef(e, b, PID_KB, 0),
		           pid_y(e, b, "dv"), v);
		return;
	}
	{
		const char *v = bk_local(e, b, "dv");
		buf_printf(e->b, "(%s > %s && %s > 0.0) || (%s < %s && %s < 0.0) "
		           "? 0.0 : %s", v, emit_coef(e, b, PID_UPPER, 0), ie, v,
		           emit_coef(e, b, PID_LOWER, 0), ie, ie);
	}
}

static void
pid_init(Emit *e, const Block *b, int i)
{
	bk_put(e, i == 0 ? emit_coef(e, b, PID_IC, 0) : "0.0");
}

/* ---- SecondOrderIntegrator ------------------------------------------------ */

/* x'' = u: states x (elements 0 .. w-1) and v = x' (w .. 2w-1), with
 * limits on each.  As the Integrator's, the limits act at step times: x
 * stops (x' = 0) while it sat at a limit at the start of the step and v
 * pushes outward, v stops while v sat at its limit and u pushes outward
 * or x sat at its limit and u pushes outward; after each step the states
 * are clamped, and v is set to 0 where x reached its limit moving
 * outward (Simulink's "reinitialize dx/dt when x reaches saturation"). */
enum { SO_X0, SO_DX0, SO_XU, SO_XL, SO_DXU, SO_DXL };

static int
soi_ports(Block *b)
{
	b->nin = 1;
	b->nout = 2;
	return 1;
}

static int
soi_widths(Block *b, int force)
{
	int w = bk_maxin(b, force);
	if (!w)
		return 0;
	b->out_width[0] = b->out_width[1] = w;
	return 1;
}

static int
soi_realize(Block *b)
{
	static const char *const n[] = {"x0", "dx0", NULL};
	static const char *const lim[] = {"xupper", "xlower", "dxupper",
	                                  "dxlower", NULL};
	int k;

	b->ft[0] = 0;
	if (!bk_scalars_realize(b, n))
		return 0;
	for (k = 0; lim[k]; k++)
		if (!bk_needscalar(b, lim[k]) || isnan(bk_pval(b, lim[k])->e[0]->val)) {
			diag_error(b->loc, "parameter '%s' of SecondOrderIntegrator "
			           "'%s' must be a number or inf", lim[k], b->path);
			return 0;
		}
	for (k = 0; k < 4; k += 2) {
		const Term *hi = bk_pval(b, lim[k])->e[0];
		const Term *lo = bk_pval(b, lim[k + 1])->e[0];
		const char *msg = xprintf("SecondOrderIntegrator '%s' has %s above "
		                          "%s", b->path, lim[k + 1], lim[k]);
		if (!(lo->val <= hi->val)) {
			diag_error(b->loc, "%s", msg);
			return 0;
		}
		bk_runtime_check(b, lo, hi, 0, msg);
		bk_valcoef(b, lim[k]);
		bk_valcoef(b, lim[k + 1]);
	}
	b->nx = 2 * b->out_width[0];
	return 1;
}

static int
soi_limited(const Block *b, int c)
{
	const Term *t = b->coef[c].t[0];
	return !term_is_const(t) || !isinf(t->val);
}

/* "(s >= hi && p > 0.0) || (s <= lo && p < 0.0)" for the limits (c, c+1)
 * that exist, or NULL: state s at a limit with p pushing outward. */
static const char *
pushing(Emit *e, const Block *b, int c, const char *s, const char *p)
{
	const char *up = soi_limited(b, c) ? xprintf("(%s >= %s && %s > 0.0)",
	                 s, emit_coef(e, b, c, 0), p) : NULL;
	const char *lo = soi_limited(b, c + 1) ? xprintf("(%s <= %s && %s < 0.0)",
	                 s, emit_coef(e, b, c + 1, 0), p) : NULL;
	if (up && lo)
		return xprintf("%s || %s", up, lo);
	return up ? up : lo;
}

static void
clamped(Emit *e, const Block *b, int c, const char *s)
{
	if (soi_limited(b, c) || soi_limited(b, c + 1))
		buf_printf(e->b, "fmin(fmax(%s, %s), %s)", s,
		           emit_coef(e, b, c + 1, 0), emit_coef(e, b, c, 0));
	else
		bk_put(e, s);
}

static void
soi_output(Emit *e, const Block *b, int port, int i)
{
	int w = b->out_width[0];
	if (port == 0)
		clamped(e, b, SO_XU, emit_x(e, b, i));
	else
		clamped(e, b, SO_DXU, emit_x(e, b, w + i));
}

static void
soi_deriv(Emit *e, const Block *b, int i)
{
	int w = b->out_width[0], j = i % w;
	const char *u, *v, *c1, *c2;

	/* each asked for where it is read: a read the text does not make
	 * would keep a stage state alive (body.c) */
	if (i < w) {
		v = emit_x(e, b, w + j);
		c1 = pushing(e, b, SO_XU, emit_xmajor(e, b, j), v);
		if (c1)
			buf_printf(e->b, "%s ? 0.0 : %s", c1, v);
		else
			bk_put(e, v);
		return;
	}
	u = emit_in(e, b, 0, j);
	c1 = pushing(e, b, SO_DXU, emit_xmajor(e, b, w + j), u);
	c2 = pushing(e, b, SO_XU, emit_xmajor(e, b, j), u);
	if (c1 && c2)
		buf_printf(e->b, "%s || %s ? 0.0 : %s", c1, c2, u);
	else if (c1 || c2)
		buf_printf(e->b, "%s ? 0.0 : %s", c1 ? c1 : c2, u);
	else
		bk_put(e, u);
}

static void
soi_init(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, i < b->out_width[0] ? SO_X0 : SO_DX0, 0));
}

static void
soi_project(Emit *e, const Block *b)
{
	int w = b->out_width[0], i;
	for (i = 0; i < w; i++) {
		const char *x = emit_x(e, b, i), *v = emit_x(e, b, w + i);
		if (soi_limited(b, SO_XU))
			buf_printf(e->b, "\tif (%s >= %s) {\n\t\t%s = %s;\n"
			           "\t\tif (%s > 0.0)\n\t\t\t%s = 0.0;\n\t}\n", x,
			           emit_coef(e, b, SO_XU, 0), x,
			           emit_coef(e, b, SO_XU, 0), v, v);
		if (soi_limited(b, SO_XL))
			buf_printf(e->b, "\tif (%s <= %s) {\n\t\t%s = %s;\n"
			           "\t\tif (%s < 0.0)\n\t\t\t%s = 0.0;\n\t}\n", x,
			           emit_coef(e, b, SO_XL, 0), x,
			           emit_coef(e, b, SO_XL, 0), v, v);
		if (soi_limited(b, SO_DXU))
			buf_printf(e->b, "\tif (%s > %s)\n\t\t%s = %s;\n", v,
			           emit_coef(e, b, SO_DXU, 0), v,
			           emit_coef(e, b, SO_DXU, 0));
		if (soi_limited(b, SO_DXL))
			buf_printf(e->b, "\tif (%s < %s)\n\t\t%s = %s;\n", v,
			           emit_coef(e, b, SO_DXL, 0), v,
			           emit_coef(e, b, SO_DXL, 0));
	}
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

const BlockOps bk_ops_PID = {
	.ports = pid_ports,
	.widths = bk_width_one,
	.realize = pid_realize,
	.emit_output = pid_output,
	.emit_deriv = pid_deriv,
	.emit_init = pid_init,
	.emit_pre = pid_pre,
};

const BlockOps bk_ops_SECONDORDERINTEGRATOR = {
	.ports = soi_ports,
	.widths = soi_widths,
	.realize = soi_realize,
	.emit_output = soi_output,
	.emit_deriv = soi_deriv,
	.emit_init = soi_init,
	.emit_project = soi_project,
};
