/*
 * emit_mpi.c - the MPI backend: the single-process <m>.h and <m>.c, and
 * <m>_mpi.c, the model partitioned over ranks (runtime/brt_mpi.h).
 *
 * <m>_mpi.c holds, per rank, an outputs function, a derivatives function,
 * for a model with memory an update function, and one step function per
 * fixed-step method, written from the same block code as the
 * single-process functions (blocks.c through Emit);
 * the rank computes only the blocks it owns, in execution order, phase
 * by phase (partition.c), storing the signals that others read into the
 * cut buffer and reading those that others computed from it after each
 * exchange.  A received signal is declared as the same const local that
 * the single-process function would have computed, so every block's
 * code, and every state's stage arithmetic, is the single process's,
 * and the trace is the same bit for bit.  The update runs first in every
 * step, as the single process's <m>_update does: each rank stores the
 * held outputs and updates the memory of the blocks it owns, in its own
 * copy of the States struct, and advances its own copy of the step
 * counter; at the stages a held value that another rank reads crosses
 * in the derivatives, computed from its owner's memory.
 *
 * The generated main() comes from runtime/mpi_main.c.in.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "emit.h"
#include "../../runtime/brt_model.h"

/* The exchange of phase ph of `kind` in rank r's function, written by e:
 * what it sends, the call, what it receives, declared (declare) as the
 * const locals the single process would have computed, else stored
 * where e's spill says (the rank's Signals struct). */
static void
exchange(Buf *b, const Model *m, const Partition *pt, Emit *e, int kind,
         int r, int ph, const char *eval, int declare)
{
	int c, j, to;

	emit_read(e, "c", -1);
	emit_read_root(e, eval);
	for (c = 0, to = -1; c < pt->nx; c++) {
		const Crossing *x = &pt->x[c];
		if (x->kind != kind || x->phase != ph || x->from != r)
			continue;
		if (x->to != to)
			buf_printf(b, "\t/* to rank %d */\n", to = x->to);
		for (j = 0; j < x->width; j++)
			buf_printf(b, "\tc->v[%d] = %s;\n", x->slot + j,
			           emit_sigel(e, x->block, x->port, j));
	}
	buf_printf(b, "\tc->exchange(c, %s, %d);\n", eval, ph);
	for (c = 0; c < pt->nx; c++) {
		const Crossing *x = &pt->x[c];
		const Block *s = &m->blocks[x->block];
		const char *name, *from;
		if (x->kind != kind || x->phase != ph || x->to != r)
			continue;
		name = emit_sigdef(e, x->block, x->port);
		from = xprintf("\t/* from rank %d: %s '%s' */\n", x->from,
		               block_type(s->kind), s->path);
		if (!declare) {
			buf_puts(b, from);
			for (j = 0; j < x->width; j++)
				buf_printf(b, x->width == 1 ? "\t%s = c->v[%d];\n"
				           : "\t%s[%d] = c->v[%d];\n", name,
				           x->width == 1 ? x->slot : j, x->slot + j);
			continue;
		}
		emit_note(e, from);
		emit_decl(e);
		if (x->width == 1)
			buf_printf(b, "\tconst double %s = c->v[%d];\n", name, x->slot);
		else {
			buf_printf(b, "\tconst double %s[%d] = {", name, x->width);
			for (j = 0; j < x->width; j++)
				buf_printf(b, "%sc->v[%d]", j ? ", " : "", x->slot + j);
			buf_puts(b, "};\n");
		}
		emit_decl_end(e, name);
	}
}

/* The code of rank r's share of one evaluation of `kind`. */
static void
evaluation(Buf *b, const Model *m, const Partition *pt, Emit *e, int kind,
           int r, const char *eval)
{
	const Need *n = &pt->eval[kind];
	Need sel;
	int ph, i;

	sel.port = n->port;
	sel.block = xalloc((size_t)m->nblocks + 1);
	for (ph = 0; ph <= pt->maxphase[kind]; ph++) {
		int any = 0;
		for (i = 0; i < m->nblocks; i++) {
			sel.block[i] = n->block[i] && pt->owner[i] == r &&
			               pt->phase[kind][i] == ph;
			any |= sel.block[i];
		}
		if (any) {
			emit_sep(e);
			emit_blocks(e, &sel);
		}
		if (ph >= pt->nphases[kind])
			continue;
		emit_sep(e);
		exchange(b, m, pt, e, kind, r, ph, eval, 1);
	}
}

