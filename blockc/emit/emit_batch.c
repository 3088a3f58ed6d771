/*
 * emit_batch.c - the batch backends: N instances of one model, on CPU
 * cores (--target batch: <m>_batch.c) or on a CUDA GPU (--target cuda:
 * <m>_cuda.cu), beside the single-process <m>.h and <m>.c.
 *
 * Neither file holds code of any block.  Each includes <m>.c and writes
 * the single process's step over scalar locals: the same block code
 * (blocks.c through Emit, with states as x_<block>_<i> and derived
 * coefficients loaded from the block of parameters) and the same stage
 * arithmetic (rk.c), so an instance computes what the single process
 * does.  The CPU file steps a block of instances lane by lane in a loop
 * the compiler vectorises (<m>_step1_<method>); the CUDA file keeps a
 * thread's states in registers for the whole run (<m>_steps_<method>).
 * Outputs come from the single process's <m>_outputs() on an instance
 * gathered into the model's structs.  Layouts and the driver:
 * runtime/brt_batch.h.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "emit.h"
#include "../../runtime/brt_model.h"

/* 1 if state block k takes part in the step (not virtual, not removed). */
static int
stepped(const Block *k)
{
	return k->nx && !k->virt && k->kind != BK_NKINDS;
}

/* Appends the stage states s<s>_<k>_<i> of state block k (after the
 * first stage). */
static void
stage_states(Emit *e, const Tableau *tb, int s, const Block *k)
{
	int j;

	for (j = 0; s && j < k->nx; j++) {
		const char *el = xprintf("_%s_%d", k->cname, j);
		const char *xs = xprintf("s%d", s + 1);
		emit_decl(e);
		buf_printf(e->b, "\tconst double %s%s = x%s", xs, el, el);
		emit_wsum(e, tb->a[s], s, el);
		buf_puts(e->b, ";\n");
		emit_decl_end(e, xprintf("%s%s", xs, el));
	}
}

/* The kernels' storage: an instance's states in scalar locals
 * <Emit.x>_<block>_<i> ("x" at the step's start, "s2" at stage 2, ...),
 * its derived coefficients through <m>_P(field, i) (the first field with
 * the very same terms: the same double, loaded once for all), its memory
 * through <m>_X(member): the layout macros over the block of instances. */
static const char *
batch_state(const Emit *e, const Block *b, int i)
{
	const char *name = xprintf("%s_%s_%d", e->x, b->cname, i);
	emit_read(e, name, -1);
	return name;
}

static const char *
batch_coef(const Emit *e, const Block *b, const Coef *k, int i)
{
	const char *pm = xprintf("%s_P", e->m->name);
	(void)b;
	if (!k->derived)
		return NULL;
	emit_read_root(e, pm);
	return xprintf("%s(%s, %d)", pm, k->same ? k->same : k->name, i);
}

static const char *
batch_mem(const Emit *e, const char *member)
{
	const char *xm = xprintf("%s_X", e->m->name);
	emit_read_root(e, xm);
	return xprintf("%s(%s)", xm, member);
}

static const Storage storage_batch = {batch_state, batch_coef, batch_mem};

/* Makes e read stage s: its time, its states, its signals' suffix. */
static void
stage_set(Emit *e, const Tableau *tb, int s)
{
	Buf t = {0};

	rk_stagetime(&t, tb->c[s]);
	e->t = s ? xprintf("(%s)", t.s) : "t";
	e->stageh = tb->c[s].num != 0;
	free(t.s);
	e->x = s ? xprintf("s%d", s + 1) : "x";
	e->sfx = xprintf("_s%d", s + 1);
}

/* Appends the derivatives k<s>_<k>_<i> of state block k at the stage e
 * reads (stage_set). */
static void
stage_derivs(Emit *e, int s, const Block *k)
{
	int j;

	if (block_ops[k->kind]->emit_pre)
		block_ops[k->kind]->emit_pre(e, k, 1);
	for (j = 0; j < k->nx; j++) {
		const char *kn = xprintf("k%d_%s_%d", s + 1, k->cname, j);
		emit_decl(e);
		buf_printf(e->b, "\tconst double %s = ", kn);
		emit_deriv_el(e, k, j);
		buf_puts(e->b, ";\n");
		emit_decl_end(e, kn);
	}
}

/* Appends the update of state block k's locals by the weighted stages. */
static void
advance(Emit *e, const Tableau *tb, const Block *k)
{
	int j;

	for (j = 0; j < k->nx; j++) {
		const char *el = xprintf("_%s_%d", k->cname, j);
		buf_printf(e->b, "\tx%s = x%s", el, el);
		emit_wsum(e, tb->b, tb->stages, el);
		buf_puts(e->b, ";\n");
	}
}

