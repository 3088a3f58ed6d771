/*
 * emit_c.c - the single-process C backend: writes <m>.h and <m>.c.
 *
 * Assumes a sorted Model.  The source holds, in this order: the parameter
 * defaults and their derived coefficients, initial states, the outputs
 * function, the derivatives function, one fixed-step function per method
 * with its Runge-Kutta stages written out, and the brt_Model descriptor.
 *
 * Each function evaluates only the blocks it needs: the outputs function
 * the blocks that feed a root Outport, the derivatives function those that
 * feed a state, both following direct feedthrough backwards from there.
 * The stages call one static inline derivatives function, so the C
 * compiler fuses them; what a stage does not need is never computed.
 * Blocks whose states depend on no other state within a step are stepped
 * apart, in lane groups (below), one loop over alike blocks with every
 * stage value in a register.
 *
 * Output is a pure function of the Model: blocks in execution order,
 * struct fields in document order, numbers through buf_double, no dates,
 * paths or versions.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blockc.h"
#include "blocklib.h"
#include "emit.h"
#include "../runtime/brt_model.h"

void
emit_subst(Buf *o, const char *tmpl, const char *name)
{
	for (; *tmpl; tmpl++)
		if (*tmpl == '$')
			buf_puts(o, name);
		else
			buf_putc(o, *tmpl);
}

/* ---- bounded functions ------------------------------------------------------- */

/* A function over more blocks than FUSE_MAX is written in parts of at
 * most PART_BLOCKS blocks each, in execution order, which the function
 * calls in turn: a C compiler's time grows faster than linearly in the
 * size of one function (register allocation, vectorisation, value
 * numbering), and a part's stays bounded.  The signals that one part
 * computes and a later one reads live in the Signals struct on the
 * function's stack (Emit.spill), the rest stay locals.  Up to FUSE_MAX
 * blocks a function stays whole, the stages fused by the C compiler
 * (bench/e2e.sh measures both sides of the threshold). */
enum { FUSE_MAX = 400, PART_BLOCKS = 200 };

/* 1 if m's functions may be split: it has more than FUSE_MAX blocks,
 * or blockc --split-blocks says so.  Such a model has no lane groups,
 * whose loops would need their own parts. */
int
emit_big(const Model *m)
{
	return m->split > 0 || (m->split == 0 && m->nblocks > FUSE_MAX);
}

/* ---- lane groups (m->lanes->c) ------------------------------------------------ */

/* Appends the paths of g's blocks, the first eight and a count of the
 * rest, for comments. */
static void
members(Buf *b, const Model *m, const Lane *g, const char *sep)
{
	const char *q = sep[0] == ',' ? "'" : "";
	int k;
	for (k = 0; k < g->n && k < 8; k++)
		buf_printf(b, "%s%s%s%s", k ? sep : "", q,
		           m->blocks[g->member[k]].path, q);
	if (g->n > 8)
		buf_printf(b, " and %d more", g->n - 8);
}

int
emit_inlane(const Model *m, const Block *b)
{
	return m->lanes && m->lanes->of[b->index] >= 0;
}

/* ---- names and operands ---------------------------------------------------- */

static const char *resets_of(const Emit *e, const Block *b);
static const char *initial(const Emit *e, const Block *b, int i,
                           void (*fn)(Emit *, const Block *, int));

const char *
emit_signame(const Emit *e, int block, int port)
{
	const Block *b = &e->m->blocks[block];
	const char *sfx = e->sfx ? e->sfx : "";
	const char *s = e->spill && e->spill[block] ? "s->" : "";
	if (b->nout == 1)
		return xprintf("%s%s_y%s", s, b->cname, sfx);
	return xprintf("%s%s_y%d%s", s, b->cname, port + 1, sfx);
}

static const char *
sigel(const Emit *e, int block, int port, int i)
{
	const Block *b = &e->m->blocks[block];
	if (b->out_width[port] == 1)
		return emit_signame(e, block, port);
	return xprintf("%s[%d]", emit_signame(e, block, port), i);
}

const char *
emit_in(Emit *e, const Block *b, int port, int i)
{
	const Input *in = &b->in[port];
	if (e->lane && emit_inlane(e->m, b))
		return e->lanein[port];
	return sigel(e, in->block, in->port, in->width == 1 ? 0 : i);
}

const char *
emit_x(Emit *e, const Block *b, int i)
{
	if (e->subst && resets_of(e, b)) {
		/* a major step shows the reset its update is about to make */
		Emit plain = *e;
		plain.subst = 0;
		return xprintf("(%s ? %s : %s)", resets_of(e, b),
		               initial(e, b, i, block_ops[b->kind]->emit_init),
		               emit_x(&plain, b, i));
	}
	if (e->xnames)
		return xprintf("%s_%s_%d", e->xnames, b->cname, i);
	if (e->xloc)
		return xprintf("%s%d", e->xloc, i);
	if (emit_inlane(e->m, b))
		return xprintf("%s%s[%d][%d]", e->x,
		               e->m->lanes->g[e->m->lanes->of[b->index]].name, i,
		               e->m->lanes->k[b->index]);
	if (b->nx == 1)
		return xprintf("%s%s", e->x, b->cname);
	return xprintf("%s%s[%d]", e->x, b->cname, i);
}

const char *
emit_xmajor(Emit *e, const Block *b, int i)
{
	Emit m = *e;
	if (e->xloc)
		m.xloc = "x";   /* the lane loop keeps them in x0, x1, ... */
	m.x = e->xm ? e->xm : e->x;
	if (e->xnames)
		m.xnames = e->xmnames ? e->xmnames : e->xnames;
	return emit_x(&m, b, i);
}

const char *
emit_coef(Emit *e, const Block *b, int c, int i)
{
	const Coef *k = &b->coef[c];
	Buf s = {0};
	const char *r;

	if (k->n == 1)
		i = 0;
	if (i >= k->n)
		ICE("coefficient %s has no element %d", k->name, i);
	if (e->lane && emit_inlane(e->m, b))
		return xprintf("%s%s_%s[%d][%s]", e->p,
		               e->m->lanes->g[e->m->lanes->of[b->index]].name,
		               k->name + strlen(b->cname) + 1, i, e->lane);
	if (k->derived && e->pmacro)
		return xprintf("%s(%s, %d)", e->pmacro, k->name, i);
	if (k->derived)
		return k->n == 1 ? xprintf("%s%s", e->p, k->name)
		                 : xprintf("%s%s[%d]", e->p, k->name, i);
	if (b->kind == BK_CONSTANT)
		buf_double_signed(&s, k->t[i]->val);
	else
		buf_double(&s, k->t[i]->val);
	r = xstrdup(s.s);
	free(s.s);
	return r;
}

const char *
emit_input(Emit *e, const Block *b, int i)
{
	const char *idx = b->out_width[0] == 1 ? "" : xprintf("[%d]", i);
	return xprintf("(%s%s%s + (%s - %st0) * %s%s_rate%s)", e->u, b->cname,
	               idx, e->t, e->u, e->u, b->cname, idx);
}

const char *
emit_heldname(const Block *b, int port)
{
	if (b->nout == 1)
		return xprintf("%s_h", b->cname);
	return xprintf("%s_h%d", b->cname, port + 1);
}

const char *
emit_gatename(const Emit *e, const Block *g)
{
	return xprintf("%s%s_on%s", e->spill && e->spill[g->index] ? "s->" : "",
	               g->cname, e->sfx ? e->sfx : "");
}

/* The reset flag of EnablePort g: "<g>_rst". */
static const char *
rstname(const Emit *e, const Block *g)
{
	return xprintf("%s%s_rst", e->spill && e->spill[g->index] ? "s->" : "",
	               g->cname);
}

/* Appends the start of the statement that defines name: "const <type>
 * name = ", or "name = " for a field of the Signals struct. */
static void
define(Buf *b, const char *type, const char *name)
{
	if (strncmp(name, "s->", 3) == 0)
		buf_printf(b, "\t%s = ", name);
	else
		buf_printf(b, "\tconst %s %s = ", type, name);
}

/* The innermost EnablePort around b that resets `what` ("states",
 * "outputs") when it disables, or NULL. */
static const Block *
resetgate(const Model *m, const Block *b, const char *what)
{
	int g;
	for (g = b->gate; g >= 0; g = m->blocks[g].gate)
		if (m->blocks[g].kind == BK_ENABLEPORT &&
		    bk_enable_resets(&m->blocks[g], what))
			return &m->blocks[g];
	return NULL;
}

/* The reset flags, "<gate>_rst || ...", of the enabled subsystems
 * around b that reset their states when enabled again, or NULL. */
static const char *
resets_of(const Emit *e, const Block *b)
{
	const Model *m = e->m;
	const char *r = NULL;
	int g;
	for (g = b->gate; g >= 0; g = m->blocks[g].gate)
		if (m->blocks[g].kind == BK_ENABLEPORT &&
		    bk_enable_resets(&m->blocks[g], "states")) {
			const char *f = rstname(e, &m->blocks[g]);
			r = r ? xprintf("%s || %s", r, f) : f;
		}
	return r;
}

/* The text of what fn(e, b, i) appends: an initial value. */
static const char *
initial(const Emit *e, const Block *b, int i,
        void (*fn)(Emit *, const Block *, int))
{
	Emit t = *e;
	Buf s = {0};
	const char *r;
	t.b = &s;
	t.major = 0;
	t.subst = 0;
	fn(&t, b, i);
	r = xstrdup(s.s ? s.s : "0.0");
	free(s.s);
	return r;
}

const char *
emit_hitname(const Model *m, int r)
{
	if (r < 0 || (m->rates[r].ticks == 1 && m->rates[r].phase == 0))
		return NULL;
	return xprintf("hit%d", r + 1);
}

/* Text of memory member `member` (a field of the States struct). */
static const char *
memref(const Emit *e, const char *member)
{
	if (e->mmacro)
		return xprintf("%s(%s)", e->mmacro, member);
	return xprintf("%s%s", e->xm ? e->xm : e->x, member);
}

const char *
emit_mem(Emit *e, const Block *b, int i)
{
	if (e->subst && resets_of(e, b)) {
		Emit plain = *e;
		plain.subst = 0;
		return xprintf("(%s ? %s : %s)", resets_of(e, b),
		               initial(e, b, i, block_ops[b->kind]->emit_minit),
		               emit_mem(&plain, b, i));
	}
	if (b->nd == 1)
		return memref(e, xprintf("%s_m", b->cname));
	return memref(e, xprintf("%s_m[%d]", b->cname, i));
}

const char *
emit_heldref(Emit *e, const Block *b, int port, int i)
{
	if (b->out_width[port] == 1)
		return memref(e, emit_heldname(b, port));
	return memref(e, xprintf("%s[%d]", emit_heldname(b, port), i));
}

void
emit_includes(Buf *o, const Model *m)
{
	Emit e = {0};
	const char *done[BK_NKINDS] = {0};
	int k, i, j, ndone = 0;
	for (k = 0; k < BK_NKINDS; k++) {
		const char *h = block_ops[k]->header;
		if (!h)
			continue;
		for (j = 0; j < ndone && strcmp(done[j], h) != 0; j++)
			;
		for (i = 0; i < m->nblocks && j == ndone; i++)
			if ((int)m->blocks[i].kind == k) {
				buf_printf(o, "#include \"%s\"\n", h);
				done[ndone++] = h;
				break;
			}
	}
	/* ---- block data (BlockOps.emit_data: lookup tables) ---- */
	e.b = o;
	e.m = m;
	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].kind != BK_NKINDS &&
		    block_ops[m->blocks[i].kind]->emit_data) {
			size_t at = o->len;
			buf_putc(o, '\n');
			block_ops[m->blocks[i].kind]->emit_data(&e, &m->blocks[i]);
			if (o->len == at + 1)   /* none: the data is another's */
				o->s[o->len = at] = 0;
		}
}

int
coef_is(const Block *b, int c, int i, double v)
{
	const Coef *k = &b->coef[c];
	const Term *t = k->t[k->n == 1 ? 0 : i];
	return !k->derived && term_is_const(t) && t->val == v;
}

