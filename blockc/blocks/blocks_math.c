/*
 * blocks_math.c - more stateless math and comparison blocks: Bias,
 * UnaryMinus, Reciprocal, DegreesToRadians, RadiansToDegrees,
 * Polynomial, DotProduct, SumOfElements, ProductOfElements, Rounding; CompareToConstant, CompareToZero,
 * IntervalTest and WrapToZero; MultiportSwitch; the PulseGenerator source.
 * Like those of blocks_nonlinear.c, each output is a C expression of the
 * inputs (or of the time) at the same instant: every one feeds through
 * and has no state and no memory.
 *
 * Semantics are those of the Simulink blocks of the same names, stated
 * in docs/blocks.md with their edges.  Arithmetic is C99's IEEE double
 * (Annex F): 1/0 is inf, floor/ceil/round/trunc of NaN is NaN, and every
 * comparison with a NaN operand is false but ~=, so that CompareTo*,
 * IntervalTest give 0 for NaN (1 for ~=) and WrapToZero passes it on.
 * Sums and products over elements are written left to right, in element
 * order, so that every backend rounds them alike.  The parameter that a
 * block applies per element (bias, constant, bounds, threshold) is a
 * scalar or a vector of the signal's width, and a vector parameter
 * widens a scalar input, as Gain's k does.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

/* ---- shared pieces ---------------------------------------------------- */

/* The output as wide as a vector parameter `name`, else as the input. */
static int
param_widths(Block *b, const char *name)
{
	const Value *v = bk_pval(b, name);
	if (value_len(v) > 1)
		b->out_width[0] = value_len(v);
	else if (b->in[0].width)
		b->out_width[0] = b->in[0].width;
	else
		return 0;
	return 1;
}

/* The parameter `name`: finite, a scalar or a vector of the output's
 * width; the input 1 or that wide.  Makes it coefficient `c` (the next
 * one).  Returns 0 after reporting. */
static int
elparam(Block *b, const char *name)
{
	const Value *v = bk_pval(b, name);
	int w = b->out_width[0];

	b->ft[0] = 1;
	if (value_len(v) == 0) {
		diag_error(b->loc, "parameter '%s' of %s '%s' is empty", name,
		           bk_typename(b), b->path);
		return 0;
	}
	if (!bk_needwidth(b, name, w) || !bk_finite(b, name) ||
	    !bk_inputs_fit(b, w))
		return 0;
	bk_valcoef(b, name);
	return 1;
}

static int
ports_two(Block *b)
{
	b->nin = 2;
	b->nout = 1;
	return 1;
}

/* ---- Bias, UnaryMinus, Reciprocal ------------------------------------- */

static int bias_widths(Block *b, int force) { (void)force; return param_widths(b, "bias"); }
static int bias_realize(Block *b) { return elparam(b, "bias"); }

static void
bias_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "%s + %s", emit_in(e, b, 0, i), emit_coef(e, b, 0, i));
}

static void
uminus_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, 0, i);
	(void)port;
	buf_printf(e->b, u[0] == '-' ? "-(%s)" : "-%s", u);   /* not "--2.0" */
}

static void
recip_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "1.0 / %s", emit_in(e, b, 0, i));
}

/* ---- DegreesToRadians, RadiansToDegrees ------------------------------- */

/* y = u * (pi/180) or u * (180/pi): one product by the double nearest
 * each ratio (the division of the double pi, rounded once). */
static void
scale_output(Emit *e, const Block *b, double k, int i)
{
	buf_printf(e->b, "%s * ", emit_in(e, b, 0, i));
	buf_double(e->b, k);
}

static void
d2r_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	scale_output(e, b, 3.141592653589793 / 180.0, i);
}

static void
r2d_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	scale_output(e, b, 180.0 / 3.141592653589793, i);
}

/* ---- Polynomial ------------------------------------------------------- */

/* The coefficients, highest power first (MATLAB's polyval order): a
 * nonempty finite vector. */
static int
poly_realize(Block *b)
{
	const Value *v = bk_pval(b, "coefs");

	b->ft[0] = 1;
	if (value_len(v) == 0 || !value_is_vector(v)) {
		diag_error(b->loc, "parameter 'coefs' of Polynomial '%s' must be a "
		           "nonempty vector, not %dx%d", b->path, v->rows, v->cols);
		return 0;
	}
	if (!bk_finite(b, "coefs"))
		return 0;
	bk_valcoef(b, "coefs");
	return 1;
}