/* The body of one step of `tb` over the locals x_<block>_<i>: the
 * single process's <m>_step_<method>, stage by stage, with each stage's
 * signals as locals suffixed _s<stage>, its derivatives as k<stage>_...
 * and its states as s<stage>_...; then the update and the projection.
 * A model with memory updates it first, in place in the block of
 * instances (through <m>_X), as the single process's <m>_update.
 *
 * The blocks of lane groups (lanes.c: driven by state-independent
 * signals alone and read by no derivative) take their whole step one
 * block after another, once every stage's signals are known, so that
 * only one block's stage values are live at a time instead of every
 * state's at every stage (the same arithmetic, so the same results). */
static char *
stepbody(const Model *m, const Tableau *tb, Map *used)
{
	Need n = need_of(m, 1, NULL, ALLSTATES);
	Buf b = {0}, o = {0};
	Body y;
	Emit e = {0};
	int s, i;

	e.m = m;
	body_start(&y, &b, &e);
	e.u = "u.";
	e.store = &storage_batch;
	e.xm = "x";
	if (m->memory) {
		/* the major step's update first, as <m>_step does */
		e.t = "t";
		e.x = "x";
		e.sfx = "";
		buf_puts(&b, emit_update_body(&e));
		emit_sep(&e);
	}
	for (s = 0; s < tb->stages; s++) {
		/* the stage states the signals read, the signals, the
		 * derivatives of the blocks outside lane groups */
		if (s)
			emit_sep(&e);
		for (i = 0; i < m->nblocks; i++)
			if (stepped(&m->blocks[i]) && !emit_inlane(m, &m->blocks[i]))
				stage_states(&e, tb, s, &m->blocks[i]);
		stage_set(&e, tb, s);
		emit_blocks(&e, &n);
		for (i = 0; i < m->norder; i++) {
			const Block *k = &m->blocks[m->order[i]];
			if (k->nx && !k->virt && !emit_inlane(m, k))
				stage_derivs(&e, s, k);
		}
	}
	/* the lane groups' blocks, each through all its stages */
	for (i = 0; i < m->norder; i++) {
		const Block *k = &m->blocks[m->order[i]];
		if (!stepped(k) || !emit_inlane(m, k))
			continue;
		emit_sep(&e);
		for (s = 0; s < tb->stages; s++) {
			stage_states(&e, tb, s, k);
			stage_set(&e, tb, s);
			stage_derivs(&e, s, k);
		}
		advance(&e, tb, k);
	}
	for (i = 0; i < m->nblocks; i++)
		if (stepped(&m->blocks[i]) && !emit_inlane(m, &m->blocks[i]))
			advance(&e, tb, &m->blocks[i]);
	e.x = "x";
	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].nx && !m->blocks[i].virt)
			emit_projection(&e, &m->blocks[i]);
	body_write(&o, &y, m, NULL, NULL);
	*used = y.used;
	free(b.s);
	if (!o.s)
		buf_putc(&o, '\n');   /* malloc'd, as the caller frees it */
	return o.s;
}

/* 1 if the step's statements read name (Body.used). */
static int
reads(const Map *used, const char *name)
{
	return map_get(used, name, strlen(name)) >= 0;
}

/* The loads (or, with store, the stores) of every state local. */
static void
states(Buf *o, const Model *m, int store)
{
	Emit e = {0};
	int i, j;

	e.m = m;
	e.x = "";
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (!k->nx || k->virt || k->kind == BK_NKINDS)
			continue;
		for (j = 0; j < k->nx; j++) {
			const char *member = emit_x(&e, k, j);
			if (store)
				buf_printf(o, "\t%s_X(%s) = x_%s_%d;\n", m->name, member,
				           k->cname, j);
			else
				buf_printf(o, "\tdouble x_%s_%d = %s_X(%s);\n", k->cname, j,
				           m->name, member);
		}
	}
}

/* Sets every root input of the local u to 0: a batch has no inputs. */
static void
inputs_zero(Buf *o, const Model *m, const char *ind)
{
	int i, j;

	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		int w = b->nout ? b->out_width[0] : 0;
		if (b->kind != BK_INPORT || !b->root)
			continue;
		for (j = 0; j < w; j++)
			if (w == 1)
				buf_printf(o, "%su.%s = u.%s_rate = 0.0;\n", ind, b->cname,
				           b->cname);
			else
				buf_printf(o, "%su.%s[%d] = u.%s_rate[%d] = 0.0;\n", ind,
				           b->cname, j, b->cname, j);
	}
}

