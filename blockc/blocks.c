/*
 * blocks.c - the block library: for each kind in blocks.def, its ports,
 * its width rule, its realization (states, feedthrough, coefficients) and
 * its code, as C expressions handed to the backend through emit.h.
 *
 * Every backend (single process, MPI, batched CPU and CUDA) emits a block
 * through these functions and nothing else, so each block has exactly one
 * implementation.
 *
 * Parameters that depend on tunable model parameters stay symbolic (Terms,
 * see expr.c); realization does its arithmetic on Terms, so a transfer
 * function whose denominator is tunable gets its normalised coefficients
 * recomputed by <m>_derive_params instead of being frozen at generation.
 * Transfer functions use the controllable canonical form (Kailath, Linear
 * Systems, 1980, sec. 2.1), the realization Simulink documents too.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blockc.h"
#include "emit.h"

/* ---- parameter lists --------------------------------------------------- */

static const char *const types[BK_NKINDS] = {
#define BLOCK(id, name, params, formula) name,
#include "blocks.def"
#undef BLOCK
};

static const char *const formulas[BK_NKINDS] = {
#define BLOCK(id, name, params, formula) formula,
#include "blocks.def"
#undef BLOCK
};

const char *block_type(int kind) { return types[kind]; }
const char *block_formula(int kind) { return formulas[kind]; }

static const char *const paramtext[BK_NKINDS] = {
#define BLOCK(id, name, params, formula) params,
#include "blocks.def"
#undef BLOCK
};

static ParamSpec *specs[BK_NKINDS];
static int nspecs[BK_NKINDS];

static char *
dupn(const char *s, size_t n)
{
	char *p = malloc(n + 1);
	if (!p) {
		fputs("blockc: out of memory\n", stderr);
		exit(EXIT_INTERNAL);
	}
	memcpy(p, s, n);
	p[n] = 0;
	return p;
}

static void
parsespecs(int kind)
{
	const char *s = paramtext[kind];
	int n = 0;

	/* malloc, not the arena: the table outlives xfree_all() */
	specs[kind] = calloc(16, sizeof(ParamSpec));
	if (!specs[kind]) {
		fputs("blockc: out of memory\n", stderr);
		exit(EXIT_INTERNAL);
	}
	while (*s) {
		const char *w, *eq;
		size_t len;
		ParamSpec *ps;
		while (*s == ' ')
			s++;
		if (!*s)
			break;
		w = s;
		while (*s && *s != ' ')
			s++;
		len = (size_t)(s - w);
		ps = &specs[kind][n++];
		if (*w == '$') {
			ps->text = 1;
			w++;
			len--;
		}
		eq = memchr(w, '=', len);
		if (eq) {
			ps->name = dupn(w, (size_t)(eq - w));
			ps->dflt = dupn(eq + 1, len - (size_t)(eq - w) - 1);
		} else
			ps->name = dupn(w, len);
	}
	nspecs[kind] = n;
}

int
block_params(int kind, const ParamSpec **out)
{
	if (!specs[kind])
		parsespecs(kind);
	*out = specs[kind];
	return nspecs[kind];
}

int
block_param_index(int kind, const char *name)
{
	const ParamSpec *ps;
	int n = block_params(kind, &ps), i;
	for (i = 0; i < n; i++)
		if (strcmp(ps[i].name, name) == 0)
			return i;
	return -1;
}

int
block_kind(const char *type)
{
	int k;
	if (!type)
		return -1;
	for (k = 0; k < BK_NKINDS; k++)
		if (strcmp(types[k], type) == 0)
			return k;
	return -1;
}

/* ---- helpers ------------------------------------------------------------ */

static const Value *
pval(const Block *b, const char *name)
{
	int i = block_param_index(b->kind, name);
	if (i < 0 || b->raw == NULL)
		ICE("no parameter '%s'", name);
	return &b->pv[i];
}

static const char *
typename(const Block *b)
{
	return types[b->kind];
}

/* Reads a constant integer parameter >= lo.  Returns 0 after reporting. */
static int
intparam(const Block *b, const char *name, int lo, int *out)
{
	const Value *v = pval(b, name);
	double d;

	/* A tunable parameter gives its diagram value: structure is fixed
	 * when the code is generated. */
	if (value_len(v) != 1) {
		diag_error(b->loc, "parameter '%s' of %s '%s' must be an integer, "
		           "not %dx%d", name, typename(b), b->path, v->rows, v->cols);
		return 0;
	}
	d = v->e[0]->val;
	if (d != floor(d) || d < lo || d > 1e7) {
		Buf s = {0};
		buf_num(&s, d);
		diag_error(b->loc, "parameter '%s' of %s '%s' must be an integer "
		           ">= %d, not %s", name, typename(b), b->path, lo, s.s);
		free(s.s);
		return 0;
	}
	*out = (int)d;
	return 1;
}