void
emit_lin(Emit *e, int *first, const Block *b, int c, int i,
         const char *operand)
{
	const Coef *k = &b->coef[c];
	const Term *t = k->t[k->n == 1 ? 0 : i];

	if (!k->derived && t->val == 0)
		return;
	if (!k->derived && (t->val == 1 || t->val == -1)) {
		if (t->val < 0)
			buf_printf(e->b, *first ? "-%s" : " - %s", operand);
		else
			buf_printf(e->b, *first ? "%s" : " + %s", operand);
	} else if (!k->derived && t->val < 0 && !e->lane) {
		Buf s = {0};
		buf_double(&s, -t->val);
		buf_printf(e->b, *first ? "-%s * %s" : " - %s * %s", s.s, operand);
		free(s.s);
	} else
		buf_printf(e->b, *first ? "%s * %s" : " + %s * %s",
		           emit_coef(e, b, c, i), operand);
	*first = 0;
}

/* ---- pieces of the source ------------------------------------------------------ */

/* The comment of block k, with its rate when it has a discrete one. */
static void
comment(Buf *b, const Model *m, const Block *k)
{
	const char *f = block_formula(k->kind), *s;
	int len = (int)strlen(f), depth = 0;
	Buf r = {0};

	/* the formula ends at the first "; " outside brackets */
	for (s = f; *s; s++) {
		depth += (*s == '[' || *s == '(') - (*s == ']' || *s == ')');
		if (depth == 0 && s[0] == ';' && s[1] == ' ') {
			len = (int)(s - f);
			break;
		}
	}

	if (m && k->rate >= 0) {
		buf_puts(&r, " [");
		buf_num(&r, m->rates[k->rate].period);
		buf_puts(&r, " s");
		if (m->rates[k->rate].offset != 0) {
			buf_puts(&r, " from ");
			buf_num(&r, m->rates[k->rate].offset);
			buf_puts(&r, " s");
		}
		buf_putc(&r, ']');
	}
	buf_printf(b, "\t/* %s '%s'%s: %.*s */\n", block_type(k->kind), k->path,
	           r.s ? r.s : "", len, f);
	free(r.s);
}

void
emit_comment(Buf *b, const Block *k)
{
	comment(b, NULL, k);
}

/* Appends output element i of port p of b: the block's expression, or
 * for a held block its memory at the stages and between its hits. */
/* Whether b's enabled subsystem ran at the last major step, as C. */
static const char *
gate_was(Emit *e, const Block *b)
{
	Emit plain = *e;
	plain.subst = 0;
	return xprintf("%s != 0.0", emit_mem(&plain, &e->m->blocks[b->gate], 0));
}

static void
output_el(Emit *e, const Block *b, int p, int i)
{
	const char *held, *hit, *on, *off;

	if (!emit_stored(b)) {
		block_ops[b->kind]->emit_output(e, b, p, i);
		return;
	}
	held = emit_heldref(e, b, p, i);
	hit = emit_hitname(e->m, b->rate);
	/* in an enabled or triggered subsystem: whether it runs, and what
	 * it gives while disabled */
	on = b->gate >= 0 ? emit_gatename(e, &e->m->blocks[b->gate]) : NULL;
	off = resetgate(e->m, b, "outputs") ? "0.0" : held;
	if (!e->major && emit_held(b)) {
		buf_puts(e->b, held);
		return;
	}
	if (!e->major || !hit) {
		/* every stage of an enabled one, or a major step without a
		 * rate to hit: at the first major step disabled, its states
		 * stopped where the last enabled step left them, and so its
		 * outputs, which then hold */
		if (on && e->major && off == held && !emit_held(b) &&
		    e->m->blocks[b->gate].kind == BK_ENABLEPORT)
			on = xprintf("(%s || %s)", on, gate_was(e, b));
		if (on)
			buf_printf(e->b, "%s ? (", on);
		block_ops[b->kind]->emit_output(e, b, p, i);
		if (on)
			buf_printf(e->b, ") : %s", off);
		return;
	}
	if (on && off != held)
		buf_printf(e->b, "%s ? (%s ? (", on, hit);
	else if (on)
		buf_printf(e->b, "%s && %s ? (", hit, on);
	else
		buf_printf(e->b, "%s ? (", hit);
	block_ops[b->kind]->emit_output(e, b, p, i);
	if (on && off != held)
		buf_printf(e->b, ") : %s) : %s", held, off);
	else
		buf_printf(e->b, ") : %s", held);
}

/* Appends derivative i of b: gated by its enabled subsystem's flag. */
void
emit_deriv_el(Emit *e, const Block *b, int i)
{
	const char *on = b->gate >= 0 ? emit_gatename(e, &e->m->blocks[b->gate])
	                              : NULL;
	if (on)
		buf_printf(e->b, "%s ? (", on);
	block_ops[b->kind]->emit_deriv(e, b, i);
	if (on)
		buf_puts(e->b, ") : 0.0");
}

/* Declares the flag of EnablePort or TriggerPort g: at a major step from
 * its input (and the flag around it), at the stages what the last major
 * step decided; with states reset, the flag of being enabled again. */
static void
gate_of(Emit *e, const Block *g)
{
	const char *outer = g->gate >= 0
	                    ? xprintf(" && %s", emit_gatename(e, &e->m->blocks[g->gate]))
	                    : "";
	const char *in = emit_in(e, g, 0, 0), *mem = emit_mem(e, g, 0);

	define(e->b, "int", emit_gatename(e, g));
	if (!e->major && g->kind == BK_ENABLEPORT)
		buf_printf(e->b, "%s != 0.0;\n", mem);
	else if (!e->major)   /* the stages hold a triggered subsystem */
		buf_puts(e->b, "0;\n");
	else if (g->kind == BK_ENABLEPORT)
		buf_printf(e->b, "%s > 0.0%s;\n", in, outer);
	else
		buf_printf(e->b, "%s%s;\n", bk_edge(bk_trigger_edge(g), in, mem),
		           outer);
	if (e->major && g->kind == BK_ENABLEPORT && bk_enable_resets(g, "states")) {
		define(e->b, "int", rstname(e, g));
		buf_printf(e->b, "%s && %s == 0.0;\n", emit_gatename(e, g), mem);
	}
}

/* Declares and computes the needed outputs of b as const locals. */
static void
outputs_of(Emit *e, const Block *b, const unsigned char *ports)
{
	int p, i;

	for (p = 0; p < b->nout; p++) {
		int w = b->out_width[p];
		if (!ports[p])
			continue;
		if (w == 1) {
			define(e->b, "double", emit_signame(e, b->index, p));
			output_el(e, b, p, 0);
			buf_puts(e->b, ";\n");
			continue;
		}
		if (e->spill && e->spill[b->index]) {
			for (i = 0; i < w; i++) {
				buf_printf(e->b, "\t%s[%d] = ", emit_signame(e, b->index, p),
				           i);
				output_el(e, b, p, i);
				buf_puts(e->b, ";\n");
			}
			continue;
		}
		buf_printf(e->b, "\tconst double %s[%d] = {\n",
		           emit_signame(e, b->index, p), w);
		for (i = 0; i < w; i++) {
			buf_puts(e->b, "\t\t");
			output_el(e, b, p, i);
			buf_puts(e->b, i + 1 < w ? ",\n" : "\n");
		}
		buf_puts(e->b, "\t};\n");
	}
}

/* Wraps a function body: emits (void) casts for the arguments that the
 * code (comments aside) does not use. */
int
emit_uses(const char *text, const char *name)
{
	size_t len = strlen(text), n = strlen(name);
	char *code = malloc(len + 1), *c;
	const char *s;
	int used = 0;

	if (!code) {
		fputs("blockc: out of memory\n", stderr);
		exit(EXIT_INTERNAL);
	}
	memcpy(code, text, len + 1);
	for (c = code; (c = str_find(c, "/*")) != NULL;) {
		char *end = str_find(c + 2, "*/");
		if (!end)
			break;
		memset(c, ' ', (size_t)(end + 2 - c));
		c = end + 2;
	}
	for (s = code; !used && (s = str_find(s, name)) != NULL; s += n) {
		int before = s == code ? ' ' : (unsigned char)s[-1];
		int after = (unsigned char)s[n];
		int word = !(before == '_' || (before >= 'a' && before <= 'z') ||
		             (before >= 'A' && before <= 'Z') ||
		             (before >= '0' && before <= '9') || before == '.' ||
		             before == '>');
		int end = !(after == '_' || (after >= 'a' && after <= 'z') ||
		            (after >= 'A' && after <= 'Z') ||
		            (after >= '0' && after <= '9'));
		used = word && end;
	}
	free(code);
	return used;
}

void
emit_body(Buf *out, const char *text, const char *const *args)
{
	int i;

	for (i = 0; args[i]; i++)
		if (!emit_uses(text, args[i]))
			buf_printf(out, "\t(void)%s;\n", args[i]);
	buf_puts(out, text);
}

/* Where the parts of a big model's functions go: static functions in
 * the model's .c, just before the function that calls them (nfiles 0),
 * or functions spread over nfiles part files of about equal size,
 * declared in the model's private header (blockc --parts). */
typedef struct {
	int nfiles;
	Buf *part;            /* the parts' definitions, in order */
	int n, cap;
	Buf protos;           /* their declarations */
} Files;

/* Starts part function decl ("m_derivs_3(double t, ...)") after its
 * comment: returns the buffer that its body and closing brace go to. */
static Buf *
part_open(Files *f, Buf *o, const char *comment, const char *decl)
{
	Buf *q;

	if (!f || !f->nfiles) {
		buf_printf(o, "%s\nstatic BLOCKC_NOINLINE BLOCKC_HOSTDEV void\n%s\n",
		           comment, decl);
		return o;
	}
	if (f->n == f->cap) {
		int cap = f->cap ? 2 * f->cap : 64;
		f->part = xrealloc_arr(f->part, (size_t)f->cap, (size_t)cap,
		                       sizeof *f->part);
		memset(f->part + f->n, 0, (size_t)(cap - f->n) * sizeof *f->part);
		f->cap = cap;
	}
	q = &f->part[f->n++];
	buf_printf(&f->protos, "BLOCKC_HOSTDEV void %s;\n", decl);
	buf_printf(q, "%s\nBLOCKC_HOSTDEV void\n%s\n", comment, decl);
	return q;
}

/* Writes a big model's straight-line function in parts: after each
 * block's statements, once PART_BLOCKS blocks have filled *b, moves b's
 * text into a part function, proto with %d its number, and appends its
 * call, call with %d, to *calls.  With last, flushes what is left. */
static void
part_cut(Files *f, Buf *parts, Buf *calls, Buf *b, int *filled, int *n,
         int last, const char *proto, const char *call,
         const char *const *args)
{
	Buf *q;

	if (!last)
		++*filled;
	if (!b->len || (!last && *filled < PART_BLOCKS))
		return;
	++*n;
	q = part_open(f, parts, xprintf("/* Part %d. */", *n), xprintf(proto, *n));
	buf_puts(q, "{\n");
	emit_body(q, b->s, args);
	buf_puts(q, "}\n\n");
	buf_printf(calls, call, *n);
	b->len = 0;
	b->s[0] = 0;
	*filled = 0;
}