/* One function per method.  The CPU's, <m>_step1_<method>: one step of
 * lane l of the block of instances at Xb, pb, for a loop over the lanes
 * that the compiler vectorises.  With `cuda`, <m>_steps_<method>: steps
 * s0 to s1 of instance k with its states in registers throughout. */
/* A big model's CPU step (emit_big): lane l's states and parameters
 * gathered into the model's structs and stepped by the single process's
 * own <m>_step, whose functions come in parts; written out, its stages
 * would make one function of the whole model per method. */
static void
kernel_big(Buf *o, const Model *m, const Tableau *tb)
{
	emit_subst(o, xprintf("/* One %s step of lane l of a block, from t to t + h, "
	           "by the model's own\n * step on the lane gathered into its "
	           "structs (a big model). */\nstatic void\n"
	           "$_step1_%s(const double *BLOCKC_RESTRICT pb,\n    "
	           "double *BLOCKC_RESTRICT Xb, size_t l, double t, double h)\n{\n"
	           "\t$_States x;\n\t$_Params p;\n\t$_Inputs u;\n"
	           "\tdouble *xv = (double *)&x, *pv = (double *)&p;\n"
	           "\tsize_t j;\n\n"
	           "\tfor (j = 0; j < $_NX; j++)\n"
	           "\t\txv[j] = Xb[j * BRT_BATCH_BLOCK + l];\n"
	           "\tfor (j = 0; j < $_NP; j++)\n"
	           "\t\tpv[j] = pb[j * BRT_BATCH_BLOCK + l];\n", tb->name, tb->name),
	           m->name);
	inputs_zero(o, m, "\t");
	emit_subst(o, xprintf("\tu.t0 = t;\n\t$_step(%s, t, h, &x, &u, &p);\n"
	           "\tfor (j = 0; j < $_NX; j++)\n"
	           "\t\tXb[j * BRT_BATCH_BLOCK + l] = xv[j];\n}\n\n", tb->enumname),
	           m->name);
}

/* A big model's CUDA steps: instance k's states and parameters gathered
 * into the model's structs (in the thread's local memory, not its
 * registers), stepped s0 to s1 by the single process's own <m>_step,
 * whose parts are BLOCKC_HOSTDEV, and scattered back; the fused form
 * would make one function of the whole model per method. */
static void
kernel_big_cuda(Buf *o, const Model *m, const Tableau *tb)
{
	emit_subst(o, xprintf("/* Steps s0 to s1 of instance k, %s, by the model's "
	           "own step on the\n * instance gathered into its structs (a big "
	           "model). */\nstatic BLOCKC_HOSTDEV void\n$_steps_%s(const "
	           "brt_BatchRun *r, size_t k, long long s0,\n    long long s1)\n{\n"
	           "\tconst double *BLOCKC_RESTRICT pb = r->p + k / BRT_BATCH_BLOCK * "
	           "$_NP *\n\t    BRT_BATCH_BLOCK;\n"
	           "\tdouble *BLOCKC_RESTRICT Xb = r->x + k / BRT_BATCH_BLOCK * $_NX *"
	           "\n\t    BRT_BATCH_BLOCK;\n"
	           "\tconst size_t l = k %% BRT_BATCH_BLOCK;\n"
	           "\t$_States x;\n\t$_Params p;\n\t$_Inputs u;\n"
	           "\tdouble *xv = (double *)&x, *pv = (double *)&p;\n"
	           "\tsize_t j;\n\tlong long s;\n\n"
	           "\tfor (j = 0; j < $_NX; j++)\n"
	           "\t\txv[j] = Xb[j * BRT_BATCH_BLOCK + l];\n"
	           "\tfor (j = 0; j < $_NP; j++)\n"
	           "\t\tpv[j] = pb[j * BRT_BATCH_BLOCK + l];\n", tb->name, tb->name),
	           m->name);
	inputs_zero(o, m, "\t");
	emit_subst(o, xprintf("\tfor (s = s0; s < s1; s++) {\n"
	           "\t\tconst double t = brt_batch_time(r, s);\n"
	           "\t\tu.t0 = t;\n"
	           "\t\t$_step(%s, t, brt_batch_step(r, s), &x, &u, &p);\n\t}\n"
	           "\tfor (j = 0; j < $_NX; j++)\n"
	           "\t\tXb[j * BRT_BATCH_BLOCK + l] = xv[j];\n}\n\n", tb->enumname),
	           m->name);
}