/* ---- a big model's rank functions, in parts ------------------------------ */

/* Rank r's function of one evaluation kind in a big model is cut, as
 * the single process's functions are (emit_c.c), into parts of at most
 * part_budget blocks each, in execution order; no part spans two phases,
 * since the exchanges stay in the function that calls the parts.  The
 * derivatives of the rank's state blocks take parts of their own after
 * the last phase.  What a part computes and another part, a derivative
 * elsewhere or an exchange reads, and what arrives from other ranks,
 * lives in the rank's Signals struct (Emit.spill). */
typedef struct {
	int n;                 /* parts of blocks; 0: the function is whole */
	int *of;               /* per block: its part, -1 when not computed */
	int *phase;            /* per part: its phase */
	int nd;                /* parts of derivatives, after them */
	int *dof;              /* per state block: its derivative's part */
	unsigned char *spill;  /* per block: outputs and flags in Signals */
} Plan;

/* 1 if rank r computes the derivatives of block k. */
static int
owns(const Partition *pt, const Block *k, int r)
{
	return k->nx > 0 && !k->virt && k->kind != BK_NKINDS &&
	       pt->owner[k->index] == r;
}

static int
part_budget(const Model *m)
{
	return m->split > 0 ? m->split : PART_BLOCKS;
}

/* The parts of rank r's function of `kind` (with derivs, and the
 * derivatives of its states); n == 0 when it stays whole. */
static Plan
plan(const Model *m, const Partition *pt, int kind, int r, int derivs)
{
	const Need *n = &pt->eval[kind];
	Plan pl = {0};
	unsigned char *has;
	int i, j, c, ph, count = 0, inpart, budget = part_budget(m);

	for (i = 0; i < m->nblocks; i++)
		count += n->block[i] && pt->owner[i] == r;
	if (!emit_big(m) || (m->split == 0 && count <= FUSE_MAX))
		return pl;
	pl.of = xalloc((size_t)m->nblocks * sizeof *pl.of + 1);
	pl.dof = xalloc((size_t)m->nblocks * sizeof *pl.dof + 1);
	pl.phase = xalloc((size_t)count * sizeof *pl.phase + sizeof *pl.phase);
	pl.spill = xalloc((size_t)m->nblocks + 1);
	has = xalloc((size_t)m->nblocks + 1);
	for (i = 0; i < m->nblocks; i++)
		pl.of[i] = pl.dof[i] = -1;
	for (ph = 0; ph <= pt->maxphase[kind]; ph++) {
		inpart = budget;
		for (i = 0; i < m->norder; i++) {
			int k = m->order[i];
			if (!n->block[k] || pt->owner[k] != r || pt->phase[kind][k] != ph)
				continue;
			if (inpart == budget) {
				pl.phase[pl.n++] = ph;
				inpart = 0;
			}
			pl.of[k] = pl.n - 1;
			inpart++;
		}
	}
	inpart = budget;
	for (i = 0; derivs && i < m->norder; i++) {
		const Block *k = &m->blocks[m->order[i]];
		if (!owns(pt, k, r))
			continue;
		if (inpart == budget) {
			pl.nd++;
			inpart = 0;
		}
		pl.dof[k->index] = pl.n + pl.nd - 1;
		inpart++;
	}
	/* what rank r has: what it computes, what arrives from others */
	for (i = 0; i < m->nblocks; i++)
		has[i] = pl.of[i] >= 0;
	for (c = 0; c < pt->nx; c++)
		if (pt->x[c].kind == kind && pt->x[c].to == r)
			has[pt->x[c].block] = 1;
	/* read in another part (what was never computed here stays a
	 * local: the C compiler then says so, as in the whole function) */
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int at[2], a;
		at[0] = pl.of[i];
		at[1] = pl.dof[i];
		for (a = 0; a < 2; a++) {
			if (at[a] < 0)
				continue;
			for (j = 0; j < k->nin; j++) {
				int src = k->in[j].block;
				if (has[src] && pl.of[src] != at[a])
					pl.spill[src] = 1;
			}
			if (k->gate >= 0 && has[k->gate] && pl.of[k->gate] != at[a])
				pl.spill[k->gate] = 1;
		}
	}
	/* what the exchanges send and receive */
	for (c = 0; c < pt->nx; c++)
		if (pt->x[c].kind == kind && (pt->x[c].from == r || pt->x[c].to == r))
			pl.spill[pt->x[c].block] = 1;
	/* the update: what the memory updates read (a block's own outputs,
	 * its inputs) and the control flags, as the single process's */
	for (i = 0; kind == EV_UPDATE && i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int mem = k->nd > 0 || emit_stored(k);
		if (has[i] && (mem || BK_ENABLING(k->kind) ||
		               k->kind == BK_TRIGGERPORT))
			pl.spill[i] = 1;
		for (j = 0; mem && pt->owner[i] == r && j < k->nin; j++)
			if (has[k->in[j].block])
				pl.spill[k->in[j].block] = 1;
	}
	return pl;
}

