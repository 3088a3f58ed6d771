/*
 * blocks.c - the core block families (sources, math, continuous, ports
 * and routing): for each kind, its ports, its width rule, its realization
 * (states, feedthrough, coefficients) and its code, as C expressions
 * handed to the backend through emit.h.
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

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

/* ---- sources ------------------------------------------------------------ */

static int
constant_widths(Block *b, int force)
{
	(void)force;
	b->out_width[0] = value_len(bk_pval(b, "value"));
	return 1;
}

static int
constant_realize(Block *b)
{
	if (value_len(bk_pval(b, "value")) == 0) {
		diag_error(b->loc, "Constant '%s' has an empty value", b->path);
		return 0;
	}
	bk_valcoef(b, "value");
	return 1;
}

static void
constant_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	bk_put(e, emit_coef(e, b, 0, i));
}

int
bk_scalars_realize(Block *b, const char *const *names)
{
	int i, ok = 1;
	for (i = 0; names[i]; i++)
		ok &= bk_needscalar(b, names[i]) && bk_finite(b, names[i]);
	if (!ok)
		return 0;
	for (i = 0; names[i]; i++)
		bk_valcoef(b, names[i]);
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
	return bk_scalars_realize(b, n);
}

static void
step_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	buf_printf(e->b, "%s < %s ? %s : %s", emit_tmajor(e), emit_coef(e, b, 0, 0),
	           emit_coef(e, b, 1, 0), emit_coef(e, b, 2, 0));
}

static int
ramp_realize(Block *b)
{
	static const char *const n[] = {"slope", "start", "initial", NULL};
	return bk_scalars_realize(b, n);
}

static void
ramp_output(Emit *e, const Block *b, int port, int i)
{
	const char *start = emit_coef(e, b, 1, 0), *t = emit_time(e);
	(void)port, (void)i;
	buf_printf(e->b, "%s + (%s >= %s ? %s * (%s - %s) : 0.0)",
	           emit_coef(e, b, 2, 0), t, start, emit_coef(e, b, 0, 0), t,
	           start);
}

static int
sine_realize(Block *b)
{
	static const char *const n[] = {"amplitude", "frequency", "phase",
	                                "bias", NULL};
	return bk_scalars_realize(b, n);
}

static void
sine_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	buf_printf(e->b, "%s + %s * sin(%s * %s + %s)", emit_coef(e, b, 3, 0),
	           emit_coef(e, b, 0, 0), emit_coef(e, b, 1, 0), emit_time(e),
	           emit_coef(e, b, 2, 0));
}

int bk_clock_realize(Block *b) { (void)b; return 1; }

static void
clock_output(Emit *e, const Block *b, int port, int i)
{
	(void)b, (void)port, (void)i;
	bk_put(e, emit_time(e));
}

/* ---- math ------------------------------------------------------------- */

/* A Gain whose k is a matrix (neither dimension 1) multiplies: y = K u. */
static int
gain_matrix(const Block *b)
{
	const Value *k = bk_pval(b, "k");
	return k->rows > 1 && k->cols > 1;
}

static int
gain_widths(Block *b, int force)
{
	const Value *k = bk_pval(b, "k");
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
	const Value *k = bk_pval(b, "k");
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
	if (!gain_matrix(b) && value_len(k) > 1 && w != 1 &&
	    w != value_len(k)) {
		diag_error(b->in[0].loc, "wrong vector size: Gain '%s' has %d "
		           "gains but its input has width %d", b->path,
		           value_len(k), w);
		return 0;
	}
	bk_valcoef(b, "k");
	return 1;
}

