/*
 * blocks_discrete.c - the blocks with memory: discrete-time blocks
 * (UnitDelay, ZeroOrderHold, DiscreteIntegrator, DiscreteTransferFcn,
 * DiscreteFilter, DiscreteZeroPole, DiscreteStateSpace) and those that
 * remember their last major step (Memory, Relay, RateLimiter); the
 * delays and differences are in blocks_discrete2.c.
 *
 * Their memory (Block.nd doubles) changes only in the model's update, at
 * the block's sample hits (rates.c): the output expressions read it, the
 * update statements write it from the inputs and the block's own outputs
 * of the same hit.  Between hits the emitters hold the outputs (emit.h,
 * emit_held), so nothing here deals with stages or rates beyond asking
 * for the period T.  The formulas follow Simulink's documented ones, so
 * that a model ported from there gives the same sequence.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

/* The block's own output element i of port 0, as computed at this hit. */
static const char *
own(Emit *e, const Block *b, int i)
{
	const char *y = emit_signame(e, b->index, 0);
	return b->out_width[0] == 1 ? y : xprintf("%s[%d]", y, i);
}

const char *
bk_period(Emit *e, const Block *b)
{
	Buf s = {0};
	const char *r;
	if (b->rate < 0)
		ICE("'%s' has no discrete rate", b->path);
	buf_double(&s, e->m->rates[b->rate].period);
	r = xstrdup(s.s);
	free(s.s);
	return r;
}

static void
mem_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	bk_put(e, emit_mem(e, b, i));
}

/* ---- UnitDelay, Memory ------------------------------------------------- */

/* y = x, then x = u: UnitDelay at its sample hits, Memory at every major
 * step (its default rate is inherited, continuous). */
enum { DELAY_IC };

static int
delay_realize(Block *b)
{
	if (!bk_ic_fits(b))
		return 0;
	b->ft[0] = 0;
	b->nd = b->out_width[0];
	bk_valcoef(b, "ic");
	return 1;
}

static void
ic_minit(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, DELAY_IC, i));
}

static void
delay_update(Emit *e, const Block *b)
{
	int i;
	for (i = 0; i < b->nd; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, i),
		           emit_in(e, b, 0, i));
}

const BlockOps bk_ops_UNITDELAY = {
	.ports = bk_ports_siso,
	.widths = bk_ic_widths,
	.realize = delay_realize,
	.emit_output = mem_output,
	.emit_minit = ic_minit,
	.emit_update = delay_update,
	.discrete = 1,
};

const BlockOps bk_ops_MEMORY = {
	.ports = bk_ports_siso,
	.widths = bk_ic_widths,
	.realize = delay_realize,
	.emit_output = mem_output,
	.emit_minit = ic_minit,
	.emit_update = delay_update,
};

/* ---- ZeroOrderHold ------------------------------------------------------- */

/* y = u at the hits, held between: the holding is the emitters' (a
 * discrete rate), so the block itself is a wire. */
static int
zoh_realize(Block *b)
{
	b->ft[0] = 1;
	return 1;
}

static void
zoh_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	bk_put(e, emit_in(e, b, 0, i));
}

const BlockOps bk_ops_ZEROORDERHOLD = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = zoh_realize,
	.emit_output = zoh_output,
	.discrete = 1,
};

/* ---- DiscreteIntegrator ------------------------------------------------ */

/* With T the period and K the gain, at hit n:
 *   forward      y(n) = x(n)                x(n+1) = x(n) + K T u(n)
 *   backward     y(n) = x(n) + K T u(n)     x(n+1) = y(n)
 *   trapezoidal  y(n) = x(n) + K T/2 u(n)   x(n+1) = y(n) + K T/2 u(n)
 * y and x(n+1) are clamped to [lower, upper].  With a reset port (input
 * 2), a reset at hit n makes x(n) = ic first, so y(n) = ic for forward
 * Euler and ic plus the hit's own increment otherwise.  Memory: the
 * state per element, then (with a reset port) the reset input of the
 * previous hit, for edge detection. */