/* How the parts of one kind of rank function are declared and called. */
typedef struct {
	const char *fn;             /* "outputs", "derivs", "update" */
	const char *params;         /* the parts' parameters before s */
	const char *const *names;   /* the parts' argument names, s last */
	const char *tick;           /* body_write's tick: hit flags */
} PartKind;

/* Appends part q of rank r's function (pk), whose text is y's (or
 * text), to o or f's files, and to the calling function (writing t) the
 * call of it. */
static void
part_fn(Buf *o, Files *f, Emit *t, const Model *m, int r, const PartKind *pk,
        int q, const char *cs, Body *y, const char *text, const char *what)
{
	Buf pruned = {0}, *def;
	int i;

	if (!text)
		body_write(&pruned, y, m, pk->tick, NULL);
	def = parts_open(f, o, xprintf("/* Part %d of %s_rank%d_%s: %s. */", q + 1,
	                 m->name, r, pk->fn, what),
	                 xprintf("%s_rank%d_%s_%d(%s, %s%s_rank%d_Signals *s)",
	                         m->name, r, pk->fn, q + 1, pk->params, cs, m->name,
	                         r));
	buf_puts(def, "{\n");
	emit_body(def, text ? text : pruned.s ? pruned.s : "", pk->names, &y->used);
	buf_puts(def, "}\n\n");
	free(pruned.s);
	buf_printf(t->b, "\t%s_rank%d_%s_%d(", m->name, r, pk->fn, q + 1);
	for (i = 0; pk->names[i + 1]; i++) {
		emit_read(t, pk->names[i], -1);
		buf_printf(t->b, "%s, ", pk->names[i]);
	}
	emit_read(t, "s", -1);
	buf_puts(t->b, "s);\n");
}

/* Writes the parts of rank r's function of `kind` (pl) to o, and the
 * calls of them, phase by phase around the exchanges, by t (a body's
 * writer); e is set as the whole function's evaluation would be. */
static void
parts_of(Buf *o, Files *f, Emit *t, const Model *m, const Partition *pt,
         const Emit *e, int kind, int r, const Plan *pl, const PartKind *pk,
         const char *eval)
{
	const Need *n = &pt->eval[kind];
	Need sel;
	int ph, q, i;

	sel.port = n->port;
	sel.block = xalloc((size_t)m->nblocks + 1);
	for (ph = 0, q = 0; ph <= pt->maxphase[kind]; ph++) {
		for (; q < pl->n && pl->phase[q] == ph; q++) {
			Buf b = {0};
			Body y;
			Emit local = *e;
			body_start(&y, &b, &local);
			local.spill = pl->spill;
			for (i = 0; i < m->nblocks; i++)
				sel.block[i] = pl->of[i] == q;
			emit_blocks(&local, &sel);
			part_fn(o, f, t, m, r, pk, q, "", &y, NULL,
			        xprintf("phase %d", ph));
			free(b.s);
		}
		if (ph < pt->nphases[kind])
			exchange(t->b, m, pt, t, kind, r, ph, eval, 0);
	}
	for (q = pl->n; q < pl->n + pl->nd; q++) {
		Buf b = {0};
		Body y;
		Emit local = *e;
		body_start(&y, &b, &local);
		local.spill = pl->spill;
		for (i = 0; i < m->norder; i++)
			if (pl->dof[m->order[i]] == q)
				emit_derivs(&local, &m->blocks[m->order[i]], "dx->");
		part_fn(o, f, t, m, r, pk, q, "", &y, NULL, "derivatives");
		free(b.s);
	}
}