static void
gain_output(Emit *e, const Block *b, int port, int i)
{
	const Value *k = bk_pval(b, "k");
	int j, first = 1;

	(void)port;
	if (!gain_matrix(b)) {
		if (coef_is(b, 0, i, 1))
			bk_put(e, emit_in(e, b, 0, i));
		else
			buf_printf(e->b, "%s * %s", emit_coef(e, b, 0, i),
			           emit_in(e, b, 0, i));
		return;
	}
	for (j = 0; j < k->cols; j++)
		if (!coef_is(b, 0, i * k->cols + j, 0.0))
			emit_lin(e, &first, b, 0, i * k->cols + j, emit_in(e, b, 0, j));
	if (first)
		bk_put(e, "0.0");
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
			diag_error(b->loc, "parameter '%s' of %s '%s' may hold "
			           "only '%c' and '%c', not '%c'", param,
			           bk_typename(b), b->path, ops[0], ops[1], *s);
			return 0;
		}
		n++;
	}
	if (n == 0) {
		diag_error(b->loc, "parameter '%s' of %s '%s' is empty", param,
		           bk_typename(b), b->path);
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

int
bk_elementwise_widths(Block *b, int force)
{
	int w = bk_maxin(b, force);
	if (!w)
		return 0;
	b->out_width[0] = w;
	return 1;
}

int
bk_elementwise_realize(Block *b)
{
	bk_allft(b);
	return bk_inputs_fit(b, b->out_width[0]);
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
	int w = value_len(bk_pval(b, "upper"));
	if (value_len(bk_pval(b, "lower")) > w)
		w = value_len(bk_pval(b, "lower"));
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
	const Value *vu = bk_pval(b, "upper"), *vl = bk_pval(b, "lower");

	b->ft[0] = 1;
	if (!bk_needwidth(b, "upper", w) || !bk_needwidth(b, "lower", w) ||
	    !bk_inputs_fit(b, w))
		return 0;
	for (i = 0; i < w; i++) {
		const Term *tu = vu->e[value_len(vu) == 1 ? 0 : i];
		const Term *tl = vl->e[value_len(vl) == 1 ? 0 : i];
		if (!(tl->val <= tu->val)) {
			diag_error(b->loc, "Saturation '%s' has lower limit "
			           "above its upper limit", b->path);
			return 0;
		}
		bk_runtime_check(b, tl, tu, 0, xprintf("Saturation '%s' has lower "
		                 "limit above its upper limit", b->path));
	}
	up = bk_valcoef(b, "upper");
	lo = bk_valcoef(b, "lower");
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

/* Two surfaces per element: u - upper and u - lower. */
static int
saturation_zcs(const Block *b)
{
	return 2 * b->out_width[0];
}

static void
saturation_zc(Emit *e, const Block *b, int j)
{
	buf_printf(e->b, "%s - %s", emit_in(e, b, 0, j / 2),
	           emit_coef(e, b, j % 2, j / 2));
}

/* ---- continuous --------------------------------------------------------- */

enum { INT_IC, INT_UPPER, INT_LOWER };

/* An Integrator's optional ports after u: a reset (reset= an edge kind)
 * and an external initial condition (icsource="external"), the
 * instructor station's reposition.  Both act at major steps: at a reset
 * (and, with an external ic, at the first major step) the output is the
 * ic input (or parameter) and the update sets the state to it.  Memory:
 * the reset input of the last major step per element, then, with an
 * external ic, 1 once the first step set the state. */
static const char *const icsources[] = {"internal", "external", NULL};

static int
int_resetport(const Block *b)
{
	return bk_word(b, "reset", bk_resets) != RS_NONE ? 1 : -1;
}

/* IntegratorOutput reads the state port after the Integrator's inputs. */
static int
int_icport(const Block *b)
{
	return bk_word(b, "icsource", icsources) == 1
	       ? b->nin - 1 - (b->kind == BK_INTEGRATOROUTPUT) : -1;
}

static const char *const stateports[] = {"no", "yes", NULL};

int
bk_int_stateport(const Block *b)
{
	return bk_theword(b, "stateport", stateports) == 1;
}

static int
integrator_ports(Block *b)
{
	int r = bk_word(b, "reset", bk_resets);
	int ic = bk_word(b, "icsource", icsources);
	int sp = bk_word(b, "stateport", stateports);
	if (r < 0 || ic < 0 || sp < 0)
		return 0;
	b->nin = 1 + (r != RS_NONE) + ic;
	b->nout = 1 + sp;
	return 1;
}

int
bk_ic_widths(Block *b, int force)
{
	int n = value_len(bk_pval(b, "ic"));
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

int
bk_ic_fits(const Block *b)
{
	int w = b->out_width[0];
	if (b->in[0].width != w) {
		diag_error(b->in[0].loc, "wrong vector size: the input of %s '%s' "
		           "has width %d but its initial condition 'ic' has %d "
		           "elements", bk_typename(b), b->path, b->in[0].width, w);
		return 0;
	}
	return bk_needwidth(b, "ic", w) && bk_finite(b, "ic");
}

static int
limited(const Block *b, int c)
{
	int i;
	for (i = 0; i < b->coef[c].n; i++)
		if (!term_is_const(b->coef[c].t[i]) ||
		    !isinf(b->coef[c].t[i]->val))
			return 1;
	return 0;
}

static int
integrator_realize(Block *b)
{
	int w = b->out_width[0];

	if (!bk_ic_fits(b) || !bk_needwidth(b, "upper", w) ||
	    !bk_needwidth(b, "lower", w))
		return 0;
	{
		const Value *vu = bk_pval(b, "upper"),
		            *vl = bk_pval(b, "lower");
		int i;
		for (i = 0; i < w; i++) {
			const Term *tu = vu->e[value_len(vu) == 1 ? 0 : i];
			const Term *tl = vl->e[value_len(vl) == 1 ? 0 : i];
			if (!(tl->val <= tu->val)) {
				diag_error(b->loc, "Integrator '%s' has lower "
				           "limit above its upper limit",
				           b->path);
				return 0;
			}
			bk_runtime_check(b, tl, tu, 0, xprintf("Integrator '%s' has "
			                 "lower limit above its upper limit", b->path));
		}
	}
	{
		int ports[2], k;
		ports[0] = int_resetport(b);
		ports[1] = int_icport(b);
		for (k = 0; k < 2; k++) {
			int j = ports[k];
			if (j < 0)
				continue;
			if (b->in[j].width != 1 && b->in[j].width != w) {
				diag_error(b->in[j].loc, "wrong vector size: the %s input "
				           "of Integrator '%s' has width %d, expected 1 or "
				           "%d", k ? "initial-condition" : "reset", b->path,
				           b->in[j].width, w);
				return 0;
			}
			/* at a reset the output is the ic at once; with a state
			 * port, IntegratorOutput gives that output */
			b->ft[j] = !bk_int_stateport(b);
		}
		b->nd = (ports[0] >= 0 ? b->in[1].width : 0) + (ports[1] >= 0);
	}
	b->nx = w;
	bk_valcoef(b, "ic");
	bk_valcoef(b, "upper");
	bk_valcoef(b, "lower");
	return 1;
}

/* The condition, as C, under which element i of b takes its initial
 * condition at this major step; NULL if it never does. */
static const char *
int_resetting(Emit *e, const Block *b, int i)
{
	int r = int_resetport(b), ic = int_icport(b);
	const char *c = NULL;

	if (r >= 0) {
		int j = b->in[r].width == 1 ? 0 : i;
		c = bk_edge(bk_word(b, "reset", bk_resets), emit_in(e, b, r, j),
		            emit_mem(e, b, j));
	}
	if (ic >= 0) {
		const char *first = xprintf("%s == 0.0", emit_mem(e, b, b->nd - 1));
		c = c ? xprintf("%s || %s", first, c) : first;
	}
	return c;
}

static const char *
int_icvalue(Emit *e, const Block *b, int i)
{
	int ic = int_icport(b);
	if (ic < 0)
		return emit_coef(e, b, INT_IC, i);
	return emit_in(e, b, ic, b->in[ic].width == 1 ? 0 : i);
}

/* The output, or with a state port the state before a reset (the
 * Integrator's only output once elaborate.c gave the other to an
 * IntegratorOutput); IntegratorOutput's output from that state port,
 * its last input. */
static void
integrator_output(Emit *e, const Block *b, int port, int i)
{
	const char *x, *r;

	(void)port;
	if (b->kind == BK_INTEGRATOR && bk_int_stateport(b)) {
		bk_put(e, emit_x(e, b, i));
		return;
	}
	x = b->kind == BK_INTEGRATOR ? emit_x(e, b, i)
	                             : emit_in(e, b, b->nin - 1, i);
	/* at a major step the reset the update is about to make shows */
	if (e->major && (r = int_resetting(e, b, i)) != NULL)
		x = xprintf("(%s ? %s : %s)", r, int_icvalue(e, b, i), x);
	if (limited(b, INT_UPPER) || limited(b, INT_LOWER))
		buf_printf(e->b, "fmin(fmax(%s, %s), %s)", x,
		           emit_coef(e, b, INT_LOWER, i),
		           emit_coef(e, b, INT_UPPER, i));
	else
		bk_put(e, x);
}

static void
integrator_update(Emit *e, const Block *b)
{
	int r = int_resetport(b), i;

	for (i = 0; i < b->nx; i++)
		buf_printf(e->b, "\tif (%s)\n\t\t%s = %s;\n", int_resetting(e, b, i),
		           emit_x(e, b, i), int_icvalue(e, b, i));
	for (i = 0; r >= 0 && i < b->in[r].width; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, i),
		           emit_in(e, b, r, i));
	if (int_icport(b) >= 0)
		buf_printf(e->b, "\t%s = 1.0;\n", emit_mem(e, b, b->nd - 1));
}

/* A limited Integrator stops at a limit when, at the start of the step,
 * it sits there and its input pushes outward, as Simulink's does: the
 * mode is decided at step times, so a state that reaches its limit on
 * the grid gets there exactly, and project() clamps what overshoots
 * within a step. */
static void
integrator_deriv(Emit *e, const Block *b, int i)
{
	const char *x, *u = emit_in(e, b, 0, i);
	int up = limited(b, INT_UPPER), lo = limited(b, INT_LOWER);

	if (!up && !lo) {
		bk_put(e, u);
		return;
	}
	x = emit_xmajor(e, b, i);   /* asked for where it is read */
	bk_put(e, "(");
	if (up)
		buf_printf(e->b, "(%s >= %s && %s > 0.0)", x,
		           emit_coef(e, b, INT_UPPER, i), u);
	if (up && lo)
		bk_put(e, " || ");
	if (lo)
		buf_printf(e->b, "(%s <= %s && %s < 0.0)", x,
		           emit_coef(e, b, INT_LOWER, i), u);
	buf_printf(e->b, ") ? 0.0 : %s", u);
}

/* Surfaces: per element x - upper and x - lower where limited, then
 * each element of the reset input (its edges are about 0). */
static int
integrator_zcs(const Block *b)
{
	int r = int_resetport(b);
	return b->nx * (limited(b, INT_UPPER) + limited(b, INT_LOWER)) +
	       (r >= 0 ? b->in[r].width : 0);
}

static void
integrator_zc(Emit *e, const Block *b, int j)
{
	int nl = limited(b, INT_UPPER) + limited(b, INT_LOWER);

	if (j < b->nx * nl) {
		int c = nl == 1 ? (limited(b, INT_UPPER) ? INT_UPPER : INT_LOWER)
		                : j % 2 ? INT_LOWER : INT_UPPER;
		buf_printf(e->b, "%s - %s", emit_x(e, b, j / nl),
		           emit_coef(e, b, c, j / nl));
		return;
	}
	bk_put(e, emit_in(e, b, int_resetport(b), j - b->nx * nl));
}

static void
integrator_init(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, INT_IC, i));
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

int
bk_tf_realize(Block *b)
{
	const Value *vn = bk_pval(b, "num"), *vd = bk_pval(b, "den");
	Term **num, **den;
	int nn, nd;

	b->ft[0] = 0;
	if (b->in[0].width != 1) {
		diag_error(b->in[0].loc, "wrong vector size: %s '%s' is "
		           "single-input, its input has width %d",
		           bk_typename(b), b->path, b->in[0].width);
		return 0;
	}
	if (!value_is_vector(vn) || !value_is_vector(vd)) {
		diag_error(b->loc, "num and den of %s '%s' must be "
		           "vectors", bk_typename(b), b->path);
		return 0;
	}
	if (!bk_finite(b, "num") || !bk_finite(b, "den"))
		return 0;
	num = strip(vn, &nn);
	den = strip(vd, &nd);
	return bk_tf_terms(b, num, nn, den, nd);
}

int
bk_tf_terms(Block *b, Term **num, int nn, Term **den, int nd)
{
	Term **a, **c, **d, **bn;
	int n, j;

	if (nd == 0 || den[0]->val == 0) {
		diag_error(b->loc, "the denominator of %s '%s' is zero",
		           bk_typename(b), b->path);
		return 0;
	}
	if (nn > nd) {
		diag_error(b->loc, "%s '%s' is improper: the numerator "
		           "has degree %d, the denominator %d", bk_typename(b),
		           b->path, nn - 1, nd - 1);
		if (block_ops[b->kind]->discrete)
			diag_note(b->loc, "it would need inputs from the future; "
			          "add poles (powers of z in den) so that deg num <= "
			          "deg den");
		else
			diag_note(b->loc, "an improper transfer function "
			          "differentiates its input; add poles (for example a "
			          "fast first-order lag) so that deg num <= deg den");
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
			                 term_binary(TM_MUL, a[n - j - 1],
			                             d[0]));
		c[j] = bj;
	}
	bk_addcoef(b, "a", a, n);
	bk_addcoef(b, "c", c, n);
	bk_addcoef(b, "d", d, 1);
	return 1;
}

