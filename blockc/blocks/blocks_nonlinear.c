/*
 * blocks_nonlinear.c - the stateless nonlinear and logic blocks: Abs,
 * Sign, MinMax, Sqrt, Math, Trigonometric, Fcn, DeadZone, Quantizer,
 * Switch, RelationalOperator, Logic, Terminator, Ground, Selector and
 * Concatenate.  Each one's output is a C expression of its inputs at the
 * same instant, so every one feeds through, has no state and no memory.
 *
 * Semantics are those of the Simulink blocks of the same names;
 * docs/blocks.md states each one, edges included.  Values at the edges of
 * a function's domain are what C99's <math.h> gives (Annex F of the
 * standard: sqrt(-1) and log(-1) are NaN, log(0) is -inf, atan2(0, 0) is
 * 0): blockc adds no test of its own around a function.  Logic values are 1.0 and 0.0, and an
 * input counts as true when it is nonzero (NaN included), as in Simulink.
 *
 * The kinds whose behaviour is chosen by a word (Math's `function`,
 * Switch's `criteria`, ...) check the word in ports(), since the word
 * decides the number of inputs; the code reads it again when emitting.
 * Fcn's expression is parsed by expr.c like any parameter (the input
 * elements become TM_INPUT terms); its input-free subterms that use
 * tunable parameters become the block's coefficients, derived fields
 * computed by <m>_derive_params, so that every backend reaches them the
 * way it reaches any coefficient.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

/* ---- words ------------------------------------------------------------ */

/* ---- shared pieces ---------------------------------------------------- */

static int
ports_inputs(Block *b)
{
	if (!bk_intparam(b, "inputs", 1, &b->nin))
		return 0;
	b->nout = 1;
	return 1;
}

/* The diagram's value of the scalar-or-vector parameter `name` for
 * element i of the signal. */
static double
pel(const Block *b, const char *name, int i)
{
	const Value *v = bk_pval(b, name);
	return v->e[value_len(v) == 1 ? 0 : i]->val;
}

/* A parameter applied elementwise to a signal of width w: a finite
 * scalar, or a vector of w elements. */
static int
elparam(const Block *b, const char *name, int w)
{
	return bk_needwidth(b, name, w) && bk_finite(b, name);
}

/* ---- Abs, Sign, Sqrt -------------------------------------------------- */

static void
abs_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "fabs(%s)", emit_in(e, b, 0, i));
}

/* Three tests so that 0 gives 0 (not -0) and NaN stays NaN. */
static void
sign_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, 0, i);
	(void)port;
	buf_printf(e->b, "(%s > 0.0 ? 1.0 : %s < 0.0 ? -1.0 : %s == 0.0 ? 0.0 : "
	           "%s)", u, u, u, u);
}

/* Zero crossings of the blocks whose output is a function of one
 * element of input 0, with a kink or a jump at 0 (Abs, Sign, and
 * CompareToZero's kind): u itself, per element. */
int
bk_zc_width(const Block *b)
{
	return b->out_width[0];
}

void
bk_zc_input(Emit *e, const Block *b, int j)
{
	bk_put(e, emit_in(e, b, 0, j));
}

static void
sqrt_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "sqrt(%s)", emit_in(e, b, 0, i));
}

/* ---- MinMax ----------------------------------------------------------- */

static const char *const minmax_words[] = {"min", "max", NULL};

static int
minmax_ports(Block *b)
{
	return bk_word(b, "function", minmax_words) >= 0 && ports_inputs(b);
}

/* One input: the extreme of its elements, so width 1. */
static int
minmax_widths(Block *b, int force)
{
	return b->nin == 1 ? bk_width_one(b, force)
	                   : bk_elementwise_widths(b, force);
}

static int
minmax_realize(Block *b)
{
	bk_allft(b);
	return b->nin == 1 || bk_inputs_fit(b, b->out_width[0]);
}

/* fmin and fmax skip a NaN operand, as MATLAB's min and max do. */
static void
minmax_output(Emit *e, const Block *b, int port, int i)
{
	const char *fn = bk_theword(b, "function", minmax_words) ? "fmax" : "fmin";
	int n = b->nin == 1 ? b->in[0].width : b->nin, k;

	(void)port;
	for (k = 1; k < n; k++)
		buf_printf(e->b, "%s(", fn);
	for (k = 0; k < n; k++) {
		const char *u = b->nin == 1 ? emit_in(e, b, 0, k)
		                            : emit_in(e, b, k, i);
		buf_printf(e->b, k == 0 ? "%s" : ", %s)", u);
	}
}

