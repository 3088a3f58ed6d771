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

/* The code of rank r's share of one evaluation of `kind`. */
static void
evaluation(Buf *b, const Model *m, const Partition *pt, Emit *e, int kind,
           int r, const char *eval)
{
	const Need *n = &pt->eval[kind];
	Need sel;
	int ph, i, j, c, to;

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
			if (x->kind != kind || x->phase != ph || x->to != r)
				continue;
			const char *name = emit_sigdef(e, x->block, x->port);
			emit_note(e, xprintf("\t/* from rank %d: %s '%s' */\n", x->from,
			                     block_type(s->kind), s->path));
			emit_decl(e);
			if (x->width == 1)
				buf_printf(b, "\tconst double %s = c->v[%d];\n", name,
				           x->slot);
			else {
				buf_printf(b, "\tconst double %s[%d] = {", name, x->width);
				for (j = 0; j < x->width; j++)
					buf_printf(b, "%sc->v[%d]", j ? ", " : "", x->slot + j);
				buf_puts(b, "};\n");
			}
			emit_decl_end(e, name);
		}
	}
}

static void
outputs_fn(Buf *o, const Model *m, const Partition *pt, const Emit *e,
           int r)
{
	const char *const args[] = {"t", "x", "u", "p", "y", "c", NULL};
	Buf b = {0}, pruned = {0};
	Body y;
	Emit local = *e;

	body_start(&y, &b, &local);
	local.major = 1;
	local.subst = 1;   /* as the single process's outputs */
	evaluation(&b, m, pt, &local, EV_OUTPUTS, r, "BRT_EVAL_OUTPUTS");
	buf_printf(o, "static void\n%s_rank%d_outputs(double t,\n    const "
	           "%s_States *x,\n    const %s_Inputs *u,\n    const %s_Params "
	           "*p,\n    %s_Outputs *y, brt_Cut *c)\n{\n", m->name, r,
	           m->name, m->name, m->name, m->name);
	body_write(&pruned, &y, m, "x->tick_", NULL);
	emit_body(o, pruned.s ? pruned.s : "", args, &y.used);
	buf_puts(o, "}\n\n");
	free(pruned.s);
	free(b.s);
}

/* Rank r's share of the update at the start of a step: the update
 * evaluation, then the stores and updates of its own blocks. */
static void
update_fn(Buf *o, const Model *m, const Partition *pt, const Emit *e,
          int r)
{
	const char *const args[] = {"t", "x", "u", "p", "c", NULL};
	unsigned char *mine = xalloc((size_t)m->nblocks + 1);
	Buf b = {0};
	Body y;
	Emit local = *e;
	int i;

	body_start(&y, &b, &local);
	local.major = 1;
	local.subst = 1;   /* as the single process's update */
	local.xm = NULL;
	evaluation(&b, m, pt, &local, EV_UPDATE, r, "BRT_EVAL_UPDATE");
	emit_sep(&local);
	for (i = 0; i < m->nblocks; i++)
		mine[i] = pt->owner[i] == r;
	buf_printf(o, "static void\n%s_rank%d_update(double t, %s_States *x,\n"
	           "    const %s_Inputs *u,\n    const %s_Params *p, brt_Cut *c)"
	           "\n{\n", m->name, r, m->name, m->name, m->name);
	{
		/* the update writes y: then what it read is known */
		const char *text = emit_update_rest(&local, mine);
		emit_body(o, text, args, &y.used);
	}
	buf_puts(o, "}\n\n");
	free(b.s);
}

static int
owns(const Partition *pt, const Block *k, int r)
{
	return k->nx > 0 && !k->virt && k->kind != BK_NKINDS &&
	       pt->owner[k->index] == r;
}

static void
derivs_fn(Buf *o, const Model *m, const Partition *pt, const Emit *e,
          int r)
{
	const char *const args[] = {"stage", "t", "xm", "x", "u", "p", "dx", "c",
	                            NULL};
	Buf b = {0}, pruned = {0};
	Body y;
	Emit local = *e;
	int i;

	body_start(&y, &b, &local);
	local.xm = "xm->";
	evaluation(&b, m, pt, &local, EV_DERIVS, r, "stage");
	for (i = 0; i < m->norder; i++) {
		const Block *k = &m->blocks[m->order[i]];
		if (!owns(pt, k, r))
			continue;
		emit_sep(&local);
		emit_derivs(&local, k, "dx->");
	}
	/* not inline: the exchanges inside gain nothing from fusing it into
	 * the stages, and five methods' worth of copies would multiply the C
	 * compiler's work on a big model */
	buf_printf(o, "static void\n%s_rank%d_derivs(int stage, double t,"
	           "\n    const %s_States *xm,\n    const %s_States *x,\n    const "
	           "%s_Inputs *u,\n    const %s_Params *p,\n    %s_States *dx, "
	           "brt_Cut *c)\n{\n", m->name, r, m->name, m->name, m->name,
	           m->name, m->name);
	/* what only a major step reads (an Integrator's reset input) */
	body_write(&pruned, &y, m, NULL, NULL);
	emit_body(o, pruned.s ? pruned.s : "", args, &y.used);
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

static void
method_fn(Buf *o, const Model *m, int r, const Tableau *tb, const Field *f,
          int nf)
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
	          xprintf("%s_rank%d_derivs", m->name, r), 1, ", c", 0);
	/* each stage calls the rank's derivatives (t + c h, x, xs, u, p,
	 * &k, c); h is read by a stage time after the first or by the
	 * combinations of the rank's states */
	for (j = 0; args[j]; j++)
		if (strcmp(args[j], "h") != 0)
			map_put(&used, args[j], 1);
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
	f = xalloc((size_t)n * sizeof *f);
	nf = fields(m, pt, r, f);
	Buf proj = {0};
	Emit local = *e;

	for (i = 0; i < BRT_NMETHODS; i++)
		if (m->methods & 1u << i)
			method_fn(o, m, r, &rk_tableaux[i], f, nf);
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

static void
mpi_c(Buf *o, const Model *m, const Partition *pt, const char *report)
{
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
	buf_printf(o, " */\n#include <math.h>\n#include <stddef.h>\n\n#include \"brt_mpi.h\"\n"
	           "#include \"%s.h\"\n", nm);
	emit_includes(o, m);
	buf_putc(o, '\n');
	for (r = 0; r < pt->nranks; r++) {
		buf_printf(o, "/* ---- rank %d ---- */\n\n", r);
		outputs_fn(o, m, pt, &e, r);
		derivs_fn(o, m, pt, &e, r);
		if (m->memory)
			update_fn(o, m, pt, &e, r);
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
}

static int
emit(const Model *m, const char *outdir, const EmitOptions *opt)
{
	Buf t[3] = {{0}, {0}, {0}}, report = {0};
	const char *names[3];
	Partition *pt;
	int ok;

	if (!(pt = partition_model(m, opt->ranks)))
		return 0;
	partition_report(&report, m, pt);
	if (!opt->quiet)
		fputs(report.s, stderr);
	emit_c_sources(m, &t[0], &t[1]);
	partition_hash(pt, m, 2, t);
	mpi_c(&t[2], m, pt, report.s);
	names[0] = xprintf("%s.h", m->name);
	names[1] = xprintf("%s.c", m->name);
	names[2] = xprintf("%s_mpi.c", m->name);
	ok = emit_files(outdir, 3, names, t);
	free(report.s);
	return ok;
}

const Backend backend_mpi = {"mpi", emit};