void
bk_tf_output(Emit *e, const Block *b, int n, StateText x)
{
	int j, first = 1;
	for (j = 0; j < n; j++)
		if (!coef_is(b, TF_C, j, 0.0))
			emit_lin(e, &first, b, TF_C, j, x(e, b, j));
	if (b->ft[0] && !coef_is(b, TF_D, 0, 0.0))
		emit_lin(e, &first, b, TF_D, 0, emit_in(e, b, 0, 0));
	if (first)
		bk_put(e, "0.0");
}

void
bk_tf_last(Emit *e, const Block *b, int n, StateText x)
{
	int j;

	bk_put(e, emit_in(e, b, 0, 0));
	for (j = 0; j < n; j++) {
		/* - a_{n-j} x_{j+1}; a is stored a_1..a_n */
		const Term *t = b->coef[TF_A].t[n - j - 1];
		if (term_is_const(t) && t->val == 0)
			continue;
		if (term_is_const(t) && t->val < 0 && !e->lane) {
			Buf s = {0};
			buf_double(&s, -t->val);
			buf_printf(e->b, " + %s * %s", s.s, x(e, b, j));
			free(s.s);
		} else if (term_is_const(t) && t->val == 1)
			buf_printf(e->b, " - %s", x(e, b, j));
		else
			buf_printf(e->b, " - %s * %s",
			           emit_coef(e, b, TF_A, n - j - 1), x(e, b, j));
	}
}

