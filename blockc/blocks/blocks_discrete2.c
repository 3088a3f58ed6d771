/*
 * blocks_discrete2.c - the discrete blocks that keep the last samples of
 * their input: Delay, TappedDelay and DiscreteFIR (a shift register),
 * Difference and DiscreteDerivative (the previous sample); and two
 * controllers, DiscretePID and the first-order LeadLag.
 *
 * Their memory changes at the block's sample hits only, as that of the
 * blocks of blocks_discrete.c, whose opening paragraph says how (rates.c
 * chooses the hits, the emitters hold the outputs between them).  A
 * shift register of N samples costs N assignments per hit and element,
 * no index arithmetic: plain code that every backend emits alike, fine
 * for the short delays and filters of control models.  The formulas are
 * Simulink's documented ones for the blocks of the same names.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

enum { DELAY_IC };

static void
ic_minit(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, DELAY_IC, i));
}

/* ---- Delay ------------------------------------------------------------- */

/* y(n) = u(n - N), ic for n < N: a shift register of N samples per
 * element.  Memory: sample j of element i at j*w + i, j = 0 the oldest
 * (u(n - N)), j = N - 1 the newest (u(n - 1)); the update shifts each
 * down by one, oldest first, so that each is read before it is
 * overwritten, and stores u(n) last.  With a reset input r (width 1 or
 * w), a reset of element i at hit n sets its register to ic first (so
 * y(n) = ic), and r(n) is kept after the register, for edge detection,
 * as the DiscreteIntegrator keeps it. */
static int
delay_n(const Block *b)
{
	int n = 1;
	if (!bk_intparam(b, "length", 1, &n))
		return 0;
	return n;
}

/* With icsource="external" the initial condition is the last input (x0),
 * taken at the first hit as at a reset: memory then ends with a flag, 1
 * once the first hit was. */
static const char *const delay_icsources[] = {"internal", "external", NULL};

static int
delay_resets(const Block *b)
{
	return bk_theword(b, "reset", bk_resets) != RS_NONE;
}

static int
delay_icport(const Block *b)
{
	return bk_theword(b, "icsource", delay_icsources) == 1 ? b->nin - 1 : -1;
}

static int
delayn_ports(Block *b)
{
	int r = bk_word(b, "reset", bk_resets);
	int ic = bk_word(b, "icsource", delay_icsources);
	if (r < 0 || ic < 0)
		return 0;
	b->nin = 1 + (r != RS_NONE) + ic;
	b->nout = 1;
	return 1;
}

static int
delayn_realize(Block *b)
{
	int n = delay_n(b), w = b->out_width[0];
	int j;
	if (!n || !bk_ic_fits(b))
		return 0;
	for (j = 1; j < b->nin; j++) {
		if (b->in[j].width != 1 && b->in[j].width != w) {
			diag_error(b->in[j].loc, "wrong vector size: the %s input of "
			           "Delay '%s' has width %d, expected 1 or %d",
			           j == delay_icport(b) ? "initial-condition" : "reset",
			           b->path, b->in[j].width, w);
			return 0;
		}
		b->ft[j] = 1;   /* a reset, or the first hit, shows at once */
	}
	b->ft[0] = 0;
	b->nd = n * w + (delay_resets(b) ? b->in[1].width : 0) +
	        (delay_icport(b) >= 0);
	bk_valcoef(b, "ic");
	return 1;
}

/* The number of memory elements of the shift register (the rest, the
 * previous reset input). */
static int
reg_len(const Block *b)
{
	if (b->kind != BK_DELAY)
		return b->nd;
	return b->nd - (delay_resets(b) ? b->in[1].width : 0) -
	       (delay_icport(b) >= 0);
}

/* The condition, as C, under which Delay b's element i resets now: a
 * reset edge, or with an external initial condition the first hit. */
static const char *
delay_resetting(Emit *e, const Block *b, int i)
{
	const char *c = NULL;
	if (delay_resets(b)) {
		int j = b->in[1].width == 1 ? 0 : i;
		c = bk_edge(bk_theword(b, "reset", bk_resets), emit_in(e, b, 1, j),
		            emit_mem(e, b, reg_len(b) + j));
	}
	if (delay_icport(b) >= 0) {
		const char *first = xprintf("%s == 0.0", emit_mem(e, b, b->nd - 1));
		c = c ? xprintf("%s || %s", first, c) : first;
	}
	return c;
}