static void
kernels(Buf *o, const Model *m, int cuda)
{
	int i, j;

	for (i = 0; i < BRT_NMETHODS; i++) {
		const Tableau *tb = &rk_tableaux[i];
		char *body;
		if (!(m->methods & 1u << i))
			continue;
		if (emit_big(m)) {
			if (cuda)
				kernel_big_cuda(o, m, tb);
			else
				kernel_big(o, m, tb);
			continue;
		}
		Map used = {0};
		body = stepbody(m, tb, &used);
		/* the inputs struct and the parameters, where the step reads them;
		 * the states, which every model with states loads and stores */
		int useu = reads(&used, "u");
		int usep = reads(&used, xprintf("%s_P", m->name));
		int usex = reads(&used, xprintf("%s_X", m->name));
		Buf f = {0};
		for (j = 0; j < m->nblocks; j++)
			usex |= m->blocks[j].nx > 0 && !m->blocks[j].virt &&
			        m->blocks[j].kind != BK_NKINDS;
		if (cuda) {
			emit_subst(o, xprintf("/* Steps s0 to s1 of instance k, %s, its "
			           "states in registers\n * throughout. */\nstatic "
			           "BLOCKC_HOSTDEV void\n$_steps_%s(const brt_BatchRun *r, "
			           "size_t k, long long s0,\n    long long s1)\n{\n",
			           tb->name, tb->name), m->name);
			if (usep)
				emit_subst(&f, "\tconst double *BLOCKC_RESTRICT pb = r->p + k / "
				           "BRT_BATCH_BLOCK * $_NP *\n\t    BRT_BATCH_BLOCK;\n",
				           m->name);
			if (usex)
				emit_subst(&f, "\tdouble *BLOCKC_RESTRICT Xb = r->x + k / "
				           "BRT_BATCH_BLOCK * $_NX *\n\t    BRT_BATCH_BLOCK;\n",
				           m->name);
			if (usex || usep)
				buf_puts(&f, "\tconst size_t l = k % BRT_BATCH_BLOCK;\n");
			buf_puts(&f, "\tlong long s;\n");
		} else
			emit_subst(o, xprintf("/* One %s step of lane l of a block, from t "
			           "to t + h. */\nstatic BLOCKC_HOSTDEV $_INLINE void\n"
			           "$_step1_%s(const double *BLOCKC_RESTRICT pb,\n    "
			           "double *BLOCKC_RESTRICT Xb, size_t l, double t, "
			           "double h)\n{\n", tb->name, tb->name), m->name);
		if (useu)
			emit_subst(&f, "\t$_Inputs u;\n", m->name);
		states(&f, m, 0);
		buf_putc(&f, '\n');
		if (useu)
			inputs_zero(&f, m, "\t");
		if (cuda) {
			buf_puts(&f, "\tfor (s = s0; s < s1; s++) {\n");
			if (useu || reads(&used, "t"))
				buf_puts(&f, "\tconst double t = brt_batch_time(r, s);\n");
			if (reads(&used, "h"))
				buf_puts(&f, "\tconst double h = brt_batch_step(r, s);\n");
			buf_putc(&f, '\n');
		}
		if (useu)
			buf_puts(&f, "\tu.t0 = t;\n");
		buf_puts(&f, body);
		if (cuda)
			buf_puts(&f, "\t}\n");
		states(&f, m, 1);
		if (cuda)
			buf_puts(o, f.s);
		else {
			/* pb, Xb and l are read through the layout macros */
			const char *const args[] = {"t", "h", NULL};
			if (!usep)
				buf_puts(o, "\t(void)pb;\n");
			if (!usex)
				buf_puts(o, "\t(void)Xb;\n");
			if (!usex && !usep)
				buf_puts(o, "\t(void)l;\n");
			if (useu)
				map_put(&used, "t", 1);   /* u.t0 = t */
			emit_body(o, f.s, args, &used);
		}
		buf_puts(o, "}\n\n");
		free(f.s);
		free(body);
	}
}

/* 1 if m has StopSimulation blocks: then an instance stops stepping at
 * the first major step where one's input is nonzero, r->stopped[k]
 * records that step, and its final outputs are those of that step. */
static int
has_stops(const Model *m)
{
	int i;
	for (i = 0; i < m->nblocks; i++)
		if (m->blocks[i].kind == BK_STOPSIMULATION)
			return 1;
	return 0;
}

/* For a model with StopSimulation blocks: <m>_stop(), whether instance k
 * stops at step s (its outputs there leave an element of a stop field
 * nonzero, NaN included, as brt_stop_hit says). */