/* A crossing wherever two candidates tie: each pair, per element. */
static int
minmax_zcs(const Block *b)
{
	int n = b->nin == 1 ? b->in[0].width : b->nin;
	return n * (n - 1) / 2 * (b->nin == 1 ? 1 : b->out_width[0]);
}

static void
minmax_zc(Emit *e, const Block *b, int j)
{
	int n = b->nin == 1 ? b->in[0].width : b->nin;
	int pairs = n * (n - 1) / 2, i = j / pairs, q = j % pairs, k, l;

	for (k = 0; q >= n - 1 - k; k++)
		q -= n - 1 - k;
	l = k + 1 + q;
	if (b->nin == 1)
		buf_printf(e->b, "%s - %s", emit_in(e, b, 0, k), emit_in(e, b, 0, l));
	else
		buf_printf(e->b, "%s - %s", emit_in(e, b, k, i), emit_in(e, b, l, i));
}

/* ---- Math and Trigonometric ------------------------------------------- */

/* A function of one or two inputs: C's fmt, with %s for each argument. */
typedef struct {
	const char *name;
	int nargs;
	const char *fmt;
} Fn;

static const Fn math_fns[] = {
	{"exp", 1, "exp(%s)"},
	{"log", 1, "log(%s)"},
	{"log10", 1, "log10(%s)"},
	{"pow", 2, "pow(%s, %s)"},
	{"square", 1, "%s * %s"},
	{"reciprocal", 1, "1.0 / %s"},
	{"hypot", 2, "hypot(%s, %s)"},
	{NULL, 0, NULL},
};
static const char *const math_words[] = {"exp", "log", "log10", "pow",
	"square", "reciprocal", "hypot", NULL};

static const Fn trig_fns[] = {
	{"sin", 1, "sin(%s)"},
	{"cos", 1, "cos(%s)"},
	{"tan", 1, "tan(%s)"},
	{"asin", 1, "asin(%s)"},
	{"acos", 1, "acos(%s)"},
	{"atan", 1, "atan(%s)"},
	{"atan2", 2, "atan2(%s, %s)"},
	{"sinh", 1, "sinh(%s)"},
	{"cosh", 1, "cosh(%s)"},
	{"tanh", 1, "tanh(%s)"},
	{NULL, 0, NULL},
};
static const char *const trig_words[] = {"sin", "cos", "tan", "asin",
	"acos", "atan", "atan2", "sinh", "cosh", "tanh", NULL};

static int
fn_ports(Block *b, const Fn *fns, const char *const *words)
{
	int k = bk_word(b, "function", words);
	if (k < 0)
		return 0;
	b->nin = fns[k].nargs;
	b->nout = 1;
	return 1;
}

static void
fn_output(Emit *e, const Block *b, int i, const Fn *fns,
          const char *const *words)
{
	const Fn *f = &fns[bk_theword(b, "function", words)];
	const char *u1 = emit_in(e, b, 0, i);

	/* square reads its one argument twice */
	buf_printf(e->b, f->fmt, u1, f->nargs == 2 ? emit_in(e, b, 1, i) : u1);
}

static int math_ports(Block *b) { return fn_ports(b, math_fns, math_words); }
static int trig_ports(Block *b) { return fn_ports(b, trig_fns, trig_words); }

static void
math_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	fn_output(e, b, i, math_fns, math_words);
}

static void
trig_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	fn_output(e, b, i, trig_fns, trig_words);
}

/* ---- Fcn -------------------------------------------------------------- */

static int
fcn_ports(Block *b)
{
	const Value *v = bk_pval(b, "expr");
	if (value_len(v) != 1) {
		diag_error(b->loc, "parameter 'expr' of Fcn '%s' must be a scalar "
		           "expression, not %dx%d", b->path, v->rows, v->cols);
		return 0;
	}
	return bk_ports_siso(b);
}

static int
has_input(const Term *t)
{
	return t && (t->kind == TM_INPUT || has_input(t->a) || has_input(t->b));
}

/* Appends to l (n so far) the largest subterms of t that read no input
 * but some tunable parameter, each once; returns the new count.  Checks
 * the input elements against width w, counting the bad ones in *bad. */
static int
subterms(const Block *b, Term *t, Term **l, int n, int w, int *bad)
{
	int j;

	if (term_is_const(t))
		return n;   /* printed as a literal */
	if (!has_input(t)) {
		for (j = 0; j < n; j++)
			if (l[j] == t)
				return n;
		l[n] = t;
		return n + 1;
	}
	if (t->kind == TM_INPUT) {
		if (t->index >= w) {
			diag_error(b->loc, "Fcn '%s' reads u[%d] but its input has "
			           "width %d", b->path, t->index + 1, w);
			(*bad)++;
		}
		return n;
	}
	n = subterms(b, t->a, l, n, w, bad);
	return t->b ? subterms(b, t->b, l, n, w, bad) : n;
}