/* The initial condition of element i: the parameter, or the x0 input. */
static const char *
delay_ic(Emit *e, const Block *b, int i)
{
	int p = delay_icport(b);
	if (p < 0)
		return emit_coef(e, b, DELAY_IC, i);
	return emit_in(e, b, p, b->in[p].width == 1 ? 0 : i);
}

static void
delayn_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	if (b->nin > 1)
		buf_printf(e->b, "(%s) ? %s : %s", delay_resetting(e, b, i),
		           delay_ic(e, b, i), emit_mem(e, b, i));
	else
		bk_put(e, emit_mem(e, b, i));
}

/* Memory element i of the register holds ic of its signal element
 * (i mod w); the previous reset input starts at 0. */
static void
ic_wrapped_minit(Emit *e, const Block *b, int i)
{
	if (i >= reg_len(b))
		bk_put(e, "0.0");
	else
		bk_put(e, emit_coef(e, b, DELAY_IC, i % b->out_width[0]));
}

static void
shift_update(Emit *e, const Block *b)
{
	int w = b->in[0].width, n = reg_len(b), i;
	for (i = 0; i < n; i++) {
		const char *v = i + w < n ? emit_mem(e, b, i + w)
		                          : emit_in(e, b, 0, i + w - n);
		if (b->kind == BK_DELAY && b->nin > 1 && i + w < n)
			v = xprintf("(%s) ? %s : %s", delay_resetting(e, b, i % w),
			            delay_ic(e, b, i % w), v);
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, i), v);
	}
	/* the conditions above read the previous reset input and the first
	 * hit's flag: stored last */
	if (b->kind != BK_DELAY)
		return;
	for (i = 0; delay_resets(b) && i < b->in[1].width; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, n + i),
		           emit_in(e, b, 1, i));
	if (delay_icport(b) >= 0)
		buf_printf(e->b, "\t%s = 1.0;\n", emit_mem(e, b, b->nd - 1));
}

const BlockOps bk_ops_DELAY = {
	.ports = delayn_ports,
	.widths = bk_ic_widths,
	.realize = delayn_realize,
	.emit_output = delayn_output,
	.emit_minit = ic_wrapped_minit,
	.emit_update = shift_update,
	.discrete = 1,
};

/* ---- Difference, DiscreteDerivative --------------------------------------- */

/* Difference: y(n) = u(n) - x(n), x(n+1) = u(n), x(0) = ic.
 * DiscreteDerivative, as Simulink writes it: y(n) = K u(n)/T - x(n),
 * x(n+1) = K u(n)/T, x(0) = ic, the previous weighted input.  Memory:
 * x per element. */
enum { DIFF_IC, DIFF_K };

static int
diff_realize(Block *b)
{
	if (!bk_ic_fits(b))
		return 0;
	if (b->kind == BK_DISCRETEDERIVATIVE &&
	    (!bk_needwidth(b, "gain", b->out_width[0]) || !bk_finite(b, "gain")))
		return 0;
	b->ft[0] = 1;
	b->nd = b->out_width[0];
	bk_valcoef(b, "ic");
	if (b->kind == BK_DISCRETEDERIVATIVE)
		bk_valcoef(b, "gain");
	return 1;
}

/* u(n), weighted by K/T for DiscreteDerivative. */
static const char *
diff_weighted(Emit *e, const Block *b, int i)
{
	const char *u = emit_in(e, b, 0, i);
	if (b->kind != BK_DISCRETEDERIVATIVE)
		return u;
	if (!coef_is(b, DIFF_K, i, 1))
		u = xprintf("%s * %s", emit_coef(e, b, DIFF_K, i), u);
	return xprintf("%s / %s", u, bk_period(e, b));
}

static void
diff_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "%s - %s", diff_weighted(e, b, i), emit_mem(e, b, i));
}

static void
diff_update(Emit *e, const Block *b)
{
	int i;
	for (i = 0; i < b->nd; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, i),
		           diff_weighted(e, b, i));
}

const BlockOps bk_ops_DIFFERENCE = {
	.ports = bk_ports_siso,
	.widths = bk_ic_widths,
	.realize = diff_realize,
	.emit_output = diff_output,
	.emit_minit = ic_minit,
	.emit_update = diff_update,
	.discrete = 1,
};