static void
params_c(Buf *o, const Model *m, Files *fs)
{
	const char *const args[] = {"p", NULL};
	const char *proto = xprintf("%s_derive_params_%%d(%s_Params *p)", m->name,
	                            m->name);
	const char *call = xprintf("\t%s_derive_params_%%d(p);\n", m->name);
	Buf b = {0}, parts = {0}, calls = {0};
	int i, j, filled = 0, nparts = 0;

	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_default_params(%s_Params *p)\n{\n",
	           m->name, m->name);
	for (i = 0; i < m->nparams; i++) {
		const Param *p = &m->params[i];
		int n = value_len(&p->value);
		if (!p->tunable)
			continue;
		for (j = 0; j < n; j++) {
			buf_printf(o, n == 1 ? "\tp->%s = " : "\tp->%s[%d] = ", p->cname, j);
			buf_double(o, p->value.e[j]->val);
			buf_puts(o, ";\n");
		}
	}
	buf_printf(o, "\t%s_derive_params(p);\n}\n\n", m->name);

	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int c, any = 0;
		for (c = 0; c < k->ncoef; c++) {
			const Coef *f = &k->coef[c];
			if (!f->derived)
				continue;
			if (!any++)
				emit_comment(&b, k);
			for (j = 0; j < f->n; j++) {
				buf_printf(&b, f->n == 1 ? "\tp->%s = " : "\tp->%s[%d] = ",
				           f->name, j);
				term_print_c(&b, f->t[j], "p->");
				buf_puts(&b, ";\n");
			}
		}
		if (any && emit_big(m))
			part_cut(fs, &parts, &calls, &b, &filled, &nparts, 0, proto, call,
			         args);
	}
	for (i = 0; i < m->lanes->ng; i++) {
		const Lane *g = &m->lanes->g[i];
		const Block *rep = &m->blocks[g->member[0]];
		int c, k;
		buf_printf(&b, "\t/* lanes of %s */\n", g->name);
		for (c = 0; c < rep->ncoef; c++) {
			if (!(block_ops[rep->kind]->dcoefs & 1u << c))
				continue;
			for (j = 0; j < rep->coef[c].n; j++)
				for (k = 0; k < g->n; k++) {
					const Coef *f = &m->blocks[g->member[k]].coef[c];
					buf_printf(&b, "\tp->%s_%s[%d][%d] = ", g->name,
					           rep->coef[c].name + strlen(rep->cname) + 1, j, k);
					if (f->derived)
						term_print_c(&b, f->t[j], "p->");
					else
						buf_double(&b, f->t[j]->val);
					buf_puts(&b, ";\n");
				}
		}
	}
	if (nparts)
		part_cut(fs, &parts, &calls, &b, &filled, &nparts, 1, proto, call, args);
	if (parts.s)
		buf_puts(o, parts.s);
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_derive_params(%s_Params *p)\n{\n",
	           m->name, m->name);
	if (nparts)
		buf_puts(o, calls.s);
	else
		emit_body(o, b.s ? b.s : "", args);
	buf_puts(o, "}\n\n");
	free(b.s);
	free(parts.s);
	free(calls.s);
}

static void
init_c(Buf *o, const Model *m, Emit *e, Files *fs)
{
	const char *const args[] = {"x", "p", NULL};
	const char *proto = xprintf("%s_init_%%d(%s_States *x, const %s_Params *p)",
	                            m->name, m->name, m->name);
	const char *call = xprintf("\t%s_init_%%d(x, p);\n", m->name);
	Buf b = {0}, parts = {0}, calls = {0};
	Emit local;
	int i, j, filled = 0, nparts = 0, big = emit_big(m);

	local = *e;
	local.b = &b;
	e = &local;
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (!k->nx || k->virt)
			continue;
		emit_comment(&b, k);
		for (j = 0; j < k->nx; j++) {
			buf_printf(&b, "\t%s = ", emit_x(e, k, j));
			block_ops[k->kind]->emit_init(e, k, j);
			buf_puts(&b, ";\n");
		}
		if (big)
			part_cut(fs, &parts, &calls, &b, &filled, &nparts, 0, proto, call,
			         args);
	}
	if (m->memory) {
		if (b.len)
			buf_putc(&b, '\n');
		buf_puts(&b, "\t/* memory */\n\tx->tick_ = 0.0;\n");
	}
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int p, ft;
		if (!k->nd && !emit_stored(k))
			continue;
		comment(&b, m, k);
		for (j = 0; j < k->nd; j++) {
			buf_printf(&b, "\t%s = ", emit_mem(e, k, j));
			block_ops[k->kind]->emit_minit(e, k, j);
			buf_puts(&b, ";\n");
		}
		/* Held outputs before the first hit (a rate with an offset): a
		 * block without feedthrough gives what its memory says (a
		 * UnitDelay its ic), any other 0. */
		for (ft = p = 0; p < k->nin; p++)
			ft |= k->ft[p];
		for (p = 0; emit_stored(k) && p < k->nout; p++)
			for (j = 0; j < k->out_width[p]; j++) {
				buf_printf(&b, k->out_width[p] == 1 ? "\tx->%s = "
				           : "\tx->%s[%d] = ", emit_heldname(k, p), j);
				if (ft || !k->nd)
					buf_puts(&b, "0.0");
				else
					block_ops[k->kind]->emit_output(e, k, p, j);
				buf_puts(&b, ";\n");
			}
		if (big)
			part_cut(fs, &parts, &calls, &b, &filled, &nparts, 0, proto, call,
			         args);
	}
	if (nparts)
		part_cut(fs, &parts, &calls, &b, &filled, &nparts, 1, proto, call, args);
	if (parts.s)
		buf_puts(o, parts.s);
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_init(%s_States *x, const "
	           "%s_Params *p)\n{\n", m->name, m->name, m->name);
	if (nparts)
		buf_puts(o, calls.s);
	else
		emit_body(o, b.s ? b.s : "", args);
	buf_puts(o, "}\n\n");
	free(b.s);
	free(parts.s);
	free(calls.s);
}

/* Appends the code of the blocks in n, in execution order; a root
 * Outport writes its field of the Outputs struct.  Returns how many. */
static int blocks_range(Emit *e, const Need *n, int from, int to);

int
emit_blocks(Emit *e, const Need *n)
{
	return blocks_range(e, n, 0, e->m->norder);
}

/* emit_blocks over the blocks at order[from .. to) alone. */
static int
blocks_range(Emit *e, const Need *n, int from, int to)
{
	const Model *m = e->m;
	int i, j, count = 0;

	for (i = from; i < to; i++) {
		const Block *k = &m->blocks[m->order[i]];
		if (!n->block[k->index])
			continue;
		/* a blank line between groups; a big model's comments alone */
		if (count++ && !emit_big(m))
			buf_putc(e->b, '\n');
		comment(e->b, m, k);
		if (k->kind == BK_ENABLEPORT || k->kind == BK_TRIGGERPORT) {
			Emit plain = *e;
			plain.subst = 0;
			gate_of(&plain, k);
			continue;
		}
		if (k->kind == BK_OUTPORT && k->root) {
			int w = k->in[0].width;
			for (j = 0; j < w; j++)
				if (w == 1)
					buf_printf(e->b, "\ty->%s = %s;\n", k->cname,
					           emit_in(e, k, 0, 0));
				else
					buf_printf(e->b, "\ty->%s[%d] = %s;\n", k->cname, j,
					           emit_in(e, k, 0, j));
			continue;
		}
		if (block_ops[k->kind]->emit_pre)
			block_ops[k->kind]->emit_pre(e, k, 0);
		outputs_of(e, k, n->port[k->index]);
	}
	return count;
}

/* Appends text to o with every nonblank line one tab further in. */
static void
indent(Buf *o, const char *text)
{
	while (*text) {
		size_t len = strcspn(text, "\n");
		buf_printf(o, len ? "\t%.*s\n" : "%.*s\n", (int)len, text);
		text += len + (text[len] == '\n');
	}
}

const char *
emit_hits(const Model *m, const char *text, const char *tick)
{
	Buf b = {0};
	const char *r;
	int i;

	for (i = 0; i < m->nrates; i++) {
		const char *h = emit_hitname(m, i);
		if (!h || !emit_uses(text, h))
			continue;
		buf_printf(&b, "\tconst int %s = brt_hit(%s, %ld, %ld); /* ", h, tick,
		           m->rates[i].ticks, m->rates[i].phase);
		buf_num(&b, m->rates[i].period);
		buf_puts(&b, " s */\n");
	}
	if (!b.s)
		return text;
	buf_putc(&b, '\n');
	buf_puts(&b, text);
	r = xstrdup(b.s);
	free(b.s);
	return r;
}

const char *
emit_update_body(Emit *e)
{
	Need n = need_of(e->m, NEED_UPDATE, NULL, ALLSTATES);
	Buf b = {0};
	Emit local = *e;
	const char *text;

	local.b = &b;
	local.major = 1;
	local.subst = 1;
	local.xm = NULL;
	if (emit_blocks(&local, &n))
		buf_putc(&b, '\n');
	text = emit_update_rest(e, b.s ? b.s : "", NULL);
	free(b.s);
	return text;
}

/* Appends block k's update to into instead of e->b. */
static void
update_into(Emit *e, const Block *k, Buf *into)
{
	Buf *was = e->b;
	e->b = into;
	block_ops[k->kind]->emit_update(e, k);
	e->b = was;
}

/* What update_rest writes: the restarts of enabled subsystems, the
 * stores and memory updates of the blocks, the control ports' memory,
 * the step counter. */
enum { UPD_RESETS = 1, UPD_STORES = 2, UPD_CONTROL = 4, UPD_TICK = 8,
       UPD_ALL = 15 };

static const char *update_rest(Emit *e, const char *evaluated,
                               const unsigned char *mine, unsigned what,
                               int from, int to);

const char *
emit_update_rest(Emit *e, const char *evaluated, const unsigned char *mine)
{
	return update_rest(e, evaluated, mine, UPD_ALL, 0, e->m->norder);
}

/* emit_update_rest of what, the stores and updates those of the blocks
 * at order[from .. to) alone. */
static const char *
update_rest(Emit *e, const char *evaluated, const unsigned char *mine,
            unsigned what, int from, int to)
{
	const Model *m = e->m;
	Buf b = {0};
	Emit local = *e;
	int r, i, j, p;
	const char *text;

	local.b = &b;
	e = &local;
	e->major = 1;
	e->subst = 0;
	e->xm = NULL;
	buf_puts(&b, evaluated);
	/* enabled subsystems that reset their states when enabled again */
	for (i = 0; i < m->norder; i++) {
		const Block *g = &m->blocks[m->order[i]];
		Buf t = {0};
		if (g->kind != BK_ENABLEPORT || !bk_enable_resets(g, "states") ||
		    (mine && !mine[g->index]) || !(what & UPD_RESETS))
			continue;
		for (j = 0; j < m->nblocks; j++) {
			const Block *k = &m->blocks[j];
			int in = 0, q;
			for (q = k->gate; q >= 0 && !in; q = m->blocks[q].gate)
				in = q == g->index;
			if (!in || k->virt || k->kind == BK_NKINDS)
				continue;
			for (p = 0; p < k->nx; p++)
				buf_printf(&t, "\t\t%s = %s;\n", emit_x(e, k, p),
				           initial(e, k, p, block_ops[k->kind]->emit_init));
			for (p = 0; p < k->nd; p++)
				buf_printf(&t, "\t\t%s = %s;\n", emit_mem(e, k, p),
				           initial(e, k, p, block_ops[k->kind]->emit_minit));
		}
		if (t.s)
			buf_printf(&b, "\t/* %s '%s': enabled again, its subsystem "
			           "starts over */\n\tif (%s) {\n%s\t}\n",
			           block_type(g->kind), g->path, rstname(e, g), t.s);
		free(t.s);
	}
	/* continuous-rate memory first, then the rates fastest first */
	for (r = -1; r < m->nrates; r++) {
		const char *hit = emit_hitname(m, r);
		Buf g = {0};
		for (i = from; i < to; i++) {
			const Block *k = &m->blocks[m->order[i]];
			Buf u = {0};
			if ((r < 0 ? k->rate >= 0 : k->rate != r) || !(what & UPD_STORES) ||
			    (!k->nd && !emit_stored(k)) || (mine && !mine[k->index]) ||
			    k->kind == BK_ENABLEPORT || k->kind == BK_TRIGGERPORT)
				continue;   /* the control ports come last */
			comment(&g, m, k);
			for (p = 0; emit_stored(k) && p < k->nout; p++)
				for (j = 0; j < k->out_width[p]; j++)
					buf_printf(&u, "\t%s = %s;\n", emit_heldref(e, k, p, j),
					           sigel(e, k->index, p, j));
			if (k->nd)
				update_into(e, k, &u);
			if (k->gate < 0) {
				buf_puts(&g, u.s);
			} else {
				/* only while its subsystem runs (and, for a continuous
				 * block's outputs, at the first step disabled); what it
				 * gives while disabled, 0 for outputs that reset */
				const char *on = emit_gatename(e, &m->blocks[k->gate]);
				if (!emit_held(k) && !resetgate(m, k, "outputs") && !k->nd &&
				    m->blocks[k->gate].kind == BK_ENABLEPORT)
					on = xprintf("%s || %s", on, gate_was(e, k));
				buf_printf(&g, "\tif (%s) {\n", on);
				indent(&g, u.s);
				buf_puts(&g, "\t}");
				if (resetgate(m, k, "outputs")) {
					buf_puts(&g, " else {\n");
					for (p = 0; p < k->nout; p++)
						for (j = 0; j < k->out_width[p]; j++)
							buf_printf(&g, "\t\t%s = 0.0;\n",
							           emit_heldref(e, k, p, j));
					buf_puts(&g, "\t}");
				}
				buf_putc(&g, '\n');
			}
			free(u.s);
		}
		if (!g.s)
			continue;
		if (!hit) {
			buf_puts(&b, g.s);
		} else {
			buf_printf(&b, "\tif (%s) {\n", hit);
			indent(&b, g.s);
			buf_puts(&b, "\t}\n");
		}
		free(g.s);
	}
	/* last, the control ports: what ran above read what they held */
	for (i = 0; i < m->norder; i++) {
		const Block *k = &m->blocks[m->order[i]];
		if ((k->kind != BK_ENABLEPORT && k->kind != BK_TRIGGERPORT) ||
		    (mine && !mine[k->index]) || !(what & UPD_CONTROL))
			continue;
		comment(&b, m, k);
		block_ops[k->kind]->emit_update(e, k);
	}
	if (what & UPD_TICK)
		buf_printf(&b, "\t%s += 1.0;\n", memref(e, "tick_"));
	{
		Buf pruned = {0};
		emit_prune(&pruned, b.s);   /* what only the stages read */
		free(b.s);
		/* emit_hits gives its argument back when no flag is read */
		text = xstrdup(emit_hits(m, pruned.s ? pruned.s : "",
		                         memref(e, "tick_")));
		free(pruned.s);
	}
	return text;
}