static int
count(const Term *t)
{
	return t ? 1 + count(t->a) + count(t->b) : 0;
}

static int
fcn_realize(Block *b)
{
	Term *t = bk_pval(b, "expr")->e[0];
	Term **l = xalloc((size_t)count(t) * sizeof *l);
	int bad = 0, n;

	b->ft[0] = 1;
	n = subterms(b, t, l, 0, b->in[0].width, &bad);
	if (bad)
		return 0;
	if (n)
		bk_addcoef(b, "expr", l, n);
	return 1;
}

typedef struct {
	Emit *e;
	const Block *b;
} FcnLeaf;

/* The expression's leaves: input elements, and the tunable input-free
 * subterms as the coefficients realize() made of them. */
static int
fcn_leaf(void *ctx, Buf *out, const Term *t)
{
	FcnLeaf *f = ctx;
	int j;

	if (t->kind == TM_INPUT) {
		buf_puts(out, emit_in(f->e, f->b, 0, t->index));
		return 1;
	}
	for (j = 0; f->b->ncoef && j < f->b->coef[0].n; j++)
		if (f->b->coef[0].t[j] == t) {
			buf_puts(out, emit_coef(f->e, f->b, 0, j));
			return 1;
		}
	return 0;
}

static void
fcn_output(Emit *e, const Block *b, int port, int i)
{
	FcnLeaf f;
	(void)port, (void)i;
	f.e = e;
	f.b = b;
	term_print(e->b, bk_pval(b, "expr")->e[0], fcn_leaf, &f);
}

/* ---- DeadZone and Quantizer ------------------------------------------- */

enum { DZ_START, DZ_END };

static int
deadzone_realize(Block *b)
{
	int w = b->out_width[0], i;

	b->ft[0] = 1;
	if (!elparam(b, "start", w) || !elparam(b, "end", w))
		return 0;
	for (i = 0; i < w; i++)
		if (!(pel(b, "start", i) <= pel(b, "end", i))) {
			if (w == 1)
				diag_error(b->loc, "DeadZone '%s' has its start above its "
				           "end", b->path);
			else
				diag_error(b->loc, "DeadZone '%s' has its start above its "
				           "end in element %d", b->path, i + 1);
			return 0;
		}
	bk_valcoef(b, "start");
	bk_valcoef(b, "end");
	return 1;
}

/* The tests in this order let NaN through: it fails both. */
static void
deadzone_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, 0, i), *s = emit_coef(e, b, DZ_START, i),
	           *en = emit_coef(e, b, DZ_END, i);
	(void)port;
	buf_printf(e->b, "(%s > %s ? %s - %s : %s >= %s ? 0.0 : %s - %s)", u, en,
	           u, en, u, s, u, s);
}

static int
quantizer_realize(Block *b)
{
	int w = b->out_width[0], i;

	b->ft[0] = 1;
	if (!elparam(b, "interval", w))
		return 0;
	for (i = 0; i < w; i++)
		if (!(pel(b, "interval", i) > 0)) {
			Buf s = {0};
			buf_num(&s, pel(b, "interval", i));
			diag_error(b->loc, "parameter 'interval' of Quantizer '%s' must "
			           "be > 0, not %s", b->path, s.s);
			free(s.s);
			return 0;
		}
	bk_valcoef(b, "interval");
	return 1;
}

/* C99's round takes halves away from zero, as MATLAB's does. */
static void
quantizer_output(Emit *e, const Block *b, int port, int i)
{
	const char *q = emit_coef(e, b, 0, i);
	(void)port;
	buf_printf(e->b, "%s * round(%s / %s)", q, emit_in(e, b, 0, i), q);
}

/* ---- Switch and RelationalOperator ------------------------------------ */

enum { SW_GE, SW_GT, SW_NE };
static const char *const switch_words[] = {"u2>=threshold", "u2>threshold",
	"u2~=0", NULL};

static int
switch_ports(Block *b)
{
	if (bk_word(b, "criteria", switch_words) < 0)
		return 0;
	b->nin = 3;
	b->nout = 1;
	return 1;
}

static int
switch_realize(Block *b)
{
	if (!bk_elementwise_realize(b))
		return 0;
	if (bk_theword(b, "criteria", switch_words) == SW_NE)
		return 1;   /* no threshold */
	if (!elparam(b, "threshold", b->out_width[0]))
		return 0;
	bk_valcoef(b, "threshold");
	return 1;
}