const BlockOps bk_ops_DISCRETEDERIVATIVE = {
	.ports = bk_ports_siso,
	.widths = bk_ic_widths,
	.realize = diff_realize,
	.emit_output = diff_output,
	.emit_minit = ic_minit,
	.emit_update = diff_update,
	.discrete = 1,
};

/* ---- TappedDelay ------------------------------------------------------- */

/* The last N samples of a scalar u, y = [u(n-N) ... u(n-1)] (order
 * oldest) or [u(n-1) ... u(n-N)] (newest); ic for those before the
 * first hit.  Memory: the Delay's shift register, oldest first. */
static const char *const td_orders[] = {"oldest", "newest", NULL};

static int
td_ports(Block *b)
{
	if (bk_word(b, "order", td_orders) < 0)
		return 0;
	return bk_ports_siso(b);
}

static int
td_widths(Block *b, int force)
{
	int n = 1;
	(void)force;
	if (!bk_intparam(b, "length", 1, &n))
		return -1;
	b->out_width[0] = n;
	return 1;
}

static int
td_realize(Block *b)
{
	int n = b->out_width[0];
	if (b->in[0].width != 1) {
		diag_error(b->in[0].loc, "wrong vector size: TappedDelay '%s' "
		           "delays a scalar, its input has width %d", b->path,
		           b->in[0].width);
		return 0;
	}
	if (value_len(bk_pval(b, "ic")) != 1 &&
	    value_len(bk_pval(b, "ic")) != n) {
		diag_error(b->loc, "wrong vector size: parameter 'ic' of "
		           "TappedDelay '%s' has %d elements, expected 1 or its "
		           "length, %d", b->path, value_len(bk_pval(b, "ic")), n);
		return 0;
	}
	if (!bk_finite(b, "ic"))
		return 0;
	b->ft[0] = 0;
	b->nd = n;
	bk_valcoef(b, "ic");
	return 1;
}

/* ic is the output before the first hits, in the output's order. */
static void
td_minit(Emit *e, const Block *b, int i)
{
	if (bk_word(b, "order", td_orders) == 1)
		i = b->nd - 1 - i;
	bk_put(e, emit_coef(e, b, DELAY_IC, i));
}

static void
td_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	if (bk_word(b, "order", td_orders) == 1)
		i = b->nd - 1 - i;
	bk_put(e, emit_mem(e, b, i));
}

const BlockOps bk_ops_TAPPEDDELAY = {
	.ports = td_ports,
	.widths = td_widths,
	.realize = td_realize,
	.emit_output = td_output,
	.emit_minit = td_minit,
	.emit_update = shift_update,
	.discrete = 1,
};

/* ---- DiscreteFIR ------------------------------------------------------- */

/* y(n) = b0 u(n) + b1 u(n-1) + ... + bM u(n-M), elementwise: the Delay's
 * shift register of M samples per element (memory j*w + i holds
 * u(n - M + j)), all 0 at first.  Feedthrough unless b0 is a constant
 * 0. */
enum { FIR_NUM };

static int
fir_realize(Block *b)
{
	const Value *v = bk_pval(b, "num");
	int n = value_len(v);

	if (!bk_coefvector(b, "num", 0))
		return 0;
	b->ft[0] = !(term_is_const(v->e[0]) && v->e[0]->val == 0);
	b->nd = (n - 1) * b->out_width[0];
	bk_valcoef(b, "num");
	return 1;
}

static void
fir_output(Emit *e, const Block *b, int port, int i)
{
	int w = b->out_width[0], m = b->nd / w, k, first = 1;
	(void)port;
	if (b->ft[0])
		emit_lin(e, &first, b, FIR_NUM, 0, emit_in(e, b, 0, i));
	for (k = 1; k <= m; k++)   /* u(n-k) is memory (m - k) w + i */
		if (!coef_is(b, FIR_NUM, k, 0.0))
			emit_lin(e, &first, b, FIR_NUM, k,
			         emit_mem(e, b, (m - k) * w + i));
	if (first)
		bk_put(e, "0.0");
}

const BlockOps bk_ops_DISCRETEFIR = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = fir_realize,
	.emit_output = fir_output,
	.emit_minit = bk_zero_init,
	.emit_update = shift_update,
	.discrete = 1,
};

/* ---- DiscretePID --------------------------------------------------------- */