static int
needscalar(const Block *b, const char *name)
{
	const Value *v = pval(b, name);
	if (value_len(v) == 1)
		return 1;
	diag_error(b->loc, "parameter '%s' of %s '%s' must be a scalar, not "
	           "%dx%d", name, typename(b), b->path, v->rows, v->cols);
	return 0;
}

/* Parameter given as a scalar or a vector of width w. */
static int
needwidth(const Block *b, const char *name, int w)
{
	const Value *v = pval(b, name);
	if (value_len(v) == 1 || (value_is_vector(v) && value_len(v) == w))
		return 1;
	diag_error(b->loc, "wrong vector size: parameter '%s' of %s '%s' has "
	           "%d elements but the signal has width %d", name, typename(b),
	           b->path, value_len(v), w);
	return 0;
}

static int
finite(const Block *b, const char *name)
{
	const Value *v = pval(b, name);
	int i;
	for (i = 0; i < value_len(v); i++)
		if (isnan(v->e[i]->val) || isinf(v->e[i]->val)) {
			diag_error(b->loc, "parameter '%s' of %s '%s' must be finite",
			           name, typename(b), b->path);
			return 0;
		}
	return 1;
}

static int
addcoef(Block *b, const char *name, Term **t, int n)
{
	Coef *c;
	int i;

	b->coef = xrealloc_arr(b->coef, (size_t)b->ncoef, (size_t)b->ncoef + 1,
	                       sizeof *b->coef);
	c = &b->coef[b->ncoef];
	c->name = xprintf("%s_%s", b->cname, name);
	c->t = t;
	c->n = n;
	for (i = 0; i < n; i++)
		if (!term_is_const(t[i]))
			c->derived = 1;
	return b->ncoef++;
}

static int
valcoef(Block *b, const char *name)
{
	const Value *v = pval(b, name);
	return addcoef(b, name, v->e, value_len(v));
}

/* Checks that every input has width 1 or w. */
static int
inputs_fit(const Block *b, int w)
{
	int i, ok = 1;
	for (i = 0; i < b->nin; i++)
		if (b->in[i].width != 1 && b->in[i].width != w) {
			diag_error(b->in[i].loc, "wrong vector size: input %d of %s "
			           "'%s' has width %d, expected %d%s", i + 1,
			           typename(b), b->path, b->in[i].width, w,
			           w > 1 ? " or 1" : "");
			ok = 0;
		}
	return ok;
}

static void
allft(Block *b)
{
	int i;
	for (i = 0; i < b->nin; i++)
		b->ft[i] = 1;
}

static int
maxin(const Block *b, int force)
{
	int i, w = 0;
	for (i = 0; i < b->nin; i++) {
		if (!b->in[i].width && !force)
			return 0;
		if (b->in[i].width > w)
			w = b->in[i].width;
	}
	return w;
}

static void
put(Emit *e, const char *s)
{
	buf_puts(e->b, s);
}

static int ports_src(Block *b) { b->nin = 0; b->nout = 1; return 1; }
static int ports_siso(Block *b) { b->nin = 1; b->nout = 1; return 1; }
static int width_one(Block *b, int force) { (void)force; b->out_width[0] = 1; return 1; }

/* ---- sources ------------------------------------------------------------ */

static int
constant_widths(Block *b, int force)
{
	(void)force;
	b->out_width[0] = value_len(pval(b, "value"));
	return 1;
}

static int
constant_realize(Block *b)
{
	if (value_len(pval(b, "value")) == 0) {
		diag_error(b->loc, "Constant '%s' has an empty value", b->path);
		return 0;
	}
	valcoef(b, "value");
	return 1;
}

static void
constant_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	put(e, emit_coef(e, b, 0, i));
}

static int
scalars_realize(Block *b, const char *const *names)
{
	int i, ok = 1;
	for (i = 0; names[i]; i++)
		ok &= needscalar(b, names[i]) && finite(b, names[i]);
	if (!ok)
		return 0;
	for (i = 0; names[i]; i++)
		valcoef(b, names[i]);
	return 1;
}