enum { DI_K, DI_IC, DI_UPPER, DI_LOWER };
enum { DI_FORWARD, DI_BACKWARD, DI_TRAPEZOIDAL };
static const char *const di_methods[] = {"forward", "backward",
                                         "trapezoidal", NULL};

static int
di_ports(Block *b)
{
	int r = bk_word(b, "reset", bk_resets);
	if (r < 0 || bk_word(b, "method", di_methods) < 0)
		return 0;
	b->nin = r == RS_NONE ? 1 : 2;
	b->nout = 1;
	return 1;
}

static int
di_realize(Block *b)
{
	int w = b->out_width[0], i;
	const Value *vu = bk_pval(b, "upper"), *vl = bk_pval(b, "lower");

	if (!bk_ic_fits(b) || !bk_needwidth(b, "gain", w) ||
	    !bk_finite(b, "gain") || !bk_needwidth(b, "upper", w) ||
	    !bk_needwidth(b, "lower", w))
		return 0;
	for (i = 0; i < w; i++) {
		const Term *tu = vu->e[value_len(vu) == 1 ? 0 : i];
		const Term *tl = vl->e[value_len(vl) == 1 ? 0 : i];
		if (!(tl->val <= tu->val)) {
			diag_error(b->loc, "%s '%s' has lower limit above its upper "
			           "limit", bk_typename(b), b->path);
			return 0;
		}
		bk_runtime_check(b, tl, tu, 0, xprintf("%s '%s' has lower limit "
		                 "above its upper limit", bk_typename(b), b->path));
	}
	if (b->nin == 2 && b->in[1].width != 1 && b->in[1].width != w) {
		diag_error(b->in[1].loc, "wrong vector size: the reset input of "
		           "%s '%s' has width %d, expected 1 or %d", bk_typename(b),
		           b->path, b->in[1].width, w);
		return 0;
	}
	b->ft[0] = bk_word(b, "method", di_methods) != DI_FORWARD;
	if (b->nin == 2)
		b->ft[1] = 1;
	b->nd = w + (b->nin == 2 ? b->in[1].width : 0);
	bk_valcoef(b, "gain");
	bk_valcoef(b, "ic");
	bk_valcoef(b, "upper");
	bk_valcoef(b, "lower");
	return 1;
}

/* The condition, as C, under which element i resets at this hit. */
static const char *
di_resetting(Emit *e, const Block *b, int i)
{
	int w = b->out_width[0], j = b->in[1].width == 1 ? 0 : i;
	return bk_edge(bk_word(b, "reset", bk_resets), emit_in(e, b, 1, j),
	               emit_mem(e, b, w + j));
}

static int
di_limited(const Block *b)
{
	int c, i;
	for (c = DI_UPPER; c <= DI_LOWER; c++)
		for (i = 0; i < b->coef[c].n; i++)
			if (!term_is_const(b->coef[c].t[i]) ||
			    !isinf(b->coef[c].t[i]->val))
				return 1;
	return 0;
}

/* Appends v clamped to the limits of element i, if it has any. */
static void
clamp(Emit *e, const Block *b, int i, const char *v)
{
	if (di_limited(b))
		buf_printf(e->b, "fmin(fmax(%s, %s), %s)", v,
		           emit_coef(e, b, DI_LOWER, i), emit_coef(e, b, DI_UPPER, i));
	else
		bk_put(e, v);
}

/* "K*T*u" (half of it for trapezoidal) of element i. */
static const char *
di_step(Emit *e, const Block *b, int i, int method)
{
	const char *kt = method == DI_TRAPEZOIDAL
	                 ? xprintf("0.5 * %s", bk_period(e, b)) : bk_period(e, b);
	if (!coef_is(b, DI_K, i, 1))
		kt = xprintf("%s * %s", emit_coef(e, b, DI_K, i), kt);
	return xprintf("%s * %s", kt, emit_in(e, b, 0, i));
}