/* Simulink's discrete PID Controller in parallel form with forward-Euler
 * integrator and filter: v(n) = P e(n) + xi(n) + d(n), d(n) = N (D e(n)
 * - xf(n)), y(n) = min(max(v(n), lower), upper); xf(n+1) = xf(n) + T
 * d(n), xi(n+1) = xi(n) + T (I e(n) + a(n)), T the period.  Anti-windup
 * a(n): clamping, xi(n+1) = xi(n) while v is beyond a limit and I e drives
 * it further; back-calculation, a(n) = Kb (y(n) - v(n)).  Memory: xi
 * (xi(0) = ic) and xf (0).  The update recomputes d and v in a block of
 * its own. */
enum { DP_P, DP_I, DP_D, DP_N, DP_IC, DP_UPPER, DP_LOWER, DP_KB };
static const char *const dp_windups[] = {"clamping", "backcalc", NULL};

static int
dpid_realize(Block *b)
{
	static const char *const n[] = {"P", "I", "D", "N", "ic", NULL};
	static const char *const lim[] = {"upper", "lower", NULL};
	const Value *lo = bk_pval(b, "lower"), *hi = bk_pval(b, "upper");
	double nt;
	int k;

	if (bk_word(b, "antiwindup", dp_windups) < 0)
		return 0;
	if (b->in[0].width != 1) {
		diag_error(b->in[0].loc, "wrong vector size: DiscretePID '%s' is "
		           "single-input, its input has width %d", b->path,
		           b->in[0].width);
		return 0;
	}
	if (!bk_scalars_realize(b, n))
		return 0;
	for (k = 0; lim[k]; k++)
		if (!bk_needscalar(b, lim[k]) || isnan(bk_pval(b, lim[k])->e[0]->val)) {
			diag_error(b->loc, "parameter '%s' of DiscretePID '%s' must be "
			           "a number or inf", lim[k], b->path);
			return 0;
		}
	if (!bk_needscalar(b, "Kb") || !bk_finite(b, "Kb"))
		return 0;
	if (!(bk_pval(b, "N")->e[0]->val > 0)) {
		diag_error(b->loc, "parameter 'N' of DiscretePID '%s', the "
		           "derivative filter's coefficient, must be > 0", b->path);
		return 0;
	}
	nt = bk_pval(b, "N")->e[0]->val * b->sample[0];
	if (b->sample[0] > 0 && !coef_is(b, DP_D, 0, 0.0) && !(nt < 2)) {
		diag_error(b->loc, "DiscretePID '%s': N T = %g >= 2, its "
		           "forward-Euler derivative filter (pole 1 - N T) is "
		           "unstable", b->path, nt);
		return 0;
	}
	if (!(lo->e[0]->val < hi->e[0]->val)) {
		diag_error(b->loc, "DiscretePID '%s' has its lower output limit "
		           "at or above its upper one", b->path);
		return 0;
	}
	bk_runtime_check(b, term_const(0.0), bk_pval(b, "N")->e[0], 1,
	                 xprintf("parameter 'N' of DiscretePID '%s' must be > 0",
	                         b->path));
	bk_runtime_check(b, lo->e[0], hi->e[0], 1, xprintf("DiscretePID '%s' "
	                 "has its lower output limit at or above its upper one",
	                 b->path));
	bk_valcoef(b, "upper");
	bk_valcoef(b, "lower");
	bk_valcoef(b, "Kb");
	b->nd = 2;
	b->ft[0] = !(coef_is(b, DP_P, 0, 0.0) && coef_is(b, DP_D, 0, 0.0));
	return 1;
}

static int
dpid_limited(const Block *b)
{
	return !coef_is(b, DP_UPPER, 0, INFINITY) ||
	       !coef_is(b, DP_LOWER, 0, -INFINITY);
}

/* The texts of d (NULL with a constant D of 0) and v for input u. */
static const char *
dpid_d(Emit *e, const Block *b, const char *u)
{
	if (coef_is(b, DP_D, 0, 0.0))
		return NULL;
	return xprintf("%s * (%s * %s - %s)", emit_coef(e, b, DP_N, 0),
	               emit_coef(e, b, DP_D, 0), u, emit_mem(e, b, 1));
}

static const char *
dpid_v(Emit *e, const Block *b, const char *u, const char *d)
{
	const char *v = emit_mem(e, b, 0);
	if (!coef_is(b, DP_P, 0, 0.0))
		v = xprintf("%s * %s + %s", emit_coef(e, b, DP_P, 0), u, v);
	return d ? xprintf("%s + %s", v, d) : v;
}