static void
tf_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	bk_tf_output(e, b, b->nx, emit_x);
}

static void
tf_deriv(Emit *e, const Block *b, int i)
{
	if (i < b->nx - 1)
		bk_put(e, emit_x(e, b, i + 1));
	else
		bk_tf_last(e, b, b->nx, emit_x);
}

void
bk_zero_init(Emit *e, const Block *b, int i)
{
	(void)b, (void)i;
	bk_put(e, "0.0");
}


int
bk_ss_widths(Block *b, int force)
{
	(void)force;
	b->out_width[0] = bk_pval(b, "C")->rows;
	return 1;
}

int
bk_ss_realize(Block *b)
{
	const Value *A = bk_pval(b, "A"), *B = bk_pval(b, "B"),
	            *C = bk_pval(b, "C"), *D = bk_pval(b, "D");
	int n = A->rows, m = B->cols, p = C->rows, i;

	if (A->rows != A->cols || B->rows != n || C->cols != n ||
	    D->rows != p || D->cols != m || n == 0) {
		diag_error(b->loc, "wrong matrix sizes in %s '%s': A is "
		           "%dx%d, B %dx%d, C %dx%d, D %dx%d", bk_typename(b),
		           b->path, A->rows, A->cols, B->rows, B->cols, C->rows,
		           C->cols, D->rows, D->cols);
		diag_note(b->loc, "with n states, m inputs and p outputs, A is "
		          "n x n, B n x m, C p x n, D p x m");
		return 0;
	}
	if (b->in[0].width != m) {
		diag_error(b->in[0].loc, "wrong vector size: %s '%s' has "
		           "%d input%s (columns of B) but its input has "
		           "width %d", bk_typename(b), b->path, m,
		           m == 1 ? "" : "s", b->in[0].width);
		return 0;
	}
	if (!bk_needwidth(b, "x0", n) || !bk_finite(b, "A") ||
	    !bk_finite(b, "B") || !bk_finite(b, "C") || !bk_finite(b, "D") ||
	    !bk_finite(b, "x0"))
		return 0;
	b->nx = n;
	/* Feedthrough is structure, fixed by the diagram's values of D. */
	for (i = 0; i < p * m; i++)
		if (D->e[i]->val != 0)
			b->ft[0] = 1;
	bk_valcoef(b, "A");
	bk_valcoef(b, "B");
	bk_valcoef(b, "C");
	bk_valcoef(b, "D");
	bk_valcoef(b, "x0");
	return 1;
}