static void
switch_output(Emit *e, const Block *b, int port, int i)
{
	static const char *const op[] = {">=", ">", "!="};
	int k = bk_theword(b, "criteria", switch_words);

	(void)port;
	buf_printf(e->b, "(%s %s %s ? %s : %s)", emit_in(e, b, 1, i), op[k],
	           k == SW_NE ? "0.0" : emit_coef(e, b, 0, i),
	           emit_in(e, b, 0, i), emit_in(e, b, 2, i));
}

/* The criterion's surface: u2 - threshold, or u2 for u2~=0. */
static void
switch_zc(Emit *e, const Block *b, int j)
{
	if (bk_theword(b, "criteria", switch_words) == SW_NE)
		bk_put(e, emit_in(e, b, 1, j));
	else
		buf_printf(e->b, "%s - %s", emit_in(e, b, 1, j),
		           emit_coef(e, b, 0, j));
}

static void
rel_zc(Emit *e, const Block *b, int j)
{
	buf_printf(e->b, "%s - %s", emit_in(e, b, 0, j), emit_in(e, b, 1, j));
}

static const char *const rel_words[] = {"==", "~=", "<", "<=", ">", ">=",
	NULL};

static int
rel_ports(Block *b)
{
	if (bk_word(b, "operator", rel_words) < 0)
		return 0;
	b->nin = 2;
	b->nout = 1;
	return 1;
}

static void
rel_output(Emit *e, const Block *b, int port, int i)
{
	static const char *const op[] = {"==", "!=", "<", "<=", ">", ">="};
	(void)port;
	buf_printf(e->b, "(%s %s %s ? 1.0 : 0.0)", emit_in(e, b, 0, i),
	           op[bk_theword(b, "operator", rel_words)], emit_in(e, b, 1, i));
}

/* ---- Logic ------------------------------------------------------------ */

enum { LG_AND, LG_OR, LG_NAND, LG_NOR, LG_XOR, LG_NOT };
static const char *const logic_words[] = {"AND", "OR", "NAND", "NOR", "XOR",
	"NOT", NULL};

static int
logic_ports(Block *b)
{
	int k = bk_word(b, "operator", logic_words);
	if (k < 0 || !ports_inputs(b))
		return 0;
	if (k == LG_NOT && b->nin != 1) {
		diag_error(b->loc, "Logic '%s' with operator NOT takes one input, "
		           "not %d", b->path, b->nin);
		return 0;
	}
	return 1;
}

/* One input but NOT: the operator over its elements, so width 1. */
static int
logic_widths(Block *b, int force)
{
	if (b->nin == 1 && bk_theword(b, "operator", logic_words) != LG_NOT)
		return bk_width_one(b, force);
	return bk_elementwise_widths(b, force);
}

static int
logic_realize(Block *b)
{
	bk_allft(b);
	return b->nin == 1 || bk_inputs_fit(b, b->out_width[0]);
}

/* "(a != 0.0 && b != 0.0 ? 1.0 : 0.0)"; XOR: "((a != 0.0) ^ (b != 0.0)
 * ? ...)", true when an odd number of inputs is. */
static void
logic_output(Emit *e, const Block *b, int port, int i)
{
	static const char *const join[] = {" && ", " || ", " && ", " || ",
	                                   " ^ "};
	int k = bk_theword(b, "operator", logic_words), j, n;

	(void)port;
	if (k == LG_NOT) {
		buf_printf(e->b, "(%s == 0.0 ? 1.0 : 0.0)", emit_in(e, b, 0, i));
		return;
	}
	n = b->nin == 1 ? b->in[0].width : b->nin;
	buf_putc(e->b, '(');
	for (j = 0; j < n; j++) {
		const char *u = b->nin == 1 ? emit_in(e, b, 0, j)
		                            : emit_in(e, b, j, i);
		buf_printf(e->b, k == LG_XOR ? "%s(%s != 0.0)" : "%s%s != 0.0",
		           j ? join[k] : "", u);
	}
	buf_puts(e->b, k == LG_NAND || k == LG_NOR ? " ? 0.0 : 1.0)"
	                                           : " ? 1.0 : 0.0)");
}

/* ---- Terminator, Ground, Selector, Concatenate ------------------------ */

static int
terminator_ports(Block *b)
{
	b->nin = 1;
	b->nout = 0;
	return 1;
}

static int
terminator_widths(Block *b, int force)
{
	(void)b, (void)force;
	return 1;   /* no output */
}