/* If m's update is written in parts, the blocks whose signals live in
 * the Signals struct there: every block that it evaluates; else NULL. */
static const unsigned char *
update_spill(const Model *m)
{
	Need n;
	unsigned char *spill;
	int i, count = 0;

	if (!m->memory || !emit_big(m))
		return NULL;
	n = need_of(m, NEED_UPDATE, NULL, ALLSTATES);
	for (i = 0; i < m->nblocks; i++)
		count += n.block[i] || m->blocks[i].nd > 0 ||
		         emit_stored(&m->blocks[i]);
	if (m->split == 0 && count <= FUSE_MAX)
		return NULL;
	spill = xalloc((size_t)m->nblocks + 1);
	for (i = 0; i < m->nblocks; i++)
		spill[i] = n.block[i];
	return spill;
}

/* <m>_update: at a major time, each held block stores its outputs and
 * each block with memory updates it, at its sample hits; then the clock
 * of the discrete rates advances. */
static void
update_c(Buf *o, const Model *m, Emit *e, Files *f)
{
	const char *const args[] = {"t", "x", "u", "p", NULL};
	const char *const pargs[] = {"t", "x", "u", "p", "s", NULL};
	Need n = need_of(m, NEED_UPDATE, NULL, ALLSTATES);
	Buf calls = {0};
	const unsigned char *spill = update_spill(m);
	Buf *q;
	int nparts = 0, start;

	if (!spill) {
		buf_printf(o, "BLOCKC_HOSTDEV void\n%s_update(double t, %s_States *x, "
		           "const %s_Inputs *u,\n    const %s_Params *p)\n{\n",
		           m->name, m->name, m->name, m->name);
		emit_body(o, emit_update_body(e), args);
		buf_puts(o, "}\n\n");
		return;
	}
	/* In parts: first what the update reads, every signal of it in the
	 * Signals struct; then the restarts, the stores and memory updates,
	 * a part's worth of blocks at a time (each block writes only its own
	 * memory, from signals computed before), and last the control ports
	 * and the step counter. */
	for (start = 0; start < m->norder || !nparts; ) {
		Buf b = {0}, pruned = {0};
		Emit local = *e;
		int taken = 0, from = start;
		for (; start < m->norder && taken < (m->split > 0 ? m->split : PART_BLOCKS);
		     start++)
			taken += n.block[m->order[start]] != 0;
		if (!taken && nparts)
			break;
		local.b = &b;
		local.major = 1;
		local.subst = 1;
		local.xm = NULL;
		local.spill = spill;
		blocks_range(&local, &n, from, start);
		emit_prune(&pruned, b.s ? b.s : "");
		++nparts;
		q = part_open(f, o, xprintf("/* Part %d of %s_update: what it reads. */",
		              nparts, m->name),
		              xprintf("%s_update_%d(double t, %s_States *x, const "
		                      "%s_Inputs *u,\n    const %s_Params *p, %s_Signals "
		                      "*s)", m->name, nparts, m->name, m->name, m->name,
		                      m->name));
		buf_puts(q, "{\n");
		emit_body(q, emit_hits(m, pruned.s ? pruned.s : "", "x->tick_"), pargs);
		buf_puts(q, "}\n\n");
		emit_subst(&calls, xprintf("\t$_update_%d(t, x, u, p, &s);\n", nparts),
		           m->name);
		free(b.s);
		free(pruned.s);
	}
	for (start = 0; start <= m->norder; ) {
		Emit local = *e;
		unsigned what = start == 0 ? UPD_RESETS | UPD_STORES : UPD_STORES;
		int taken = 0, from = start;
		const char *text;
		for (; start < m->norder &&
		       taken < (m->split > 0 ? m->split : PART_BLOCKS); start++) {
			const Block *k = &m->blocks[m->order[start]];
			taken += (k->nd > 0 || emit_stored(k)) &&
			         k->kind != BK_ENABLEPORT && k->kind != BK_TRIGGERPORT;
		}
		if (start == m->norder) {
			what |= UPD_CONTROL | UPD_TICK;
			start++;
		}
		/* the restarts (first) and the control ports (last) of every
		 * subsystem, the stores of this part's blocks */
		local.spill = spill;
		text = update_rest(&local, "", NULL, what, from,
		                   start < m->norder ? start : m->norder);
		++nparts;
		q = part_open(f, o, xprintf("/* Part %d of %s_update: memory. */",
		              nparts, m->name),
		              xprintf("%s_update_%d(double t, %s_States *x, const "
		                      "%s_Inputs *u,\n    const %s_Params *p, const "
		                      "%s_Signals *s)", m->name, nparts, m->name,
		                      m->name, m->name, m->name));
		buf_puts(q, "{\n");
		emit_body(q, text, pargs);
		buf_puts(q, "}\n\n");
		emit_subst(&calls, xprintf("\t$_update_%d(t, x, u, p, &s);\n", nparts),
		           m->name);
	}
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_update(double t, %s_States *x, "
	           "const %s_Inputs *u,\n    const %s_Params *p)\n{\n", m->name,
	           m->name, m->name, m->name);
	emit_subst(o, "\t$_Signals s;\n\n", m->name);
	buf_puts(o, calls.s);
	buf_puts(o, "}\n\n");
	free(calls.s);
}

/* ---- function parts -------------------------------------------------------------- */

static void field(Buf *b, const char *name, int n, const char *what);

typedef struct {
	int n;                 /* parts; 0: the function is whole */
	int *of;               /* per block: its part, -1 if not evaluated */
	int *dof;              /* per state block: the part of its derivatives */
	unsigned char *spill;  /* per block: outputs and flags in Signals */
	Need need;             /* what the whole function evaluates */
	int *from;             /* [n + 1]: part p is order[from[p] .. from[p+1]) */
	int **dlist, *dn;      /* per part: its derivatives' blocks, in order */
} Split;

/* The parts of a function that evaluates n (and with derivs, the
 * derivatives of the state blocks not in lanes), or n == 0 when it
 * stays whole. */
static Split
split_plan(const Model *m, const Need *n, int derivs)
{
	Split sp = {0};
	int count = 0, budget, i, j, part, inpart;

	for (i = 0; i < m->nblocks; i++)
		count += n->block[i] != 0;
	budget = m->split > 0 ? m->split : PART_BLOCKS;
	if (!emit_big(m) || (m->split == 0 && count <= FUSE_MAX))
		return sp;
	sp.of = xalloc((size_t)m->nblocks * sizeof *sp.of + 1);
	sp.dof = xalloc((size_t)m->nblocks * sizeof *sp.dof + 1);
	sp.spill = xalloc((size_t)m->nblocks + 1);
	for (i = 0; i < m->nblocks; i++)
		sp.of[i] = sp.dof[i] = -1;
	sp.need = *n;
	sp.from = xalloc((size_t)(m->norder + 2) * sizeof *sp.from);
	part = inpart = 0;
	for (i = 0; i < m->norder; i++) {
		int b = m->order[i];
		if (!n->block[b])
			continue;
		if (inpart == budget) {
			sp.from[++part] = i;
			inpart = 0;
		}
		sp.of[b] = part;
		inpart++;
	}
	sp.n = part + 1;
	sp.from[sp.n] = m->norder;
	if (sp.n == 1) {
		sp.n = 0;
		return sp;
	}
	/* a derivative goes in the last part that computes what it reads */
	for (i = 0; derivs && i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int d = sp.of[i] > 0 ? sp.of[i] : 0;
		if (!k->nx || emit_inlane(m, k))
			continue;
		for (j = 0; j < k->nin; j++)
			if (sp.of[k->in[j].block] > d)
				d = sp.of[k->in[j].block];
		if (k->gate >= 0 && sp.of[k->gate] > d)
			d = sp.of[k->gate];
		sp.dof[i] = d;
	}
	sp.dlist = xalloc((size_t)sp.n * sizeof *sp.dlist);
	sp.dn = xalloc((size_t)sp.n * sizeof *sp.dn);
	for (i = 0; derivs && i < m->norder; i++)
		if (sp.dof[m->order[i]] >= 0)
			sp.dn[sp.dof[m->order[i]]]++;
	for (i = 0; i < sp.n; i++) {
		sp.dlist[i] = xalloc((size_t)sp.dn[i] * sizeof(int) + 1);
		sp.dn[i] = 0;
	}
	for (i = 0; derivs && i < m->norder; i++) {
		int d = sp.dof[m->order[i]];
		if (d >= 0)
			sp.dlist[d][sp.dn[d]++] = m->order[i];
	}
	/* what a block, a derivative or a gate reads from another part */
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int at[2], a;
		at[0] = sp.of[i];
		at[1] = sp.dof[i];
		for (a = 0; a < 2; a++) {
			if (at[a] < 0)
				continue;
			for (j = 0; j < k->nin; j++) {
				int src = k->in[j].block;
				if (sp.of[src] >= 0 && sp.of[src] != at[a])
					sp.spill[src] = 1;
			}
			if (k->gate >= 0 && sp.of[k->gate] >= 0 &&
			    sp.of[k->gate] != at[a])
				sp.spill[k->gate] = 1;
		}
	}
	return sp;
}

/* The fields of the Signals struct: every spilled output and flag of
 * sp (per block; a block spilled by two functions appears once). */
static void
signals_fields(Buf *o, const Model *m, const Split *sp, unsigned char *done)
{
	Emit e = {0};
	int i, p;

	e.m = m;
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (!sp->spill || !sp->spill[i] || done[i])
			continue;
		done[i] = 1;
		if (b->kind == BK_ENABLEPORT || b->kind == BK_TRIGGERPORT) {
			buf_printf(o, "\tint %s_on; /* %s '%s' */\n", b->cname,
			           block_type(b->kind), b->path);
			if (b->kind == BK_ENABLEPORT && bk_enable_resets(b, "states"))
				buf_printf(o, "\tint %s_rst;\n", b->cname);
			continue;
		}
		for (p = 0; p < b->nout; p++)
			field(o, emit_signame(&e, i, p), b->out_width[p],
			      xprintf("%s '%s'", block_type(b->kind), b->path));
	}
}

/* The body of the outputs function, or of its part `part` of sp. */
static void
outputs_body(Buf *o, const Model *m, Emit *e, const Split *sp, int part)
{
	const char *const args[] = {"t", "x", "u", "p", "y", NULL};
	const char *const pargs[] = {"t", "x", "u", "p", "y", "s", NULL};
	Need n = sp->n ? sp->need : need_of(m, 0, m->lanes->of, ALLSTATES);
	Buf b = {0}, pruned = {0};
	Emit local;

	local = *e;
	local.b = &b;
	e = &local;
	e->major = 1;
	e->subst = 1;
	if (sp->n) {
		e->spill = sp->spill;
		blocks_range(e, &n, sp->from[part], sp->from[part + 1]);
	} else
		emit_blocks(e, &n);
	/* a reset flag that no state here reads */
	emit_prune(&pruned, b.s ? b.s : "");
	emit_body(o, emit_hits(m, pruned.s ? pruned.s : "", "x->tick_"),
	          sp->n ? pargs : args);
	free(pruned.s);
	free(b.s);
}