/* Starts the body of a function in parts: its Signals struct. */
static void
parts_start(Body *y, Buf *b, Emit *t, const Emit *e, const Model *m, int r,
            const Plan *pl)
{
	*t = *e;
	body_start(y, b, t);
	t->spill = pl->spill;
	buf_printf(b, "\t%s_rank%d_Signals sig;\n\t%s_rank%d_Signals *const s = "
	           "&sig;\n\n", m->name, r, m->name, r);
}

static void
outputs_fn(Buf *o, Files *f, const Model *m, const Partition *pt,
            const Emit *e, int r, const Plan *pl)
{
	static const char *const pnames[] = {"t", "x", "u", "p", "y", "s", NULL};
	const PartKind pk = {"outputs", xprintf("double t, const %s_States *x, "
	                     "const %s_Inputs *u,\n    const %s_Params *p, "
	                     "%s_Outputs *y", m->name, m->name, m->name, m->name),
	                     pnames, "x->tick_"};
	const char *const args[] = {"t", "x", "u", "p", "y", "c", NULL};
	Buf b = {0}, pruned = {0};
	Body y;
	Emit local = *e, top;

	local.major = 1;
	local.subst = 1;   /* as the single process's outputs */
	if (pl->n) {
		Buf parts = {0};
		parts_start(&y, &b, &top, &local, m, r, pl);
		parts_of(&parts, f, &top, m, pt, &local, EV_OUTPUTS, r, pl, &pk,
		         "BRT_EVAL_OUTPUTS");
		buf_puts(o, parts.s ? parts.s : "");
		free(parts.s);
	} else {
		body_start(&y, &b, &local);
		evaluation(&b, m, pt, &local, EV_OUTPUTS, r, "BRT_EVAL_OUTPUTS");
	}
	buf_printf(o, "static void\n%s_rank%d_outputs(double t,\n    const "
	           "%s_States *x,\n    const %s_Inputs *u,\n    const %s_Params "
	           "*p,\n    %s_Outputs *y, brt_Cut *c)\n{\n", m->name, r,
	           m->name, m->name, m->name, m->name);
	if (pl->n)
		emit_body_of(o, &y, args);
	else {
		body_write(&pruned, &y, m, "x->tick_", NULL);
		emit_body(o, pruned.s ? pruned.s : "", args, &y.used);
	}
	buf_puts(o, "}\n\n");
	free(pruned.s);
	free(b.s);
}

/* The memory parts of rank r's update in parts: the restarts (first)
 * and the control ports (last) of the subsystems it owns, the stores
 * and memory updates of its blocks a part's worth at a time (each block
 * writes only its own memory, from signals computed before), its step
 * counter last; as the single process's update in parts (emit_c.c). */
static void
memory_parts(Buf *o, Files *f, Emit *t, const Model *m, const Emit *e,
             const unsigned char *mine, int r, const Plan *pl,
             const PartKind *pk)
{
	int start, q = pl->n;

	for (start = 0; start <= m->norder; ) {
		Emit local = *e;
		Body y;
		unsigned what = start == 0 ? UPD_RESETS | UPD_STORES : UPD_STORES;
		int taken = 0, from = start;
		const char *text;
		for (; start < m->norder && taken < part_budget(m); start++) {
			const Block *k = &m->blocks[m->order[start]];
			taken += mine[k->index] && (k->nd > 0 || emit_stored(k)) &&
			         !BK_ENABLING(k->kind) && k->kind != BK_TRIGGERPORT;
		}
		if (start == m->norder) {
			what |= UPD_CONTROL | UPD_TICK;
			start++;
		}
		local.spill = pl->spill;
		local.body = NULL;
		text = emit_update_text(&local, mine, what, from,
		                        start < m->norder ? start : m->norder, &y);
		part_fn(o, f, t, m, r, pk, q++, "const ", &y, text, "memory");
	}
}

/* Rank r's share of the update at the start of a step: the update
 * evaluation, then the stores and updates of its own blocks. */