/* A Step switches at major time steps only, as Simulink's does: over a
 * step, every stage sees the value at the step's start (u->t0).  A step
 * time on the grid is then integrated exactly, and variable-step solvers
 * restart there (<m>_events). */
static int
step_realize(Block *b)
{
	static const char *const n[] = {"time", "before", "after", NULL};
	return scalars_realize(b, n);
}

static void
step_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	buf_printf(e->b, "%st0 < %s ? %s : %s", e->u, emit_coef(e, b, 0, 0),
	           emit_coef(e, b, 1, 0), emit_coef(e, b, 2, 0));
}

static int
ramp_realize(Block *b)
{
	static const char *const n[] = {"slope", "start", "initial", NULL};
	return scalars_realize(b, n);
}

static void
ramp_output(Emit *e, const Block *b, int port, int i)
{
	const char *start = emit_coef(e, b, 1, 0);
	(void)port, (void)i;
	buf_printf(e->b, "%s + (%s >= %s ? %s * (%s - %s) : 0.0)",
	           emit_coef(e, b, 2, 0), e->t, start, emit_coef(e, b, 0, 0),
	           e->t, start);
}

static int
sine_realize(Block *b)
{
	static const char *const n[] = {"amplitude", "frequency", "phase",
	                                "bias", NULL};
	return scalars_realize(b, n);
}

static void
sine_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	buf_printf(e->b, "%s + %s * sin(%s * %s + %s)", emit_coef(e, b, 3, 0),
	           emit_coef(e, b, 0, 0), emit_coef(e, b, 1, 0), e->t,
	           emit_coef(e, b, 2, 0));
}

static int clock_realize(Block *b) { (void)b; return 1; }

static void
clock_output(Emit *e, const Block *b, int port, int i)
{
	(void)b, (void)port, (void)i;
	put(e, e->t);
}

/* ---- math ------------------------------------------------------------- */

/* A Gain whose k is a matrix (neither dimension 1) multiplies: y = K u. */
static int
gain_matrix(const Block *b)
{
	const Value *k = pval(b, "k");
	return k->rows > 1 && k->cols > 1;
}

static int
gain_widths(Block *b, int force)
{
	const Value *k = pval(b, "k");
	(void)force;
	if (gain_matrix(b))
		b->out_width[0] = k->rows;
	else if (value_len(k) > 1)
		b->out_width[0] = value_len(k);
	else if (b->in[0].width)
		b->out_width[0] = b->in[0].width;
	else
		return 0;
	return 1;
}

static int
gain_realize(Block *b)
{
	const Value *k = pval(b, "k");
	int w = b->in[0].width;

	b->ft[0] = 1;
	if (value_len(k) == 0) {
		diag_error(b->loc, "Gain '%s' has an empty k", b->path);
		return 0;
	}
	if (gain_matrix(b) && k->cols != w) {
		diag_error(b->in[0].loc, "wrong vector size: the %dx%d gain of "
		           "'%s' needs an input of width %d, not %d", k->rows,
		           k->cols, b->path, k->cols, w);
		return 0;
	}
	if (!gain_matrix(b) && value_len(k) > 1 && w != 1 && w != value_len(k)) {
		diag_error(b->in[0].loc, "wrong vector size: Gain '%s' has %d "
		           "gains but its input has width %d", b->path,
		           value_len(k), w);
		return 0;
	}
	valcoef(b, "k");
	return 1;
}

static void
gain_output(Emit *e, const Block *b, int port, int i)
{
	const Value *k = pval(b, "k");
	int j, first = 1;

	(void)port;
	if (!gain_matrix(b)) {
		if (coef_is(b, 0, i, 1))
			put(e, emit_in(e, b, 0, i));
		else
			buf_printf(e->b, "%s * %s", emit_coef(e, b, 0, i),
			           emit_in(e, b, 0, i));
		return;
	}
	for (j = 0; j < k->cols; j++)
		emit_lin(e, &first, b, 0, i * k->cols + j, emit_in(e, b, 0, j));
	if (first)
		put(e, "0.0");
}

/* Sum and Product: a string of operators, one per input. */
static int
opports(Block *b, const char *param, const char *ops)
{
	const char *s = block_text(b, param);
	int n = 0;

	for (; *s; s++) {
		if (*s == '|' || *s == ' ')
			continue;
		if (!strchr(ops, *s)) {
			diag_error(b->loc, "parameter '%s' of %s '%s' may hold only "
			           "'%c' and '%c', not '%c'", param, typename(b),
			           b->path, ops[0], ops[1], *s);
			return 0;
		}
		n++;
	}
	if (n == 0) {
		diag_error(b->loc, "parameter '%s' of %s '%s' is empty", param,
		           typename(b), b->path);
		return 0;
	}
	b->nin = n;
	b->nout = 1;
	return 1;
}