static const char *
dpid_sat(Emit *e, const Block *b, const char *v)
{
	if (!dpid_limited(b))
		return v;
	return xprintf("fmin(fmax(%s, %s), %s)", v, emit_coef(e, b, DP_LOWER, 0),
	               emit_coef(e, b, DP_UPPER, 0));
}

/* y(n): v and d inline (the initial held output of a block without
 * feedthrough, v = xi, is read where no local is declared). */
static void
dpid_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, 0, 0);
	(void)port, (void)i;
	if (!b->ft[0]) {
		bk_put(e, dpid_sat(e, b, emit_mem(e, b, 0)));
		return;
	}
	bk_put(e, dpid_sat(e, b, dpid_v(e, b, u, dpid_d(e, b, u))));
}

static void
dpid_minit(Emit *e, const Block *b, int i)
{
	bk_put(e, i == 0 ? emit_coef(e, b, DP_IC, 0) : "0.0");
}

static void
dpid_update(Emit *e, const Block *b)
{
	const char *u = emit_in(e, b, 0, 0), *d = dpid_d(e, b, u);
	const char *dn = xprintf("%s_dn", b->cname), *vn = xprintf("%s_vn", b->cname);
	const char *ie = xprintf("%s * %s", emit_coef(e, b, DP_I, 0), u);
	const char *T = bk_period(e, b), *xi = emit_mem(e, b, 0);

	buf_puts(e->b, "\t{\n");
	if (d)
		buf_printf(e->b, "\t\tconst double %s = %s;\n", dn, d);
	if (dpid_limited(b))
		buf_printf(e->b, "\t\tconst double %s = %s;\n", vn,
		           dpid_v(e, b, u, d ? dn : NULL));
	if (!dpid_limited(b))
		buf_printf(e->b, "\t\t%s = %s + %s * %s;\n", xi, xi, T, ie);
	else if (bk_theword(b, "antiwindup", dp_windups) == 0)
		buf_printf(e->b, "\t\tif (!((%s > %s && %s > 0.0) || (%s < %s && "
		           "%s < 0.0)))\n\t\t\t%s = %s + %s * %s;\n", vn,
		           emit_coef(e, b, DP_UPPER, 0), ie, vn,
		           emit_coef(e, b, DP_LOWER, 0), ie, xi, xi, T, ie);
	else
		buf_printf(e->b, "\t\t%s = %s + %s * (%s + %s * (%s - %s));\n", xi,
		           xi, T, ie, emit_coef(e, b, DP_KB, 0), dpid_sat(e, b, vn),
		           vn);
	if (d)
		buf_printf(e->b, "\t\t%s = %s + %s * %s;\n", emit_mem(e, b, 1),
		           emit_mem(e, b, 1), T, dn);
	buf_puts(e->b, "\t}\n");
}

const BlockOps bk_ops_DISCRETEPID = {
	.ports = bk_ports_siso,
	.widths = bk_width_one,
	.realize = dpid_realize,
	.emit_output = dpid_output,
	.emit_minit = dpid_minit,
	.emit_update = dpid_update,
	.discrete = 1,
};

/* ---- LeadLag ------------------------------------------------------------- */

/* Y(z)/U(z) = gain (z - zero)/(z - pole), elementwise, in transposed
 * direct form II: y(n) = gain u(n) + x(n), x(n+1) = pole y(n) - gain
 * zero u(n), x(0) = 0.  Memory: x per element. */
enum { LL_ZERO, LL_POLE, LL_GAIN };

static int
leadlag_realize(Block *b)
{
	static const char *const n[] = {"zero", "pole", "gain", NULL};
	if (!bk_scalars_realize(b, n))
		return 0;
	b->nd = b->out_width[0];
	b->ft[0] = !coef_is(b, LL_GAIN, 0, 0.0);
	return 1;
}

/* gain u(n), or NULL for a constant gain of 0. */
static const char *
leadlag_gu(Emit *e, const Block *b, int i)
{
	if (!b->ft[0])
		return NULL;
	return xprintf("%s * %s", emit_coef(e, b, LL_GAIN, 0), emit_in(e, b, 0, i));
}

static void
leadlag_output(Emit *e, const Block *b, int port, int i)
{
	const char *gu = leadlag_gu(e, b, i);
	(void)port;
	if (gu)
		buf_printf(e->b, "%s + %s", gu, emit_mem(e, b, i));
	else
		bk_put(e, emit_mem(e, b, i));
}