static void
update_fn(Buf *o, Files *f, const Model *m, const Partition *pt,
           const Emit *e, int r, const Plan *pl)
{
	static const char *const pnames[] = {"t", "x", "u", "p", "s", NULL};
	const PartKind pk = {"update", xprintf("double t, %s_States *x, const "
	                     "%s_Inputs *u,\n    const %s_Params *p", m->name,
	                     m->name, m->name), pnames, "x->tick_"};
	const char *const args[] = {"t", "x", "u", "p", "c", NULL};
	unsigned char *mine = xalloc((size_t)m->nblocks + 1);
	Buf b = {0}, parts = {0};
	Body y;
	Emit local = *e, top;
	int i;

	for (i = 0; i < m->nblocks; i++)
		mine[i] = pt->owner[i] == r;
	local.major = 1;
	local.subst = 1;   /* as the single process's update */
	local.xm = NULL;
	if (pl->n) {
		parts_start(&y, &b, &top, &local, m, r, pl);
		parts_of(&parts, f, &top, m, pt, &local, EV_UPDATE, r, pl, &pk,
		         "BRT_EVAL_UPDATE");
		memory_parts(&parts, f, &top, m, &local, mine, r, pl, &pk);
		buf_puts(o, parts.s ? parts.s : "");
		free(parts.s);
	} else {
		body_start(&y, &b, &local);
		evaluation(&b, m, pt, &local, EV_UPDATE, r, "BRT_EVAL_UPDATE");
		emit_sep(&local);
	}
	buf_printf(o, "static void\n%s_rank%d_update(double t, %s_States *x,\n"
	           "    const %s_Inputs *u,\n    const %s_Params *p, brt_Cut *c)"
	           "\n{\n", m->name, r, m->name, m->name, m->name);
	if (pl->n)
		emit_body_of(o, &y, args);
	else {
		/* the update writes y: then what it read is known */
		const char *text = emit_update_rest(&local, mine);
		emit_body(o, text, args, &y.used);
	}
	buf_puts(o, "}\n\n");
	free(b.s);
}

static void
derivs_fn(Buf *o, Files *f, const Model *m, const Partition *pt,
           const Emit *e, int r, const Plan *pl)
{
	static const char *const pnames[] = {"t", "xm", "x", "u", "p", "dx", "s",
	                                      NULL};
	const PartKind pk = {"derivs", xprintf("double t, const %s_States *xm, "
	                     "const %s_States *x,\n    const %s_Inputs *u, const "
	                     "%s_Params *p, %s_States *dx", m->name, m->name,
	                     m->name, m->name, m->name), pnames, NULL};
	const char *const args[] = {"stage", "t", "xm", "x", "u", "p", "dx", "c",
	                            NULL};
	Buf b = {0}, pruned = {0};
	Body y;
	Emit local = *e, top;
	int i;

	local.xm = "xm->";
	if (pl->n || pl->nd) {
		Buf parts = {0};
		parts_start(&y, &b, &top, &local, m, r, pl);
		parts_of(&parts, f, &top, m, pt, &local, EV_DERIVS, r, pl, &pk, "stage");
		buf_puts(o, parts.s ? parts.s : "");
		free(parts.s);
	} else {
		body_start(&y, &b, &local);
		evaluation(&b, m, pt, &local, EV_DERIVS, r, "stage");
		for (i = 0; i < m->norder; i++) {
			const Block *k = &m->blocks[m->order[i]];
			if (!owns(pt, k, r))
				continue;
			emit_sep(&local);
			emit_derivs(&local, k, "dx->");
		}
	}
	/* not inline: the exchanges inside gain nothing from fusing it into
	 * the stages, and five methods' worth of copies would multiply the C
	 * compiler's work on a big model */
	buf_printf(o, "static void\n%s_rank%d_derivs(int stage, double t,"
	           "\n    const %s_States *xm,\n    const %s_States *x,\n    const "
	           "%s_Inputs *u,\n    const %s_Params *p,\n    %s_States *dx, "
	           "brt_Cut *c)\n{\n", m->name, r, m->name, m->name, m->name,
	           m->name, m->name);
	if (pl->n || pl->nd)
		emit_body_of(o, &y, args);
	else {
		/* what only a major step reads (an Integrator's reset input) */
		body_write(&pruned, &y, m, NULL, NULL);
		emit_body(o, pruned.s ? pruned.s : "", args, &y.used);
	}
	buf_puts(o, "}\n\n");
	free(b.s);
	free(pruned.s);
}

/* The state fields of rank r, as rk_combine() takes them: a lane group's
 * elements one by one, since the group's other lanes are other ranks'. */