static char
opof(const Block *b, const char *param, int k)
{
	const char *s = block_text(b, param);
	for (; *s; s++) {
		if (*s == '|' || *s == ' ')
			continue;
		if (k-- == 0)
			return *s;
	}
	ICE("operator %d of '%s'", k, b->path);
	return 0;
}

static int sum_ports(Block *b) { return opports(b, "signs", "+-"); }
static int product_ports(Block *b) { return opports(b, "ops", "*/"); }

static int
elementwise_widths(Block *b, int force)
{
	int w = maxin(b, force);
	if (!w)
		return 0;
	b->out_width[0] = w;
	return 1;
}

static int
elementwise_realize(Block *b)
{
	allft(b);
	return inputs_fit(b, b->out_width[0]);
}

static void
sum_output(Emit *e, const Block *b, int port, int i)
{
	int k;
	(void)port;
	for (k = 0; k < b->nin; k++) {
		char op = opof(b, "signs", k);
		if (k == 0)
			buf_printf(e->b, "%s%s", op == '-' ? "-" : "",
			           emit_in(e, b, k, i));
		else
			buf_printf(e->b, " %c %s", op, emit_in(e, b, k, i));
	}
}

static void
product_output(Emit *e, const Block *b, int port, int i)
{
	int k;
	(void)port;
	for (k = 0; k < b->nin; k++) {
		char op = opof(b, "ops", k);
		if (k == 0)
			buf_printf(e->b, "%s%s", op == '/' ? "1.0 / " : "",
			           emit_in(e, b, k, i));
		else
			buf_printf(e->b, " %c %s", op, emit_in(e, b, k, i));
	}
}

static int
saturation_widths(Block *b, int force)
{
	int w = value_len(pval(b, "upper"));
	if (value_len(pval(b, "lower")) > w)
		w = value_len(pval(b, "lower"));
	if (b->in[0].width)
		w = b->in[0].width;
	else if (w <= 1 && !force)
		return 0;
	b->out_width[0] = w;
	return 1;
}

static int
saturation_realize(Block *b)
{
	int w = b->out_width[0], i, up, lo;
	const Value *vu = pval(b, "upper"), *vl = pval(b, "lower");

	b->ft[0] = 1;
	if (!needwidth(b, "upper", w) || !needwidth(b, "lower", w) ||
	    !inputs_fit(b, w))
		return 0;
	for (i = 0; i < w; i++) {
		double u = vu->e[value_len(vu) == 1 ? 0 : i]->val;
		double l = vl->e[value_len(vl) == 1 ? 0 : i]->val;
		if (!(l <= u)) {
			diag_error(b->loc, "Saturation '%s' has lower limit above its "
			           "upper limit", b->path);
			return 0;
		}
	}
	up = valcoef(b, "upper");
	lo = valcoef(b, "lower");
	(void)up, (void)lo;
	return 1;
}

static void
saturation_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "fmin(fmax(%s, %s), %s)", emit_in(e, b, 0, i),
	           emit_coef(e, b, 1, i), emit_coef(e, b, 0, i));
}

/* ---- continuous ----------------------------------------------------------- */

enum { INT_IC, INT_UPPER, INT_LOWER };

static int
integrator_widths(Block *b, int force)
{
	int n = value_len(pval(b, "ic"));
	if (n > 1)
		b->out_width[0] = n;
	else if (b->in[0].width)
		b->out_width[0] = b->in[0].width;
	else if (force)
		b->out_width[0] = 1;
	else
		return 0;
	return 1;
}

static int
limited(const Block *b, int c)
{
	int i;
	for (i = 0; i < b->coef[c].n; i++)
		if (!term_is_const(b->coef[c].t[i]) || !isinf(b->coef[c].t[i]->val))
			return 1;
	return 0;
}