static void
di_output(Emit *e, const Block *b, int port, int i)
{
	int method = bk_word(b, "method", di_methods);
	const char *x = emit_mem(e, b, i);
	(void)port;
	if (b->nin == 2)
		x = xprintf("(%s ? %s : %s)", di_resetting(e, b, i),
		            emit_coef(e, b, DI_IC, i), x);
	if (method != DI_FORWARD)
		x = xprintf("%s + %s", x, di_step(e, b, i, method));
	clamp(e, b, i, x);
}

static void
di_minit(Emit *e, const Block *b, int i)
{
	if (i < b->out_width[0])
		bk_put(e, emit_coef(e, b, DI_IC, i));
	else
		bk_put(e, "0.0");   /* the reset input before the first hit */
}

static void
di_update(Emit *e, const Block *b)
{
	int method = bk_word(b, "method", di_methods), w = b->out_width[0], i;

	for (i = 0; i < w; i++) {
		const char *y = own(e, b, i);
		buf_printf(e->b, "\t%s = ", emit_mem(e, b, i));
		if (method == DI_BACKWARD)
			bk_put(e, y);
		else   /* y(n) holds the reset and the limits already */
			clamp(e, b, i, xprintf("%s + %s", y, di_step(e, b, i, method)));
		buf_puts(e->b, ";\n");
	}
	/* the reset conditions above read the previous reset input: it is
	 * stored last */
	for (i = 0; b->nin == 2 && i < b->in[1].width; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, w + i),
		           emit_in(e, b, 1, i));
}

const BlockOps bk_ops_DISCRETEINTEGRATOR = {
	.ports = di_ports,
	.widths = bk_ic_widths,
	.realize = di_realize,
	.emit_output = di_output,
	.emit_minit = di_minit,
	.emit_update = di_update,
	.discrete = 1,
};

/* ---- DiscreteTransferFcn, DiscreteStateSpace ---------------------------- */

/* The continuous blocks' realizations with the shift for the derivative:
 * x(n+1) = A x(n) + B u(n), y(n) = C x(n) + D u(n); for a transfer
 * function in z the controllable canonical form, x1(n+1) = x2(n), ...,
 * xn(n+1) = u(n) - a_n x1(n) - ... - a_1 xn(n).  Every new state is
 * computed from the old ones before any is stored. */
static int
dtf_realize(Block *b)
{
	if (!bk_tf_realize(b))
		return 0;
	b->nd = b->nx;
	b->nx = 0;
	return 1;
}

static void
dtf_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	bk_tf_output(e, b, b->nd, emit_mem);
}

static void
dtf_update(Emit *e, const Block *b)
{
	int n = b->nd, j;

	if (n == 0)   /* a gain: den of degree 0 */
		return;
	buf_puts(e->b, "\t{\n\t\tconst double next = ");
	bk_tf_last(e, b, n, emit_mem);
	buf_puts(e->b, ";\n");
	for (j = 0; j + 1 < n; j++)
		buf_printf(e->b, "\t\t%s = %s;\n", emit_mem(e, b, j),
		           emit_mem(e, b, j + 1));
	buf_printf(e->b, "\t\t%s = next;\n\t}\n", emit_mem(e, b, n - 1));
}

const BlockOps bk_ops_DISCRETETRANSFERFCN = {
	.ports = bk_ports_siso,
	.widths = bk_width_one,
	.realize = dtf_realize,
	.emit_output = dtf_output,
	.emit_minit = bk_zero_init,
	.emit_update = dtf_update,
	.discrete = 1,
};

/* ---- DiscreteFilter, DiscreteZeroPole ----------------------------------- */

/* Both become the DiscreteTransferFcn's realization.  DiscreteFilter's
 * num and den are in ascending powers of z^-1, as Simulink's Discrete
 * Filter writes them, den[0] normalising: padded with zeros at their
 * end to the same length L, they are the coefficients of z^(L-1) ...
 * z^0 of the same ratio.  DiscreteZeroPole's
 * gain (z - z1)...(z - zm) / ((z - p1)...(z - pn)) is expanded into
 * those polynomials; zeros and poles are real. */