static int
fields(const Model *m, const Partition *pt, int r, Field *f)
{
	int i, j, nf = 0;
	Emit e = {0};

	e.m = m;
	e.x = "";
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (!owns(pt, k, r))
			continue;
		if (!emit_inlane(m, k)) {
			f[nf].cname = k->cname;
			f[nf++].n = k->nx;
			continue;
		}
		for (j = 0; j < k->nx; j++) {
			f[nf].cname = emit_x(&e, k, j);
			f[nf++].n = 1;
		}
	}
	return nf;
}

/* A big model's rank r: the constant table of the runs of doubles its
 * states take in the States struct (where the continuous states lead,
 * in block order, all doubles), written to o, in fl. */
static void
runs_table(Buf *o, const Model *m, const Partition *pt, int r, Flat *fl)
{
	int i, at = 0, from = -1;
	Buf rows = {0};

	fl->n = 0;
	fl->nruns = 0;
	fl->runs = xprintf("%s_rank%d_xruns", m->name, r);
	for (i = 0; i <= m->nblocks; i++) {
		const Block *k = i < m->nblocks ? &m->blocks[i] : NULL;
		int mine = k && owns(pt, k, r);
		if (k && !(k->nx && !k->virt))
			continue;
		if (mine && from < 0)
			from = at;
		if (!mine && from >= 0) {
			buf_printf(&rows, "\t{%d, %d},\n", from, at);
			fl->nruns++;
			from = -1;
		}
		if (k)
			at += k->nx;
	}
	if (fl->nruns)
		buf_printf(o, "/* The states of rank %d: doubles [from, to) of "
		           "%s_States. */\nstatic const int %s[][2] = {\n%s};\n\n",
		           r, m->name, fl->runs, rows.s);
	free(rows.s);
}

static void
method_fn(Buf *o, const Model *m, int r, const Tableau *tb, const Field *f,
          int nf, const Flat *fl)
{
	const char *const args[] = {"t", "h", "x", "u", "p", "c", NULL};
	Buf b = {0};
	Map used = {0};
	int s, j;

	buf_printf(o, "static void\n%s_rank%d_step_%s(double t, double h,\n"
	           "    %s_States *BLOCKC_RESTRICT x,\n"
	           "    const %s_Inputs *BLOCKC_RESTRICT u,\n"
	           "    const %s_Params *BLOCKC_RESTRICT p, brt_Cut *c)\n{\n",
	           m->name, r, tb->name, m->name, m->name, m->name);
	rk_stages(&b, tb, f, nf, xprintf("%s_States", m->name),
	          xprintf("%s_rank%d_derivs", m->name, r), 1, ", c", fl);
	/* each stage calls the rank's derivatives (t + c h, x, xs, u, p,
	 * &k, c); h is read by a stage time after the first or by the
	 * combinations of the rank's states */
	for (j = 0; args[j]; j++)
		if (strcmp(args[j], "h") != 0)
			map_put(&used, args[j], 1);
	if (fl && !fl->nruns)
		nf = 0;
	for (s = 0; s < tb->stages; s++)
		if (nf || tb->c[s].num)
			map_put(&used, "h", 1);
	emit_body(o, b.s, args, &used);
	buf_puts(o, "}\n\n");
	free(b.s);
}

static void
step_fn(Buf *o, const Model *m, const Partition *pt, const Emit *e,
        int r)
{
	Field *f;
	int nf, i, n = 1;

	for (i = 0; i < m->nblocks; i++)
		n += m->blocks[i].nx;
	Buf proj = {0};
	Emit local = *e;
	Flat fl = {0};

	f = xalloc((size_t)n * sizeof *f);
	nf = fields(m, pt, r, f);
	if (emit_big(m))
		runs_table(o, m, pt, r, &fl);
	for (i = 0; i < BRT_NMETHODS; i++)
		if (m->methods & 1u << i)
			method_fn(o, m, r, &rk_tableaux[i], f, nf,
			          emit_big(m) ? &fl : NULL);
	local.b = &proj;
	for (i = 0; i < m->nblocks; i++)
		if (owns(pt, &m->blocks[i], r))
			emit_projection(&local, &m->blocks[i]);
	buf_printf(o, "static void\n%s_rank%d_step(brt_Method method, double t, "
	           "double h,\n    %s_States *x,\n    const %s_Inputs *u,\n    "
	           "const %s_Params *p, brt_Cut *c)\n{\n", m->name, r, m->name,
	           m->name, m->name);
	if (m->memory)
		buf_printf(o, "\t%s_rank%d_update(t, x, u, p, c);\n", m->name, r);
	rk_switch(o, m, "\t", "method",
	          xprintf("%s_rank%d_step_$(t, h, x, u, p, c);", m->name, r));
	if (proj.s)
		buf_puts(o, proj.s);
	buf_puts(o, "}\n\n");
	free(proj.s);
}