static int
integrator_realize(Block *b)
{
	int w = b->out_width[0];

	if (b->in[0].width != w) {
		diag_error(b->in[0].loc, "wrong vector size: the input of "
		           "Integrator '%s' has width %d but its initial condition "
		           "'ic' has %d elements", b->path, b->in[0].width, w);
		return 0;
	}
	if (!needwidth(b, "ic", w) || !needwidth(b, "upper", w) ||
	    !needwidth(b, "lower", w) || !finite(b, "ic"))
		return 0;
	{
		const Value *vu = pval(b, "upper"), *vl = pval(b, "lower");
		int i;
		for (i = 0; i < w; i++)
			if (!(vl->e[value_len(vl) == 1 ? 0 : i]->val <=
			      vu->e[value_len(vu) == 1 ? 0 : i]->val)) {
				diag_error(b->loc, "Integrator '%s' has lower limit above "
				           "its upper limit", b->path);
				return 0;
			}
	}
	b->nx = w;
	valcoef(b, "ic");
	valcoef(b, "upper");
	valcoef(b, "lower");
	return 1;
}

static void
integrator_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	if (limited(b, INT_UPPER) || limited(b, INT_LOWER))
		buf_printf(e->b, "fmin(fmax(%s, %s), %s)", emit_x(e, b, i),
		           emit_coef(e, b, INT_LOWER, i),
		           emit_coef(e, b, INT_UPPER, i));
	else
		put(e, emit_x(e, b, i));
}

/* A limited Integrator stops at a limit when, at the start of the step,
 * it sits there and its input pushes outward, as Simulink's does: the
 * mode is decided at step times, so a state that reaches its limit on
 * the grid gets there exactly, and project() clamps what overshoots
 * within a step. */
static void
integrator_deriv(Emit *e, const Block *b, int i)
{
	const char *x = emit_xmajor(e, b, i), *u = emit_in(e, b, 0, i);
	int up = limited(b, INT_UPPER), lo = limited(b, INT_LOWER);

	if (!up && !lo) {
		put(e, u);
		return;
	}
	put(e, "(");
	if (up)
		buf_printf(e->b, "(%s >= %s && %s > 0.0)", x,
		           emit_coef(e, b, INT_UPPER, i), u);
	if (up && lo)
		put(e, " || ");
	if (lo)
		buf_printf(e->b, "(%s <= %s && %s < 0.0)", x,
		           emit_coef(e, b, INT_LOWER, i), u);
	buf_printf(e->b, ") ? 0.0 : %s", u);
}

static void
integrator_init(Emit *e, const Block *b, int i)
{
	put(e, emit_coef(e, b, INT_IC, i));
}

static void
integrator_project(Emit *e, const Block *b)
{
	int i;
	if (!limited(b, INT_UPPER) && !limited(b, INT_LOWER))
		return;
	for (i = 0; i < b->nx; i++) {
		const char *x = emit_x(e, b, i);
		if (limited(b, INT_UPPER))
			buf_printf(e->b, "\tif (%s > %s)\n\t\t%s = %s;\n", x,
			           emit_coef(e, b, INT_UPPER, i), x,
			           emit_coef(e, b, INT_UPPER, i));
		if (limited(b, INT_LOWER))
			buf_printf(e->b, "\tif (%s < %s)\n\t\t%s = %s;\n", x,
			           emit_coef(e, b, INT_LOWER, i), x,
			           emit_coef(e, b, INT_LOWER, i));
	}
}

/* TransferFcn: coefficients a (den[1..n]/den[0]), c (output row) and d
 * (direct term).  States x1..xn with x1' = x2, ..., xn' = u - a_n x1 - ...
 * - a_1 xn, and y = sum_j c_j x_j + d u. */
enum { TF_A, TF_C, TF_D };

/* Strips leading constant zeros of v; sets *n to what remains. */
static Term **
strip(const Value *v, int *n)
{
	int i = 0, len = value_len(v);
	while (i < len && term_is_const(v->e[i]) && v->e[i]->val == 0)
		i++;
	*n = len - i;
	return v->e + i;
}

