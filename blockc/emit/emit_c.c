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
 * apart, in lane groups (lanes.c), one loop over alike blocks with every
 * stage value in a register.  The shared emitter (emit.c) writes each
 * block's code; this file decides which functions hold which blocks,
 * and, in a big model, how the functions are cut into parts and files.
 *
 * Output is a pure function of the Model: blocks in execution order,
 * struct fields in document order, numbers through buf_double, no dates,
 * paths or versions.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "../blocks/blocklib.h"
#include "emit.h"
#include "../../runtime/brt_model.h"

/* ---- lane groups (lanes.c) ------------------------------------------------ */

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

/* Blocks per part of a big model's functions. */
static int
part_budget(const Model *m)
{
	return m->split > 0 ? m->split : PART_BLOCKS;
}

/* Appends the body of a function that calls its n parts, fn_1 to fn_n,
 * each with the arguments args and the Signals struct they share. */
static void
part_calls(Buf *o, const Model *m, const char *fn, int n, const char *args)
{
	int i;

	emit_subst(o, "\t$_Signals s;\n\n", m->name);
	for (i = 0; i < n; i++)
		buf_printf(o, "\t%s_%s_%d(%s, &s);\n", m->name, fn, i + 1, args);
}

/* Writes a big model's straight-line function in parts: after each
 * block's statements, once PART_BLOCKS blocks have filled y's text, moves
 * it into a part function, proto with %d its number, and appends its
 * call, call with %d, to *calls.  With last, flushes what is left. */
static void
part_cut(Files *f, Buf *parts, Buf *calls, Body *y, int *filled, int *n,
         int last, const char *proto, const char *call,
         const char *const *args)
{
	Buf *q, *b = y->b;

	if (!last)
		++*filled;
	if (!b->len || (!last && *filled < PART_BLOCKS))
		return;
	++*n;
	q = parts_open(f, parts, xprintf("/* Part %d. */", *n), xprintf(proto, *n));
	buf_puts(q, "{\n");
	emit_body_of(q, y, args);
	buf_puts(q, "}\n\n");
	buf_printf(calls, call, *n);
	b->len = 0;
	b->s[0] = 0;
	body_start(y, b, NULL);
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
	Body y;
	Emit pe = {0};
	int i, j, filled = 0, nparts = 0;

	pe.m = m;
	body_start(&y, &b, &pe);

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
			if (!f->derived || f->shared)
				continue;
			if (!any++)
				emit_comment(&b, k);
			emit_read(&pe, "p", -1);
			for (j = 0; j < f->n; j++) {
				buf_printf(&b, f->n == 1 ? "\tp->%s = " : "\tp->%s[%d] = ",
				           f->name, j);
				term_print_c(&b, f->t[j], "p->");
				buf_puts(&b, ";\n");
			}
		}
		if (any && emit_big(m))
			part_cut(fs, &parts, &calls, &y, &filled, &nparts, 0, proto, call,
			         args);
	}
	for (i = 0; i < m->lanes->ng; i++) {
		const Lane *g = &m->lanes->g[i];
		const Block *rep = &m->blocks[g->member[0]];
		int c, k;
		emit_read(&pe, "p", -1);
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
		part_cut(fs, &parts, &calls, &y, &filled, &nparts, 1, proto, call, args);
	if (parts.s)
		buf_puts(o, parts.s);
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_derive_params(%s_Params *p)\n{\n",
	           m->name, m->name);
	if (nparts)
		buf_puts(o, calls.s);
	else
		emit_body_of(o, &y, args);
	buf_puts(o, "}\n\n");
	free(b.s);
	free(parts.s);
	free(calls.s);
}

/* 1 if some block has conditions on tunable parameters (Block.check). */
static int
has_checks(const Model *m)
{
	int i;
	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].ncheck && !m->blocks[i].virt)
			return 1;
	return 0;
}

/* 1 if the model's only memory is the lookup tables' search hints (the
 * piece each found last): they change how fast a table is read, never
 * what it gives, so trim and linearize may evaluate the model at any
 * point without its major-step updates. */
static int
hints_only(const Model *m)
{
	int i;
	if (!m->memory || m->nrates > 0)
		return 0;
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (b->nd > 0 && !b->virt && b->kind != BK_LOOKUP1D &&
		    b->kind != BK_LOOKUP2D && b->kind != BK_LOOKUPND)
			return 0;
	}
	return 1;
}

/* <m>_check_params: the conditions that realize checked on the diagram's
 * values, on a run's (--param, a batch's instances); written only for a
 * model that has some. */
static void
check_c(Buf *o, const Model *m)
{
	int i, j;

	if (!has_checks(m))
		return;
	buf_printf(o, "/* NULL if p meets the conditions the diagram's values met, "
	           "else which one\n * it does not. */\nconst char *\n"
	           "%s_check_params(const %s_Params *p)\n{\n", m->name, m->name);
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (!k->ncheck || k->virt)
			continue;
		emit_comment(o, k);
		for (j = 0; j < k->ncheck; j++) {
			const struct BlockCheck *c = &k->check[j];
			buf_puts(o, "\tif (!(");
			term_print_c(o, c->lo, "p->");
			buf_puts(o, c->strict ? " < " : " <= ");
			term_print_c(o, c->hi, "p->");
			buf_printf(o, "))\n\t\treturn \"%s\";\n", c->msg);
		}
	}
	buf_puts(o, "\treturn NULL;\n}\n\n");
}