static int
siso_scalar(const Block *b)
{
	if (b->in[0].width == 1)
		return 1;
	diag_error(b->in[0].loc, "wrong vector size: %s '%s' is single-input, "
	           "its input has width %d", bk_typename(b), b->path,
	           b->in[0].width);
	return 0;
}

int
bk_coefvector(const Block *b, const char *name, int empty_ok)
{
	const Value *v = bk_pval(b, name);
	if ((value_len(v) == 0 && !empty_ok) ||
	    (value_len(v) > 0 && !value_is_vector(v))) {
		diag_error(b->loc, "parameter '%s' of %s '%s' must be a vector of "
		           "at least one element, not %dx%d", name, bk_typename(b),
		           b->path, v->rows, v->cols);
		return 0;
	}
	return bk_finite(b, name);
}

/* terms[0..n) with its leading constant zeros dropped, into *out. */
static Term **
lead_strip(Term **t, int n, int *out)
{
	while (n > 0 && term_is_const(t[0]) && t[0]->val == 0)
		t++, n--;
	*out = n;
	return t;
}

/* The first n terms of v, then zeros to length l. */
static Term **
padded(const Value *v, int l)
{
	Term **t = xalloc((size_t)l * sizeof *t);
	int i;
	for (i = 0; i < l; i++)
		t[i] = i < value_len(v) ? v->e[i] : term_const(0);
	return t;
}

static int
dfilter_realize(Block *b)
{
	const Value *vn = bk_pval(b, "num"), *vd = bk_pval(b, "den");
	Term **num, **den;
	int l, nn, nd;

	b->ft[0] = 0;
	if (!siso_scalar(b) || !bk_coefvector(b, "num", 0) ||
	    !bk_coefvector(b, "den", 0))
		return 0;
	if (vd->e[0]->val == 0) {
		diag_error(b->loc, "den(1) of DiscreteFilter '%s' is zero: it is "
		           "the coefficient of z^0 that normalises the filter",
		           b->path);
		return 0;
	}
	l = value_len(vn) > value_len(vd) ? value_len(vn) : value_len(vd);
	num = lead_strip(padded(vn, l), l, &nn);
	den = lead_strip(padded(vd, l), l, &nd);
	if (!bk_tf_terms(b, num, nn, den, nd))
		return 0;
	b->nd = b->nx;
	b->nx = 0;
	return 1;
}

/* The coefficients, descending, of k (z - r_1)...(z - r_n): n + 1. */
static Term **
expand(const Value *r, Term *k)
{
	int n = value_len(r), i, j;
	Term **c = xalloc((size_t)(n + 1) * sizeof *c);

	c[0] = k;
	for (i = 0; i < n; i++) {          /* times (z - r_i) */
		c[i + 1] = term_binary(TM_MUL, term_binary(TM_SUB, term_const(0),
		                       r->e[i]), c[i]);
		for (j = i; j >= 1; j--)
			c[j] = term_binary(TM_SUB, c[j],
			                   term_binary(TM_MUL, r->e[i], c[j - 1]));
	}
	return c;
}