void
bk_ss_output(Emit *e, const Block *b, int i, int n, StateText x)
{
	int m = b->in[0].width, j, first = 1;
	for (j = 0; j < n; j++)
		if (!coef_is(b, SS_C, i * n + j, 0.0))
			emit_lin(e, &first, b, SS_C, i * n + j, x(e, b, j));
	for (j = 0; j < m && b->ft[0]; j++)
		if (!coef_is(b, SS_D, i * m + j, 0.0))
			emit_lin(e, &first, b, SS_D, i * m + j, emit_in(e, b, 0, j));
	if (first)
		bk_put(e, "0.0");
}

void
bk_ss_row(Emit *e, const Block *b, int i, int n, StateText x)
{
	int m = b->in[0].width, j, first = 1;
	for (j = 0; j < n; j++)
		if (!coef_is(b, SS_A, i * n + j, 0.0))
			emit_lin(e, &first, b, SS_A, i * n + j, x(e, b, j));
	for (j = 0; j < m; j++)
		if (!coef_is(b, SS_B, i * m + j, 0.0))
			emit_lin(e, &first, b, SS_B, i * m + j, emit_in(e, b, 0, j));
	if (first)
		bk_put(e, "0.0");
}

static void
ss_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	bk_ss_output(e, b, i, b->nx, emit_x);
}