/* <m>_mpi.c into o; with f->nfiles, its parts go to f's files and what
 * they share with it (the includes, the tables, the ranks' Signals
 * structs, the parts' declarations) to <m>_mpi_private.h, priv. */
static void
mpi_c(Buf *o, Buf *priv, Files *f, const Model *m, const Partition *pt,
      const char *report)
{
	Buf *data = f->nfiles ? priv : o;
	static const char *const kinds[EV_NKINDS] = {"BRT_MSG_DERIVS",
	                                             "BRT_MSG_OUTPUTS",
	                                             "BRT_MSG_UPDATE"};
	const char *nm = m->name;
	Emit e = {0};
	const char *s;
	int r, i, k;

	e.m = m;
	e.t = "t";
	e.x = "x->";
	e.u = "u->";
	e.p = "p->";
	buf_printf(o, "/*\n * %s_mpi.c - generated by blockc from %s:\n * the "
	           "model over %d MPI ranks (runtime/brt_mpi.h).\n * Edit the "
	           "diagram, not this file.\n *\n", nm, emit_basename(m->file),
	           pt->nranks);
	for (s = report; *s;) {
		const char *nl = strchr(s, '\n');
		int len = nl ? (int)(nl - s) : (int)strlen(s);
		buf_printf(o, len ? " * %.*s\n" : " *\n", len, s);
		s += len + (nl != NULL);
	}
	buf_puts(o, " */\n");
	if (f->nfiles) {
		buf_printf(o, "#include \"%s_mpi_private.h\"\n\n", nm);
		buf_printf(priv, "/*\n * %s_mpi_private.h - generated by blockc from "
		           "%s: what %s_mpi.c and\n * its part files %s_mpi_part1.c ... "
		           "%s_mpi_part%d.c share.  Edit the\n * diagram, not this "
		           "file.\n */\n#ifndef %s_MPI_PRIVATE_H\n#define "
		           "%s_MPI_PRIVATE_H\n\n", nm, emit_basename(m->file), nm, nm,
		           nm, f->nfiles, nm, nm);
	}
	buf_printf(data, "#include <math.h>\n#include <stddef.h>\n\n#include "
	           "\"brt_mpi.h\"\n#include \"%s.h\"\n", nm);
	emit_includes(data, m);
	buf_putc(data, '\n');
	for (r = 0; r < pt->nranks; r++) {
		Plan po = plan(m, pt, EV_OUTPUTS, r, 0);
		Plan pd = plan(m, pt, EV_DERIVS, r, 1);
		Plan pu = {0};
		if (m->memory)
			pu = plan(m, pt, EV_UPDATE, r, 0);
		buf_printf(o, "/* ---- rank %d ---- */\n\n", r);
		if (po.n || pd.n || pd.nd || pu.n) {
			Buf fl = {0};
			unsigned char *done = xalloc((size_t)m->nblocks + 1);
			emit_signals_fields(&fl, m, po.spill, done);
			emit_signals_fields(&fl, m, pd.spill, done);
			emit_signals_fields(&fl, m, pu.spill, done);
			buf_printf(data, "/* What one part of a rank %d function computes "
			           "and another part or an\n * exchange reads, or what "
			           "arrives from another rank. */\ntypedef struct {\n%s} "
			           "%s_rank%d_Signals;\n\n", r, fl.s ? fl.s : "\tint none;\n",
			           nm, r);
			free(fl.s);
		}
		outputs_fn(o, f, m, pt, &e, r, &po);
		derivs_fn(o, f, m, pt, &e, r, &pd);
		if (m->memory)
			update_fn(o, f, m, pt, &e, r, &pu);
		step_fn(o, m, pt, &e, r);
		buf_printf(o, "static void\nrank%d_outputs_(double t, const void *x, "
		           "const void *u, const void *p,\n    void *y, brt_Cut *c)\n"
		           "{\n\t%s_rank%d_outputs(t, x, u, p, y, c);\n}\n\n"
		           "static void\nrank%d_step_(brt_Method m, double t, double h, "
		           "void *x, const void *u,\n    const void *p, brt_Cut *c)\n"
		           "{\n\t%s_rank%d_step(m, t, h, x, u, p, c);\n}\n\n", r, nm,
		           r, r, nm, r);
	}
	if (pt->nmsg) {
		buf_printf(o, "/* kind, phase, from, to, first slot, slots */\n"
		           "static const brt_Msg %s_msgs[] = {\n", nm);
		for (i = 0; i < pt->nmsg; i++) {
			const Message *g = &pt->msg[i];
			buf_printf(o, "\t{%s, %d, %d, %d, %d, %d},", kinds[g->kind],
			           g->phase, g->from, g->to, g->offset, g->count);
			buf_puts(o, " /*");
			for (k = g->first; k < g->first + g->n && k < g->first + 3; k++)
				buf_printf(o, " %s", m->blocks[pt->x[k].block].path);
			if (g->n > 3)
				buf_printf(o, " (+%d)", g->n - 3);
			buf_puts(o, " */\n");
		}
		buf_puts(o, "};\n\n");
	}
	buf_printf(o, "static const brt_Rank %s_ranks[] = {\n", nm);
	for (r = 0; r < pt->nranks; r++)
		buf_printf(o, "\t{rank%d_outputs_, rank%d_step_},\n", r, r);
	buf_puts(o, "};\n\n");
	buf_printf(o, "const brt_Partition %s_partition = {\n\t&%s_model,\n"
	           "\t\"%s\",\n\t%d,\n\t%d,\n\t{%d, %d, %d},\n\t%d, %s,\n\t%s_ranks\n"
	           "};\n", nm, nm, pt->hash, pt->nranks, pt->nslots,
	           pt->nphases[EV_DERIVS], pt->nphases[EV_OUTPUTS],
	           pt->nphases[EV_UPDATE], pt->nmsg,
	           pt->nmsg ? xprintf("%s_msgs", nm) : "NULL", nm);
	if (f->nfiles) {
		buf_printf(priv, "/* The parts of the ranks' functions, in the part "
		           "files. */\n%s\n#endif\n", f->protos.s ? f->protos.s : "");
		free(f->protos.s);
		f->protos.s = NULL;
	}
}