int
bk_zp_realize(Block *b)
{
	const Value *vz = bk_pval(b, "zeros"), *vp = bk_pval(b, "poles");
	Term **num, **den;
	int nn, nd;

	b->ft[0] = 0;
	if (!siso_scalar(b) || !bk_coefvector(b, "zeros", 1) ||
	    !bk_coefvector(b, "poles", 1) || !bk_needscalar(b, "gain") ||
	    !bk_finite(b, "gain"))
		return 0;
	if (value_len(vz) > value_len(vp)) {
		diag_error(b->loc, "%s '%s' is improper: it has %d zeros but %d "
		           "pole%s", bk_typename(b), b->path, value_len(vz),
		           value_len(vp), value_len(vp) == 1 ? "" : "s");
		if (block_ops[b->kind]->discrete)
			diag_note(b->loc, "it would need inputs from the future; add "
			          "poles (at 0 for pure delays) so that there are no "
			          "more zeros than poles");
		else
			diag_note(b->loc, "an improper transfer function "
			          "differentiates its input; add poles (for example a "
			          "fast first-order lag) so that there are no more "
			          "zeros than poles");
		return 0;
	}
	num = lead_strip(expand(vz, bk_pval(b, "gain")->e[0]), value_len(vz) + 1,
	                 &nn);
	den = expand(vp, term_const(1));
	nd = value_len(vp) + 1;
	return bk_tf_terms(b, num, nn, den, nd);
}

static int
dzp_realize(Block *b)
{
	if (!bk_zp_realize(b))
		return 0;
	b->nd = b->nx;
	b->nx = 0;
	return 1;
}

const BlockOps bk_ops_DISCRETEFILTER = {
	.ports = bk_ports_siso,
	.widths = bk_width_one,
	.realize = dfilter_realize,
	.emit_output = dtf_output,
	.emit_minit = bk_zero_init,
	.emit_update = dtf_update,
	.discrete = 1,
};

const BlockOps bk_ops_DISCRETEZEROPOLE = {
	.ports = bk_ports_siso,
	.widths = bk_width_one,
	.realize = dzp_realize,
	.emit_output = dtf_output,
	.emit_minit = bk_zero_init,
	.emit_update = dtf_update,
	.discrete = 1,
};

static int
dss_realize(Block *b)
{
	if (!bk_ss_realize(b))
		return 0;
	b->nd = b->nx;
	b->nx = 0;
	return 1;
}

static void
dss_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	bk_ss_output(e, b, i, b->nd, emit_mem);
}

static void
dss_minit(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, SS_X0, i));
}

static void
dss_update(Emit *e, const Block *b)
{
	int n = b->nd, i;

	buf_puts(e->b, "\t{\n");
	for (i = 0; i < n; i++) {
		buf_printf(e->b, "\t\tconst double next%d = ", i);
		bk_ss_row(e, b, i, n, emit_mem);
		buf_puts(e->b, ";\n");
	}
	for (i = 0; i < n; i++)
		buf_printf(e->b, "\t\t%s = next%d;\n", emit_mem(e, b, i), i);
	buf_puts(e->b, "\t}\n");
}

const BlockOps bk_ops_DISCRETESTATESPACE = {
	.ports = bk_ports_siso,
	.widths = bk_ss_widths,
	.realize = dss_realize,
	.emit_output = dss_output,
	.emit_minit = dss_minit,
	.emit_update = dss_update,
	.discrete = 1,
};

/* ---- Relay ----------------------------------------------------------------- */

/* On once u >= on, off once u <= off, else as it was at the last major
 * step; y is onvalue or offvalue.  Memory: 1 per element while on.  It
 * starts off. */
enum { RL_ON, RL_OFF, RL_ONV, RL_OFFV };

static int
relay_realize(Block *b)
{
	static const char *const n[] = {"on", "off", "onvalue", "offvalue", NULL};
	const Value *on = bk_pval(b, "on"), *off = bk_pval(b, "off");

	if (!bk_scalars_realize(b, n))
		return 0;
	if (!(off->e[0]->val <= on->e[0]->val)) {
		diag_error(b->loc, "Relay '%s' switches off above where it switches "
		           "on (off > on)", b->path);
		return 0;
	}
	bk_runtime_check(b, off->e[0], on->e[0], 0, xprintf("Relay '%s' switches "
	                 "off above where it switches on (off > on)", b->path));
	b->ft[0] = 1;
	b->nd = b->out_width[0];
	return 1;
}

static const char *
relay_on(Emit *e, const Block *b, int i)
{
	const char *u = emit_in(e, b, 0, i);
	return xprintf("(%s >= %s || (%s > %s && %s != 0.0))", u,
	               emit_coef(e, b, RL_ON, 0), u, emit_coef(e, b, RL_OFF, 0),
	               emit_mem(e, b, i));
}