static void
ss_deriv(Emit *e, const Block *b, int i)
{
	bk_ss_row(e, b, i, b->nx, emit_x);
}

static void
ss_init(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, SS_X0, i));
}

/* ---- ports and routing -------------------------------------------------- */

static int
inport_ports(Block *b)
{
	int w;
	if (!bk_intparam(b, "port", 0, &w) || !bk_intparam(b, "width", 1, &w))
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
	bk_intparam(b, "width", 1, &w);
	b->out_width[0] = w;
	return 1;
}

static void
inport_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	bk_put(e, emit_input(e, b, i));
}

static int
outport_ports(Block *b)
{
	int w;
	if (!bk_intparam(b, "port", 0, &w))
		return 0;
	b->nin = 1;
	b->nout = b->virt;
	return 1;
}

static int
outport_widths(Block *b, int force)
{
	(void)b, (void)force;
	return 1;
}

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
	bk_put(e, emit_in(e, b, 0, i));
}

static int
mux_ports(Block *b)
{
	if (!bk_intparam(b, "inputs", 1, &b->nin))
		return 0;
	b->nout = 1;
	return 1;
}

int
bk_concat_widths(Block *b, int force)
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
	bk_allft(b);
	return 1;
}

void
bk_concat_output(Emit *e, const Block *b, int port, int i)
{
	int k = 0;
	(void)port;
	while (i >= b->in[k].width)
		i -= b->in[k++].width;
	bk_put(e, emit_in(e, b, k, i));
}