static void
outputs_c(Buf *o, const Model *m, Emit *e, const Split *sp, Files *f)
{
	int i;

	for (i = 0; i < sp->n; i++) {
		Buf *q = part_open(f, o, xprintf("/* Part %d of %d of %s_outputs. */",
		                   i + 1, sp->n, m->name),
		                   xprintf("%s_outputs_%d(double t, const %s_States *x, "
		                           "const %s_Inputs *u,\n    const %s_Params *p, "
		                           "%s_Outputs *y, %s_Signals *s)", m->name, i + 1,
		                           m->name, m->name, m->name, m->name, m->name));
		buf_puts(q, "{\n");
		outputs_body(q, m, e, sp, i);
		buf_puts(q, "}\n\n");
	}
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_outputs(double t, const %s_States "
	           "*x, const %s_Inputs *u,\n    const %s_Params *p, %s_Outputs "
	           "*y)\n{\n", m->name, m->name, m->name, m->name, m->name);
	if (sp->n) {
		emit_subst(o, "\t$_Signals s;\n\n", m->name);
		for (i = 0; i < sp->n; i++)
			emit_subst(o, xprintf("\t$_outputs_%d(t, x, u, p, y, &s);\n",
			           i + 1), m->name);
	} else
		outputs_body(o, m, e, sp, 0);
	buf_puts(o, "}\n\n");
}

/* The body of a derivatives function over the state blocks of `group`
 * (see need()), as a malloc'd string; with `major`, the function takes
 * the states at the step's start as xm beside the stage's x. */
static char *
derivs_body(const Model *m, Emit *e, int group, int major, const Split *sp,
            int part)
{
	const char *const args[] = {"t", "x", "u", "p", "dx", NULL};
	const char *const margs[] = {"t", "xm", "x", "u", "p", "dx", NULL};
	const char *const pargs[] = {"t", "xm", "x", "u", "p", "dx", "s", NULL};
	int parted = sp->n > 0;
	Need n = parted ? sp->need : need_of(m, 1, m->lanes->of, group);
	Buf b = {0}, out = {0};
	Emit local;
	int i, j, first, nd = parted ? sp->dn[part] : m->norder;
	char *r;

	local = *e;
	local.b = &b;
	e = &local;
	e->xm = major ? "xm->" : "x->";
	if (parted) {
		e->spill = sp->spill;
		first = !blocks_range(e, &n, sp->from[part], sp->from[part + 1]);
	} else
		first = !emit_blocks(e, &n);
	for (i = 0; i < nd; i++) {
		const Block *k = &m->blocks[parted ? sp->dlist[part][i] : m->order[i]];
		if (!k->nx || (group == NOTINLANES && emit_inlane(m, k)))
			continue;
		if (!first && !emit_big(m))
			buf_putc(&b, '\n');
		first = 0;
		buf_printf(&b, "\t/* %s '%s': derivatives */\n",
		           block_type(k->kind), k->path);
		if (block_ops[k->kind]->emit_pre)
			block_ops[k->kind]->emit_pre(e, k, 1);
		for (j = 0; j < k->nx; j++) {
			const char *x = e->x;
			e->x = "dx->";
			buf_printf(&b, "\t%s = ", emit_x(e, k, j));
			e->x = x;
			emit_deriv_el(e, k, j);
			buf_puts(&b, ";\n");
		}
	}
	{
		/* what only a major step reads (an Integrator's reset input) */
		Buf pruned = {0};
		emit_prune(&pruned, b.s ? b.s : "");
		emit_body(&out, pruned.s ? pruned.s : "",
		          parted ? pargs : major ? margs : args);
		free(pruned.s);
	}
	free(b.s);
	r = out.s;
	return r;   /* malloc'd: the caller frees it */
}

/* <m>_derivatives, and <m>_derivs, the static inline function the step
 * functions call: the same when there are no lane groups, else only the
 * blocks outside them (the lanes compute their own). */
static void
derivs_c(Buf *o, const Model *m, Emit *e, int rest, const Split *sp,
         Files *f)
{
	const Split whole = {0};
	const char *nm = m->name;
	int i;

	for (i = 0; i < sp->n; i++) {
		char *body = derivs_body(m, e, ALLSTATES, 1, sp, i);
		Buf *q = part_open(f, o, xprintf("/* Part %d of %d of %s_derivs. */",
		                   i + 1, sp->n, nm),
		                   xprintf("%s_derivs_%d(double t, const %s_States *xm, "
		                           "const %s_States *x,\n    const %s_Inputs *u, "
		                           "const %s_Params *p, %s_States *dx,\n    "
		                           "%s_Signals *s)", nm, i + 1, nm, nm, nm, nm, nm,
		                           nm));
		buf_puts(q, "{\n");
		buf_puts(q, body);
		free(body);
		buf_puts(q, "}\n\n");
	}
	if (rest || !m->lanes->ng) {
		char *body;
		emit_subst(o, "static inline BLOCKC_HOSTDEV void\n$_derivs(double t, "
		      "const $_States *xm, const $_States *x,\n    const $_Inputs *u, "
		      "const $_Params *p, $_States *dx)\n{\n", nm);
		if (sp->n) {
			emit_subst(o, "\t$_Signals s;\n\n", nm);
			for (i = 0; i < sp->n; i++)
				emit_subst(o, xprintf("\t$_derivs_%d(t, xm, x, u, p, dx, &s);\n",
				           i + 1), nm);
		} else {
			body = derivs_body(m, e, m->lanes->ng ? NOTINLANES : ALLSTATES, 1,
			                   &whole, 0);
			buf_puts(o, body);
			free(body);
		}
		buf_puts(o, "}\n\n");
	}
	emit_subst(o, "BLOCKC_HOSTDEV void\n$_derivatives(double t, const $_States *x, "
	      "const $_Inputs *u,\n    const $_Params *p, $_States *dx)\n{\n", nm);
	if (m->lanes->ng) {
		char *body = derivs_body(m, e, ALLSTATES, 0, &whole, 0);
		buf_puts(o, body);
		free(body);
	} else
		emit_subst(o, "\t$_derivs(t, x, x, u, p, dx);\n", nm);
	buf_puts(o, "}\n\n");
}

void
emit_projection(Emit *e, const Block *k)
{
	Buf *b = e->b;
	size_t before = b->len;

	if (!block_ops[k->kind]->emit_project)
		return;
	block_ops[k->kind]->emit_project(e, k);
	/* it appended to e->b, which is b */
	/* cppcheck-suppress knownConditionTrueFalse */
	if (b->len > before) {
		char *tail = xstrdup(b->s + before);
		Buf c = {0};
		b->len = before;
		b->s[before] = 0;
		emit_comment(&c, k);
		buf_puts(b, c.s);
		buf_puts(b, tail);
		free(c.s);
	}
}

/* Returns 1 if any block has limits to keep. */
static int
project_c(Buf *o, const Model *m, Emit *e)
{
	const char *const args[] = {"x", "p", NULL};
	Buf b = {0};
	Emit local;
	int i;

	local = *e;
	local.b = &b;
	e = &local;
	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].nx && !m->blocks[i].virt)
			emit_projection(e, &m->blocks[i]);
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_project(%s_States *x, const "
	           "%s_Params *p)\n{\n", m->name, m->name, m->name);
	emit_body(o, b.s ? b.s : "", args);
	buf_puts(o, "}\n\n");
	i = b.len > 0;
	free(b.s);
	return i;
}

/* ---- fixed-step methods --------------------------------------------------------- */

/* Appends the statements of text less the declarations "const double
 * NAME ..." (or "const int NAME", a flag) whose NAME no later kept
 * statement uses (a stage value that a
 * method's weights leave out, say), with the comment line just before a
 * dropped declaration.  A statement is a line, or the lines from one
 * ending in "= {" to one ending in "};". */
/* The statement st, "const double NAME[n] = {" with one element per line
 * and "};", with every element that no later statement reads (no
 * NAME[k] in el) made 0.0, so its computation goes; st itself when it
 * has another shape. */
static char *
unread_elements(char *st, const char *name, const Map *el)
{
	Buf b = {0};
	char *line, *next, *r;
	int k = 0, lines = 0, n;
	char tail[16];

	if (!strstr(st, "= {\n") ||
	    /* NOLINTNEXTLINE(cert-err34-c): the emitter's own text */
	    sscanf(strchr(st, '['), "[%d]%15s", &n, tail) != 2)
		return st;
	for (line = strchr(st, '\n'); line; line = strchr(line + 1, '\n'))
		lines++;
	if (lines != n + 1)   /* an element over several lines */
		return st;
	next = strchr(st, '\n') + 1;
	buf_printf(&b, "%.*s", (int)(next - st), st);
	for (k = 0; k < n; k++) {
		const char *key = xprintf("%s[%d]", name, k);
		line = next;
		next = strchr(line, '\n') + 1;
		if (map_get(el, key, strlen(key)) >= 0)
			buf_printf(&b, "%.*s", (int)(next - line), line);
		else
			buf_printf(&b, "\t\t0.0 /* not read */%s\n",
			           k + 1 < n ? "," : "");
	}
	buf_puts(&b, next);
	r = xstrdup(b.s);
	free(b.s);
	return r;
}

void
emit_prune(Buf *o, const char *text)
{
	char *copy = xstrdup(text), *c = copy;
	char **st = NULL;
	unsigned char *keep;
	Map used = {0}, whole = {0}, el = {0};
	int n = 0, cap = 0, i;

	while (*c) {
		char *start = c, *nl;
		for (;;) {
			nl = strchr(c, '\n');
			if (!nl) {
				nl = c + strlen(c);
				break;
			}
			if (nl - start >= 3 && strncmp(nl - 3, "= {", 3) == 0) {
				char *end = str_find(nl, "};\n");
				nl = end ? end + 2 : nl;
			}
			break;
		}
		if (n == cap)
			st = xrealloc_arr(st, (size_t)n, (size_t)(cap = cap ? 2 * cap : 64),
			                  sizeof *st);
		st[n++] = start;
		c = *nl ? nl + 1 : nl;
		*nl = 0;
	}
	/* backwards, with the set of names the kept statements use: `used`
	 * any use, `whole` a use other than NAME[<digits>], `el` those
	 * elements, as "NAME[k]" */
	keep = xalloc((size_t)n + 1);
	for (i = n - 1; i >= 0; i--) {
		const char *d = st[i] + strspn(st[i], "\t"), *t;
		char name[64];
		keep[i] = 1;
		if ((strncmp(d, "const double ", 13) == 0 &&
		     sscanf(d, "const double %63[A-Za-z0-9_]", name) == 1) ||
		    (strncmp(d, "const brt_", 10) == 0 &&
		     sscanf(d, "const brt_%*[A-Za-z0-9_] %63[A-Za-z0-9_]", name) == 1) ||
		    (strncmp(d, "const int ", 10) == 0 &&
		     sscanf(d, "const int %63[A-Za-z0-9_]", name) == 1))
			keep[i] = map_get(&used, name, strlen(name)) >= 0;
		if (!keep[i] || strncmp(d, "/*", 2) == 0)
			continue;
		if (strncmp(d, "const double ", 13) == 0 &&
		    map_get(&whole, name, strlen(name)) < 0) {
			st[i] = unread_elements(st[i], name, &el);
			d = st[i] + strspn(st[i], "\t");
		}
		for (t = d; *t;) {
			if (*t == '_' || (*t >= 'a' && *t <= 'z') || (*t >= 'A' && *t <= 'Z')) {
				const char *w = t, *k;
				size_t len;
				while (*t == '_' || (*t >= 'a' && *t <= 'z') ||
				       (*t >= 'A' && *t <= 'Z') || (*t >= '0' && *t <= '9'))
					t++;
				len = (size_t)(t - w);
				if (map_get(&used, w, len) < 0)
					map_put(&used, xstrndup(w, len), 1);
				for (k = t + (*t == '['); k > t && *k >= '0' && *k <= '9';)
					k++;
				if (k > t + 1 && *k == ']') {
					if (map_get(&el, w, (size_t)(k + 1 - w)) < 0)
						map_put(&el, xstrndup(w, (size_t)(k + 1 - w)), 1);
				} else if (map_get(&whole, w, len) < 0)
					map_put(&whole, xstrndup(w, len), 1);
			} else if (*t >= '0' && *t <= '9') {
				while (*t == '.' || (*t >= '0' && *t <= '9') ||
				       (*t >= 'a' && *t <= 'z') || (*t >= 'A' && *t <= 'Z'))
					t++;
			} else if (t[0] == '/' && t[1] == '*') {
				const char *e = str_find(t + 2, "*/");
				t = e ? e + 2 : t + strlen(t);
			} else
				t++;
		}
	}
	for (i = 0; i + 1 < n; i++) {
		const char *d = st[i] + strspn(st[i], "\t");
		if (strncmp(d, "/*", 2) == 0 && !keep[i + 1])
			keep[i] = 0;
	}
	for (i = 0; i < n; i++) {
		if (!keep[i])
			continue;
		if (!*st[i] && o->len >= 2 && o->s[o->len - 2] == '\n')
			continue;   /* no second blank line */
		buf_printf(o, "%s\n", st[i]);
	}
}