static void
relay_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "%s ? %s : %s", relay_on(e, b, i),
	           emit_coef(e, b, RL_ONV, 0), emit_coef(e, b, RL_OFFV, 0));
}

static void
relay_update(Emit *e, const Block *b)
{
	int i;
	for (i = 0; i < b->nd; i++)
		buf_printf(e->b, "\t%s = %s ? 1.0 : 0.0;\n", emit_mem(e, b, i),
		           relay_on(e, b, i));
}

/* Two surfaces per element: u - on and u - off. */
static int
relay_zcs(const Block *b)
{
	return 2 * b->out_width[0];
}

static void
relay_zc(Emit *e, const Block *b, int j)
{
	buf_printf(e->b, "%s - %s", emit_in(e, b, 0, j / 2),
	           emit_coef(e, b, j % 2 ? RL_OFF : RL_ON, 0));
}

const BlockOps bk_ops_RELAY = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = relay_realize,
	.emit_output = relay_output,
	.emit_minit = bk_zero_init,
	.emit_update = relay_update,
	.zcs = relay_zcs,
	.emit_zc = relay_zc,
	.zc_update = 1,
};

/* ---- RateLimiter ----------------------------------------------------------- */

/* y = min(max(u, y0 + falling*dt), y0 + rising*dt), with y0 the output
 * and dt the time since the last hit (a major step, or its rate's
 * period); y = u at the first.  Memory: y0 per element, then the time of
 * the last hit, then 1 once there was one. */
enum { RLIM_RISING, RLIM_FALLING };

static int
ratelimit_realize(Block *b)
{
	static const char *const n[] = {"rising", "falling", NULL};
	if (!bk_scalars_realize(b, n))
		return 0;
	if (bk_pval(b, "rising")->e[0]->val < 0 ||
	    bk_pval(b, "falling")->e[0]->val > 0) {
		diag_error(b->loc, "RateLimiter '%s' needs rising >= 0 and falling "
		           "<= 0 (rates per second)", b->path);
		return 0;
	}
	{
		const char *msg = xprintf("RateLimiter '%s' needs rising >= 0 and "
		                          "falling <= 0 (rates per second)", b->path);
		Term *zero = term_const(0.0);
		bk_runtime_check(b, zero, bk_pval(b, "rising")->e[0], 0, msg);
		bk_runtime_check(b, bk_pval(b, "falling")->e[0], zero, 0, msg);
	}
	b->ft[0] = 1;
	b->nd = b->out_width[0] + 2;
	return 1;
}

static void
ratelimit_output(Emit *e, const Block *b, int port, int i)
{
	int w = b->out_width[0];
	const char *y0 = emit_mem(e, b, i);
	const char *dt = xprintf("(%s - %s)", emit_time(e), emit_mem(e, b, w));
	(void)port;
	buf_printf(e->b, "%s != 0.0 ? fmin(fmax(%s, %s + %s * %s), %s + %s * %s) "
	           ": %s", emit_mem(e, b, w + 1), emit_in(e, b, 0, i), y0,
	           emit_coef(e, b, RLIM_FALLING, 0), dt, y0,
	           emit_coef(e, b, RLIM_RISING, 0), dt, emit_in(e, b, 0, i));
}

static void
ratelimit_update(Emit *e, const Block *b)
{
	int w = b->out_width[0], i;
	for (i = 0; i < w; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, i), own(e, b, i));
	buf_printf(e->b, "\t%s = %s;\n\t%s = 1.0;\n", emit_mem(e, b, w),
	           emit_time(e), emit_mem(e, b, w + 1));
}

const BlockOps bk_ops_RATELIMITER = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = ratelimit_realize,
	.emit_output = ratelimit_output,
	.emit_minit = bk_zero_init,
	.emit_update = ratelimit_update,
};
