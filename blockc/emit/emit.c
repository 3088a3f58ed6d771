/*
 * emit.c - the emitter every backend shares: how block code reads its
 * operands (signals, states, memory, coefficients, inputs) and where
 * each lives, the outputs and derivatives of the blocks a function
 * needs, the memory update of a major step, the pruning of what no
 * statement reads, and the files' line wrapping and writing.
 *
 * A block's code is written once, in blocks*.c, through Emit; a backend
 * (emit_c.c, emit_mpi.c, emit_batch.c) only sets the access prefixes in
 * Emit and decides which functions hold which blocks.  Assumes a sorted
 * model whose lanes are found (lanes.c).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "../blocks/blocklib.h"
#include "emit.h"
#include "../../runtime/brt_model.h"

void
emit_subst(Buf *o, const char *tmpl, const char *name)
{
	for (; *tmpl; tmpl++)
		if (*tmpl == '$')
			buf_puts(o, name);
		else
			buf_putc(o, *tmpl);
}

/* 1 if m's functions may be split: it has more than FUSE_MAX blocks,
 * or blockc --split-blocks says so.  Such a model has no lane groups,
 * whose loops would need their own parts. */
int
emit_big(const Model *m)
{
	return m->split > 0 || (m->split == 0 && m->nblocks > FUSE_MAX);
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
emit_sigdef(const Emit *e, int block, int port)
{
	const Block *b = &e->m->blocks[block];
	const char *sfx = e->sfx ? e->sfx : "";
	const char *s = e->spill && e->spill[block] ? "s->" : "";
	emit_read_root(e, s);
	if (b->nout == 1)
		return xprintf("%s%s_y%s", s, b->cname, sfx);
	return xprintf("%s%s_y%d%s", s, b->cname, port + 1, sfx);
}

const char *
emit_signame(const Emit *e, int block, int port)
{
	const char *name = emit_sigdef(e, block, port);
	emit_read(e, name, -1);
	return name;
}

const char *
emit_sigel(const Emit *e, int block, int port, int i)
{
	const Block *b = &e->m->blocks[block];
	const char *name = emit_sigdef(e, block, port);
	if (b->out_width[port] == 1) {
		emit_read(e, name, -1);
		return name;
	}
	emit_read(e, name, i);
	return xprintf("%s[%d]", name, i);
}

const char *
emit_in(Emit *e, const Block *b, int port, int i)
{
	const Input *in = &b->in[port];
	if (e->lane && emit_inlane(e->m, b)) {
		int k;
		for (k = 0; e->laneref && k < e->nlaneref[port]; k++)
			emit_read(e, e->laneref[port][k].name, e->laneref[port][k].el);
		return e->lanein[port];
	}
	return emit_sigel(e, in->block, in->port, in->width == 1 ? 0 : i);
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
	return (e->store ? e->store : &storage_structs)->state(e, b, i);
}

const char *
emit_xmajor(Emit *e, const Block *b, int i)
{
	Emit m = *e;
	m.x = e->xm ? e->xm : e->x;
	return emit_x(&m, b, i);
}

/* ---- the model's structs: storage_structs ----------------------------- */

static const char *
structs_state(const Emit *e, const Block *b, int i)
{
	const char *x = e->x;
	emit_read_root(e, x);
	if (emit_inlane(e->m, b))
		return xprintf("%s%s[%d][%d]", x,
		               e->m->lanes->g[e->m->lanes->of[b->index]].name, i,
		               e->m->lanes->k[b->index]);
	if (b->nx == 1)
		return xprintf("%s%s", x, b->cname);
	return xprintf("%s%s[%d]", x, b->cname, i);
}

static const char *
structs_coef(const Emit *e, const Block *b, const Coef *k, int i)
{
	(void)b;
	if (!k->derived)
		return NULL;
	emit_read_root(e, e->p);
	return k->n == 1 ? xprintf("%s%s", e->p, k->name)
	                 : xprintf("%s%s[%d]", e->p, k->name, i);
}

static const char *
structs_mem(const Emit *e, const char *member)
{
	emit_read_root(e, e->xm ? e->xm : e->x);
	return xprintf("%s%s", e->xm ? e->xm : e->x, member);
}

const Storage storage_structs = {structs_state, structs_coef, structs_mem};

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
	if ((r = (e->store ? e->store : &storage_structs)->coef(e, b, k, i)))
		return r;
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
	emit_read_root(e, e->u);
	return xprintf("(%s%s%s + (%s - %st0) * %s%s_rate%s)", e->u, b->cname,
	               idx, emit_time(e), e->u, e->u, b->cname, idx);
}