static void
init_c(Buf *o, const Model *m, Emit *e, Files *fs)
{
	const char *const args[] = {"x", "p", NULL};
	const char *proto = xprintf("%s_init_%%d(%s_States *x, const %s_Params *p)",
	                            m->name, m->name, m->name);
	const char *call = xprintf("\t%s_init_%%d(x, p);\n", m->name);
	Buf b = {0}, parts = {0}, calls = {0};
	Body y;
	Emit local;
	int i, j, filled = 0, nparts = 0, big = emit_big(m);

	local = *e;
	/* init() takes no time: an initial held output that reads it (a
	 * TransportDelay's in an enabled subsystem, ic from its empty
	 * buffer) reads 0 */
	local.t = "0.0";
	body_start(&y, &b, &local);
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
			part_cut(fs, &parts, &calls, &y, &filled, &nparts, 0, proto, call,
			         args);
	}
	if (m->memory) {
		if (b.len)
			buf_putc(&b, '\n');
		emit_read(e, "x", -1);
		buf_puts(&b, "\t/* memory */\n\tx->tick_ = 0.0;\n");
	}
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int p, ft;
		if (!k->nd && !emit_stored(k))
			continue;
		emit_comment_at(&b, m, k);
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
				emit_read(e, "x", -1);
				buf_printf(&b, k->out_width[p] == 1 ? "\tx->%s = "
				           : "\tx->%s[%d] = ", emit_heldname(k, p), j);
				if (ft || !k->nd)
					buf_puts(&b, "0.0");
				else
					block_ops[k->kind]->emit_output(e, k, p, j);
				buf_puts(&b, ";\n");
			}
		if (big)
			part_cut(fs, &parts, &calls, &y, &filled, &nparts, 0, proto, call,
			         args);
	}
	if (nparts)
		part_cut(fs, &parts, &calls, &y, &filled, &nparts, 1, proto, call, args);
	if (parts.s)
		buf_puts(o, parts.s);
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_init(%s_States *x, const "
	           "%s_Params *p)\n{\n", m->name, m->name, m->name);
	if (nparts)
		buf_puts(o, calls.s);
	else
		emit_body_of(o, &y, args);
	buf_puts(o, "}\n\n");
	free(b.s);
	free(parts.s);
	free(calls.s);
}

/* If m's update is written in parts, the blocks whose signals live in
 * the Signals struct there; else NULL. */
static const unsigned char *
update_spill(const Model *m)
{
	Need n;
	unsigned char *spill;
	int *part, i, p, taken, count = 0;
	int budget = part_budget(m);

	if (!m->memory || !emit_big(m))
		return NULL;
	n = need_of(m, NEED_UPDATE, NULL, ALLSTATES);
	for (i = 0; i < m->nblocks; i++)
		count += n.block[i] || m->blocks[i].nd > 0 ||
		         emit_stored(&m->blocks[i]);
	if (m->split == 0 && count <= FUSE_MAX)
		return NULL;
	/* the parts of the evaluation, as update_c cuts them */
	part = xalloc((size_t)m->nblocks * sizeof *part + 1);
	for (i = 0, p = 0, taken = 0; i < m->norder; i++) {
		int b = m->order[i];
		if (!n.block[b])
			continue;
		if (taken == budget) {
			p++;
			taken = 0;
		}
		part[b] = p;
		taken++;
	}
	/* in Signals: what another part reads, what the memory updates read
	 * (a block's own outputs and its inputs), and the control flags */
	spill = xalloc((size_t)m->nblocks + 1);
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int mem = k->nd > 0 || emit_stored(k), j;
		if (n.block[i] && (mem || BK_ENABLING(k->kind) ||
		                   k->kind == BK_TRIGGERPORT))
			spill[i] = 1;
		for (j = 0; j < k->nin; j++) {
			int src = k->in[j].block;
			if (n.block[src] && (mem || (n.block[i] && part[i] != part[src])))
				spill[src] = 1;
		}
	}
	return spill;
}

/* Writes part n of <m>_update, `what` it does, with body text, which
 * reads used; cs is "const " where the part only reads the Signals
 * struct. */
static void
update_part(Files *f, Buf *o, const Model *m, int n, const char *what,
            const char *cs, const char *text, const Map *used)
{
	const char *const args[] = {"t", "x", "u", "p", "s", NULL};
	Buf *q = parts_open(f, o, xprintf("/* Part %d of %s_update: %s. */", n,
	                   m->name, what),
	                   xprintf("%s_update_%d(double t, %s_States *x, const "
	                           "%s_Inputs *u,\n    const %s_Params *p, %s%s_Signals "
	                           "*s)", m->name, n, m->name, m->name, m->name, cs,
	                           m->name));
	buf_puts(q, "{\n");
	emit_body(q, text, args, used);
	buf_puts(q, "}\n\n");
}

