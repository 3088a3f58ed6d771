/*
 * blocklib.c - the block library's registry and the helpers every block
 * family shares.
 *
 * blocks.def lists the kinds; each kind's BlockOps, bk_ops_<ID>, lives in
 * the file of its family:
 *
 *   blocks.c           sources, math, continuous, ports and routing
 *   blocks_discrete.c  discrete-time blocks (memory updated at sample hits)
 *   blocks_discrete2.c delays, differences and FIR filters (shift registers),
 *                      DiscretePID, LeadLag
 *   blocks_nonlinear.c nonlinear and logic blocks
 *   blocks_math.c      more math (Bias, Polynomial, Rounding, ...) and
 *                      comparisons (CompareToConstant, IntervalTest, ...)
 *   blocks_sources.c   more sources (Counter, Chirp, RandomNumber, ...)
 *   blocks_logic.c     edge and crossing detectors, Backlash, friction
 *   blocks_continuous.c ZeroPole, Derivative, PID, SecondOrderIntegrator
 *   blocks_delay.c     TransportDelay, VariableTransportDelay
 *   blocks_vector.c    CrossProduct and quaternion operations
 *   blocks_lookup.c    lookup tables and splines
 *   blocks_action.c    conditional execution: If, SwitchCase, Merge
 *
 * and this file gathers them into block_ops[]->  A kind listed in
 * blocks.def without its bk_ops_<ID> does not link.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

#define BLOCK(id, name, params, formula) extern const BlockOps bk_ops_##id;
#include "blocks.def"
#undef BLOCK

const BlockOps *const block_ops[BK_NKINDS] = {
#define BLOCK(id, name, params, formula) &bk_ops_##id,
#include "blocks.def"
#undef BLOCK
};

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

const Value *
bk_pval(const Block *b, const char *name)
{
	int i = block_param_index(b->kind, name);
	if (i < 0 || b->raw == NULL)
		ICE("no parameter '%s'", name);
	return &b->pv[i];
}

const char *
bk_typename(const Block *b)
{
	return types[b->kind];
}

/* Reads a constant integer parameter >= lo.  Returns 0 after reporting. */
int
bk_intparam(const Block *b, const char *name, int lo, int *out)
{
	const Value *v = bk_pval(b, name);
	double d;

	/* A tunable parameter gives its diagram value: structure is fixed
	 * when the code is generated. */
	if (value_len(v) != 1) {
		diag_error(b->loc, "parameter '%s' of %s '%s' must be an "
		           "integer, not %dx%d", name, bk_typename(b), b->path,
		           v->rows, v->cols);
		return 0;
	}
	d = v->e[0]->val;
	if (d != floor(d) || d < lo || d > 1e7) {
		Buf s = {0};
		buf_num(&s, d);
		diag_error(b->loc, "parameter '%s' of %s '%s' must be an "
		           "integer >= %d, not %s", name, bk_typename(b),
		           b->path, lo, s.s);
		free(s.s);
		return 0;
	}
	*out = (int)d;
	return 1;
}

int
bk_needscalar(const Block *b, const char *name)
{
	const Value *v = bk_pval(b, name);
	if (value_len(v) == 1)
		return 1;
	diag_error(b->loc, "parameter '%s' of %s '%s' must be a scalar, not "
	           "%dx%d", name, bk_typename(b), b->path, v->rows, v->cols);
	return 0;
}

/* Parameter given as a scalar or a vector of width w. */
int
bk_needwidth(const Block *b, const char *name, int w)
{
	const Value *v = bk_pval(b, name);
	if (value_len(v) == 1 || (value_is_vector(v) && value_len(v) == w))
		return 1;
	diag_error(b->loc, "wrong vector size: parameter '%s' of %s '%s' has "
	           "%d elements but the signal has width %d", name,
	           bk_typename(b), b->path, value_len(v), w);
	return 0;
}

int
bk_finite(const Block *b, const char *name)
{
	const Value *v = bk_pval(b, name);
	int i;
	for (i = 0; i < value_len(v); i++)
		if (isnan(v->e[i]->val) || isinf(v->e[i]->val)) {
			diag_error(b->loc, "parameter '%s' of %s '%s' must be "
			           "finite", name, bk_typename(b), b->path);
			return 0;
		}
	return 1;
}

int
bk_addcoef(Block *b, const char *name, Term **t, int n)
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

void
bk_runtime_check(Block *b, const Term *lo, const Term *hi, int strict,
                 const char *msg)
{
	struct BlockCheck *c;
	int i;

	if (term_is_const(lo) && term_is_const(hi))
		return;
	/* against an infinite bound (an Integrator without a lower limit)
	 * only NaN fails, and a run refuses non-finite parameters anyway */
	if ((term_is_const(lo) && lo->val == -INFINITY) ||
	    (term_is_const(hi) && hi->val == INFINITY))
		return;
	for (i = 0; i < b->ncheck; i++)   /* a scalar limit of every element */
		if (b->check[i].lo == lo && b->check[i].hi == hi &&
		    b->check[i].strict == strict)
			return;
	b->check = xrealloc_arr(b->check, (size_t)b->ncheck,
	                        (size_t)b->ncheck + 1, sizeof *b->check);
	c = &b->check[b->ncheck++];
	c->lo = lo;
	c->hi = hi;
	c->strict = strict;
	c->msg = msg;
}