const char *
emit_time(Emit *e)
{
	emit_read(e, "t", -1);
	if (e->stageh)
		emit_read(e, "h", -1);
	return e->t;
}

const char *
emit_tmajor(Emit *e)
{
	emit_read_root(e, e->u);
	return xprintf("%st0", e->u);
}

const char *
emit_heldname(const Block *b, int port)
{
	if (b->nout == 1)
		return xprintf("%s_h", b->cname);
	return xprintf("%s_h%d", b->cname, port + 1);
}

/* The name of the flag that EnablePort or TriggerPort g sets. */
static const char *
gatedef(const Emit *e, const Block *g)
{
	if (e->spill && e->spill[g->index])
		emit_read(e, "s", -1);
	return xprintf("%s%s_on%s", e->spill && e->spill[g->index] ? "s->" : "",
	               g->cname, e->sfx ? e->sfx : "");
}

const char *
emit_gatename(const Emit *e, const Block *g)
{
	const char *name = gatedef(e, g);
	emit_read(e, name, -1);
	return name;
}

/* The name of the reset flag of EnablePort g: "<g>_rst". */
static const char *
rstdef(const Emit *e, const Block *g)
{
	if (e->spill && e->spill[g->index])
		emit_read(e, "s", -1);
	return xprintf("%s%s_rst", e->spill && e->spill[g->index] ? "s->" : "",
	               g->cname);
}

/* The reset flag of EnablePort g, read. */
static const char *
rstname(const Emit *e, const Block *g)
{
	const char *name = rstdef(e, g);
	emit_read(e, name, -1);
	return name;
}

/* The hit flag of rate r, read (emit_hitname). */
static const char *
hitref(const Emit *e, int r)
{
	const char *h = emit_hitname(e->m, r);
	if (h)
		emit_read(e, h, -1);
	return h;
}

/* Appends the start of the statement that defines name, an output or
 * flag of block k: "const <type> name = ", or "name = " where k's live
 * in the Signals struct; define_end ends it. */
static void
define(Emit *e, const Block *k, const char *type, const char *name)
{
	if (e->spill && e->spill[k->index]) {
		buf_printf(e->b, "\t%s = ", name);
		return;
	}
	emit_decl(e);
	buf_printf(e->b, "\tconst %s %s = ", type, name);
}

/* Ends what define started, with ";". */
static void
define_end(Emit *e, const Block *k, const char *name)
{
	buf_puts(e->b, ";\n");
	if (!(e->spill && e->spill[k->index]))
		emit_decl_end(e, name);
}

/* The innermost EnablePort around b that resets `what` ("states",
 * "outputs") when it disables, or NULL. */