static int
emit(const Model *m, const char *outdir, const EmitOptions *opt)
{
	Buf *t, *all, report = {0};
	const char **names, **allnames;
	Partition *pt;
	Files f = {0};
	int n, nall, ok, i;

	if (!(pt = partition_model(m, opt->ranks)))
		return 0;
	partition_report(&report, m, pt);
	if (!opt->quiet)
		fputs(report.s, stderr);
	/* the single process's files (a big model's parts in files of their
	 * own with --parts), then <m>_mpi.c; the ranks compare a hash of all
	 * the code */
	emit_c_files(m, opt->parts, &n, &names, &t);
	partition_hash(pt, m, n, t);
	nall = n + 1 + (opt->parts > 0 ? opt->parts + 1 : 0);
	all = xalloc((size_t)nall * sizeof *all);
	allnames = xalloc((size_t)nall * sizeof *allnames);
	memcpy(all, t, (size_t)n * sizeof *all);
	memcpy(allnames, names, (size_t)n * sizeof *allnames);
	f.nfiles = opt->parts > 0 ? opt->parts : 0;
	f.host_only = 1;
	mpi_c(&all[n], &all[n + 1], &f, m, pt, report.s);
	allnames[n] = xprintf("%s_mpi.c", m->name);
	if (f.nfiles) {
		allnames[n + 1] = xprintf("%s_mpi_private.h", m->name);
		parts_files(m, &f, &all[n + 2], xprintf("%s_mpi", m->name),
		            "the\n * ranks' functions");
		for (i = 0; i < f.nfiles; i++)
			allnames[n + 2 + i] = xprintf("%s_mpi_part%d.c", m->name, i + 1);
	}
	ok = emit_files(outdir, nall, allnames, all);
	free(report.s);
	return ok;
}

const Backend backend_mpi = {"mpi", emit};