static void
stop_fn(Buf *o, const Model *m)
{
	int i, e, first = 1;

	emit_subst(o,
	    "/* 1 if instance k stops at step s: a StopSimulation's input is\n"
	    " * nonzero there (NaN included; runtime/simulate.c, brt_stop_hit). */\n"
	    "static BLOCKC_HOSTDEV int\n"
	    "$_stop(const brt_BatchRun *r, size_t k, long long s)\n"
	    "{\n"
	    "\tdouble y[$_NY];\n"
	    "\n"
	    "\t$_output(r, k, brt_batch_time(r, s), y);\n"
	    "\treturn ", m->name);
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (b->kind != BK_STOPSIMULATION)
			continue;
		for (e = 0; e < b->in[0].width; e++) {
			buf_printf(o, "%sy[offsetof(%s_Outputs, %s) / sizeof(double) + "
			           "%d] != 0", first ? "" : " ||\n\t    ", m->name,
			           b->cname, e);
			first = 0;
		}
	}
	buf_puts(o, ";\n}\n\n");
}

/* What both targets share: the layout macros, the kernels, and an
 * instance's outputs from the model's own outputs function. */
static void
common(Buf *o, const Model *m, int cuda)
{
	emit_subst(o,
	    "/* The doubles of each struct: they hold nothing else. */\n"
	    "#define $_NX (sizeof($_States) / sizeof(double))\n"
	    "#define $_NY (sizeof($_Outputs) / sizeof(double))\n"
	    "#define $_NP (sizeof($_Params) / sizeof(double))\n"
	    "/* State member f, and element i of Params field f, of lane l in\n"
	    " * the block of instances at Xb and pb (runtime/brt_batch.h). */\n"
	    "#define $_X(f) \\\n"
	    "\tXb[offsetof($_States, f) / sizeof(double) * BRT_BATCH_BLOCK + l]\n"
	    "#define $_P(f, i) \\\n"
	    "\tpb[(offsetof($_Params, f) / sizeof(double) + (i)) * \\\n"
	    "\tBRT_BATCH_BLOCK + l]\n\n", m->name);
	if (!cuda)
		emit_subst(o,
		    "/* clang warns where it cannot honour the pragma (a loop that\n"
		    " * calls sin(), say); it vectorises what it can without. */\n"
		    "#if defined(_OPENMP) && !defined(__clang__)\n"
		    "#define $_SIMD _Pragma(\"omp simd\")\n#else\n"
		    "#define $_SIMD\n#endif\n"
		    "/* A step inlined into the loop over lanes, so the loop\n"
		    " * vectorises. */\n"
		    "#if defined(__GNUC__)\n"
		    "#define $_INLINE inline __attribute__((always_inline))\n"
		    "#else\n#define $_INLINE inline\n#endif\n\n", m->name);
	kernels(o, m, cuda);
	emit_subst(o,
	    "/* Instance k's outputs at t, from its states and parameters\n"
	    " * gathered into the model's structs: for traced rows and the end. */\n"
	    "static BLOCKC_HOSTDEV void\n"
	    "$_output(const brt_BatchRun *r, size_t k, double t, double *dst)\n"
	    "{\n"
	    "\t$_States x;\n"
	    "\t$_Params p;\n"
	    "\t$_Inputs u;\n"
	    "\t$_Outputs y;\n"
	    "\tdouble *xv = (double *)&x, *pv = (double *)&p;\n"
	    "\tconst double *yv = (const double *)&y;\n"
	    "\tsize_t j;\n"
	    "\n"
	    "\tfor (j = 0; j < $_NX; j++)\n"
	    "\t\txv[j] = r->x[brt_batch_at(k, j, $_NX)];\n"
	    "\tfor (j = 0; j < $_NP; j++)\n"
	    "\t\tpv[j] = r->p[brt_batch_at(k, j, $_NP)];\n", m->name);
	inputs_zero(o, m, "\t");
	emit_subst(o,
	    "\tu.t0 = t;\n"
	    "\t$_outputs(t, &x, &u, &p, &y);\n"
	    "\tfor (j = 0; j < $_NY; j++)\n"
	    "\t\tdst[j] = yv[j];\n"
	    "}\n\n", m->name);
	if (has_stops(m)) {
		stop_fn(o, m);
		emit_subst(o,
		    "/* The rows that step s writes for the traced instances in [k0, k1):\n"
		    " * NaN for those that stopped at an earlier step. */\n"
		    "static BLOCKC_HOSTDEV void\n"
		    "$_rows(const brt_BatchRun *r, size_t k0, size_t k1, long long s)\n"
		    "{\n"
		    "\tconst long long row = brt_batch_row(r, s);\n"
		    "\tsize_t j;\n"
		    "\tint i;\n"
		    "\n"
		    "\tif (row < 0)\n"
		    "\t\treturn;\n"
		    "\tfor (i = 0; i < r->ntrace; i++) {\n"
		    "\t\tdouble *dst = r->trace_y + ((size_t)row * (size_t)r->ntrace +\n"
		    "\t\t    (size_t)i) * $_NY;\n"
		    "\t\tconst long long at = r->stopped[r->trace[i]];\n"
		    "\t\tif (r->trace[i] < k0 || r->trace[i] >= k1)\n"
		    "\t\t\tcontinue;\n"
		    "\t\tif (at >= 0 && at < s)\n"
		    "\t\t\tfor (j = 0; j < $_NY; j++)\n"
		    "\t\t\t\tdst[j] = NAN;\n"
		    "\t\telse\n"
		    "\t\t\t$_output(r, r->trace[i], brt_batch_time(r, s), dst);\n"
		    "\t}\n"
		    "}\n\n"
		    "/* Instance k's final outputs into y: at its stop, if it stopped. */\n"
		    "static BLOCKC_HOSTDEV void\n"
		    "$_final(const brt_BatchRun *r, size_t k)\n"
		    "{\n"
		    "\tdouble y[$_NY > 0 ? $_NY : 1];\n"
		    "\tsize_t j;\n"
		    "\n"
		    "\t$_output(r, k, r->stopped[k] >= 0 ?\n"
		    "\t    brt_batch_time(r, r->stopped[k]) : r->stop, y);\n"
		    "\tfor (j = 0; j < $_NY; j++)\n"
		    "\t\tr->y[brt_batch_at(k, j, $_NY)] = y[j];\n"
		    "}\n\n", m->name);
		return;
	}
	emit_subst(o,
	    "/* The rows that step s writes for the traced instances in [k0, k1). */\n"
	    "static BLOCKC_HOSTDEV void\n"
	    "$_rows(const brt_BatchRun *r, size_t k0, size_t k1, long long s)\n"
	    "{\n"
	    "\tconst long long row = brt_batch_row(r, s);\n"
	    "\tint i;\n"
	    "\n"
	    "\tif (row < 0)\n"
	    "\t\treturn;\n"
	    "\tfor (i = 0; i < r->ntrace; i++)\n"
	    "\t\tif (r->trace[i] >= k0 && r->trace[i] < k1)\n"
	    "\t\t\t$_output(r, r->trace[i], brt_batch_time(r, s),\n"
	    "\t\t\t    r->trace_y + ((size_t)row * (size_t)r->ntrace +\n"
	    "\t\t\t    (size_t)i) * $_NY);\n"
	    "}\n\n"
	    "/* Instance k's final outputs into y. */\n"
	    "static BLOCKC_HOSTDEV void\n"
	    "$_final(const brt_BatchRun *r, size_t k)\n"
	    "{\n"
	    "\tdouble y[$_NY > 0 ? $_NY : 1];\n"
	    "\tsize_t j;\n"
	    "\n"
	    "\t$_output(r, k, r->stop, y);\n"
	    "\tfor (j = 0; j < $_NY; j++)\n"
	    "\t\tr->y[brt_batch_at(k, j, $_NY)] = y[j];\n"
	    "}\n\n", m->name);
}