static int
tf_realize(Block *b)
{
	const Value *vn = pval(b, "num"), *vd = pval(b, "den");
	Term **num, **den, **a, **c, **d, **bn;
	int nn, nd, n, j;

	b->ft[0] = 0;
	if (b->in[0].width != 1) {
		diag_error(b->in[0].loc, "wrong vector size: TransferFcn '%s' is "
		           "single-input, its input has width %d", b->path,
		           b->in[0].width);
		return 0;
	}
	if (!value_is_vector(vn) || !value_is_vector(vd)) {
		diag_error(b->loc, "num and den of TransferFcn '%s' must be "
		           "vectors", b->path);
		return 0;
	}
	if (!finite(b, "num") || !finite(b, "den"))
		return 0;
	num = strip(vn, &nn);
	den = strip(vd, &nd);
	if (nd == 0 || den[0]->val == 0) {
		diag_error(b->loc, "the denominator of TransferFcn '%s' is zero",
		           b->path);
		return 0;
	}
	if (nn > nd) {
		diag_error(b->loc, "TransferFcn '%s' is improper: the numerator "
		           "has degree %d, the denominator %d", b->path, nn - 1,
		           nd - 1);
		diag_note(b->loc, "an improper transfer function differentiates "
		          "its input; add poles (for example a fast first-order "
		          "lag) so that deg num <= deg den");
		return 0;
	}
	n = nd - 1;
	b->nx = n;
	a = xalloc((size_t)(n + 1) * sizeof *a);
	c = xalloc((size_t)(n + 1) * sizeof *c);
	d = xalloc(sizeof *d);
	bn = xalloc((size_t)(n + 1) * sizeof *bn);
	for (j = 0; j <= n; j++) {
		int k = j - (nd - nn);          /* num padded to nd terms */
		Term *nj = k >= 0 ? num[k] : term_const(0);
		int zero = term_is_const(nj) && nj->val == 0;
		bn[j] = zero || (term_is_const(den[0]) && den[0]->val == 1)
		        ? nj : term_binary(TM_DIV, nj, den[0]);
	}
	for (j = 1; j <= n; j++)
		a[j - 1] = term_is_const(den[0]) && den[0]->val == 1
		           ? den[j] : term_binary(TM_DIV, den[j], den[0]);
	d[0] = bn[0];
	b->ft[0] = !(term_is_const(d[0]) && d[0]->val == 0);
	/* c_j, the weight of state x_{j+1}: bn_{n-j} - a_{n-j} d */
	for (j = 0; j < n; j++) {
		Term *bj = bn[n - j];
		if (b->ft[0])
			bj = term_binary(TM_SUB, bj,
			                 term_binary(TM_MUL, a[n - j - 1], d[0]));
		c[j] = bj;
	}
	addcoef(b, "a", a, n);
	addcoef(b, "c", c, n);
	addcoef(b, "d", d, 1);
	return 1;
}

static void
tf_output(Emit *e, const Block *b, int port, int i)
{
	int j, first = 1;
	(void)port, (void)i;
	for (j = 0; j < b->nx; j++)
		emit_lin(e, &first, b, TF_C, j, emit_x(e, b, j));
	if (b->ft[0])
		emit_lin(e, &first, b, TF_D, 0, emit_in(e, b, 0, 0));
	if (first)
		put(e, "0.0");
}

static void
tf_deriv(Emit *e, const Block *b, int i)
{
	int n = b->nx, j;

	if (i < n - 1) {
		put(e, emit_x(e, b, i + 1));
		return;
	}
	put(e, emit_in(e, b, 0, 0));
	for (j = 0; j < n; j++) {
		/* - a_{n-j} x_{j+1}; a is stored a_1..a_n */
		const Term *t = b->coef[TF_A].t[n - j - 1];
		if (term_is_const(t) && t->val == 0)
			continue;
		if (term_is_const(t) && t->val < 0 && !e->lane) {
			Buf s = {0};
			buf_double(&s, -t->val);
			buf_printf(e->b, " + %s * %s", s.s, emit_x(e, b, j));
			free(s.s);
		} else if (term_is_const(t) && t->val == 1)
			buf_printf(e->b, " - %s", emit_x(e, b, j));
		else
			buf_printf(e->b, " - %s * %s", emit_coef(e, b, TF_A, n - j - 1),
			           emit_x(e, b, j));
	}
}

static void
zero_init(Emit *e, const Block *b, int i)
{
	(void)b, (void)i;
	put(e, "0.0");
}

enum { SS_A, SS_B, SS_C, SS_D, SS_X0 };

static int
ss_widths(Block *b, int force)
{
	(void)force;
	b->out_width[0] = pval(b, "C")->rows;
	return 1;
}