int
bk_valcoef(Block *b, const char *name)
{
	const Value *v = bk_pval(b, name);
	return bk_addcoef(b, name, v->e, value_len(v));
}

const char *
bk_localdef(const Emit *e, const Block *b, const char *tag)
{
	return xprintf("%s_%s%s", b->cname, tag, e->sfx ? e->sfx : "");
}

const char *
bk_local(const Emit *e, const Block *b, const char *tag)
{
	const char *name = bk_localdef(e, b, tag);
	emit_read(e, name, -1);
	return name;
}

void
bk_decl(Emit *e, const Block *b, const char *type, const char *tag,
        const char *fmt, ...)
{
	const char *name = bk_localdef(e, b, tag);
	va_list ap;

	/* the arguments were read before: emit_decl counts those made since
	 * the last text as the declaration's */
	emit_decl(e);
	buf_printf(e->b, "\tconst %s %s = ", type, name);
	va_start(ap, fmt);
	buf_vprintf(e->b, fmt, ap);
	va_end(ap);
	buf_puts(e->b, ";\n");
	emit_decl_end(e, name);
}

int
bk_in_zero(const Model *m, const Block *b, int port)
{
	const Block *d = &m->blocks[b->in[port].block];
	const Value *v;
	int i;

	if (d->kind != BK_CONSTANT)
		return 0;
	v = bk_pval(d, "value");
	for (i = 0; i < value_len(v); i++)
		if (!term_is_const(v->e[i]) || v->e[i]->val != 0)
			return 0;
	return 1;
}

/* Checks that every input has width 1 or w. */
int
bk_inputs_fit(const Block *b, int w)
{
	int i, ok = 1;
	for (i = 0; i < b->nin; i++)
		if (b->in[i].width != 1 && b->in[i].width != w) {
			diag_error(b->in[i].loc, "wrong vector size: input %d "
			           "of %s '%s' has width %d, expected %d%s",
			           i + 1, bk_typename(b), b->path,
			           b->in[i].width, w, w > 1 ? " or 1" : "");
			ok = 0;
		}
	return ok;
}

void
bk_allft(Block *b)
{
	int i;
	for (i = 0; i < b->nin; i++)
		b->ft[i] = 1;
}

int
bk_maxin(const Block *b, int force)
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

void
bk_put(Emit *e, const char *s)
{
	buf_puts(e->b, s);
}

int bk_ports_src(Block *b) { b->nin = 0; b->nout = 1; return 1; }
int bk_ports_siso(Block *b) { b->nin = 1; b->nout = 1; return 1; }

int
bk_width_one(Block *b, int force)
{
	(void)force;
	b->out_width[0] = 1;
	return 1;
}


int
bk_word(const Block *b, const char *param, const char *const *words)
{
	const char *s = block_text(b, param);
	Buf known = {0};
	int i;

	for (i = 0; words[i]; i++)
		if (strcmp(s, words[i]) == 0)
			return i;
	for (i = 0; words[i]; i++)
		buf_printf(&known, "%s%s", i ? ", " : "", words[i]);
	diag_error(b->loc, "parameter '%s' of %s '%s' must be one of %s, not "
	           "'%s'", param, bk_typename(b), b->path, known.s, s);
	free(known.s);
	return -1;
}

int
bk_theword(const Block *b, const char *param, const char *const *words)
{
	const char *s = block_text(b, param);
	int i;

	for (i = 0; words[i]; i++)
		if (strcmp(s, words[i]) == 0)
			return i;
	ICE("%s '%s': unchecked %s", bk_typename(b), b->path, param);
	return 0;
}

const char *const bk_resets[] = {"none", "rising", "falling", "either",
                                 "level", NULL};

const char *
bk_edge(int kind, const char *now, const char *before)
{
	const char *up = xprintf("(%s > 0.0 && %s <= 0.0) || (%s == 0.0 && %s "
	                         "< 0.0)", now, before, now, before);
	const char *down = xprintf("(%s < 0.0 && %s >= 0.0) || (%s == 0.0 && "
	                           "%s > 0.0)", now, before, now, before);
	switch (kind) {
	case RS_RISING:
		return xprintf("(%s)", up);
	case RS_FALLING:
		return xprintf("(%s)", down);
	case RS_EITHER:
		return xprintf("(%s || %s)", up, down);
	default:
		return xprintf("%s != 0.0", now);
	}
}