/* Horner: "((c1 * u + c2) * u + c3)"; one coefficient is c1 alone. */
static void
poly_output(Emit *e, const Block *b, int port, int i)
{
	int n = b->coef[0].n, k;
	const char *u = emit_in(e, b, 0, i);

	(void)port;
	for (k = 2; k < n; k++)
		buf_putc(e->b, '(');
	buf_puts(e->b, emit_coef(e, b, 0, 0));
	for (k = 1; k < n; k++)
		buf_printf(e->b, " * %s + %s%s", u, emit_coef(e, b, 0, k),
		           k < n - 1 ? ")" : "");
}

/* ---- DotProduct, SumOfElements, ProductOfElements --------------------- */

static int
dot_realize(Block *b)
{
	bk_allft(b);
	if (b->in[0].width != b->in[1].width) {
		diag_error(b->in[1].loc, "wrong vector size: the inputs of "
		           "DotProduct '%s' have widths %d and %d, which must be "
		           "equal", b->path, b->in[0].width, b->in[1].width);
		return 0;
	}
	return 1;
}

/* "u1[0] * u2[0] + u1[1] * u2[1] + ...", left to right. */
static void
dot_output(Emit *e, const Block *b, int port, int i)
{
	int k;
	(void)port, (void)i;
	for (k = 0; k < b->in[0].width; k++)
		buf_printf(e->b, "%s%s * %s", k ? " + " : "", emit_in(e, b, 0, k),
		           emit_in(e, b, 1, k));
}

static int
allft_realize(Block *b)
{
	bk_allft(b);
	return 1;
}

static void
elements(Emit *e, const Block *b, const char *op)
{
	int k;
	for (k = 0; k < b->in[0].width; k++)
		buf_printf(e->b, "%s%s", k ? op : "", emit_in(e, b, 0, k));
}

static void
sumel_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	elements(e, b, " + ");
}

static void
prodel_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	elements(e, b, " * ");
}

/* ---- Rounding --------------------------------------------------------- */

/* C99's round takes halves away from zero (Simulink's round); trunc is
 * MATLAB's fix. */
static const char *const round_words[] = {"floor", "ceil", "round", "fix",
	NULL};
static const char *const round_fns[] = {"floor", "ceil", "round", "trunc"};

static int
round_ports(Block *b)
{
	return bk_word(b, "function", round_words) >= 0 && bk_ports_siso(b);
}

static void
round_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "%s(%s)", round_fns[bk_theword(b, "function", round_words)],
	           emit_in(e, b, 0, i));
}

/* ---- CompareToConstant and CompareToZero ------------------------------ */

static const char *const cmp_words[] = {"==", "~=", "<", "<=", ">", ">=",
	NULL};
static const char *const cmp_ops[] = {"==", "!=", "<", "<=", ">", ">="};

static int
cmp_ports(Block *b)
{
	return bk_word(b, "operator", cmp_words) >= 0 && bk_ports_siso(b);
}

static int cmpc_widths(Block *b, int force) { (void)force; return param_widths(b, "constant"); }
static int cmpc_realize(Block *b) { return elparam(b, "constant"); }

static void
cmpc_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "(%s %s %s ? 1.0 : 0.0)", emit_in(e, b, 0, i),
	           cmp_ops[bk_theword(b, "operator", cmp_words)],
	           emit_coef(e, b, 0, i));
}

static void
cmpc_zc(Emit *e, const Block *b, int j)
{
	buf_printf(e->b, "%s - %s", emit_in(e, b, 0, j), emit_coef(e, b, 0, j));
}

static void
cmpz_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "(%s %s 0.0 ? 1.0 : 0.0)", emit_in(e, b, 0, i),
	           cmp_ops[bk_theword(b, "operator", cmp_words)]);
}

/* ---- IntervalTest and WrapToZero -------------------------------------- */

enum { IT_LOWER, IT_UPPER };
static const char *const end_words[] = {"closed", "open", NULL};

static int
interval_ports(Block *b)
{
	int lo = bk_word(b, "lowerend", end_words);
	int hi = bk_word(b, "upperend", end_words);
	return lo >= 0 && hi >= 0 && bk_ports_siso(b);
}

static int
interval_widths(Block *b, int force)
{
	const Value *lo = bk_pval(b, "lower"), *hi = bk_pval(b, "upper");
	(void)force;
	if (value_len(lo) > 1 || value_len(hi) > 1) {
		b->out_width[0] = value_len(lo) > 1 ? value_len(lo) : value_len(hi);
		return 1;
	}
	return param_widths(b, "lower");
}