static int
allft_realize(Block *b)
{
	bk_allft(b);
	return 1;
}

static void
ground_output(Emit *e, const Block *b, int port, int i)
{
	(void)b, (void)port, (void)i;
	bk_put(e, "0.0");
}

/* The indices are structure: the diagram's values, fixed when the code
 * is generated, as for every count. */
static int
selector_ports(Block *b)
{
	const Value *v = bk_pval(b, "indices");
	int i;

	if (!value_is_vector(v) || value_len(v) == 0) {
		diag_error(b->loc, "parameter 'indices' of Selector '%s' must be a "
		           "vector of indices, not %dx%d", b->path, v->rows, v->cols);
		return 0;
	}
	for (i = 0; i < value_len(v); i++) {
		double d = v->e[i]->val;
		if (d != floor(d) || d < 1 || d > 1e7) {
			Buf s = {0};
			buf_num(&s, d);
			diag_error(b->loc, "parameter 'indices' of Selector '%s' must "
			           "hold integers >= 1, not %s", b->path, s.s);
			free(s.s);
			return 0;
		}
	}
	return bk_ports_siso(b);
}

static int
selector_widths(Block *b, int force)
{
	(void)force;
	b->out_width[0] = value_len(bk_pval(b, "indices"));
	return 1;
}

static int
selector_realize(Block *b)
{
	int i, ok = 1;

	b->ft[0] = 1;
	for (i = 0; i < b->out_width[0]; i++)
		if ((int)pel(b, "indices", i) > b->in[0].width) {
			diag_error(b->loc, "index %d in 'indices' of Selector '%s' is "
			           "out of range: its input has width %d",
			           (int)pel(b, "indices", i), b->path, b->in[0].width);
			ok = 0;
		}
	return ok;
}

static void
selector_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	bk_put(e, emit_in(e, b, 0, (int)pel(b, "indices", i) - 1));
}

/* ---- the table -------------------------------------------------------- */

const BlockOps bk_ops_ABS = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = abs_output,
	.zcs = bk_zc_width,
	.emit_zc = bk_zc_input,
};

const BlockOps bk_ops_SIGN = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = sign_output,
	.zcs = bk_zc_width,
	.emit_zc = bk_zc_input,
};

const BlockOps bk_ops_MINMAX = {
	.ports = minmax_ports,
	.widths = minmax_widths,
	.realize = minmax_realize,
	.emit_output = minmax_output,
	.zcs = minmax_zcs,
	.emit_zc = minmax_zc,
};

const BlockOps bk_ops_SQRT = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = sqrt_output,
};

const BlockOps bk_ops_MATH = {
	.ports = math_ports,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = math_output,
};

const BlockOps bk_ops_TRIGONOMETRIC = {
	.ports = trig_ports,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = trig_output,
};

const BlockOps bk_ops_FCN = {
	.ports = fcn_ports,
	.widths = bk_width_one,
	.realize = fcn_realize,
	.emit_output = fcn_output,
};

const BlockOps bk_ops_DEADZONE = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = deadzone_realize,
	.emit_output = deadzone_output,
};

const BlockOps bk_ops_QUANTIZER = {
	.ports = bk_ports_siso,
	.widths = bk_elementwise_widths,
	.realize = quantizer_realize,
	.emit_output = quantizer_output,
};

const BlockOps bk_ops_SWITCH = {
	.ports = switch_ports,
	.widths = bk_elementwise_widths,
	.realize = switch_realize,
	.emit_output = switch_output,
	.zcs = bk_zc_width,
	.emit_zc = switch_zc,
};

const BlockOps bk_ops_RELATIONALOPERATOR = {
	.ports = rel_ports,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = rel_output,
	.zcs = bk_zc_width,
	.emit_zc = rel_zc,
};

const BlockOps bk_ops_LOGIC = {
	.ports = logic_ports,
	.widths = logic_widths,
	.realize = logic_realize,
	.emit_output = logic_output,
};

const BlockOps bk_ops_TERMINATOR = {
	.ports = terminator_ports,
	.widths = terminator_widths,
	.realize = allft_realize,
};

const BlockOps bk_ops_GROUND = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = bk_clock_realize,
	.emit_output = ground_output,
};

const BlockOps bk_ops_SELECTOR = {
	.ports = selector_ports,
	.widths = selector_widths,
	.realize = selector_realize,
	.emit_output = selector_output,
};

const BlockOps bk_ops_CONCATENATE = {
	.ports = ports_inputs,
	.widths = bk_concat_widths,
	.realize = allft_realize,
	.emit_output = bk_concat_output,
};