/* 1 if text holds name as a whole word. */
static int
mentions(const char *text, const char *name)
{
	size_t n = strlen(name);
	const char *s = text;
	while ((s = str_find(s, name)) != NULL) {
		int before = s == text ? ' ' : (unsigned char)s[-1];
		int after = (unsigned char)s[n];
		if (!(before == '_' || (before >= '0' && before <= '9') ||
		      (before >= 'a' && before <= 'z') ||
		      (before >= 'A' && before <= 'Z')) &&
		    !(after == '_' || (after >= '0' && after <= '9') ||
		      (after >= 'a' && after <= 'z') || (after >= 'A' && after <= 'Z')))
			return 1;
		s += n;
	}
	return 0;
}

/* Appends text as a block comment, one tab in, words wrapped so that no
 * line passes column 78. */
static void
blockcomment(Buf *o, const char *text)
{
	const char *s = text;
	int col = 11, first = 1;   /* the text starts at column 11 */

	buf_puts(o, "\t/* ");
	while (*s) {
		size_t n = strcspn(s, " ");
		if (!first && col + 1 + (int)n > 78) {
			buf_puts(o, "\n\t * ");
			col = 11;
		} else if (!first) {
			buf_putc(o, ' ');
			col++;
		}
		buf_printf(o, "%.*s", (int)n, s);
		col += (int)n;
		first = 0;
		s += n;
		while (*s == ' ')
			s++;
	}
	buf_puts(o, " */\n");
}

/* The stage time as an operand: "t" or "(t + 0.5 * h)". */
static char *
stagetext(Q c)
{
	Buf b = {0};
	char *r;
	rk_stagetime(&b, c);
	r = c.num ? xprintf("(%s)", b.s) : xstrdup(b.s);
	free(b.s);
	return r;
}

/* Appends the step of lane group gi: the state-independent signals that
 * drive it, at each stage time, gathered into one array per input; then
 * one loop over the lanes in which each block takes all its stages with
 * its states in scalar locals. */
/* Up to this many lanes, a lane's input is chosen on k rather than read
 * from an array. */
enum { LANE_CHOICE_MAX = 8 };

static void lanestep_raw(Buf *o, const Model *m, const Tableau *tb, int gi);

static void
lanestep(Buf *o, const Model *m, const Tableau *tb, int gi)
{
	Buf b = {0};
	lanestep_raw(&b, m, tb, gi);
	emit_prune(o, b.s);
	free(b.s);
}

static void
lanestep_raw(Buf *o, const Model *m, const Tableau *tb, int gi)
{
	const Lane *g = &m->lanes->g[gi];
	const Block *rep = &m->blocks[g->member[0]];
	Need n = need_of(m, 1, m->lanes->of, gi);
	Emit e = {0};
	Buf lb = {0}, *outer;
	int s, i, k, j, *same;
	char **texts;
	const char ***lanein;

	e.m = m;
	e.x = "x->";
	e.u = "u->";
	e.p = "p->";
	{
		Buf c = {0};
		buf_printf(&c, "%s ", block_type(rep->kind));
		members(&c, m, g, ", ");
		buf_puts(&c, ": driven by state-independent signals alone and read "
		             "by no derivative, each takes its whole step in lane k "
		             "of one loop");
		blockcomment(o, c.s);
		free(c.s);
	}
	/* The inputs at each stage time; a stage whose inputs are written
	 * exactly as an earlier one's (a Step depends on the step's start
	 * only) reuses that stage's array. */
	same = xalloc((size_t)tb->stages * sizeof *same);
	texts = xalloc((size_t)tb->stages * sizeof *texts);
	lanein = xalloc((size_t)tb->stages * sizeof *lanein);
	for (s = 0; s < tb->stages; s++) {
		Buf t = {0};
		int r;
		e.b = &t;
		e.t = stagetext(tb->c[s]);
		e.sfx = "@";
		emit_blocks(&e, &n);
		texts[s] = xstrdup(t.s ? t.s : "");
		free(t.s);
		e.b = o;
		same[s] = s;
		for (r = 0; r < s; r++)
			if (strcmp(texts[r], texts[s]) == 0) {
				same[s] = same[r];
				break;
			}
		if (same[s] != s)
			continue;
		e.sfx = xprintf("_g%ds%d", gi, s + 1);
		if (emit_blocks(&e, &n))
			buf_putc(o, '\n');
		/* Each input in lane k: one signal when every lane reads the
		 * same, a choice on k for a few lanes, else an array (a small
		 * array copied to the stack keeps clang from vectorising). */
		lanein[s] = xalloc((size_t)rep->nin * sizeof(char *) + 1);
		for (j = 0; j < rep->nin; j++) {
			const char **sig = xalloc((size_t)g->n * sizeof *sig);
			int alike = 1;
			for (k = 0; k < g->n; k++) {
				const Input *in = &m->blocks[g->member[k]].in[j];
				sig[k] = sigel(&e, in->block, in->port, 0);
				alike &= strcmp(sig[k], sig[0]) == 0;
			}
			if (alike)
				lanein[s][j] = sig[0];
			else if (g->n <= LANE_CHOICE_MAX) {
				Buf c = {0};
				for (k = 0; k + 1 < g->n; k++)
					buf_printf(&c, "k == %d ? %s : ", k, sig[k]);
				buf_printf(&c, "%s", sig[k]);
				lanein[s][j] = xprintf("(%s)", c.s);
				free(c.s);
			} else {
				buf_printf(o, "\tconst double %s_in%d%s[%d] = {", g->name, j,
				           e.sfx, g->n);
				for (k = 0; k < g->n; k++)
					buf_printf(o, "%s%s", k ? ", " : "", sig[k]);
				buf_puts(o, "};\n");
				lanein[s][j] = xprintf("%s_in%d%s[k]", g->name, j, e.sfx);
			}
		}
	}
	buf_printf(o, "\tfor (int k = 0; k < %d; k++) {\n", g->n);
	outer = o;
	o = &lb;
	for (i = 0; i < g->nx; i++)
		buf_printf(o, "\t\tconst double x%d = x->%s[%d][k];\n", i, g->name, i);
	e.lane = "k";
	for (s = 0; s < tb->stages; s++) {
		e.t = stagetext(tb->c[s]);
		e.sfx = xprintf("_g%ds%d", gi, same[s] + 1);
		e.lanein = (const char *const *)lanein[same[s]];
		e.xloc = s == 0 ? "x" : xprintf("s%d_", s + 1);
		{
			/* the stage's derivatives first, to see which stage states
			 * they read (a limited Integrator reads only x) */
			Buf d = {0};
			e.b = &d;
			for (i = 0; i < g->nx; i++) {
				buf_printf(&d, "\t\tconst double k%d_%d = ", s + 1, i);
				block_ops[rep->kind]->emit_deriv(&e, rep, i);
				buf_puts(&d, ";\n");
			}
			e.b = o;
			for (i = 0; s > 0 && i < g->nx; i++) {
				if (!mentions(d.s, xprintf("s%d_%d", s + 1, i)))
					continue;
				buf_printf(o, "\t\tconst double s%d_%d = x%d", s + 1, i, i);
				rk_wsum(o, tb->a[s], s, xprintf("_%d", i));
				buf_puts(o, ";\n");
			}
			buf_puts(o, d.s);
			free(d.s);
		}
	}
	for (i = 0; i < g->nx; i++) {
		buf_printf(o, "\t\tx->%s[%d][k] = x%d", g->name, i, i);
		rk_wsum(o, tb->b, tb->stages, xprintf("_%d", i));
		buf_puts(o, ";\n");
	}
	o = outer;
	buf_puts(o, lb.s);
	free(lb.s);
	buf_puts(o, "\t}\n");
}

static void
method_c(Buf *o, const Model *m, const Tableau *tb, const Field *f, int nf)
{
	const char *const args[] = {"t", "h", "x", "u", "p", NULL};
	Buf b = {0};
	int j, flat;

	buf_printf(o, "static BLOCKC_HOSTDEV void\n%s_step_%s(double t, double h,\n"
	           "    %s_States *BLOCKC_RESTRICT x,\n"
	           "    const %s_Inputs *BLOCKC_RESTRICT u,\n"
	           "    const %s_Params *BLOCKC_RESTRICT p)\n{\n",
	           m->name, tb->name, m->name, m->name, m->name);
	for (j = flat = 0; emit_big(m) && j < nf; j++)
		flat += f[j].n;
	if (nf > 0)
		rk_stages(&b, tb, f, nf, xprintf("%s_States", m->name),
		          xprintf("%s_derivs", m->name), 0, "", flat);
	for (j = 0; j < m->lanes->ng; j++) {
		if (j || nf)
			buf_putc(&b, '\n');
		lanestep(&b, m, tb, j);
	}
	emit_body(o, b.s ? b.s : "", args);
	buf_puts(o, "}\n\n");
	free(b.s);
}

static void
step_c(Buf *o, const Model *m, int limits)
{
	Field *f = xalloc((size_t)m->nblocks * sizeof *f + sizeof *f);
	int nf = 0, i;

	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].nx && !m->blocks[i].virt && !emit_inlane(m, &m->blocks[i])) {
			f[nf].cname = m->blocks[i].cname;
			f[nf++].n = m->blocks[i].nx;
		}
	for (i = 0; i < BRT_NMETHODS; i++)
		if (m->methods & 1u << i)
			method_c(o, m, &rk_tableaux[i], f, nf);
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_step(brt_Method method, double t, "
	           "double h, %s_States *x,\n    const %s_Inputs *u, const "
	           "%s_Params *p)\n{\n", m->name, m->name, m->name, m->name);
	if (m->memory)
		buf_printf(o, "\t%s_update(t, x, u, p);\n", m->name);
	rk_switch(o, m, "\t", "method", xprintf("%s_step_$(t, h, x, u, p);", m->name));
	if (limits)
		buf_printf(o, "\t%s_project(x, p);\n", m->name);
	buf_puts(o, "}\n\n");
}

static void
events_c(Buf *o, const Model *m, Emit *e)
{
	const char *const args[] = {"p", "times", "cap", NULL};
	Buf b = {0};
	Emit local;
	int i, n = 0;

	local = *e;
	local.b = &b;
	e = &local;
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (k->kind != BK_STEP || k->virt)
			continue;
		emit_comment(&b, k);
		buf_printf(&b, "\tif (n < cap)\n\t\ttimes[n] = %s;\n\tn++;\n",
		           emit_coef(e, k, 0, 0));
		n++;
	}
	if (n > 1)
		buf_puts(&b, "\t/* in increasing order */\n"
		             "\tfor (i = 1; i < n && i < cap; i++)\n"
		             "\t\tfor (j = i; j > 0 && times[j - 1] > times[j]; j--) {\n"
		             "\t\t\tdouble s = times[j];\n"
		             "\t\t\ttimes[j] = times[j - 1];\n"
		             "\t\t\ttimes[j - 1] = s;\n"
		             "\t\t}\n");
	buf_puts(&b, "\treturn n;\n");
	buf_printf(o, "BLOCKC_HOSTDEV int\n%s_events(const %s_Params *p, double "
	           "*times, int cap)\n{\n\tint n = 0;\n", m->name, m->name);
	if (n > 1)
		buf_puts(o, "\tint i, j;\n");
	buf_putc(o, '\n');
	emit_body(o, b.s, args);
	buf_puts(o, "}\n\n");
	free(b.s);
}