static int
ss_realize(Block *b)
{
	const Value *A = pval(b, "A"), *B = pval(b, "B"), *C = pval(b, "C"),
	            *D = pval(b, "D");
	int n = A->rows, m = B->cols, p = C->rows, i;

	if (A->rows != A->cols || B->rows != n || C->cols != n ||
	    D->rows != p || D->cols != m || n == 0) {
		diag_error(b->loc, "wrong matrix sizes in StateSpace '%s': A is "
		           "%dx%d, B %dx%d, C %dx%d, D %dx%d", b->path, A->rows,
		           A->cols, B->rows, B->cols, C->rows, C->cols, D->rows,
		           D->cols);
		diag_note(b->loc, "with n states, m inputs and p outputs, A is "
		          "n x n, B n x m, C p x n, D p x m");
		return 0;
	}
	if (b->in[0].width != m) {
		diag_error(b->in[0].loc, "wrong vector size: StateSpace '%s' has "
		           "%d input%s (columns of B) but its input has width %d",
		           b->path, m, m == 1 ? "" : "s", b->in[0].width);
		return 0;
	}
	if (!needwidth(b, "x0", n) || !finite(b, "A") || !finite(b, "B") ||
	    !finite(b, "C") || !finite(b, "D") || !finite(b, "x0"))
		return 0;
	b->nx = n;
	/* Feedthrough is structure, fixed by the diagram's values of D. */
	for (i = 0; i < p * m; i++)
		if (D->e[i]->val != 0)
			b->ft[0] = 1;
	valcoef(b, "A");
	valcoef(b, "B");
	valcoef(b, "C");
	valcoef(b, "D");
	valcoef(b, "x0");
	return 1;
}

static void
ss_output(Emit *e, const Block *b, int port, int i)
{
	int n = b->nx, m = b->in[0].width, j, first = 1;
	(void)port;
	for (j = 0; j < n; j++)
		emit_lin(e, &first, b, SS_C, i * n + j, emit_x(e, b, j));
	for (j = 0; j < m && b->ft[0]; j++)
		emit_lin(e, &first, b, SS_D, i * m + j, emit_in(e, b, 0, j));
	if (first)
		put(e, "0.0");
}

static void
ss_deriv(Emit *e, const Block *b, int i)
{
	int n = b->nx, m = b->in[0].width, j, first = 1;
	for (j = 0; j < n; j++)
		emit_lin(e, &first, b, SS_A, i * n + j, emit_x(e, b, j));
	for (j = 0; j < m; j++)
		emit_lin(e, &first, b, SS_B, i * m + j, emit_in(e, b, 0, j));
	if (first)
		put(e, "0.0");
}

static void
ss_init(Emit *e, const Block *b, int i)
{
	put(e, emit_coef(e, b, SS_X0, i));
}

/* ---- ports and routing ------------------------------------------------------ */

static int
inport_ports(Block *b)
{
	int w;
	if (!intparam(b, "port", 0, &w) || !intparam(b, "width", 1, &w))
		return 0;
	b->nin = b->virt;
	b->nout = 1;
	return 1;
}

static int
inport_widths(Block *b, int force)
{
	int w = 1;
	(void)force;
	intparam(b, "width", 1, &w);
	b->out_width[0] = w;
	return 1;
}

static void
inport_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	put(e, emit_input(e, b, i));
}

static int
outport_ports(Block *b)
{
	int w;
	if (!intparam(b, "port", 0, &w))
		return 0;
	b->nin = 1;
	b->nout = b->virt;
	return 1;
}

static int outport_widths(Block *b, int force) { (void)b, (void)force; return 1; }

static int
outport_realize(Block *b)
{
	b->ft[0] = 1;
	return 1;
}

static void
outport_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	put(e, emit_in(e, b, 0, i));
}

static int
mux_ports(Block *b)
{
	if (!intparam(b, "inputs", 1, &b->nin))
		return 0;
	b->nout = 1;
	return 1;
}

static int
mux_widths(Block *b, int force)
{
	int i, w = 0;
	(void)force;
	for (i = 0; i < b->nin; i++) {
		if (!b->in[i].width)
			return 0;
		w += b->in[i].width;
	}
	b->out_width[0] = w;
	return 1;
}

static int
mux_realize(Block *b)
{
	allft(b);
	return 1;
}

static void
mux_output(Emit *e, const Block *b, int port, int i)
{
	int k = 0;
	(void)port;
	while (i >= b->in[k].width)
		i -= b->in[k++].width;
	put(e, emit_in(e, b, k, i));
}

static int
demux_ports(Block *b)
{
	const Value *v = pval(b, "outputs");
	int i;

	b->nin = 1;
	if (value_len(v) == 1)
		return intparam(b, "outputs", 1, &b->nout);
	if (!value_is_vector(v)) {
		diag_error(b->loc, "parameter 'outputs' of Demux '%s' must be a "
		           "count or a vector of widths", b->path);
		return 0;
	}
	for (i = 0; i < value_len(v); i++)
		if (v->e[i]->val < 1 || v->e[i]->val != floor(v->e[i]->val) ||
		    v->e[i]->val > 1e7) {
			diag_error(b->loc, "Demux '%s': output widths must be "
			           "integers >= 1", b->path);
			return 0;
		}
	b->nout = value_len(v);
	return 1;
}