static void
head(Buf *o, const Model *m, const char *file, const char *what)
{
	buf_printf(o, "/*\n * %s - generated by blockc from %s:\n * %s\n"
	           " * (runtime/brt_batch.h).  Edit the diagram, not this file.\n"
	           " *\n * It includes %s.c, the single-process model; its step "
	           "functions here\n * are the model's own block code over an "
	           "instance's locals.\n */\n", file, emit_basename(m->file), what,
	           m->name);
}

static void
batch_c(Buf *o, const Model *m)
{
	const int stops = has_stops(m);

	head(o, m, xprintf("%s_batch.c", m->name), xprintf("%s over many "
	     "instances on CPU cores", m->name));
	buf_printf(o, "#include \"%s.c\"\n#include \"brt_batch.h\"\n\n", m->name);
	common(o, m, 0);
	emit_subst(o,
	    "/* Instances [k0, k1) (whole blocks) in groups of blocks, each group\n"
	    " * step by step, each block's lanes in a loop the compiler\n"
	    " * vectorises. */\n"
	    "#define $_GROUP 32\n\n"
	    "static void\n"
	    "$_run(const brt_BatchRun *r, size_t k0, size_t k1)\n"
	    "{\n"
	    "\tconst size_t bn = (k1 + BRT_BATCH_BLOCK - 1) / BRT_BATCH_BLOCK;\n"
	    "\tsize_t g0, b, l, k;\n"
	    "\n"
	    "\tfor (g0 = k0 / BRT_BATCH_BLOCK; g0 < bn; g0 += $_GROUP) {\n"
	    "\t\tconst size_t g1 = bn - g0 > $_GROUP ? g0 + $_GROUP : bn;\n"
	    "\t\tlong long s;\n"
	    "\t\tfor (s = 0;; s++) {\n"
	    "\t\t\tconst double t = brt_batch_time(r, s);\n"
	    "\t\t\tdouble h;\n", m->name);
	if (stops)
		emit_subst(o,
		    "\t\t\tsize_t live = 0;\n"
		    "\t\t\t/* a stopped instance's states stay those of its stop */\n"
		    "\t\t\tfor (k = g0 * BRT_BATCH_BLOCK; k < g1 * BRT_BATCH_BLOCK; k++)\n"
		    "\t\t\t\tif (r->stopped[k] < 0 && $_stop(r, k, s))\n"
		    "\t\t\t\t\tr->stopped[k] = s;\n"
		    "\t\t\t\telse\n"
		    "\t\t\t\t\tlive += r->stopped[k] < 0;\n", m->name);
	emit_subst(o,
	    "\t\t\tif (r->ntrace)\n"
	    "\t\t\t\t$_rows(r, g0 * BRT_BATCH_BLOCK, g1 * BRT_BATCH_BLOCK, s);\n", m->name);
	buf_puts(o, stops ? "\t\t\tif (s == r->nsteps || live == 0)\n"
	                  : "\t\t\tif (s == r->nsteps)\n");
	emit_subst(o,
	    "\t\t\t\tbreak;\n"
	    "\t\t\th = brt_batch_step(r, s);\n"
	    "\t\t\tfor (b = g0; b < g1; b++) {\n"
	    "\t\t\t\tconst double *pb = r->p + b * $_NP * BRT_BATCH_BLOCK;\n"
	    "\t\t\t\tdouble *Xb = r->x + b * $_NX * BRT_BATCH_BLOCK;\n"
	    , m->name);
	rk_switch(o, m, "\t\t\t\t", "r->method",
	          stops ? xprintf("%s_SIMD\n\t\t\t\t\tfor (l = 0; l < BRT_BATCH_BLOCK; "
	                  "l++)\n\t\t\t\t\t\tif (r->stopped[b * BRT_BATCH_BLOCK + l] < 0)"
	                  "\n\t\t\t\t\t\t\t%s_step1_$(pb, Xb, l, t, h);",
	                  m->name, m->name) :
	          xprintf("%s_SIMD\n\t\t\t\t\tfor (l = 0; l < BRT_BATCH_BLOCK; "
	                  "l++)\n\t\t\t\t\t\t%s_step1_$(pb, Xb, l, t, h);",
	                  m->name, m->name));
	emit_subst(o,
	    "\t\t\t}\n"
	    "\t\t}\n"
	    "\t\tfor (k = g0 * BRT_BATCH_BLOCK; k < g1 * BRT_BATCH_BLOCK &&\n"
	    "\t\t    k < r->n; k++)\n"
	    "\t\t\t$_final(r, k);\n"
	    "\t}\n"
	    "}\n\n"
	    "const brt_Batch $_batch = {\n"
	    "\t&$_model,\n"
	    "\t$_NX,\n"
	    "\t$_NY,\n"
	    "\t$_NP,\n"
	    "\t$_run,\n"
	    "\tNULL\n"
	    "};\n", m->name);
}