/* lower <= upper in every element; lower = upper is an empty interval
 * unless both ends are closed. */
static int
interval_realize(Block *b)
{
	const Value *vl = bk_pval(b, "lower"), *vu = bk_pval(b, "upper");
	int w = b->out_width[0], i;

	if (!elparam(b, "lower") || !elparam(b, "upper"))
		return 0;
	for (i = 0; i < w; i++) {
		const Term *tl = vl->e[value_len(vl) == 1 ? 0 : i];
		const Term *tu = vu->e[value_len(vu) == 1 ? 0 : i];
		if (!(tl->val <= tu->val)) {
			if (w == 1)
				diag_error(b->loc, "IntervalTest '%s' has its lower bound "
				           "above its upper bound", b->path);
			else
				diag_error(b->loc, "IntervalTest '%s' has its lower bound "
				           "above its upper bound in element %d", b->path,
				           i + 1);
			return 0;
		}
		bk_runtime_check(b, tl, tu, 0, xprintf("IntervalTest '%s' has its "
		                 "lower bound above its upper bound", b->path));
	}
	return 1;
}

static void
interval_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, 0, i);
	int lo = bk_theword(b, "lowerend", end_words);
	int hi = bk_theword(b, "upperend", end_words);

	(void)port;
	buf_printf(e->b, "(%s %s %s && %s %s %s ? 1.0 : 0.0)", u,
	           lo ? ">" : ">=", emit_coef(e, b, IT_LOWER, i), u,
	           hi ? "<" : "<=", emit_coef(e, b, IT_UPPER, i));
}

static int wrap_widths(Block *b, int force) { (void)force; return param_widths(b, "threshold"); }
static int wrap_realize(Block *b) { return elparam(b, "threshold"); }

/* NaN > threshold is false: NaN passes. */
static void
wrap_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, 0, i);
	(void)port;
	buf_printf(e->b, "(%s > %s ? 0.0 : %s)", u, emit_coef(e, b, 0, i), u);
}

/* ---- MultiportSwitch ------------------------------------------------- */

/* Input 1 is the control, inputs 2 .. n+1 the n data inputs. */
static int
mps_ports(Block *b)
{
	int n;
	if (!bk_intparam(b, "inputs", 1, &n))
		return 0;
	b->nin = n + 1;
	b->nout = 1;
	return 1;
}

/* The widest data input. */
static int
mps_widths(Block *b, int force)
{
	int k, w = 0;
	for (k = 1; k < b->nin; k++) {
		if (!b->in[k].width && !force)
			return 0;
		if (b->in[k].width > w)
			w = b->in[k].width;
	}
	if (!w)
		return 0;
	b->out_width[0] = w;
	return 1;
}

static int
mps_realize(Block *b)
{
	int w = b->out_width[0], k, ok = 1;

	bk_allft(b);
	if (b->in[0].width != 1) {
		diag_error(b->in[0].loc, "wrong vector size: the control input of "
		           "MultiportSwitch '%s' has width %d, not 1", b->path,
		           b->in[0].width);
		ok = 0;
	}
	for (k = 1; k < b->nin; k++)
		if (b->in[k].width != 1 && b->in[k].width != w) {
			diag_error(b->in[k].loc, "wrong vector size: input %d of "
			           "MultiportSwitch '%s' has width %d, expected %d or 1",
			           k + 1, b->path, b->in[k].width, w);
			ok = 0;
		}
	return ok;
}

/* "(c >= 3.0 ? u3 : c >= 2.0 ? u2 : u1)": the control truncated toward
 * zero and clamped to 1 .. n; trunc(c) >= m exactly when c >= m, for
 * m >= 1.  A NaN control fails every test: input 1. */
static void
mps_output(Emit *e, const Block *b, int port, int i)
{
	const char *c = emit_in(e, b, 0, 0);
	int n = b->nin - 1, k;

	(void)port;
	if (n == 1) {
		bk_put(e, emit_in(e, b, 1, i));
		return;
	}
	buf_putc(e->b, '(');
	for (k = n; k >= 2; k--)
		buf_printf(e->b, "%s >= %d.0 ? %s : ", c, k, emit_in(e, b, k, i));
	buf_printf(e->b, "%s)", emit_in(e, b, 1, i));
}

/* ---- PulseGenerator -------------------------------------------------- */

enum { PG_AMPLITUDE, PG_PERIOD, PG_WIDTH, PG_DELAY };