/* ---- structs and the descriptor ---------------------------------------------- */

static void
field(Buf *b, const char *name, int n, const char *what)
{
	if (n == 1)
		buf_printf(b, "\tdouble %s;", name);
	else
		buf_printf(b, "\tdouble %s[%d];", name, n);
	buf_printf(b, " /* %s */\n", what);
}

static int
rootports(const Model *m, BlockKind kind, const Block **out)
{
	/* by port number, document order within one: a counting sort, as a
	 * search per number costs blocks x ports on big diagrams */
	int *first, *next, *last, i, n = 0, p, maxp = 0;
	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].kind == kind && m->blocks[i].root &&
		    m->blocks[i].port > maxp)
			maxp = m->blocks[i].port;
	first = xalloc((size_t)(maxp + 2) * sizeof *first);
	last = xalloc((size_t)(maxp + 2) * sizeof *last);
	next = xalloc((size_t)m->nblocks * sizeof *next + 1);
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (b->kind != kind || !b->root || b->port < 1)
			continue;
		next[i] = -1;
		if (first[b->port])
			next[last[b->port]] = i;
		else
			first[b->port] = i + 1;   /* 0: none */
		last[b->port] = i;
	}
	/* ports 1, 2, ... up to the first number no block has */
	for (p = 1; p <= maxp && first[p]; p++)
		for (i = first[p] - 1; i >= 0; i = next[i])
			out[n++] = &m->blocks[i];
	return n;
}

static void
structs_h(Buf *o, const Model *m, const Block **ins, int nin,
          const Block **outs, int nout)
{
	int i, j, any = 0;
	const char *nm = m->name;

	buf_printf(o, "/* External inputs: each value holds at t0 and changes at "
	           "its rate. */\ntypedef struct {\n\tdouble t0;\n");
	for (i = 0; i < nin; i++) {
		int w = ins[i]->out_width[0];
		field(o, ins[i]->cname, w, xprintf("Inport '%s'", ins[i]->path));
		field(o, xprintf("%s_rate", ins[i]->cname), w,
		      xprintf("its rate of change, per second"));
	}
	buf_printf(o, "} %s_Inputs;\n\n/* Outputs, one per root Outport. */\n"
	           "typedef struct {\n", nm);
	for (i = 0; i < nout; i++)
		field(o, outs[i]->cname, outs[i]->in[0].width,
		      xprintf("Outport '%s'", outs[i]->path));
	if (!nout)
		buf_puts(o, "\tdouble none; /* the model has no outputs */\n");
	buf_printf(o, "} %s_Outputs;\n\n/* %s */\ntypedef struct {\n", nm,
	           m->memory ? "Continuous states, then memory." : "Continuous states.");
	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].nx && !m->blocks[i].virt && !emit_inlane(m, &m->blocks[i])) {
			field(o, m->blocks[i].cname, m->blocks[i].nx,
			      xprintf("%s '%s'", block_type(m->blocks[i].kind),
			              m->blocks[i].path));
			any = 1;
		} else if (m->blocks[i].nx && emit_inlane(m, &m->blocks[i]) &&
		           m->lanes->k[i] == 0) {
			const Lane *g = &m->lanes->g[m->lanes->of[i]];
			Buf c = {0};
			buf_printf(&c, "%s ", block_type(m->blocks[i].kind));
			members(&c, m, g, ", ");
			buf_puts(&c, ", by [state][lane]:");
			blockcomment(o, c.s);
			free(c.s);
			buf_printf(o, "\tdouble %s[%d][%d];\n", g->name, g->nx, g->n);
			any = 1;
		}
	if (m->memory) {
		buf_printf(o, "\t/* memory: set at major steps only (%s_update), "
		           "read at the stages */\n", m->name);
		field(o, "tick_", 1, "major steps taken: the discrete rates' clock");
		for (i = 0; i < m->nblocks; i++) {
			const Block *k = &m->blocks[i];
			if (k->nd)
				field(o, xprintf("%s_m", k->cname), k->nd,
				      xprintf("%s '%s', memory", block_type(k->kind),
				              k->path));
			for (j = 0; emit_stored(k) && j < k->nout; j++)
				field(o, emit_heldname(k, j), k->out_width[j],
				      xprintf("%s '%s', output%s held", block_type(k->kind),
				              k->path, k->nout > 1 ? xprintf(" %d", j + 1)
				              : ""));
		}
		any = 1;
	}
	if (!any)
		buf_puts(o, "\tdouble none; /* the model has no continuous states "
		            "*/\n");
	buf_printf(o, "} %s_States;\n\n/* Parameters: tunable ones first, then "
	           "coefficients derived from them. */\ntypedef struct {\n", nm);
	any = 0;
	for (i = 0; i < m->nparams; i++)
		if (m->params[i].tunable) {
			field(o, m->params[i].cname, value_len(&m->params[i].value),
			      xprintf("param '%s'", m->params[i].name));
			any = 1;
		}
	for (i = 0; i < m->nblocks; i++)
		for (j = 0; j < m->blocks[i].ncoef; j++) {
			const Coef *c = &m->blocks[i].coef[j];
			if (!c->derived)
				continue;
			field(o, c->name, c->n, xprintf("%s '%s', derived",
			      block_type(m->blocks[i].kind), m->blocks[i].path));
			any = 1;
		}
	for (i = 0; i < m->lanes->ng; i++) {
		const Lane *g = &m->lanes->g[i];
		const Block *rep = &m->blocks[g->member[0]];
		for (j = 0; j < rep->ncoef; j++)
			if (block_ops[rep->kind]->dcoefs & 1u << j) {
				buf_printf(o, "\tdouble %s_%s[%d][%d]; /* [element][lane] of "
				           "%s */\n", g->name,
				           rep->coef[j].name + strlen(rep->cname) + 1,
				           rep->coef[j].n, g->n, g->name);
				any = 1;
			}
	}
	if (!any)
		buf_puts(o, "\tdouble none; /* the model has no tunable parameters "
		            "*/\n");
	buf_printf(o, "} %s_Params;\n\n", nm);
}

static void
fields_c(Buf *o, const Model *m, const char *what, const char *type,
         const char **names, const char **cnames, const char **paths,
         const int *widths, int n, int rates)
{
	int i;
	if (!n)
		return;
	buf_printf(o, "static const brt_Field %s_%s_fields[] = {\n", m->name, what);
	for (i = 0; i < n; i++) {
		buf_printf(o, "\t{\"%s\", \"%s\", offsetof(%s, %s), ", names[i],
		           paths[i], type, cnames[i]);
		if (rates)
			buf_printf(o, "offsetof(%s, %s_rate), ", type, cnames[i]);
		else
			buf_puts(o, "0, ");
		buf_printf(o, "%d},\n", widths[i]);
	}
	buf_puts(o, "};\n\n");
}

static void
descriptor_c(Buf *o, const Model *m, const Block **ins, int nin,
             const Block **outs, int nout)
{
	const char *nm = m->name;
	int n = m->nblocks + m->nparams + nin + nout + 1, i, k, nx = 0;
	const char **names = xalloc((size_t)n * sizeof *names);
	const char **cnames = xalloc((size_t)n * sizeof *cnames);
	const char **paths = xalloc((size_t)n * sizeof *paths);
	int *widths = xalloc((size_t)n * sizeof *widths);
	int counts[4];

	for (i = 0; i < nin; i++) {
		names[i] = ins[i]->label;
		cnames[i] = ins[i]->cname;
		paths[i] = ins[i]->path;
		widths[i] = ins[i]->out_width[0];
	}
	fields_c(o, m, "input", xprintf("%s_Inputs", nm), names, cnames, paths,
	         widths, nin, 1);
	counts[0] = nin;
	for (i = 0; i < nout; i++) {
		names[i] = outs[i]->label;
		cnames[i] = outs[i]->cname;
		paths[i] = outs[i]->path;
		widths[i] = outs[i]->in[0].width;
	}
	fields_c(o, m, "output", xprintf("%s_Outputs", nm), names, cnames, paths,
	         widths, nout, 0);
	counts[1] = nout;
	for (i = k = 0; i < m->nblocks; i++)
		if (m->blocks[i].nx && !m->blocks[i].virt && !emit_inlane(m, &m->blocks[i])) {
			names[k] = m->blocks[i].label;
			cnames[k] = m->blocks[i].cname;
			paths[k] = m->blocks[i].path;
			widths[k++] = m->blocks[i].nx;
			nx += m->blocks[i].nx;
		} else if (m->blocks[i].nx && emit_inlane(m, &m->blocks[i]) &&
		           m->lanes->k[i] == 0) {
			const Lane *g = &m->lanes->g[m->lanes->of[i]];
			Buf p = {0};
			members(&p, m, g, " ");
			names[k] = cnames[k] = g->name;
			paths[k] = xstrdup(p.s);
			free(p.s);
			widths[k++] = g->nx * g->n;
			nx += g->nx * g->n;
		}
	fields_c(o, m, "state", xprintf("%s_States", nm), names, cnames, paths,
	         widths, k, 0);
	counts[2] = k;
	for (i = k = 0; i < m->nparams; i++)
		if (m->params[i].tunable) {
			names[k] = m->params[i].name;
			cnames[k] = m->params[i].cname;
			paths[k] = "";
			widths[k++] = value_len(&m->params[i].value);
		}
	fields_c(o, m, "tunable", xprintf("%s_Params", nm), names, cnames, paths,
	         widths, k, 0);
	counts[3] = k;

	/* the casts make the file valid C++ too, for nvcc (--target cuda) */
	emit_subst(o,
	    "static void default_params_(void *p)\n"
	    "    { $_default_params(($_Params *)p); }\n"
	    "static void derive_params_(void *p)\n"
	    "    { $_derive_params(($_Params *)p); }\n"
	    "static void init_(void *x, const void *p)\n"
	    "    { $_init(($_States *)x, (const $_Params *)p); }\n"
	    "static void outputs_(double t, const void *x, const void *u,\n"
	    "    const void *p, void *y)\n"
	    "    { $_outputs(t, (const $_States *)x, (const $_Inputs *)u,\n"
	    "    (const $_Params *)p, ($_Outputs *)y); }\n"
	    "static void derivatives_(double t, const void *x, const void *u,\n"
	    "    const void *p, void *dx)\n"
	    "    { $_derivatives(t, (const $_States *)x, (const $_Inputs *)u,\n"
	    "    (const $_Params *)p, ($_States *)dx); }\n"
	    "static void step_(brt_Method m, double t, double h, void *x,\n"
	    "    const void *u, const void *p)\n"
	    "    { $_step(m, t, h, ($_States *)x, (const $_Inputs *)u,\n"
	    "    (const $_Params *)p); }\n"
	    "static void project_(void *x, const void *p)\n"
	    "    { $_project(($_States *)x, (const $_Params *)p); }\n"
	    "static int events_(const void *p, double *times, int cap)\n"
	    "    { return $_events((const $_Params *)p, times, cap); }\n",
	    nm);
	if (m->memory)
		emit_subst(o,
		    "static void update_(double t, void *x, const void *u, const void *p)\n"
		    "    { $_update(t, ($_States *)x, (const $_Inputs *)u,\n"
		    "    (const $_Params *)p); }\n", nm);
	buf_putc(o, '\n');
	buf_printf(o, "const brt_Model %s_model = {\n\t\"%s\",\n\t\"%s\",\n"
	           "\t%s,\n\t", nm, nm, m->hash, rk_tableaux[m->method].enumname);
	buf_double(o, m->step);
	buf_puts(o, ",\n\t");
	buf_double(o, m->stop);
	buf_printf(o, ",\n\tsizeof(%s_Inputs), sizeof(%s_Outputs), "
	           "sizeof(%s_States), sizeof(%s_Params),\n", nm, nm, nm, nm);
	buf_printf(o, "\t%d, %s,\n", counts[0],
	           counts[0] ? xprintf("%s_input_fields", nm) : "NULL");
	buf_printf(o, "\t%d, %s,\n", counts[1],
	           counts[1] ? xprintf("%s_output_fields", nm) : "NULL");
	buf_printf(o, "\t%d, %s,\n\t%d,\n", counts[2],
	           counts[2] ? xprintf("%s_state_fields", nm) : "NULL", nx);
	buf_printf(o, "\t%d, %s,\n", counts[3],
	           counts[3] ? xprintf("%s_tunable_fields", nm) : "NULL");
	buf_puts(o, "\tdefault_params_,\n\tderive_params_,\n\tinit_,\n"
	            "\toutputs_,\n\tderivatives_,\n\tstep_,\n\tproject_,\n"
	            "\tevents_,\n");
	buf_printf(o, "\t%s,\n\t%d,\n\t", m->memory ? "update_" : "NULL",
	           m->nrates > 0);
	rk_mask(o, m->methods);
	buf_puts(o, ",\n};\n");
}