static int
demux_widths(Block *b, int force)
{
	const Value *v = pval(b, "outputs");
	int i, w = b->in[0].width;

	(void)force;
	if (value_len(v) > 1 || b->nout == 1) {
		for (i = 0; i < b->nout; i++)
			b->out_width[i] = value_len(v) > 1 ? (int)v->e[i]->val : w;
		return value_len(v) > 1 || w ? 1 : 0;
	}
	if (!w)
		return 0;
	for (i = 0; i < b->nout; i++)
		b->out_width[i] = w / b->nout ? w / b->nout : 1;
	return 1;
}

static int
demux_realize(Block *b)
{
	int i, w = 0;
	b->ft[0] = 1;
	if (value_len(pval(b, "outputs")) == 1 && b->in[0].width % b->nout) {
		diag_error(b->in[0].loc, "wrong vector size: Demux '%s' cannot "
		           "split its input of width %d into %d equal outputs",
		           b->path, b->in[0].width, b->nout);
		return 0;
	}
	for (i = 0; i < b->nout; i++)
		w += b->out_width[i];
	if (w != b->in[0].width) {
		diag_error(b->in[0].loc, "wrong vector size: Demux '%s' splits "
		           "width %d into outputs of total width %d", b->path,
		           b->in[0].width, w);
		return 0;
	}
	return 1;
}

static void
demux_output(Emit *e, const Block *b, int port, int i)
{
	int k;
	for (k = 0; k < port; k++)
		i += b->out_width[k];
	put(e, emit_in(e, b, 0, i));
}

static int
subsystem_never(Block *b)
{
	ICE("subsystem '%s' survived flattening", b->path);
	return 0;
}

/* ---- the table ------------------------------------------------------------ */

const BlockOps block_ops[BK_NKINDS] = {
	[BK_CONSTANT] = {ports_src, constant_widths,
	                 constant_realize, constant_output, NULL, NULL, NULL},
	[BK_STEP] = {ports_src, width_one, step_realize,
	             step_output, NULL, NULL, NULL},
	[BK_RAMP] = {ports_src, width_one, ramp_realize,
	             ramp_output, NULL, NULL, NULL},
	[BK_SINE] = {ports_src, width_one, sine_realize,
	             sine_output, NULL, NULL, NULL},
	[BK_CLOCK] = {ports_src, width_one,
	              clock_realize, clock_output, NULL, NULL, NULL},
	[BK_GAIN] = {ports_siso, gain_widths, gain_realize,
	             gain_output, NULL, NULL, NULL},
	[BK_SUM] = {sum_ports, elementwise_widths,
	            elementwise_realize, sum_output, NULL, NULL, NULL},
	[BK_PRODUCT] = {product_ports,
	                elementwise_widths, elementwise_realize, product_output,
	                NULL, NULL, NULL},
	[BK_INTEGRATOR] = {ports_siso,
	                   integrator_widths, integrator_realize,
	                   integrator_output, integrator_deriv, integrator_init,
	                   integrator_project, 1u << INT_UPPER | 1u << INT_LOWER},
	[BK_TRANSFERFCN] = {ports_siso, width_one,
	                    tf_realize, tf_output, tf_deriv, zero_init, NULL,
	                    1u << TF_A},
	[BK_STATESPACE] = {ports_siso, ss_widths,
	                   ss_realize, ss_output, ss_deriv, ss_init, NULL},
	[BK_SATURATION] = {ports_siso,
	                   saturation_widths, saturation_realize,
	                   saturation_output, NULL, NULL, NULL},
	[BK_INPORT] = {inport_ports, inport_widths,
	               clock_realize, inport_output, NULL, NULL, NULL},
	[BK_OUTPORT] = {outport_ports, outport_widths,
	                outport_realize, outport_output, NULL, NULL, NULL},
	[BK_MUX] = {mux_ports, mux_widths, mux_realize,
	            mux_output, NULL, NULL, NULL},
	[BK_DEMUX] = {demux_ports, demux_widths,
	              demux_realize, demux_output, NULL, NULL, NULL},
	[BK_SUBSYSTEM] = {subsystem_never, NULL, NULL,
	                  NULL, NULL, NULL, NULL},
};