static int
demux_ports(Block *b)
{
	const Value *v = bk_pval(b, "outputs");
	int i;

	b->nin = 1;
	if (value_len(v) == 1)
		return bk_intparam(b, "outputs", 1, &b->nout);
	if (!value_is_vector(v)) {
		diag_error(b->loc, "parameter 'outputs' of Demux '%s' must be "
		           "a count or a vector of widths", b->path);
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
	const Value *v = bk_pval(b, "outputs");
	int i, w = b->in[0].width;

	(void)force;
	if (value_len(v) > 1 || b->nout == 1) {
		for (i = 0; i < b->nout; i++)
			b->out_width[i] = value_len(v) > 1 ? (int)v->e[i]->val
			                                   : w;
		return value_len(v) > 1 || w ? 1 : 0;
	}
	if (!w)
		return 0;
	for (i = 0; i < b->nout; i++)
		b->out_width[i] = (w / b->nout) ? w / b->nout : 1;
	return 1;
}

static int
demux_realize(Block *b)
{
	int i, w = 0;
	b->ft[0] = 1;
	if (value_len(bk_pval(b, "outputs")) == 1 && b->in[0].width % b->nout) {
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
	bk_put(e, emit_in(e, b, 0, i));
}

/* EnablePort (and ActionPort) and TriggerPort: the control input of the subsystem that
 * holds them (its input port after the Inports).  They compute no
 * signal: the emitters turn each into a flag, <block>_on, that the
 * blocks of the subsystem test (emit_gatename).  Memory: for an
 * EnablePort whether it ran at the last major step (the stages go on
 * with that), for a TriggerPort its input then (for the edge). */
static const char *const holdreset[] = {"held", "reset", NULL};
/* "function-call" is RS_LEVEL: the subsystem runs at each major step
 * where its control input (a FunctionCallGenerator's) is nonzero. */
static const char *const edges[] = {"rising", "falling", "either",
	"function-call", NULL};

static int
control_ports(Block *b)
{
	if (BK_ENABLING(b->kind) ? bk_word(b, "states", holdreset) < 0 ||
	                               bk_word(b, "outputs", holdreset) < 0
	                             : bk_word(b, "edge", edges) < 0)
		return 0;
	b->nin = 1;
	b->nout = 0;
	return 1;
}

static int
control_realize(Block *b)
{
	if (b->in[0].width != 1) {
		diag_error(b->in[0].loc, "wrong vector size: the control input of "
		           "%s '%s' has width %d, expected 1", bk_typename(b),
		           b->path, b->in[0].width);
		return 0;
	}
	b->ft[0] = 1;
	b->nd = 1;
	return 1;
}

static void
control_update(Emit *e, const Block *b)
{
	if (BK_ENABLING(b->kind))
		buf_printf(e->b, "\t%s = %s ? 1.0 : 0.0;\n", emit_mem(e, b, 0),
		           emit_gatename(e, b));
	else
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, 0),
		           emit_in(e, b, 0, 0));
}

/* The TriggerPort's edge as RS_RISING .. RS_EITHER, or RS_LEVEL for a
 * function call. */
int
bk_trigger_edge(const Block *b)
{
	return RS_RISING + bk_word(b, "edge", edges);
}

/* 1 if EnablePort b resets what it says ("states" or "outputs"). */
int
bk_enable_resets(const Block *b, const char *what)
{
	return bk_word(b, what, holdreset) == 1;
}

static int
subsystem_never(Block *b)
{
	ICE("subsystem '%s' survived flattening", b->path);
	return 0;
}

/* ---- the table ---------------------------------------------------------- */

const BlockOps bk_ops_CONSTANT = {
	.ports = bk_ports_src,
	.widths = constant_widths,
	.realize = constant_realize,
	.emit_output = constant_output,
};

const BlockOps bk_ops_STEP = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = step_realize,
	.emit_output = step_output,
};

const BlockOps bk_ops_RAMP = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = ramp_realize,
	.emit_output = ramp_output,
};

const BlockOps bk_ops_SINE = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = sine_realize,
	.emit_output = sine_output,
};

const BlockOps bk_ops_CLOCK = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = bk_clock_realize,
	.emit_output = clock_output,
};

const BlockOps bk_ops_GAIN = {
	.ports = bk_ports_siso,
	.widths = gain_widths,
	.realize = gain_realize,
	.emit_output = gain_output,
};

const BlockOps bk_ops_SUM = {
	.ports = sum_ports,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = sum_output,
};

const BlockOps bk_ops_PRODUCT = {
	.ports = product_ports,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = product_output,
};

const BlockOps bk_ops_INTEGRATOR = {
	.ports = integrator_ports,
	.widths = bk_ic_widths,
	.realize = integrator_realize,
	.emit_output = integrator_output,
	.emit_deriv = integrator_deriv,
	.emit_init = integrator_init,
	.emit_project = integrator_project,
	.dcoefs = 1u << INT_UPPER | 1u << INT_LOWER,
	.emit_minit = bk_zero_init,
	.emit_update = integrator_update,
	.live = 1,
	.zcs = integrator_zcs,
	.emit_zc = integrator_zc,
	.zc_update = 1,
};