const char *
emit_basename(const char *path)
{
	const char *s = path ? strrchr(path, '/') : NULL;
	return s ? s + 1 : path ? path : "?";
}

static void
header(Buf *o, const Model *m, const Block **ins, int nin,
       const Block **outs, int nout)
{
	const char *nm = m->name;
	char *guard = xprintf("%s_H", nm);
	char *g;

	for (g = guard; *g; g++)
		if (*g >= 'a' && *g <= 'z')
			*g = (char)(*g - 'a' + 'A');
	buf_printf(o, "/*\n * %s.h - generated by blockc from %s.\n * Edit the "
	           "diagram, not this file.\n */\n#ifndef %s\n#define %s\n\n"
	           "#include \"brt_model.h\"\n\n", nm, emit_basename(m->file), guard,
	           guard);
	structs_h(o, m, ins, nin, outs, nout);
	emit_subst(o,
	    "BLOCKC_HOSTDEV void $_default_params($_Params *p);\n"
	    "BLOCKC_HOSTDEV void $_derive_params($_Params *p);\n"
	    "BLOCKC_HOSTDEV void $_init($_States *x, const $_Params *p);\n"
	    "BLOCKC_HOSTDEV void $_outputs(double t, const $_States *x,\n"
	    "    const $_Inputs *u, const $_Params *p, $_Outputs *y);\n"
	    "BLOCKC_HOSTDEV void $_derivatives(double t, const $_States *x,\n"
	    "    const $_Inputs *u, const $_Params *p, $_States *dx);\n"
	    "BLOCKC_HOSTDEV void $_step(brt_Method method, double t, double h,\n"
	    "    $_States *x, const $_Inputs *u, const $_Params *p);\n"
	    "BLOCKC_HOSTDEV void $_project($_States *x, const $_Params *p);\n"
	    "BLOCKC_HOSTDEV int $_events(const $_Params *p, double *times, "
	    "int cap);\n", nm);
	if (m->memory)
		emit_subst(o, "BLOCKC_HOSTDEV void $_update(double t, $_States *x, "
		           "const $_Inputs *u,\n    const $_Params *p);\n", nm);
	emit_subst(o, "\nextern const brt_Model $_model;\n\n#endif\n", nm);
}

/* Column after text[from..to) when it starts at column col (tabs are 8). */
static int
column(const char *s, const char *end, int col)
{
	for (; s < end; s++)
		col = *s == '\t' ? (col / 8 + 1) * 8 : col + 1;
	return col;
}

/* Appends text with every line longer than 80 columns broken before a
 * ' + ', ' - ', ' || ', ' ? ' or ' : ' (or after a ', ') outside
 * parentheses, continuation lines indented four more columns.  Comments
 * and strings stay whole. */
void
emit_wrap(Buf *out, const char *text)
{
	const char *line = text;
	int macro = 0;   /* the line continues a preprocessor line */

	while (*line) {
		const char *end = strchr(line, '\n'), *s, *brk = NULL, *start = line;
		int depth = 0, ind, keep;
		if (!end)
			end = line + strlen(line);
		keep = macro || line[0] == '#';
		macro = keep && end > line && end[-1] == '\\';
		if (column(line, end, 0) <= 80 || memchr(line, '"', (size_t)(end - line)) ||
		    strncmp(line + strspn(line, "\t"), "/*", 2) == 0 || line[0] == ' ' ||
		    keep) {
			buf_printf(out, "%.*s\n", (int)(end - line), line);
			line = *end ? end + 1 : end;
			continue;
		}
		ind = (int)strspn(line, "\t");
		for (s = line; s < end; s++) {
			if (s[0] == '/' && s[1] == '*')
				break;   /* a trailing comment stays whole */
			if (*s == '(' || *s == '[' || *s == '{')
				depth++;
			else if (*s == ')' || *s == ']' || *s == '}')
				depth--;
			if (depth <= 1 && s > start &&
			    (strncmp(s, " + ", 3) == 0 || strncmp(s, " - ", 3) == 0 ||
			     strncmp(s, " || ", 4) == 0 || strncmp(s, " : ", 3) == 0 ||
			     strncmp(s, " ? ", 3) == 0))
				brk = s;
			else if (depth <= 1 && strncmp(s, ", ", 2) == 0)
				brk = s + 1;
			if (brk && column(start, s, start == line ? 0 : ind * 8 + 4) > 78) {
				buf_printf(out, "%.*s\n%.*s    ", (int)(brk - start), start,
				           ind, line);
				start = brk + (*brk == ' ');
				brk = NULL;
			}
		}
		buf_printf(out, "%.*s\n", (int)(end - start), start);
		line = *end ? end + 1 : end;
	}
}

/* The single-process sources: <m>.h into h, <m>.c into c and, with
 * f->nfiles part files, the private header into priv (the part files
 * are f's afterwards). */
static void
sources(const Model *m, Buf *h, Buf *c, Buf *priv, Files *f)
{
	Emit e = {0};
	Buf *data = f->nfiles ? priv : c;
	const Block **ins = xalloc((size_t)m->nblocks * sizeof *ins + 1);
	const Block **outs = xalloc((size_t)m->nblocks * sizeof *outs + 1);
	Split osp, dsp;
	int nin = rootports(m, BK_INPORT, ins);
	int nout = rootports(m, BK_OUTPORT, outs);
	int i, rest = 0;

	e.m = m;
	e.t = "t";
	e.x = "x->";
	e.u = "u->";
	e.p = "p->";
	header(h, m, ins, nin, outs, nout);
	buf_printf(c, "/*\n * %s.c - generated by blockc from %s.\n * Edit the "
	           "diagram, not this file.\n */\n#include <math.h>\n"
	           "#include <stddef.h>\n\n#include \"%s.h\"\n", m->name,
	           emit_basename(m->file), m->name);
	if (f->nfiles) {
		buf_printf(c, "#include \"%s_private.h\"\n", m->name);
		buf_printf(priv, "/*\n * %s_private.h - generated by blockc from %s: "
		           "what %s.c and its\n * part files %s_part1.c ... %s_part%d.c "
		           "share.  Edit the diagram, not\n * this file.\n */\n"
		           "#ifndef %s_PRIVATE_H\n#define %s_PRIVATE_H\n\n"
		           "#include <math.h>\n#include <stddef.h>\n\n#include "
		           "\"%s.h\"\n", m->name, emit_basename(m->file), m->name,
		           m->name, m->name, f->nfiles, m->name, m->name, m->name);
	}
	emit_includes(data, m);
	buf_putc(data, '\n');
	{
		Need on = need_of(m, 0, m->lanes->of, ALLSTATES);
		Need dn = need_of(m, 1, m->lanes->of, ALLSTATES);
		Buf fl = {0};
		unsigned char *done = xalloc((size_t)m->nblocks + 1);
		osp = split_plan(m, &on, 0);
		dsp = split_plan(m, &dn, 1);
		Split usp = {0};
		usp.spill = (unsigned char *)update_spill(m);
		signals_fields(&fl, m, &osp, done);
		signals_fields(&fl, m, &dsp, done);
		signals_fields(&fl, m, &usp, done);
		if (osp.n || dsp.n || usp.spill) {
			buf_printf(data, "/* The signals that one part of a function computes "
			           "and a later part reads\n * (%s_outputs, %s_derivs, "
			           "%s_update). */\ntypedef struct {\n%s} %s_Signals;\n\n",
			           m->name, m->name, m->name, fl.s ? fl.s : "\tint none;\n",
			           m->name);
		}
		free(fl.s);
	}
	params_c(c, m, f);
	init_c(c, m, &e, f);
	outputs_c(c, m, &e, &osp, f);
	if (m->memory)
		update_c(c, m, &e, f);
	for (i = 0; i < m->nblocks; i++)
		rest |= m->blocks[i].nx > 0 && !m->blocks[i].virt &&
		        !emit_inlane(m, &m->blocks[i]);
	derivs_c(c, m, &e, rest, &dsp, f);
	step_c(c, m, project_c(c, m, &e));
	events_c(c, m, &e);
	descriptor_c(c, m, ins, nin, outs, nout);
	if (f->nfiles) {
		buf_printf(priv, "\n/* The parts of the functions, in the part "
		           "files. */\n%s\n#endif\n", f->protos.s ? f->protos.s : "");
		free(f->protos.s);
	}
}

void
emit_c_sources(const Model *m, Buf *h, Buf *c)
{
	Files none = {0};
	sources(m, h, c, NULL, &none);
}

/* The part files of f, nfiles of them: its parts in order, cut where
 * the files come nearest to equal sizes; a file without parts still
 * declares something, as a C file must. */
static void
part_files(const Model *m, Files *f, Buf *file)
{
	size_t total = 0, done = 0;
	int i, k = 0;

	for (i = 0; i < f->n; i++)
		total += f->part[i].len;
	for (k = 0; k < f->nfiles; k++)
		buf_printf(&file[k], "/*\n * %s_part%d.c - generated by blockc from "
		           "%s: part %d of %d of the\n * model's functions (see "
		           "%s.c).  Edit the diagram, not this file.\n */\n"
		           "#include \"%s_private.h\"\n\n", m->name, k + 1,
		           emit_basename(m->file), k + 1, f->nfiles, m->name, m->name);
	for (i = k = 0; i < f->n; i++) {
		/* file k takes the parts that end before (k + 1) / nfiles of all */
		while (k + 1 < f->nfiles &&
		       done >= total / (size_t)f->nfiles * (size_t)(k + 1))
			k++;
		buf_puts(&file[k], f->part[i].s);
		done += f->part[i].len;
		free(f->part[i].s);
	}
	for (k = 0; k < f->nfiles; k++)
		if (!strstr(file[k].s, "BLOCKC_HOSTDEV void\n"))
			buf_printf(&file[k], "/* (no part fell here) */\n"
			           "typedef int %s_part%d_empty;\n", m->name, k + 1);
}

int
emit_files(const char *outdir, int n, const char *const *names, Buf *texts)
{
	const char **paths = xalloc((size_t)n * sizeof *paths);
	Buf *data = xalloc((size_t)n * sizeof *data);
	int i, ok;

	for (i = 0; i < n; i++) {
		paths[i] = xprintf("%s/%s", outdir, names[i]);
		emit_wrap(&data[i], texts[i].s ? texts[i].s : "");
		free(texts[i].s);
	}
	ok = write_files_atomic(n, paths, data);
	for (i = 0; i < n; i++)
		free(data[i].s);
	return ok;
}

static int
emit(const Model *m, const char *outdir, const EmitOptions *opt)
{
	Buf t[2] = {{0}, {0}};

	if (opt && opt->parts > 0) {
		Files f = {0};
		int n = opt->parts + 3, i;
		Buf *texts = xalloc((size_t)n * sizeof *texts);
		const char **names = xalloc((size_t)n * sizeof *names);
		f.nfiles = opt->parts;
		sources(m, &texts[0], &texts[1], &texts[2], &f);
		part_files(m, &f, &texts[3]);
		names[0] = xprintf("%s.h", m->name);
		names[1] = xprintf("%s.c", m->name);
		names[2] = xprintf("%s_private.h", m->name);
		for (i = 0; i < opt->parts; i++)
			names[3 + i] = xprintf("%s_part%d.c", m->name, i + 1);
		return emit_files(outdir, n, names, texts);
	}
	const char *names[2];

	(void)opt;
	emit_c_sources(m, &t[0], &t[1]);
	names[0] = xprintf("%s.h", m->name);
	names[1] = xprintf("%s.c", m->name);
	return emit_files(outdir, 2, names, t);
}

const Backend backend_c = {"c", emit};