static void
leadlag_update(Emit *e, const Block *b)
{
	int i;
	for (i = 0; i < b->nd; i++) {
		const char *gu = leadlag_gu(e, b, i), *x = emit_mem(e, b, i);
		if (gu)
			buf_printf(e->b, "\t%s = %s * (%s + %s) - %s * %s;\n", x,
			           emit_coef(e, b, LL_POLE, 0), gu, x,
			           emit_coef(e, b, LL_ZERO, 0), gu);
		else
			buf_printf(e->b, "\t%s = %s * %s;\n", x,
			           emit_coef(e, b, LL_POLE, 0), x);
	}
}

const BlockOps bk_ops_LEADLAG = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = leadlag_realize,
	.emit_output = leadlag_output,
	.emit_minit = bk_zero_init,
	.emit_update = leadlag_update,
	.discrete = 1,
};

/* ---- FirstOrderHold ---------------------------------------------------- */

/* Samples u every `period` (at the first major time from n*period on)
 * and extrapolates linearly from the last two samples between them:
 * y(t) = a + s (t - t_n), a = u(t_n), s = (u(t_n) - u(t_(n-1)))/period
 * (0 after the first sample).  The output changes at every stage, so
 * the block is continuous-rate with memory of its own: a and s per
 * element, then t_n, then the index of the next sample (the first
 * period after t_n).  At a sample time the output is u itself (it
 * feeds through). */
enum { FOH_PERIOD };

static int
foh_realize(Block *b)
{
	static const char *const n[] = {"period", NULL};
	const Term *T;

	if (!bk_scalars_realize(b, n))
		return 0;
	T = bk_pval(b, "period")->e[0];
	if (!(T->val > 0)) {
		diag_error(b->loc, "FirstOrderHold '%s' needs period > 0",
		           b->path);
		return 0;
	}
	bk_runtime_check(b, term_const(0.0), T, 1,
	                 xprintf("FirstOrderHold '%s' needs period > 0", b->path));
	b->ft[0] = 1;
	b->nd = 2 * b->out_width[0] + 2;
	return 1;
}

/* Whether the major time t is a sample time: t >= n period for the
 * next sample's index n, less a billionth of a period for rounding. */
static const char *
foh_hit(Emit *e, const Block *b)
{
	int w = b->out_width[0];
	const char *T = emit_coef(e, b, FOH_PERIOD, 0);
	return xprintf("(%s >= %s * %s - 1e-9 * %s)", emit_time(e),
	               emit_mem(e, b, 2 * w + 1), T, T);
}

static void
foh_output(Emit *e, const Block *b, int port, int i)
{
	int w = b->out_width[0];
	const char *ex = xprintf("%s + %s * (%s - %s)", emit_mem(e, b, i),
	                         emit_mem(e, b, w + i), emit_time(e),
	                         emit_mem(e, b, 2 * w));
	(void)port;
	if (e->major)
		buf_printf(e->b, "(%s ? %s : %s)", foh_hit(e, b),
		           emit_in(e, b, 0, i), ex);
	else
		bk_put(e, ex);
}

static void
foh_update(Emit *e, const Block *b)
{
	int w = b->out_width[0], i;
	const char *n = emit_mem(e, b, 2 * w + 1);

	buf_printf(e->b, "\tif (%s) {\n", foh_hit(e, b));
	for (i = 0; i < w; i++) {
		const char *a = emit_mem(e, b, i), *u = emit_in(e, b, 0, i);
		buf_printf(e->b, "\t\t%s = %s > 0.0 ? (%s - %s) / %s : 0.0;\n",
		           emit_mem(e, b, w + i), n, u, a,
		           emit_coef(e, b, FOH_PERIOD, 0));
		buf_printf(e->b, "\t\t%s = %s;\n", a, u);
	}
	/* the next sample's index: the first period from t on */
	buf_printf(e->b, "\t\t%s = %s;\n\t\t%s = floor(%s / %s + 1e-9) + 1.0;\n"
	           "\t}\n", emit_mem(e, b, 2 * w), emit_time(e), n, emit_time(e),
	           emit_coef(e, b, FOH_PERIOD, 0));
}

const BlockOps bk_ops_FIRSTORDERHOLD = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = foh_realize,
	.emit_output = foh_output,
	.emit_minit = bk_zero_init,
	.emit_update = foh_update,
	.live = 1,
};