static const Block *
resetgate(const Model *m, const Block *b, const char *what)
{
	int g;
	for (g = b->gate; g >= 0; g = m->blocks[g].gate)
		if (BK_ENABLING(m->blocks[g].kind) &&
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
		if (BK_ENABLING(m->blocks[g].kind) &&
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
	return (e->store ? e->store : &storage_structs)->mem(e, member);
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

void
emit_wsum(Emit *e, const Q *w, int nw, const char *after)
{
	int j;
	emit_read(e, "h", -1);
	for (j = 0; j < nw; j++)
		if (w[j].num)
			emit_read(e, xprintf("k%d%s", j + 1, after), -1);
	rk_wsum(e->b, w, nw, after);
}

/* ---- pieces of the source ------------------------------------------------------ */

/* text as it may stand in a C comment: printable ASCII only (others
 * become '?'), and no slash beside a star (which would end the comment,
 * or open one inside it): such a '/' becomes '|'. */
static const char *
comment_text(const char *text)
{
	char *c = xprintf("%s", text), *q;
	for (q = c; *q; q++)
		if (*q < ' ' || *q > '~')
			*q = '?';
	for (q = c; *q; q++)
		if (*q == '/' && ((q > c && q[-1] == '*') || q[1] == '*'))
			*q = '|';
	return c;
}

/* The comment of block k, with its rate when it has a discrete one. */
void
emit_comment_at(Buf *b, const Model *m, const Block *k)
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
	if (k->raw && k->raw->note)   /* "(cz1: CZ1, nd)", no comment's end */
		buf_printf(&r, " (%s)", comment_text(k->raw->note));
	buf_printf(b, "\t/* %s '%s'%s: %.*s */\n", block_type(k->kind), k->path,
	           r.s ? r.s : "", len, f);
	free(r.s);
}

void
emit_comment(Buf *b, const Block *k)
{
	emit_comment_at(b, NULL, k);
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
	if (!e->major && emit_held(b)) {
		buf_puts(e->b, held);
		return;
	}
	hit = emit_hitname(e->m, b->rate);
	/* in an enabled or triggered subsystem: whether it runs, and what
	 * it gives while disabled */
	on = b->gate >= 0 ? emit_gatename(e, &e->m->blocks[b->gate]) : NULL;
	off = resetgate(e->m, b, "outputs") ? "0.0" : held;
	if (!e->major || !hit) {
		/* every stage of an enabled one, or a major step without a
		 * rate to hit: at the first major step disabled, its states
		 * stopped where the last enabled step left them, and so its
		 * outputs, which then hold */
		if (on && e->major && off == held && !emit_held(b) &&
		    BK_ENABLING(e->m->blocks[b->gate].kind))
			on = xprintf("(%s || %s)", on, gate_was(e, b));
		if (on)
			buf_printf(e->b, "%s ? (", on);
		block_ops[b->kind]->emit_output(e, b, p, i);
		if (on)
			buf_printf(e->b, ") : %s", off);
		return;
	}
	hit = hitref(e, b->rate);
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

void
emit_derivs(Emit *e, const Block *k, const char *dx)
{
	const char *x = e->x;
	int j;

	buf_printf(e->b, "\t/* %s '%s': derivatives */\n", block_type(k->kind),
	           k->path);
	if (block_ops[k->kind]->emit_pre)
		block_ops[k->kind]->emit_pre(e, k, 1);
	for (j = 0; j < k->nx; j++) {
		e->x = dx;
		buf_printf(e->b, "\t%s = ", emit_x(e, k, j));
		e->x = x;
		emit_deriv_el(e, k, j);
		buf_puts(e->b, ";\n");
	}
}

/* Declares the flag of EnablePort or TriggerPort g: at a major step from
 * its input (and the flag around it), at the stages what the last major
 * step decided; with states reset, the flag of being enabled again. */
static void
gate_of(Emit *e, const Block *g)
{
	/* read what the flag's expression reads, alone: the input and the
	 * enclosing subsystem's flag at a major time, the memory at the
	 * stages (an enable) or at the edge (a trigger) */
	int enable = BK_ENABLING(g->kind);
	const char *outer = g->gate >= 0 && e->major
	                    ? xprintf(" && %s", emit_gatename(e, &e->m->blocks[g->gate]))
	                    : "";
	const char *in = e->major ? emit_in(e, g, 0, 0) : NULL;
	const char *mem = e->major != enable ? emit_mem(e, g, 0) : NULL;
	const char *on = gatedef(e, g);

	define(e, g, "int", on);
	if (!e->major && BK_ENABLING(g->kind))
		buf_printf(e->b, "%s != 0.0", mem);
	else if (!e->major)   /* the stages hold a triggered subsystem */
		buf_puts(e->b, "0");
	else if (BK_ENABLING(g->kind))
		buf_printf(e->b, "%s > 0.0%s", in, outer);
	else
		buf_printf(e->b, "%s%s", bk_edge(bk_trigger_edge(g), in, mem),
		           outer);
	define_end(e, g, on);
	if (e->major && BK_ENABLING(g->kind) && bk_enable_resets(g, "states")) {
		const char *rst = rstdef(e, g);
		define(e, g, "int", rst);
		buf_printf(e->b, "%s && %s", emit_gatename(e, g), emit_mem(e, g, 0));
		buf_puts(e->b, " == 0.0");
		define_end(e, g, rst);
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
			const char *name = emit_sigdef(e, b->index, p);
			define(e, b, "double", name);
			output_el(e, b, p, 0);
			define_end(e, b, name);
			continue;
		}
		if (e->spill && e->spill[b->index]) {
			for (i = 0; i < w; i++) {
				buf_printf(e->b, "\t%s[%d] = ", emit_sigdef(e, b->index, p),
				           i);
				output_el(e, b, p, i);
				buf_puts(e->b, ";\n");
			}
			continue;
		}
		emit_decl(e);
		buf_printf(e->b, "\tconst double %s[%d] = {\n",
		           emit_sigdef(e, b->index, p), w);
		for (i = 0; i < w; i++) {
			emit_elem(e);
			buf_puts(e->b, "\t\t");
			output_el(e, b, p, i);
			buf_puts(e->b, i + 1 < w ? ",\n" : "\n");
			emit_elem_end(e);
		}
		buf_puts(e->b, "\t};\n");
		emit_decl_end(e, emit_sigdef(e, b->index, p));
	}
}

void
emit_body(Buf *out, const char *text, const char *const *args,
          const Map *used)
{
	int i;

	for (i = 0; args[i]; i++)
		if (map_get(used, args[i], strlen(args[i])) < 0)
			buf_printf(out, "\t(void)%s;\n", args[i]);
	buf_puts(out, text);
}

void
emit_body_of(Buf *out, Body *y, const char *const *args)
{
	Buf text = {0};
	body_write(&text, y, NULL, NULL, NULL);
	emit_body(out, text.s ? text.s : "", args, &y->used);
	free(text.s);
}

/* Appends the code of the blocks in n, in execution order; a root
 * Outport writes its field of the Outputs struct, a StopSimulation its
 * stop field there.  Returns how many. */
int
emit_blocks(Emit *e, const Need *n)
{
	return emit_blocks_range(e, n, 0, e->m->norder);
}

/* emit_blocks over the blocks at order[from .. to) alone. */
int
emit_blocks_range(Emit *e, const Need *n, int from, int to)
{
	const Model *m = e->m;
	int i, j, count = 0;

	for (i = from; i < to; i++) {
		const Block *k = &m->blocks[m->order[i]];
		if (!n->block[k->index])
			continue;
		/* a blank line between groups; a big model's comments alone */
		if (count++ && !emit_big(m))
			emit_sep(e);
		emit_comment_stmt(e, m, k);
		if (BK_ENABLING(k->kind) || k->kind == BK_TRIGGERPORT) {
			Emit plain = *e;
			plain.subst = 0;
			gate_of(&plain, k);
			continue;
		}
		if (emit_sink(k)) {
			int w = k->in[0].width;
			emit_read(e, "y", -1);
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

static const char *
update_body(Emit *e, unsigned what)
{
	Need n = need_of(e->m, NEED_UPDATE, NULL, ALLSTATES);
	Buf b = {0};
	Body y;
	Emit local = *e;
	const char *text;

	body_start(&y, &b, &local);
	local.major = 1;
	local.subst = 1;
	local.xm = NULL;
	if (emit_blocks(&local, &n))
		emit_sep(&local);
	text = emit_update_some(&local, NULL, what, 0, e->m->norder, e->body);
	free(b.s);
	return text;
}

const char *
emit_update_body(Emit *e)
{
	return update_body(e, UPD_ALL);
}

const char *
emit_zc_update_body(Emit *e)
{
	return update_body(e, UPD_STORES | UPD_CONTINUOUS);
}

const char *
emit_update_text(Emit *e, const unsigned char *mine, unsigned what,
                 int from, int to, Body *y)
{
	Buf none = {0}, out = {0};
	const char *text;

	body_start(y, &none, NULL);
	text = emit_update_some(e, mine, what, from, to, y);
	body_write(&out, y, NULL, NULL, NULL);
	free(out.s);
	free(none.s);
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

const char *
emit_update_rest(Emit *e, const unsigned char *mine)
{
	return emit_update_some(e, mine, UPD_ALL, 0, e->m->norder, NULL);
}

/* emit_update_rest of what, the stores and updates those of the blocks
 * at order[from .. to) alone. */
const char *
emit_update_some(Emit *e, const unsigned char *mine, unsigned what, int from,
                 int to, Body *into)
{
	const Model *m = e->m;
	Buf *out = e->b, text = {0}, ownb = {0};
	Body own;
	Emit local = *e;
	int r, i, j, p;
	const char *r0;

	if (!e->body) {
		body_start(&own, &ownb, &local);
		out = &ownb;
	}
	e = &local;
	e->major = 1;
	e->subst = 0;
	e->xm = NULL;
	/* enabled subsystems that reset their states when enabled again */
	for (i = 0; i < m->norder; i++) {
		const Block *g = &m->blocks[m->order[i]];
		Buf t = {0};
		if (!BK_ENABLING(g->kind) || !bk_enable_resets(g, "states") ||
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
			buf_printf(out, "\t/* %s '%s': enabled again, its subsystem "
			           "starts over */\n\tif (%s) {\n%s\t}\n",
			           block_type(g->kind), g->path, rstname(e, g), t.s);
		free(t.s);
	}
	/* continuous-rate memory first, then the rates fastest first */
	for (r = -1; r < ((what & UPD_CONTINUOUS) ? 0 : m->nrates); r++) {
		const char *hit = emit_hitname(m, r);
		Buf g = {0};
		for (i = from; i < to; i++) {
			const Block *k = &m->blocks[m->order[i]];
			Buf u = {0};
			if ((r < 0 ? k->rate >= 0 : k->rate != r) || !(what & UPD_STORES) ||
			    (!k->nd && !emit_stored(k)) || (mine && !mine[k->index]) ||
			    BK_ENABLING(k->kind) || k->kind == BK_TRIGGERPORT ||
			    ((what & UPD_CONTINUOUS) && (k->gate >= 0 ||
			                                 k->rate == RATE_TRIGGERED ||
			                                 !block_ops[k->kind]->zc_update)))
				continue;   /* the control ports come last */
			emit_comment_at(&g, m, k);
			for (p = 0; emit_stored(k) && p < k->nout; p++)
				for (j = 0; j < k->out_width[p]; j++)
					buf_printf(&u, "\t%s = %s;\n", emit_heldref(e, k, p, j),
					           emit_sigel(e, k->index, p, j));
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
				    BK_ENABLING(m->blocks[k->gate].kind))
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
			buf_puts(out, g.s);
		} else {
			buf_printf(out, "\tif (%s) {\n", hitref(e, r));
			indent(out, g.s);
			buf_puts(out, "\t}\n");
		}
		free(g.s);
	}
	/* last, the control ports: what ran above read what they held */
	for (i = 0; i < m->norder; i++) {
		const Block *k = &m->blocks[m->order[i]];
		if ((!BK_ENABLING(k->kind) && k->kind != BK_TRIGGERPORT) ||
		    (mine && !mine[k->index]) || !(what & UPD_CONTROL))
			continue;
		emit_comment_at(out, m, k);
		block_ops[k->kind]->emit_update(e, k);
	}
	if (what & UPD_TICK)
		buf_printf(out, "\t%s += 1.0;\n", memref(e, "tick_"));
	/* less what only the stages read */
	body_write(&text, e->body, m, memref(e, "tick_"), into);
	r0 = xstrdup(text.s ? text.s : "");
	free(text.s);
	free(ownb.s);
	return r0;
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

const char *
emit_basename(const char *path)
{
	const char *s = path ? strrchr(path, '/') : NULL;
	return s ? s + 1 : path ? path : "?";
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