/* IntegratorOutput: made by elaborate.c, never placed.  Its inputs are
 * its Integrator's, then the state port; its memory is the Integrator's
 * (the last reset input, the first step's flag), kept alike by the same
 * update, so that both see the same resets. */
static int
intout_ports(Block *b)
{
	diag_error(b->loc, "IntegratorOutput '%s' cannot be placed in a "
	           "diagram: blockc makes it for an Integrator with "
	           "stateport=\"yes\"", b->path);
	return 0;
}

static int
intout_widths(Block *b, int force)
{
	int w = b->in[b->nin - 1].width;
	if (!w && !force)
		return 0;
	b->out_width[0] = w ? w : 1;
	return 1;
}

static int
intout_realize(Block *b)
{
	int r = int_resetport(b);

	bk_allft(b);
	b->ft[0] = 0;
	b->nd = (r >= 0 ? b->in[r].width : 0) + (int_icport(b) >= 0);
	bk_valcoef(b, "ic");
	bk_valcoef(b, "upper");
	bk_valcoef(b, "lower");
	return 1;
}

const BlockOps bk_ops_INTEGRATOROUTPUT = {
	.ports = intout_ports,
	.widths = intout_widths,
	.realize = intout_realize,
	.emit_output = integrator_output,
	.emit_minit = bk_zero_init,
	.emit_update = integrator_update,
	.live = 1,
	.zc_update = 1,
};

const BlockOps bk_ops_TRANSFERFCN = {
	.ports = bk_ports_siso,
	.widths = bk_width_one,
	.realize = bk_tf_realize,
	.emit_output = tf_output,
	.emit_deriv = tf_deriv,
	.emit_init = bk_zero_init,
	.dcoefs = 1u << TF_A,
};

const BlockOps bk_ops_STATESPACE = {
	.ports = bk_ports_siso,
	.widths = bk_ss_widths,
	.realize = bk_ss_realize,
	.emit_output = ss_output,
	.emit_deriv = ss_deriv,
	.emit_init = ss_init,
};

const BlockOps bk_ops_SATURATION = {
	.ports = bk_ports_siso,
	.widths = saturation_widths,
	.realize = saturation_realize,
	.emit_output = saturation_output,
	.zcs = saturation_zcs,
	.emit_zc = saturation_zc,
};

const BlockOps bk_ops_INPORT = {
	.ports = inport_ports,
	.widths = inport_widths,
	.realize = bk_clock_realize,
	.emit_output = inport_output,
};

const BlockOps bk_ops_OUTPORT = {
	.ports = outport_ports,
	.widths = outport_widths,
	.realize = outport_realize,
	.emit_output = outport_output,
};

const BlockOps bk_ops_MUX = {
	.ports = mux_ports,
	.widths = bk_concat_widths,
	.realize = mux_realize,
	.emit_output = bk_concat_output,
};

const BlockOps bk_ops_DEMUX = {
	.ports = demux_ports,
	.widths = demux_widths,
	.realize = demux_realize,
	.emit_output = demux_output,
};

const BlockOps bk_ops_SUBSYSTEM = {
	.ports = subsystem_never,
};

const BlockOps bk_ops_ENABLEPORT = {
	.ports = control_ports,
	.widths = outport_widths,
	.realize = control_realize,
	.emit_minit = bk_zero_init,
	.emit_update = control_update,
	.live = 1,
};

const BlockOps bk_ops_TRIGGERPORT = {
	.ports = control_ports,
	.widths = outport_widths,
	.realize = control_realize,
	.emit_minit = bk_zero_init,
	.emit_update = control_update,
	.live = 1,
};

/* An ActionPort is an EnablePort whose input elaborate.c has checked to
 * be an If or SwitchCase output (docs/blocks.md, blocks_action.c). */
const BlockOps bk_ops_ACTIONPORT = {
	.ports = control_ports,
	.widths = outport_widths,
	.realize = control_realize,
	.emit_minit = bk_zero_init,
	.emit_update = control_update,
	.live = 1,
};