/* <m>_update: at a major time, each held block stores its outputs and
 * each block with memory updates it, at its sample hits; then the clock
 * of the discrete rates advances. */
static void
update_c(Buf *o, const Model *m, const Emit *e, Files *f,
         const unsigned char *spill)
{
	const char *const args[] = {"t", "x", "u", "p", NULL};
	Need n = need_of(m, NEED_UPDATE, NULL, ALLSTATES);
	int nparts = 0, start;

	if (!spill) {
		Body used;
		Buf none = {0}, out = {0};
		Emit local = *e;
		const char *text;
		body_start(&used, &none, &local);
		text = emit_update_body(&local);
		body_write(&out, &used, NULL, NULL, NULL);
		buf_printf(o, "BLOCKC_HOSTDEV void\n%s_update(double t, %s_States *x, "
		           "const %s_Inputs *u,\n    const %s_Params *p)\n{\n",
		           m->name, m->name, m->name, m->name);
		emit_body(o, text, args, &used.used);
		buf_puts(o, "}\n\n");
		free(out.s);
		free(none.s);
		return;
	}
	/* In parts: first what the update reads (into the Signals struct
	 * what update_spill says); then the restarts, the stores and memory updates,
	 * a part's worth of blocks at a time (each block writes only its own
	 * memory, from signals computed before), and last the control ports
	 * and the step counter. */
	for (start = 0; start < m->norder || !nparts; ) {
		Buf b = {0}, pruned = {0};
		Body y;
		Emit local = *e;
		int taken = 0, from = start;
		for (; start < m->norder && taken < part_budget(m); start++)
			taken += n.block[m->order[start]] != 0;
		if (!taken && nparts)
			break;
		body_start(&y, &b, &local);
		local.major = 1;
		local.subst = 1;
		local.xm = NULL;
		local.spill = spill;
		emit_blocks_range(&local, &n, from, start);
		body_write(&pruned, &y, m, "x->tick_", NULL);
		update_part(f, o, m, ++nparts, "what it reads", "",
		            pruned.s ? pruned.s : "", &y.used);
		free(b.s);
		free(pruned.s);
	}
	for (start = 0; start <= m->norder; ) {
		Emit local = *e;
		Body y;
		unsigned what = start == 0 ? UPD_RESETS | UPD_STORES : UPD_STORES;
		int taken = 0, from = start;
		const char *text;
		for (; start < m->norder && taken < part_budget(m); start++) {
			const Block *k = &m->blocks[m->order[start]];
			taken += (k->nd > 0 || emit_stored(k)) &&
			         !BK_ENABLING(k->kind) && k->kind != BK_TRIGGERPORT;
		}
		if (start == m->norder) {
			what |= UPD_CONTROL | UPD_TICK;
			start++;
		}
		/* the restarts (first) and the control ports (last) of every
		 * subsystem, the stores of this part's blocks */
		local.spill = spill;
		local.body = NULL;
		text = emit_update_text(&local, NULL, what, from,
		                   start < m->norder ? start : m->norder, &y);
		update_part(f, o, m, ++nparts, "memory", "const ", text, &y.used);
	}
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_update(double t, %s_States *x, "
	           "const %s_Inputs *u,\n    const %s_Params *p)\n{\n", m->name,
	           m->name, m->name, m->name);
	part_calls(o, m, "update", nparts, "t, x, u, p");
	buf_puts(o, "}\n\n");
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
	budget = part_budget(m);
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

/* The fields of the Signals struct: every output and flag that spill
 * marks (per block; a block spilled by two functions appears once). */
void
emit_signals_fields(Buf *o, const Model *m, const unsigned char *spill,
                    unsigned char *done)
{
	Emit e = {0};
	int i, p;

	e.m = m;
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (!spill || !spill[i] || done[i])
			continue;
		done[i] = 1;
		if (BK_ENABLING(b->kind) || b->kind == BK_TRIGGERPORT) {
			buf_printf(o, "\tint %s_on; /* %s '%s' */\n", b->cname,
			           block_type(b->kind), b->path);
			if (BK_ENABLING(b->kind) && bk_enable_resets(b, "states"))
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
	Body y;
	Emit local;

	local = *e;
	body_start(&y, &b, &local);
	e = &local;
	e->major = 1;
	e->subst = 1;
	if (sp->n) {
		e->spill = sp->spill;
		emit_blocks_range(e, &n, sp->from[part], sp->from[part + 1]);
	} else
		emit_blocks(e, &n);
	/* a reset flag that no state here reads */
	body_write(&pruned, &y, m, "x->tick_", NULL);
	emit_body(o, pruned.s ? pruned.s : "", sp->n ? pargs : args, &y.used);
	free(pruned.s);
	free(b.s);
}

static void
outputs_c(Buf *o, const Model *m, Emit *e, const Split *sp, Files *f)
{
	int i;

	for (i = 0; i < sp->n; i++) {
		Buf *q = parts_open(f, o, xprintf("/* Part %d of %d of %s_outputs. */",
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
	if (sp->n)
		part_calls(o, m, "outputs", sp->n, "t, x, u, p, y");
	else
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
	Body y;
	Emit local;
	int i, first, nd = parted ? sp->dn[part] : m->norder;
	char *r;

	local = *e;
	body_start(&y, &b, &local);
	e = &local;
	e->xm = major ? "xm->" : "x->";
	if (parted) {
		e->spill = sp->spill;
		first = !emit_blocks_range(e, &n, sp->from[part], sp->from[part + 1]);
	} else
		first = !emit_blocks(e, &n);
	for (i = 0; i < nd; i++) {
		const Block *k = &m->blocks[parted ? sp->dlist[part][i] : m->order[i]];
		if (!k->nx || (group == NOTINLANES && emit_inlane(m, k)))
			continue;
		if (!first && !emit_big(m))
			emit_sep(e);
		first = 0;
		emit_derivs(e, k, "dx->");
	}
	{
		/* what only a major step reads (an Integrator's reset input) */
		Buf pruned = {0};
		body_write(&pruned, &y, m, NULL, NULL);
		emit_body(&out, pruned.s ? pruned.s : "",
		          parted ? pargs : major ? margs : args, &y.used);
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
		Buf *q = parts_open(f, o, xprintf("/* Part %d of %d of %s_derivs. */",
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
		if (sp->n)
			part_calls(o, m, "derivs", sp->n, "t, xm, x, u, p, dx");
		else {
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

/* The number of zero-crossing surfaces of m's blocks: 0 for a model
 * without continuous states, which the variable-step solver does not
 * integrate. */
static int
zc_count(const Model *m)
{
	int i, n = 0, nx = 0;

	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (k->virt || k->kind == BK_NKINDS)
			continue;
		nx += k->nx;
		if (block_ops[k->kind]->zcs)
			n += block_ops[k->kind]->zcs(k);
	}
	return nx > 0 ? n : 0;
}

/* 1 if a located crossing updates some block's memory: a kind with
 * BlockOps.zc_update at the continuous rate, outside enabled and
 * triggered subsystems (what emit_zc_update_body writes). */
static int
zc_updates(const Model *m)
{
	int i;

	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (!k->virt && k->kind != BK_NKINDS && k->nd > 0 &&
		    block_ops[k->kind]->zc_update && k->gate < 0 && k->rate < 0 &&
		    k->rate != RATE_TRIGGERED)
			return 1;
	}
	return 0;
}

/* <m>_zcross, the zero-crossing surfaces at a stage time, for the
 * variable-step solver's root finding, and <m>_zc_update, the update at
 * a crossing it located (emit_zc_update_body); nothing when the model
 * has no surfaces. */
static void
zc_c(Buf *o, const Model *m, Emit *e)
{
	const char *const args[] = {"t", "x", "u", "p", "g", NULL};
	const char *const uargs[] = {"t", "x", "u", "p", NULL};
	Need n;
	Buf b = {0};
	Body y;
	Emit local;
	int i, j, g = 0;

	if (!zc_count(m))
		return;
	n = need_of(m, NEED_ZC, NULL, ALLSTATES);
	local = *e;
	body_start(&y, &b, &local);
	e = &local;
	e->xm = "x->";
	if (emit_blocks(e, &n))
		emit_sep(e);
	for (i = 0; i < m->norder; i++) {
		const Block *k = &m->blocks[m->order[i]];
		int nz = block_ops[k->kind]->zcs ? block_ops[k->kind]->zcs(k) : 0;
		if (!nz)
			continue;
		emit_comment(&b, k);
		emit_read(e, "g", -1);
		for (j = 0; j < nz; j++) {
			buf_printf(&b, "	g[%d] = ", g++);
			block_ops[k->kind]->emit_zc(e, k, j);
			buf_puts(&b, ";\n");
		}
	}
	buf_printf(o, "/* The zero-crossing surfaces: each changes sign where a "
	           "block's output,\n * derivative or memory jumps (--solver "
	           "cvode locates them). */\nBLOCKC_HOSTDEV void\n%s_zcross(double "
	           "t, const %s_States *x, const %s_Inputs *u,\n    const %s_Params "
	           "*p, double *g)\n{\n", m->name, m->name, m->name, m->name);
	emit_body_of(o, &y, args);
	buf_puts(o, "}\n\n");
	free(b.s);
	if (zc_updates(m)) {
		Body used;
		Buf none = {0}, out = {0};
		const char *text;
		local = *e;
		local.xm = NULL;
		body_start(&used, &none, &local);
		text = emit_zc_update_body(&local);
		body_write(&out, &used, NULL, NULL, NULL);
		buf_printf(o, "/* At a located zero crossing: the memory of the "
		           "continuous-rate blocks. */\nBLOCKC_HOSTDEV void\n"
		           "%s_zc_update(double t, %s_States *x, const %s_Inputs *u,\n"
		           "    const %s_Params *p)\n{\n", m->name, m->name, m->name,
		           m->name);
		emit_body(o, text, uargs, &used.used);
		buf_puts(o, "}\n\n");
		free(out.s);
		free(none.s);
	}
}

/* Returns 1 if any block has limits to keep. */
static int
project_c(Buf *o, const Model *m, Emit *e)
{
	const char *const args[] = {"x", "p", NULL};
	Buf b = {0};
	Body y;
	Emit local;
	int i;

	local = *e;
	body_start(&y, &b, &local);
	e = &local;
	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].nx && !m->blocks[i].virt)
			emit_projection(e, &m->blocks[i]);
	buf_printf(o, "BLOCKC_HOSTDEV void\n%s_project(%s_States *x, const "
	           "%s_Params *p)\n{\n", m->name, m->name, m->name);
	i = b.len > 0;
	emit_body_of(o, &y, args);
	buf_puts(o, "}\n\n");
	free(b.s);
	return i;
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

/* Inside a lane loop (lanestep): the stage's states in the scalar locals
 * <Emit.x><i> (x0, s2_1, ...), a lane member's coefficients, constant or
 * derived, in the group's fields by lane, p->G_coef[element][k]; memory
 * in the struct behind x. */
static const char *
lane_state(const Emit *e, const Block *b, int i)
{
	const char *name = xprintf("%s%d", e->x, i);
	(void)b;
	emit_read_root(e, "x->");
	emit_read(e, name, -1);
	return name;
}

static const char *
lane_coef(const Emit *e, const Block *b, const Coef *k, int i)
{
	if (!emit_inlane(e->m, b))
		return storage_structs.coef(e, b, k, i);
	emit_read_root(e, e->p);
	return xprintf("%s%s_%s[%d][%s]", e->p,
	               e->m->lanes->g[e->m->lanes->of[b->index]].name,
	               k->name + strlen(b->cname) + 1, i, e->lane);
}

static const char *
lane_mem(const Emit *e, const char *member)
{
	emit_read_root(e, "x->");
	return xprintf("x->%s", member);
}

static const Storage storage_lane = {lane_state, lane_coef, lane_mem};

/* Appends lane group gi's step to o (see above); what it reads goes to
 * into. */
static void
lanestep(Buf *o, const Model *m, const Tableau *tb, int gi, Body *into)
{
	const Lane *g = &m->lanes->g[gi];
	const Block *rep = &m->blocks[g->member[0]];
	Need n = need_of(m, 1, m->lanes->of, gi);
	Emit e = {0};
	Buf b = {0};
	Body y;
	int s, i, k, j, *same, timed;
	const char ***lanein;
	Ref ***laneref;
	int **nlaneref;

	e.m = m;
	e.x = "x->";
	e.u = "u->";
	e.p = "p->";
	body_start(&y, &b, &e);
	{
		Buf c = {0};
		buf_printf(&c, "%s ", block_type(rep->kind));
		members(&c, m, g, ", ");
		buf_puts(&c, ": driven by state-independent signals alone and read "
		             "by no derivative, each takes its whole step in lane k "
		             "of one loop");
		blockcomment(&b, c.s);
		free(c.s);
	}
	/* The inputs at each stage time.  The blocks that give them read the
	 * time or not (a Step depends on the step's start only); a stage
	 * whose inputs are the same as an earlier one's (no time read, or
	 * the same stage time) reuses that stage's. */
	{
		Buf t = {0};
		Body probe;
		Emit pe = e;
		pe.t = "t";
		pe.sfx = "@";
		body_start(&probe, &t, &pe);
		emit_blocks(&pe, &n);
		timed = body_read_since(&probe, 0, "t");
		body_free(&probe);
		free(t.s);
	}
	same = xalloc((size_t)tb->stages * sizeof *same);
	lanein = xalloc((size_t)tb->stages * sizeof *lanein);
	laneref = xalloc((size_t)tb->stages * sizeof *laneref);
	nlaneref = xalloc((size_t)tb->stages * sizeof *nlaneref);
	for (s = 0; s < tb->stages; s++) {
		int r;
		e.t = stagetext(tb->c[s]);
		e.stageh = tb->c[s].num != 0;
		same[s] = s;
		for (r = 0; r < s; r++)
			if (!timed || tb->c[r].num * tb->c[s].den ==
			              tb->c[s].num * tb->c[r].den) {
				same[s] = same[r];
				break;
			}
		if (same[s] != s)
			continue;
		e.sfx = xprintf("_g%ds%d", gi, s + 1);
		if (emit_blocks(&e, &n))
			emit_sep(&e);
		/* Each input in lane k: one signal when every lane reads the
		 * same, a choice on k for a few lanes, else an array (a small
		 * array copied to the stack keeps clang from vectorising).  The
		 * lane loop reads what it reads. */
		lanein[s] = xalloc((size_t)rep->nin * sizeof(char *) + 1);
		laneref[s] = xalloc((size_t)rep->nin * sizeof(Ref *) + 1);
		nlaneref[s] = xalloc((size_t)rep->nin * sizeof(int) + 1);
		for (j = 0; j < rep->nin; j++) {
			const char **sig = xalloc((size_t)g->n * sizeof *sig);
			int alike = 1, since = body_reads(&y);
			Ref *rd;
			int nrd;
			for (k = 0; k < g->n; k++) {
				const Input *in = &m->blocks[g->member[k]].in[j];
				sig[k] = emit_sigel(&e, in->block, in->port, 0);
				alike &= strcmp(sig[k], sig[0]) == 0;
			}
			body_take(&y, since, &rd, &nrd);
			laneref[s][j] = rd;
			nlaneref[s][j] = nrd;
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
				const char *name = xprintf("%s_in%d%s", g->name, j, e.sfx);
				emit_decl(&e);
				buf_printf(&b, "\tconst double %s[%d] = {", name, g->n);
				for (k = 0; k < g->n; k++)
					buf_printf(&b, "%s%s", k ? ", " : "", sig[k]);
				for (k = 0; k < nrd; k++)
					emit_read(&e, rd[k].name, rd[k].el);
				buf_puts(&b, "};\n");
				emit_decl_end(&e, name);
				lanein[s][j] = xprintf("%s[k]", name);
				laneref[s][j] = xalloc(sizeof(Ref));
				laneref[s][j]->name = name;
				laneref[s][j]->el = -1;
				nlaneref[s][j] = 1;
			}
		}
	}
	buf_printf(&b, "\tfor (int k = 0; k < %d; k++) {\n", g->n);
	for (i = 0; i < g->nx; i++) {
		const char *x = xprintf("x%d", i);
		emit_read(&e, "x", -1);
		emit_decl(&e);
		buf_printf(&b, "\t\tconst double %s = x->%s[%d][k];\n", x, g->name, i);
		emit_decl_end(&e, x);
	}
	e.lane = "k";
	for (s = 0; s < tb->stages; s++) {
		Buf d = {0};
		Body probe;
		Emit pe;
		e.t = stagetext(tb->c[s]);
		e.stageh = tb->c[s].num != 0;
		e.sfx = xprintf("_g%ds%d", gi, same[s] + 1);
		e.lanein = (const char *const *)lanein[same[s]];
		e.laneref = (const Ref *const *)laneref[same[s]];
		e.nlaneref = nlaneref[same[s]];
		/* the stage's states in locals: x0, x1, ... at the step's
		 * start, s2_0, ... at later stages (storage_lane) */
		e.store = &storage_lane;
		e.x = s == 0 ? "x" : xprintf("s%d_", s + 1);
		e.xm = "x";
		/* which stage states the stage's derivatives read (a limited
		 * Integrator reads only x), to declare those alone */
		pe = e;
		body_start(&probe, &d, &pe);
		for (i = 0; i < g->nx; i++)
			block_ops[rep->kind]->emit_deriv(&pe, rep, i);
		for (i = 0; s > 0 && i < g->nx; i++) {
			const char *st = xprintf("s%d_%d", s + 1, i);
			if (!body_read_since(&probe, 0, st))
				continue;
			emit_decl(&e);
			emit_read(&e, xprintf("x%d", i), -1);
			buf_printf(&b, "\t\tconst double %s = x%d", st, i);
			emit_wsum(&e, tb->a[s], s, xprintf("_%d", i));
			buf_puts(&b, ";\n");
			emit_decl_end(&e, st);
		}
		body_free(&probe);
		free(d.s);
		for (i = 0; i < g->nx; i++) {
			const char *kn = xprintf("k%d_%d", s + 1, i);
			emit_decl(&e);
			buf_printf(&b, "\t\tconst double %s = ", kn);
			block_ops[rep->kind]->emit_deriv(&e, rep, i);
			buf_puts(&b, ";\n");
			emit_decl_end(&e, kn);
		}
	}
	for (i = 0; i < g->nx; i++) {
		emit_read(&e, xprintf("x%d", i), -1);
		emit_read(&e, "x", -1);
		buf_printf(&b, "\t\tx->%s[%d][k] = x%d", g->name, i, i);
		emit_wsum(&e, tb->b, tb->stages, xprintf("_%d", i));
		buf_puts(&b, ";\n");
	}
	buf_puts(&b, "\t}\n");
	body_write(o, &y, m, NULL, into);
	free(b.s);
}

static void
method_c(Buf *o, const Model *m, const Tableau *tb, const Field *f, int nf)
{
	const char *const args[] = {"t", "h", "x", "u", "p", NULL};
	Buf b = {0};
	Body y;
	Emit me = {0};
	int j, flat;

	me.m = m;
	body_start(&y, &b, &me);

	buf_printf(o, "static BLOCKC_HOSTDEV void\n%s_step_%s(double t, double h,\n"
	           "    %s_States *BLOCKC_RESTRICT x,\n"
	           "    const %s_Inputs *BLOCKC_RESTRICT u,\n"
	           "    const %s_Params *BLOCKC_RESTRICT p)\n{\n",
	           m->name, tb->name, m->name, m->name, m->name);
	for (j = flat = 0; emit_big(m) && j < nf; j++)
		flat += f[j].n;
	if (nf > 0) {
		Flat fl = {0};
		fl.n = flat;
		/* each stage calls <m>_derivs(t + c h, x, xs, u, p, &k) */
		for (j = 0; args[j]; j++)
			emit_read(&me, args[j], -1);
		rk_stages(&b, tb, f, nf, xprintf("%s_States", m->name),
		          xprintf("%s_derivs", m->name), 0, "", flat ? &fl : NULL);
	}
	for (j = 0; j < m->lanes->ng; j++) {
		if (j || nf)
			buf_putc(&b, '\n');
		lanestep(&b, m, tb, j, &y);
	}
	emit_body_of(o, &y, args);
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
	Body y;
	Emit local;
	int i, n = 0;

	local = *e;
	body_start(&y, &b, &local);
	e = &local;
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (k->kind != BK_STEP || k->virt)
			continue;
		emit_comment(&b, k);
		emit_read(e, "cap", -1);
		emit_read(e, "times", -1);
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
	emit_body_of(o, &y, args);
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

/* The blocks of kind (StopSimulation, Display) in m, in document order,
 * into out; returns how many. */
static int
sinkblocks(const Model *m, BlockKind kind, const Block **out)
{
	int i, n = 0;
	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].kind == kind)
			out[n++] = &m->blocks[i];
	return n;
}

/* What a Display shows before its values: its label, else its path. */
static const char *
display_name(const Block *b)
{
	const char *l = block_text(b, "label");
	return *l ? l : b->path;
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
	{
		const Block **stops = xalloc((size_t)m->nblocks * sizeof *stops + 1);
		int ns = sinkblocks(m, BK_STOPSIMULATION, stops);
		if (ns)
			buf_puts(o, "\t/* not outputs: the inputs of the StopSimulation "
			            "blocks, which end the run\n\t * where nonzero */\n");
		for (i = 0; i < ns; i++)
			field(o, stops[i]->cname, stops[i]->in[0].width,
			      xprintf("StopSimulation '%s'", stops[i]->path));
		ns = sinkblocks(m, BK_DISPLAY, stops);
		if (ns)
			buf_puts(o, "\t/* not outputs: the inputs of the Display blocks, "
			            "printed at the end */\n");
		for (i = 0; i < ns; i++)
			field(o, stops[i]->cname, stops[i]->in[0].width,
			      xprintf("Display '%s'", stops[i]->path));
		ns = sinkblocks(m, BK_TOFILE, stops);
		if (ns)
			buf_puts(o, "\t/* not outputs: the inputs of the ToFile blocks, "
			            "written to files of their\n\t * own */\n");
		for (i = 0; i < ns; i++)
			field(o, stops[i]->cname, stops[i]->in[0].width,
			      xprintf("ToFile '%s'", stops[i]->path));
	}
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
			if (!c->derived || c->shared)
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
	int n = m->nblocks + m->nparams + nin + nout + 1, i, j, k, nx = 0;
	int nstop, ndisp, nfile;
	const char **names, **cnames, **paths;
	int *widths, counts[5];

	for (i = 0; i < m->nblocks; i++)
		n += m->blocks[i].ncoef;   /* the derived coefficients' fields */
	names = xalloc((size_t)n * sizeof *names);
	cnames = xalloc((size_t)n * sizeof *cnames);
	paths = xalloc((size_t)n * sizeof *paths);
	widths = xalloc((size_t)n * sizeof *widths);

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
	/* the derived coefficients that the diagram's values make finite: a
	 * run's values must too (brt_check_params) */
	for (i = k = 0; i < m->nblocks; i++)
		for (j = 0; j < m->blocks[i].ncoef; j++) {
			const Coef *c = &m->blocks[i].coef[j];
			int e, finite = 1;
			if (!c->derived || c->shared)
				continue;
			for (e = 0; e < c->n; e++)
				finite &= isfinite(c->t[e]->val) != 0;
			if (!finite)
				continue;
			names[k] = c->name;
			cnames[k] = c->name;
			paths[k] = m->blocks[i].path;
			widths[k++] = c->n;
		}
	fields_c(o, m, "derived", xprintf("%s_Params", nm), names, cnames, paths,
	         widths, k, 0);
	counts[4] = k;
	{
		const Block **stops = xalloc((size_t)m->nblocks * sizeof *stops + 1);
		nstop = sinkblocks(m, BK_STOPSIMULATION, stops);
		for (i = 0; i < nstop; i++) {
			names[i] = stops[i]->path;
			cnames[i] = stops[i]->cname;
			paths[i] = stops[i]->path;
			widths[i] = stops[i]->in[0].width;
		}
		fields_c(o, m, "stop", xprintf("%s_Outputs", nm), names, cnames,
		         paths, widths, nstop, 0);
		ndisp = sinkblocks(m, BK_DISPLAY, stops);
		for (i = 0; i < ndisp; i++) {
			names[i] = display_name(stops[i]);
			cnames[i] = stops[i]->cname;
			paths[i] = stops[i]->path;
			widths[i] = stops[i]->in[0].width;
		}
		fields_c(o, m, "display", xprintf("%s_Outputs", nm), names, cnames,
		         paths, widths, ndisp, 0);
		nfile = sinkblocks(m, BK_TOFILE, stops);
		if (nfile)
			buf_printf(o, "static const brt_ToFile %s_tofiles[] = {\n", nm);
		for (i = 0; i < nfile; i++)
			buf_printf(o, "\t{\"%s\", {\"%s\", \"%s\", offsetof(%s_Outputs, %s), "
			           "0, %d}, %.0f},\n", block_text(stops[i], "file"),
			           stops[i]->path, stops[i]->path, nm, stops[i]->cname,
			           stops[i]->in[0].width,
			           bk_pval(stops[i], "decimation")->e[0]->val);
		if (nfile)
			buf_puts(o, "};\n\n");
	}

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
	if (has_checks(m))
		emit_subst(o,
		    "static const char *check_params_(const void *p)\n"
		    "    { return $_check_params((const $_Params *)p); }\n", nm);
	if (zc_count(m))
		emit_subst(o,
		    "static void zcross_(double t, const void *x, const void *u,\n"
		    "    const void *p, double *g)\n"
		    "    { $_zcross(t, (const $_States *)x, (const $_Inputs *)u,\n"
		    "    (const $_Params *)p, g); }\n", nm);
	if (zc_count(m) && zc_updates(m))
		emit_subst(o,
		    "static void zc_update_(double t, void *x, const void *u, "
		    "const void *p)\n"
		    "    { $_zc_update(t, ($_States *)x, (const $_Inputs *)u,\n"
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
	buf_printf(o, ",\n\t%d, %s,\n\t%s,\n\t1,\n%s", counts[4],
	           counts[4] ? xprintf("%s_derived_fields", nm) : "NULL",
	           has_checks(m) ? "check_params_" : "NULL",
	           hints_only(m) ? "\t1, /* memory: lookup hints only */\n" : "\t0,\n");
	if (zc_count(m))
		buf_printf(o, "\t%d, zcross_, %s,\n", zc_count(m),
		           zc_updates(m) ? "zc_update_" : "NULL");
	else
		buf_puts(o, "\t0, NULL, NULL,\n");
	buf_printf(o, "\t%d, %d,\n\t%s, %s,\n\t%s, %d,\n};\n", nstop, ndisp,
	           nstop ? xprintf("%s_stop_fields", nm) : "NULL",
	           ndisp ? xprintf("%s_display_fields", nm) : "NULL",
	           nfile ? xprintf("%s_tofiles", nm) : "NULL", nfile);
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
	if (has_checks(m))
		emit_subst(o, "const char *$_check_params(const $_Params *p);\n", nm);
	if (zc_count(m))
		emit_subst(o, "BLOCKC_HOSTDEV void $_zcross(double t, const $_States "
		           "*x,\n    const $_Inputs *u, const $_Params *p, double *g);"
		           "\n", nm);
	if (zc_count(m) && zc_updates(m))
		emit_subst(o, "BLOCKC_HOSTDEV void $_zc_update(double t, $_States *x, "
		           "const $_Inputs *u,\n    const $_Params *p);\n", nm);
	emit_subst(o, "\nextern const brt_Model $_model;\n\n#endif\n", nm);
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
	const unsigned char *uspill;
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
		uspill = update_spill(m);
		emit_signals_fields(&fl, m, osp.spill, done);
		emit_signals_fields(&fl, m, dsp.spill, done);
		emit_signals_fields(&fl, m, uspill, done);
		if (osp.n || dsp.n || uspill) {
			buf_printf(data, "/* The signals that one part of a function computes "
			           "and a later part reads\n * (%s_outputs, %s_derivs, "
			           "%s_update). */\ntypedef struct {\n%s} %s_Signals;\n\n",
			           m->name, m->name, m->name, fl.s ? fl.s : "\tint none;\n",
			           m->name);
		}
		free(fl.s);
	}
	params_c(c, m, f);
	check_c(c, m);
	init_c(c, m, &e, f);
	outputs_c(c, m, &e, &osp, f);
	if (m->memory)
		update_c(c, m, &e, f, uspill);
	for (i = 0; i < m->nblocks; i++)
		rest |= m->blocks[i].nx > 0 && !m->blocks[i].virt &&
		        !emit_inlane(m, &m->blocks[i]);
	derivs_c(c, m, &e, rest, &dsp, f);
	step_c(c, m, project_c(c, m, &e));
	events_c(c, m, &e);
	zc_c(c, m, &e);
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

void
emit_c_files(const Model *m, int parts, int *n, const char ***names,
             Buf **texts)
{
	int i;

	*n = parts > 0 ? parts + 3 : 2;
	*texts = xalloc((size_t)*n * sizeof **texts);
	*names = xalloc((size_t)*n * sizeof **names);
	(*names)[0] = xprintf("%s.h", m->name);
	(*names)[1] = xprintf("%s.c", m->name);
	if (parts > 0) {
		Files f = {0};
		f.nfiles = parts;
		sources(m, &(*texts)[0], &(*texts)[1], &(*texts)[2], &f);
		parts_files(m, &f, &(*texts)[3], m->name, "the\n * model's functions");
		(*names)[2] = xprintf("%s_private.h", m->name);
		for (i = 0; i < parts; i++)
			(*names)[3 + i] = xprintf("%s_part%d.c", m->name, i + 1);
	} else
		emit_c_sources(m, &(*texts)[0], &(*texts)[1]);
}

static int
emit(const Model *m, const char *outdir, const EmitOptions *opt)
{
	const char **names;
	Buf *texts;
	int n;

	emit_c_files(m, opt ? opt->parts : 0, &n, &names, &texts);
	return emit_files(outdir, n, names, texts);
}

const Backend backend_c = {"c", emit};