/* Checks the diagram's values: period > 0, 0 <= width <= 100. */
static int
pulse_realize(Block *b)
{
	static const char *const n[] = {"amplitude", "period", "width", "delay",
	                                NULL};
	double period, width;

	if (!bk_scalars_realize(b, n))
		return 0;
	period = bk_pval(b, "period")->e[0]->val;
	width = bk_pval(b, "width")->e[0]->val;
	if (!(period > 0)) {
		diag_error(b->loc, "parameter 'period' of PulseGenerator '%s' must "
		           "be > 0", b->path);
		return 0;
	}
	if (!(width >= 0 && width <= 100)) {
		diag_error(b->loc, "parameter 'width' of PulseGenerator '%s' is a "
		           "percentage of the period, from 0 to 100", b->path);
		return 0;
	}
	return 1;
}

/* s = (t_major - delay)/period counts the periods since the first rising
 * edge; the pulse is on while s >= 0 and its fraction s - floor(s) is
 * below width/100.  Both tests give 1e-9 of a period to rounding, so that
 * an edge on the grid in decimals (t = 30*0.01 for a period of 0.3) is
 * met at that step, not one later. */
static void
pulse_output(Emit *e, const Block *b, int port, int i)
{
	const char *t = emit_tmajor(e), *d = emit_coef(e, b, PG_DELAY, 0);
	const char *p = emit_coef(e, b, PG_PERIOD, 0);

	(void)port, (void)i;
	buf_printf(e->b, "((%s - %s) / %s >= -1e-9 && (%s - %s) / %s - "
	           "floor((%s - %s) / %s + 1e-9) < %s / 100.0 - 1e-9 ? %s : 0.0)",
	           t, d, p, t, d, p, t, d, p, emit_coef(e, b, PG_WIDTH, 0),
	           emit_coef(e, b, PG_AMPLITUDE, 0));
}

/* ---- the table -------------------------------------------------------- */

const BlockOps bk_ops_BIAS = {
	.ports = bk_ports_siso,
	.widths = bias_widths,
	.realize = bias_realize,
	.emit_output = bias_output,
};

const BlockOps bk_ops_UNARYMINUS = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = uminus_output,
};

const BlockOps bk_ops_RECIPROCAL = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = recip_output,
};

const BlockOps bk_ops_DEGREESTORADIANS = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = d2r_output,
};

const BlockOps bk_ops_RADIANSTODEGREES = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = r2d_output,
};

const BlockOps bk_ops_POLYNOMIAL = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = poly_realize,
	.emit_output = poly_output,
};

const BlockOps bk_ops_DOTPRODUCT = {
	.ports = ports_two,
	.widths = bk_width_one,
	.realize = dot_realize,
	.emit_output = dot_output,
};

const BlockOps bk_ops_SUMOFELEMENTS = {
	.ports = bk_ports_siso,
	.widths = bk_width_one,
	.realize = allft_realize,
	.emit_output = sumel_output,
};

const BlockOps bk_ops_PRODUCTOFELEMENTS = {
	.ports = bk_ports_siso,
	.widths = bk_width_one,
	.realize = allft_realize,
	.emit_output = prodel_output,
};

const BlockOps bk_ops_ROUNDING = {
	.ports = round_ports,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = round_output,
};

const BlockOps bk_ops_COMPARETOCONSTANT = {
	.ports = cmp_ports,
	.widths = cmpc_widths,
	.realize = cmpc_realize,
	.emit_output = cmpc_output,
	.zcs = bk_zc_width,
	.emit_zc = cmpc_zc,
};

const BlockOps bk_ops_COMPARETOZERO = {
	.ports = cmp_ports,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = cmpz_output,
	.zcs = bk_zc_width,
	.emit_zc = bk_zc_input,
};

const BlockOps bk_ops_INTERVALTEST = {
	.ports = interval_ports,
	.widths = interval_widths,
	.realize = interval_realize,
	.emit_output = interval_output,
};

const BlockOps bk_ops_WRAPTOZERO = {
	.ports = bk_ports_siso,
	.widths = wrap_widths,
	.realize = wrap_realize,
	.emit_output = wrap_output,
};

const BlockOps bk_ops_MULTIPORTSWITCH = {
	.ports = mps_ports,
	.widths = mps_widths,
	.realize = mps_realize,
	.emit_output = mps_output,
};

const BlockOps bk_ops_PULSEGENERATOR = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = pulse_realize,
	.emit_output = pulse_output,
};