static void
cuda_cu(Buf *o, const Model *m)
{
	head(o, m, xprintf("%s_cuda.cu", m->name), xprintf("%s over many "
	     "instances on a CUDA GPU, one thread each", m->name));
	buf_printf(o, "#include \"%s.c\"\nextern \"C\" {\n#include \"brt_batch.h\"\n"
	           "}\n#include \"brt_cuda.cuh\"\n\n", m->name);
	common(o, m, 1);
	if (has_stops(m)) {
		emit_subst(o,
		    "/* Instance k through the whole run, step by step for its\n"
		    " * StopSimulation blocks, up to the step where one stops it. */\n"
		    "static BLOCKC_HOSTDEV void\n"
		    "$_instance(const brt_BatchRun *r, size_t k)\n"
		    "{\n"
		    "\tconst int traced = brt_batch_traced(r, k);\n"
		    "\tlong long s0;\n"
		    "\n"
		    "\tfor (s0 = 0;; s0++) {\n"
		    "\t\tif ($_stop(r, k, s0))\n"
		    "\t\t\tr->stopped[k] = s0;\n"
		    "\t\tif (traced >= 0)\n"
		    "\t\t\t$_rows(r, k, k + 1, s0);\n"
		    "\t\tif (r->stopped[k] >= 0 || s0 == r->nsteps)\n"
		    "\t\t\tbreak;\n", m->name);
		rk_switch(o, m, "\t\t", "r->method",
		          xprintf("%s_steps_$(r, k, s0, s0 + 1);", m->name));
		emit_subst(o,
		    "\t}\n"
		    "\t/* the rows after its stop: NaN */\n"
		    "\twhile (traced >= 0 && s0++ < r->nsteps)\n"
		    "\t\t$_rows(r, k, k + 1, s0);\n"
		    "\t$_final(r, k);\n"
		    "}\n\n", m->name);
	} else {
	emit_subst(o,
	    "/* Instance k through the whole run; a traced one stops at each row. */\n"
	    "static BLOCKC_HOSTDEV void\n"
	    "$_instance(const brt_BatchRun *r, size_t k)\n"
	    "{\n"
	    "\tconst int traced = brt_batch_traced(r, k);\n"
	    "\tlong long s0, s1;\n"
	    "\n"
	    "\tfor (s0 = 0; s0 < r->nsteps; s0 = s1) {\n"
	    "\t\tif (traced >= 0)\n"
	    "\t\t\t$_rows(r, k, k + 1, s0);\n"
	    "\t\ts1 = traced >= 0 ? s0 + 1 : r->nsteps;\n"
	    , m->name);
	rk_switch(o, m, "\t\t", "r->method",
	          xprintf("%s_steps_$(r, k, s0, s1);", m->name));
	emit_subst(o,
	    "\t}\n"
	    "\tif (traced >= 0)\n"
	    "\t\t$_rows(r, k, k + 1, r->nsteps);\n"
	    "\t$_final(r, k);\n"
	    "}\n\n", m->name);
	}
	emit_subst(o,
	    "/* One thread per instance. */\n"
	    "__global__ void\n"
	    "$_kernel(brt_BatchRun r)\n"
	    "{\n"
	    "\tconst size_t k = (size_t)blockIdx.x * blockDim.x + threadIdx.x;\n"
	    "\n"
	    "\tif (k < r.n)\n"
	    "\t\t$_instance(&r, k);\n"
	    "}\n\n"
	    "/* The same on the CPU, for --cpu and --check. */\n"
	    "static void\n"
	    "$_run(const brt_BatchRun *r, size_t k0, size_t k1)\n"
	    "{\n"
	    "\tsize_t k;\n"
	    "\n"
	    "\tfor (k = k0; k < k1 && k < r->n; k++)\n"
	    "\t\t$_instance(r, k);\n"
	    "}\n\n"
	    "static void\n"
	    "$_launch(brt_BatchRun r, unsigned blocks, unsigned threads)\n"
	    "{\n"
	    "\t$_kernel<<<blocks, threads>>>(r);\n"
	    "}\n\n"
	    "static int\n"
	    "$_run_gpu(const brt_BatchRun *r, char *err, size_t len)\n"
	    "{\n"
	    "\treturn brt_cuda_run(r, $_NP, $_NX, $_NY, $_launch, err, len);\n"
	    "}\n\n"
	    "extern \"C\" const brt_Batch $_batch = {\n"
	    "\t&$_model,\n"
	    "\t$_NX,\n"
	    "\t$_NY,\n"
	    "\t$_NP,\n"
	    "\t$_run,\n"
	    "\t$_run_gpu\n"
	    "};\n", m->name);
}

static int
emit(const Model *m, const char *outdir, int cuda)
{
	Buf t[3] = {{0}, {0}, {0}};
	const char *names[3];

	emit_c_sources(m, &t[0], &t[1]);
	if (cuda)
		cuda_cu(&t[2], m);
	else
		batch_c(&t[2], m);
	names[0] = xprintf("%s.h", m->name);
	names[1] = xprintf("%s.c", m->name);
	names[2] = xprintf("%s_%s", m->name, cuda ? "cuda.cu" : "batch.c");
	return emit_files(outdir, 3, names, t);
}

static int
emit_batch(const Model *m, const char *outdir, const EmitOptions *o)
{
	(void)o;
	return emit(m, outdir, 0);
}

static int
emit_cuda(const Model *m, const char *outdir, const EmitOptions *o)
{
	(void)o;
	return emit(m, outdir, 1);
}

const Backend backend_batch = {"batch", emit_batch};
const Backend backend_cuda = {"cuda", emit_cuda};
