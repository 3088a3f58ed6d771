/*
 * elaborate.c - turns the checked Diagram into a flat Model: evaluates the
 * model parameters and the solver settings, flattens subsystems into one
 * array of blocks in document order, evaluates every block parameter,
 * wires the lines, propagates signal widths and lets each block realize
 * itself (states, feedthrough, coefficients).
 *
 * Assumes check.c passed: names are identifiers, types and parameter names
 * are known, every line names blocks of its own system.
 *
 * Subsystem boundaries become "virtual" blocks: a subsystem's Inport and
 * Outport stay in the array (so dumps and diagnostics can name them) but
 * every input that they relay is rewired to the real driver, so later
 * passes never see them.  Goto, From and GotoTagVisibility are virtual
 * too: each From gets the Goto it sees (Simulink's visibility rules,
 * tags()) as a hidden input, so that a From relays like an Inport.
 * A BusCreator is virtual as well, and a BusSelector's outputs relay the
 * elements they name (buses(), follow()): a bus exists only until the
 * rewiring, which leaves no block but a virtual one reading it.
 * Widths propagate forward to a fixpoint; blocks
 * that can choose a width on their own (an Integrator from its initial
 * condition) are then asked to, one at a time in document order, and the
 * fixpoint is resumed.  This settles feedback loops the way Simulink's
 * forward propagation does, without backward rules.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "../blocks/blocklib.h"
#include "../../runtime/brt_model.h"

typedef struct SysInfo SysInfo;
struct SysInfo {
	const System *sys;
	int *flat;            /* per raw block: flat index, -1 for a subsystem */
	SysInfo **sub;        /* per raw block: the subsystem's info, or NULL */
	Map names;            /* raw block name -> raw index */
	SysInfo *up;          /* the system holding this one; NULL: root */
};

typedef struct {
	const Diagram *d;
	Model *m;
} Elab;

static const char *missing;     /* the name lookup() last failed on */
static size_t nmissing;

static const Param *
lookup(void *ctx, const char *name, size_t len)
{
	Model *m = ctx;
	int i;
	for (i = 0; i < m->nparams; i++)
		if (strlen(m->params[i].name) == len &&
		    strncmp(m->params[i].name, name, len) == 0)
			return &m->params[i];
	missing = name;
	nmissing = len;
	return NULL;
}

static int
countblocks(const System *s)
{
	int i, n = 0;
	for (i = 0; i < s->nblocks; i++)
		n += s->blocks[i].sub ? countblocks(s->blocks[i].sub) : 1;
	return n;
}

/* Evaluates a scalar setting such as the step size.  Returns 1 and sets
 * *v when src is a constant finite scalar. */
static int
scalar(const char *src, Loc loc, const char *what, Model *m, double *v)
{
	Value val;
	if (!expr_eval(src, loc, what, lookup, m, &val))
		return 0;
	if (value_len(&val) != 1) {
		diag_error(loc, "'%s' must be a scalar, not %dx%d", what,
		           val.rows, val.cols);
		return 0;
	}
	*v = val.e[0]->val;
	if (!isfinite(*v)) {
		diag_error(loc, "'%s' must be finite", what);
		return 0;
	}
	return 1;
}

static const struct {
	const char *name;
	int method;
} methods[] = {
#define METHOD(name, method) {name, method},
	BRT_METHOD_NAMES(METHOD)
#undef METHOD
};

const char *
methods_parse(const char *list, unsigned *mask)
{
	const char *s = list;
	size_t i;

	while (*s) {
		size_t n;
		s += strspn(s, " \t\n,");
		n = strcspn(s, " \t\n,");
		if (!n)
			break;
		if (n == 3 && strncmp(s, "all", 3) == 0)
			*mask |= (1u << BRT_NMETHODS) - 1;
		else {
			for (i = 0; i < sizeof methods / sizeof *methods; i++)
				if (strlen(methods[i].name) == n &&
				    strncmp(s, methods[i].name, n) == 0)
					break;
			if (i == sizeof methods / sizeof *methods)
				return xstrndup(s, n);
			*mask |= 1u << methods[i].method;
		}
		s += n;
	}
	return NULL;
}

const char *
methods_known(void)
{
	Buf known = {0};
	const char *r;
	size_t i;
	for (i = 0; i < sizeof methods / sizeof *methods; i++)
		buf_printf(&known, "%s%s", i ? ", " : "", methods[i].name);
	r = xstrdup(known.s);
	free(known.s);
	return r;
}

static void
solver(const Diagram *d, Model *m)
{
	size_t i;
	const char *bad;

	m->method = BRT_RK4;
	m->step = 0.01;
	m->stop = 10;
	if (d->method) {
		for (i = 0; i < sizeof methods / sizeof *methods; i++)
			if (strcmp(d->method, methods[i].name) == 0)
				break;
		if (i == sizeof methods / sizeof *methods) {
			Buf known = {0};
			for (i = 0; i < sizeof methods / sizeof *methods; i++)
				buf_printf(&known, "%s%s", i ? ", " : "", methods[i].name);
			diag_error(d->solver_loc, "unknown solver method '%s'",
			           d->method);
			diag_note(d->solver_loc, "the solver methods are %s", known.s);
			free(known.s);
		}
		else
			m->method = methods[i].method;
	}
	m->methods = 1u << m->method;
	if (d->solvers && (bad = methods_parse(d->solvers, &m->methods)) != NULL) {
		diag_error(d->solver_loc, "unknown solver method '%s' in solvers",
		           bad);
		diag_note(d->solver_loc, "the solver methods are %s, or all",
		          methods_known());
	}
	if (d->step && scalar(d->step, d->solver_loc, "step", m, &m->step) &&
	    m->step <= 0)
		diag_error(d->solver_loc, "step must be > 0, not %s", d->step);
	if (d->stop && scalar(d->stop, d->solver_loc, "stop", m, &m->stop) &&
	    m->stop < 0)
		diag_error(d->solver_loc, "stop must be >= 0, not %s", d->stop);
}

/* Evaluates the model parameters in document order; each may use the
 * ones before it.  A tunable parameter whose value is constant becomes a
 * field of <m>_Params: its terms are replaced by references to itself. */
static void
params(const Diagram *d, Model *m)
{
	int i, j;

	m->params = xalloc((size_t)d->nparams * sizeof *m->params);
	for (i = 0; i < d->nparams; i++) {
		const RawParam *rp = &d->params[i];
		Param *p = &m->params[m->nparams];
		Value v;

		missing = NULL;
		if (!expr_eval(rp->value, rp->loc, "value", lookup, m, &v)) {
			for (j = i + 1; missing && j < d->nparams; j++)
				if (strlen(d->params[j].name) == nmissing &&
				    strncmp(d->params[j].name, missing, nmissing) == 0)
					diag_note(d->params[j].loc, "'%s' is defined here, "
					          "below its use: a parameter may use only "
					          "those above it", d->params[j].name);
			continue;
		}
		p->name = p->cname = rp->name;   /* cname: until names_assign */
		p->loc = rp->loc;
		p->value = v;
		for (j = 0; j < value_len(&v); j++)
			if (!isfinite(v.e[j]->val))
				break;
		if (j < value_len(&v))
			diag_error(rp->loc, "parameter '%s' is not finite", p->name);
		if (rp->tunable && value_is_const(&v)) {
			p->tunable = 1;
			p->value.e = xalloc((size_t)value_len(&v) * sizeof(Term *));
			for (j = 0; j < value_len(&v); j++)
				p->value.e[j] = v.e[j];
			for (j = 0; j < value_len(&v); j++)
				p->value.e[j] = term_param(p, j);
		}
		m->nparams++;
	}
}

const char *
raw_attr(const RawBlock *rb, const char *name)
{
	int i;
	for (i = 0; i < rb->nattrs; i++)
		if (strcmp(rb->attrs[i].name, name) == 0)
			return rb->attrs[i].value;
	return NULL;
}

const char *
block_text(const Block *b, const char *name)
{
	const ParamSpec *ps;
	int n = block_params(b->kind, &ps), i;
	const char *v = raw_attr(b->raw, name);

	if (v)
		return v;
	for (i = 0; i < n; i++)
		if (strcmp(ps[i].name, name) == 0)
			return ps[i].dflt;
	ICE("block kind %d has no parameter '%s'", b->kind, name);
	return NULL;
}

/* A block's label is its path with '/' made '_'; it is its provisional
 * C name too, after which realize names the coefficients, until
 * names_assign gives the final one. */
static void
cname(Block *b)
{
	char *s = xstrdup(b->path), *q;

	for (q = s; *q; q++)
		if (*q == '/')
			*q = '_';
	b->label = b->cname = s;
}

static void
newblock(Elab *E, const RawBlock *rb, const char *path, int root)
{
	Model *m = E->m;
	Block *b = &m->blocks[m->nblocks];
	const ParamSpec *ps;
	int n, i, ok = 1;

	b->index = m->nblocks++;
	b->rate = RATE_CONT;   /* until rates_model */
	b->gate = -1;
	b->kind = block_kind(rb->type);
	b->raw = rb;
	b->loc = rb->loc;
	b->path = path;
	b->root = root;
	b->virt = (!root && (b->kind == BK_INPORT || b->kind == BK_OUTPORT)) ||
	          b->kind == BK_GOTO || b->kind == BK_FROM ||
	          b->kind == BK_GOTOTAGVISIBILITY || b->kind == BK_BUSCREATOR;
	cname(b);
	n = block_params(b->kind, &ps);
	b->pv = xalloc((size_t)n * sizeof *b->pv);
	for (i = 0; i < n; i++) {
		const char *src = raw_attr(rb, ps[i].name);
		if (ps[i].text)
			continue;
		if (!src)
			src = ps[i].dflt;
		if (!expr_eval(src, rb->loc, ps[i].name, lookup, m, &b->pv[i]))
			ok = 0;
	}
	if (!ok || !block_ops[b->kind]->ports(b)) {
		b->nin = b->nout = 0;
		b->kind = BK_NKINDS;   /* broken: skipped by the rest */
		return;
	}
	b->in = xalloc((size_t)b->nin * sizeof *b->in);
	for (i = 0; i < b->nin; i++)
		b->in[i].block = -1;
	b->out_width = xalloc((size_t)b->nout * sizeof *b->out_width);
	b->ft = xalloc((size_t)b->nin + 1);
}

/* The rank named by the partition attribute of rb, else `dflt`; a value
 * that is not a rank number is an error (and gives dflt). */
static int
partition_of(const RawBlock *rb, const char *path, int dflt)
{
	const char *v = raw_attr(rb, "partition");
	char *end;
	long r;

	if (!v)
		return dflt;
	r = strtol(v, &end, 10);
	if (end == v || *end || r < 0 || r >= BLOCKC_MAX_RANKS ||
	    v[strspn(v, "0123456789")]) {
		diag_error(rb->loc, "partition '%s' of '%s' is not a rank number "
		           "(0 to %d)", v, path, BLOCKC_MAX_RANKS - 1);
		return dflt;
	}
	return (int)r;
}

/* The sample attribute of rb ("period" or "[period offset]", seconds;
 * -1 inherits, 0 is continuous, inf constant) into out, else dflt. */
static void
sample_of(Elab *E, const RawBlock *rb, const char *path, const double *dflt,
          double *out)
{
	const char *v = raw_attr(rb, "sample");
	Value val;

	out[0] = dflt[0];
	out[1] = dflt[1];
	if (!v || !expr_eval(v, rb->loc, "sample", lookup, E->m, &val))
		return;
	if (!value_is_vector(&val) || value_len(&val) < 1 || value_len(&val) > 2) {
		diag_error(rb->loc, "sample time of '%s' must be a period or "
		           "[period offset], not %dx%d", path, val.rows, val.cols);
		return;
	}
	out[0] = val.e[0]->val;
	out[1] = value_len(&val) == 2 ? val.e[1]->val : 0;
	if (isnan(out[0]) || (out[0] < 0 && out[0] != -1) ||
	    (out[0] > 0 && !isinf(out[0]) &&
	     !(out[1] >= 0 && out[1] < out[0])) ||
	    ((out[0] <= 0 || isinf(out[0])) && out[1] != 0)) {
		diag_error(rb->loc, "sample time of '%s' must be -1 (inherited), "
		           "0 (continuous), inf (constant) or a period > 0 with "
		           "an offset 0 <= offset < period", path);
		out[0] = dflt[0];
		out[1] = dflt[1];
	}
}

static SysInfo *
flatten(Elab *E, const System *s, const char *prefix, int root, int part,
        const double *samp)
{
	SysInfo *si = xalloc(sizeof *si);
	int i;

	si->sys = s;
	si->flat = xalloc((size_t)s->nblocks * sizeof *si->flat);
	si->sub = xalloc((size_t)s->nblocks * sizeof *si->sub);
	for (i = 0; i < s->nblocks; i++) {
		const RawBlock *rb = &s->blocks[i];
		const char *path = prefix ? xprintf("%s/%s", prefix, rb->name)
		                          : rb->name;
		int bp = partition_of(rb, path, part);
		double bs[2];
		sample_of(E, rb, path, samp, bs);
		map_put(&si->names, rb->name, i);
		if (rb->sub) {
			si->flat[i] = -1;
			si->sub[i] = flatten(E, rb->sub, path, 0, bp, bs);
			si->sub[i]->up = si;
		} else {
			Block *b = &E->m->blocks[E->m->nblocks];
			si->flat[i] = E->m->nblocks;
			newblock(E, rb, path, root);
			b->partition = bp;
			b->sample[0] = bs[0];
			b->sample[1] = bs[1];
			E->m->partitioned |= bp >= 0;
		}
	}
	return si;
}

/* 1 if a block of kind k counts as a port of kind `kind`: an
 * ActionPort is the EnablePort of an action subsystem. */
static int
portkind(BlockKind k, BlockKind kind)
{
	return kind == BK_ENABLEPORT ? BK_ENABLING(k) : k == kind;
}

/* The flat block of subsystem si's EnablePort (or ActionPort) or
 * TriggerPort, or -1. */
static int
control(Elab *E, const SysInfo *si, BlockKind kind)
{
	int i;
	for (i = 0; i < si->sys->nblocks; i++) {
		int f = si->flat[i];
		if (f >= 0 && portkind(E->m->blocks[f].kind, kind))
			return f;
	}
	return -1;
}

static int
countports(Elab *E, const SysInfo *si, BlockKind kind)
{
	int i, n = 0;
	for (i = 0; i < si->sys->nblocks; i++)
		n += si->flat[i] >= 0 && portkind(E->m->blocks[si->flat[i]].kind, kind);
	if (kind == BK_INPORT)
		n += (control(E, si, BK_ENABLEPORT) >= 0) +
		     (control(E, si, BK_TRIGGERPORT) >= 0);
	return n;
}

/* The flat block of the Inport (kind BK_INPORT) or Outport numbered n in
 * subsystem si, or -1.  The input ports after the Inports are the
 * subsystem's enable and trigger, in that order, when it has them. */
static int
subport(Elab *E, const SysInfo *si, BlockKind kind, int n)
{
	int i, ins = 0, en;
	for (i = 0; i < si->sys->nblocks; i++) {
		int f = si->flat[i];
		if (f >= 0 && E->m->blocks[f].kind == kind &&
		    E->m->blocks[f].port == n)
			return f;
		ins += f >= 0 && E->m->blocks[f].kind == BK_INPORT;
	}
	if (kind != BK_INPORT)
		return -1;
	en = control(E, si, BK_ENABLEPORT);
	if (n == ins + 1 && en >= 0)
		return en;
	if (n == ins + 1 + (en >= 0))
		return control(E, si, BK_TRIGGERPORT);
	return -1;
}

/* Sets the gate of every block in si and below: the innermost control
 * port around it (outer for the port blocks themselves). */
static void
gates(Elab *E, const SysInfo *si, int outer)
{
	int en = control(E, si, BK_ENABLEPORT);
	int tr = control(E, si, BK_TRIGGERPORT);
	int own = outer, i;

	if (en >= 0 && tr >= 0) {
		diag_error(E->m->blocks[tr].loc, "subsystem '%s' has both an "
		           "%s and a TriggerPort; nest one subsystem in "
		           "the other instead", si->sys->name,
		           block_type(E->m->blocks[en].kind));
		return;
	}
	if (en >= 0 || tr >= 0) {
		own = en >= 0 ? en : tr;
		E->m->blocks[own].gate = outer;
		for (i = 0; en >= 0 && i < si->sys->nblocks; i++)
			if (si->flat[i] >= 0 && BK_ENABLING(E->m->blocks[si->flat[i]].kind) &&
			    E->m->blocks[si->flat[i]].kind != E->m->blocks[en].kind) {
				diag_error(E->m->blocks[si->flat[i]].loc, "subsystem '%s' has "
				           "both an EnablePort and an ActionPort; nest one "
				           "subsystem in the other instead", si->sys->name);
				return;
			}
		if (countports(E, si, en >= 0 ? BK_ENABLEPORT : BK_TRIGGERPORT) > 1)
			diag_error(E->m->blocks[own].loc, "subsystem '%s' has more "
			           "than one %s", si->sys->name,
			           block_type(E->m->blocks[own].kind));
	}
	for (i = 0; i < si->sys->nblocks; i++) {
		int f = si->flat[i];
		if (si->sub[i])
			gates(E, si->sub[i], own);
		else if (f >= 0 && f != own) {
			E->m->blocks[f].gate = own;
			if (own >= 0 && E->m->blocks[f].kind == BK_STOPSIMULATION)
				diag_error(E->m->blocks[f].loc, "StopSimulation '%s' is "
				           "in an enabled or triggered subsystem, which "
				           "blockc does not support: put it outside, its "
				           "input ANDed with the control signal",
				           E->m->blocks[f].path);
		}
	}
}

/* Splits "blk:N" into the raw block index and N (1 when absent); for
 * "blk:NAME", *port is 0 and *name the NAME. */
static int
endpoint(const SysInfo *si, const char *end, int *port, const char **name)
{
	const char *colon = strchr(end, ':');
	size_t len = colon ? (size_t)(colon - end) : strlen(end);
	*name = NULL;
	*port = colon ? (int)strtol(colon + 1, NULL, 10) : 1;
	if (colon && (colon[1] < '0' || colon[1] > '9'))
		*name = colon + 1;
	return map_get(&si->names, end, len);
}

/* The number of the port NAME of the subsystem raw block r of si: the
 * port of its Inport (kind BK_INPORT) or Outport of that name; 0 (after
 * an error at the line) when r is no subsystem or has no such port. */
static int
named_port(Elab *E, const SysInfo *si, int r, BlockKind kind,
           const char *name, const RawLine *l)
{
	const SysInfo *sub = si->sub[r];
	const char *io = kind == BK_INPORT ? "input" : "output";
	int k;

	if (!sub) {
		diag_error(l->loc, "block '%s' has no ports by name (only a "
		           "subsystem's and a DaveML block's have): give its "
		           "%s port's number", si->sys->blocks[r].name, io);
		return 0;
	}
	k = map_get(&sub->names, name, strlen(name));
	if (k < 0 || sub->flat[k] < 0 || E->m->blocks[sub->flat[k]].kind != kind) {
		diag_error(l->loc, "%s '%s' has no %s port named '%s'",
		           si->sys->blocks[r].type, si->sys->blocks[r].name, io,
		           name);
		return 0;
	}
	return E->m->blocks[sub->flat[k]].port;
}

static void
wire(Elab *E, const SysInfo *si, const RawLine *l)
{
	Model *m = E->m;
	int rs, rd, ps, pd, src, dst;
	const char *ns, *nd;
	Block *b;

	rs = endpoint(si, l->from, &ps, &ns);
	rd = endpoint(si, l->to, &pd, &nd);
	if (rs < 0 || rd < 0)
		ICE("line ends were checked");
	if (ns && !(ps = named_port(E, si, rs, BK_OUTPORT, ns, l)))
		return;
	if (nd && !(pd = named_port(E, si, rd, BK_INPORT, nd, l)))
		return;
	if (si->sub[rs]) {
		src = subport(E, si->sub[rs], BK_OUTPORT, ps);
		if (src < 0) {
			diag_error(l->loc, "subsystem '%s' has no output port %d (it "
			           "has %d)", si->sys->blocks[rs].name, ps,
			           countports(E, si->sub[rs], BK_OUTPORT));
			return;
		}
		ps = 1;
	} else {
		src = si->flat[rs];
		if (m->blocks[src].kind == BK_NKINDS)
			return;
		if (ps > m->blocks[src].nout) {
			diag_error(l->loc, "block '%s' has no output port %d (it has "
			           "%d)", m->blocks[src].path, ps,
			           m->blocks[src].nout);
			return;
		}
	}
	if (si->sub[rd]) {
		dst = subport(E, si->sub[rd], BK_INPORT, pd);
		if (dst < 0) {
			diag_error(l->loc, "subsystem '%s' has no input port %d (it "
			           "has %d)", si->sys->blocks[rd].name, pd,
			           countports(E, si->sub[rd], BK_INPORT));
			return;
		}
		pd = 1;
	} else {
		dst = si->flat[rd];
		if (m->blocks[dst].kind == BK_NKINDS)
			return;
		if (m->blocks[dst].kind == BK_FROM) {
			diag_error(l->loc, "From '%s' has no input port: it reads the "
			           "Goto of its tag ('%s')", m->blocks[dst].path,
			           block_text(&m->blocks[dst], "tag"));
			return;
		}
		if (pd > m->blocks[dst].nin) {
			diag_error(l->loc, "block '%s' has no input port %d (it has "
			           "%d)", m->blocks[dst].path, pd,
			           m->blocks[dst].nin);
			return;
		}
	}
	b = &m->blocks[dst];
	if (b->in[pd - 1].block >= 0) {
		diag_error(l->loc, "input %d of block '%s' is driven twice", pd,
		           b->path);
		diag_note(b->in[pd - 1].loc, "it is first driven here");
		return;
	}
	b->in[pd - 1].block = src;
	b->in[pd - 1].port = ps - 1;
	b->in[pd - 1].loc = l->loc;
}

static void
wireall(Elab *E, const SysInfo *si)
{
	int i;
	for (i = 0; i < si->sys->nblocks; i++)
		if (si->sub[i])
			wireall(E, si->sub[i]);
	for (i = 0; i < si->sys->nlines; i++)
		wire(E, si, &si->sys->lines[i]);
}

/* ---- Goto and From ------------------------------------------------------ */

/* A Goto, From or GotoTagVisibility and the system it sits in; for a
 * Goto, its visibility (0 local, 1 scoped, 2 global) and scope: the
 * system whose From blocks (and, scoped, those below it) see it. */
typedef struct {
	int f;
	const SysInfo *si, *scope;
	int vis;
	int next;             /* the next entry of the same tag, or -1 */
} Tagged;

typedef struct {
	Tagged *v;
	int n, cap;
	Map first;            /* tag -> its first entry */
} TagList;

static void
tagadd(TagList *l, int f, const SysInfo *si)
{
	if (l->n == l->cap) {
		int cap = l->cap ? 2 * l->cap : 16;
		l->v = xrealloc_arr(l->v, (size_t)l->cap, (size_t)cap, sizeof *l->v);
		l->cap = cap;
	}
	l->v[l->n].f = f;
	l->v[l->n].si = si;
	l->v[l->n].scope = NULL;
	l->v[l->n++].vis = 0;
}

/* Lists the Goto, From and GotoTagVisibility blocks of si and below in
 * document order. */
static void
tagcollect(Elab *E, const SysInfo *si, TagList *go, TagList *from,
           TagList *vis)
{
	int i;
	for (i = 0; i < si->sys->nblocks; i++) {
		int f = si->flat[i];
		if (si->sub[i])
			tagcollect(E, si->sub[i], go, from, vis);
		else if (E->m->blocks[f].kind == BK_GOTO)
			tagadd(go, f, si);
		else if (E->m->blocks[f].kind == BK_FROM)
			tagadd(from, f, si);
		else if (E->m->blocks[f].kind == BK_GOTOTAGVISIBILITY)
			tagadd(vis, f, si);
	}
}

static const char *
tagof(const Model *m, int f)
{
	return block_text(&m->blocks[f], "tag");
}

/* "the root system" or "subsystem 'a/b'": where block path sits. */
static const char *
where(const char *path)
{
	const char *slash = strrchr(path, '/');
	if (!slash)
		return "the root system";
	return xprintf("subsystem '%.*s'", (int)(slash - path), path);
}

/* 1 if system s is a or below it. */
static int
within(const SysInfo *s, const SysInfo *a)
{
	for (; s; s = s->up)
		if (s == a)
			return 1;
	return 0;
}

static int
sees(const Tagged *from, const Tagged *go)
{
	return go->vis == 2 || (go->vis == 0 && go->scope == from->si) ||
	       (go->vis == 1 && within(from->si, go->scope));
}

static const char *const visnames[] = {"local", "scoped", "global"};

/* Chains the entries of l by tag, in document order, so that a tag's
 * entries are found without a search of the whole list. */
static void
tagchain(const Model *m, TagList *l)
{
	int i;
	for (i = l->n - 1; i >= 0; i--) {
		const char *tag = tagof(m, l->v[i].f);
		l->v[i].next = map_get(&l->first, tag, strlen(tag));
		map_put(&l->first, tag, i);
	}
}

/* The first entry of tag in l, or -1. */
static int
tagfirst(const TagList *l, const char *tag)
{
	return map_get(&l->first, tag, strlen(tag));
}

/* Gives every From the one Goto of its tag that it sees as its input,
 * by Simulink's rules: a local Goto is seen in its own system, a scoped
 * one at and below the nearest system at or above it that holds a
 * GotoTagVisibility of its tag, a global one everywhere.  Reports a
 * scoped Goto with no such system, two Gotos of a tag in one scope, two
 * GotoTagVisibility blocks of a tag in one system, and a From that sees
 * no Goto or more than one. */
static void
tags(Elab *E, const SysInfo *root)
{
	Model *m = E->m;
	TagList go = {0}, from = {0}, vis = {0};
	int i, j, nerr = diag_nerr;

	tagcollect(E, root, &go, &from, &vis);
	tagchain(m, &go);
	tagchain(m, &vis);
	for (i = 0; i < vis.n; i++)
		for (j = tagfirst(&vis, tagof(m, vis.v[i].f)); j >= 0 && j < i;
		     j = vis.v[j].next)
			if (vis.v[j].si == vis.v[i].si) {
				diag_error(m->blocks[vis.v[i].f].loc, "%s has two "
				           "GotoTagVisibility blocks of tag '%s'",
				           where(m->blocks[vis.v[i].f].path),
				           tagof(m, vis.v[i].f));
				diag_note(m->blocks[vis.v[j].f].loc, "the first is '%s'",
				          m->blocks[vis.v[j].f].path);
				break;
			}
	for (i = 0; i < go.n; i++) {
		Tagged *g = &go.v[i];
		const char *v = block_text(&m->blocks[g->f], "visibility");
		const char *tag = tagof(m, g->f);
		for (g->vis = 0; strcmp(v, visnames[g->vis]) != 0; g->vis++)
			if (g->vis == 2)
				ICE("visibility '%s' was checked", v);
		g->scope = g->vis == 0 ? g->si : NULL;
		if (g->vis == 1) {
			const SysInfo *s;
			for (s = g->si; s && !g->scope; s = s->up)
				for (j = tagfirst(&vis, tag); j >= 0 && !g->scope;
				     j = vis.v[j].next)
					if (vis.v[j].si == s)
						g->scope = s;
			if (!g->scope) {
				diag_error(m->blocks[g->f].loc, "scoped Goto '%s' has no "
				           "GotoTagVisibility of tag '%s' in its system or "
				           "above", m->blocks[g->f].path, tag);
				diag_note(m->blocks[g->f].loc, "put a GotoTagVisibility "
				          "with tag=\"%s\" in the subsystem whose blocks "
				          "may read it, or make the Goto local or global",
				          tag);
				continue;
			}
		}
		for (j = tagfirst(&go, tag); j >= 0 && j < i; j = go.v[j].next)
			if (go.v[j].vis == g->vis && go.v[j].scope == g->scope) {
				diag_error(m->blocks[g->f].loc, "two %s Goto blocks of tag "
				           "'%s'%s%s: '%s' and '%s'", visnames[g->vis], tag,
				           g->vis == 2 ? "" : " in ",
				           g->vis == 2 ? "" : where(m->blocks[g->f].path),
				           m->blocks[go.v[j].f].path, m->blocks[g->f].path);
				diag_note(m->blocks[go.v[j].f].loc, "the first is here");
				break;
			}
	}
	if (diag_nerr != nerr)
		return;
	for (i = 0; i < from.n; i++) {
		Block *b = &m->blocks[from.v[i].f];
		const char *tag = tagof(m, from.v[i].f);
		int n = 0, last = -1;
		for (j = tagfirst(&go, tag); j >= 0; j = go.v[j].next)
			if (sees(&from.v[i], &go.v[j])) {
				n++;
				last = go.v[j].f;
			}
		if (n == 1) {
			b->in[0].block = last;
			b->in[0].port = 0;
			b->in[0].loc = b->loc;
			continue;
		}
		if (n == 0)
			diag_error(b->loc, "From '%s' sees no Goto of tag '%s'",
			           b->path, tag);
		else
			diag_error(b->loc, "From '%s' sees %d Goto blocks of tag '%s'",
			           b->path, n, tag);
		for (j = tagfirst(&go, tag); j >= 0; j = go.v[j].next) {
			const Block *g = &m->blocks[go.v[j].f];
			if (sees(&from.v[i], &go.v[j]))
				diag_note(g->loc, "it sees %s Goto '%s'",
				          visnames[go.v[j].vis], g->path);
			else
				diag_note(g->loc, "%s Goto '%s' is not seen from %s",
				          visnames[go.v[j].vis], g->path, where(b->path));
		}
	}
}

/* ---- buses -------------------------------------------------------------- */

/* Buses nested deeper than this (follow() and element() recurse on each
 * level) are taken for a loop. */
enum { BUS_DEPTH = 1000 };

static int element(Model *m, const Block *s, int idx, Input *out, int depth);

/* Follows *in, an input of block b, back through the virtual blocks
 * that relay one signal (subsystem ports, Goto and From) and through the
 * outputs of BusSelectors, to the output of a real block or to a
 * BusCreator (a bus).  Returns 1 with *in set; 0 after an error. */
static int
follow(Model *m, const Block *b, Input *in, int depth)
{
	int k;

	for (k = 0;; k++) {
		const Block *v = &m->blocks[in->block];
		if (!v->virt || v->kind == BK_BUSCREATOR)
			return 1;
		if (k > m->nblocks || depth > BUS_DEPTH) {
			diag_error(b->loc, "signals are wired into a loop with no block "
			           "on it, through %s '%s' (a loop of subsystem ports, "
			           "Goto and From, or buses%s)", block_type(v->kind),
			           v->path, depth > BUS_DEPTH ? ", or buses nested too "
			           "deep" : "");
			return 0;
		}
		if (v->kind == BK_BUSSELECTOR) {
			if (!element(m, v, in->port, in, depth + 1))
				return 0;
		} else {
			in->block = v->in[0].block;
			in->port = v->in[0].port;
		}
	}
}

/* Sets *out to the element that output idx of BusSelector s selects
 * (its signals' word idx, "a.b" element b of the bus that is element a),
 * not followed further.  Returns 1, or 0 after an error at s. */
static int
element(Model *m, const Block *s, int idx, Input *out, int depth)
{
	const char *w = bk_selected(s, idx), *p = w, *end;
	size_t len = strlen(w), n;
	Input bus = s->in[0];
	int i;

	end = w + len;
	for (;;) {
		const Block *c;
		if (!follow(m, s, &bus, depth))
			return 0;
		c = &m->blocks[bus.block];
		n = strcspn(p, ".");
		if (n > (size_t)(end - p))
			n = (size_t)(end - p);
		if (c->kind != BK_BUSCREATOR) {
			if (p == w)
				diag_error(s->loc, "the input of BusSelector '%s' is not a "
				           "bus (it comes from %s '%s')", s->path,
				           block_type(c->kind), c->path);
			else
				diag_error(s->loc, "'%.*s' is not a bus: BusSelector '%s' "
				           "cannot select '%.*s'", (int)(p - 1 - w), w,
				           s->path, (int)len, w);
			return 0;
		}
		i = bk_buselement(c, p, n);
		if (i < 0) {
			Buf known = {0};
			for (i = 0; i < c->nin; i++)
				buf_printf(&known, "%s%s", i ? ", " : "", bk_busname(c, i));
			diag_error(s->loc, "BusSelector '%s' selects '%.*s', but the bus "
			           "%shas no element '%.*s'", s->path, (int)len, w,
			           p == w ? "" : xprintf("'%.*s' ", (int)(p - 1 - w), w),
			           (int)n, p);
			diag_note(c->loc, "BusCreator '%s' makes that bus, of %s",
			          c->path, known.s);
			free(known.s);
			return 0;
		}
		bus.block = c->in[i].block;
		bus.port = c->in[i].port;
		p += n;
		if (p == end)
			break;
		p++;
	}
	out->block = bus.block;
	out->port = bus.port;
	return 1;
}

/* Checks every BusSelector's selection, and gives one that concatenates
 * (outputmode=vector) the selected elements as its inputs. */
static void
buses(Model *m)
{
	int i, j, n;

	for (i = 0; i < m->nblocks; i++) {
		Block *s = &m->blocks[i];
		Input *in;
		if (s->kind != BK_BUSSELECTOR)
			continue;
		n = bk_nselected(s);
		in = xalloc((size_t)n * sizeof *in);
		for (j = 0; j < n; j++) {
			in[j] = s->in[0];
			if (!element(m, s, j, &in[j], 0) || !follow(m, s, &in[j], 0))
				break;
			if (s->virt || m->blocks[in[j].block].kind != BK_BUSCREATOR)
				continue;
			diag_error(s->loc, "BusSelector '%s' with outputmode=vector "
			           "selects '%s', which is a bus: select its "
			           "elements instead", s->path, bk_selected(s, j));
			break;
		}
		if (j == n && !s->virt) {
			s->in = in;
			s->nin = n;
			s->ft = xalloc((size_t)n + 1);
		}
	}
}

/* Reports unconnected inputs, then rewires every input that a virtual
 * block relays to the real driver, through buses to their elements:
 * only virtual blocks may be left reading a bus (a Terminator reads an
 * element of it). */
static void
unvirtualize(Model *m)
{
	int i, j, k, nerr = diag_nerr;

	for (i = 0; i < m->nblocks; i++) {
		Block *b = &m->blocks[i];
		for (j = 0; j < b->nin; j++) {
			if (b->in[j].block >= 0)
				continue;
			if (b->virt && b->kind == BK_INPORT)
				diag_error(b->loc, "input port %d of subsystem '%.*s' is "
				           "not connected", b->port,
				           (int)(strrchr(b->path, '/') - b->path), b->path);
			else if ((BK_ENABLING(b->kind) ||
			          b->kind == BK_TRIGGERPORT) && strrchr(b->path, '/'))
				diag_error(b->loc, "the %s input of subsystem '%.*s' (%s "
				           "'%s') is not connected",
				           b->kind == BK_ENABLEPORT ? "enable" :
				           b->kind == BK_ACTIONPORT ? "action" : "trigger",
				           (int)(strrchr(b->path, '/') - b->path), b->path,
				           block_type(b->kind), b->path);
			else
				diag_error(b->loc, "input %d of block '%s' is not connected",
				           j + 1, b->path);
		}
	}
	if (diag_nerr != nerr)
		return;
	buses(m);
	if (diag_nerr != nerr)
		return;
	for (i = 0; i < m->nblocks; i++) {
		Block *b = &m->blocks[i];
		for (j = 0; j < b->nin; j++) {
			const Block *c;
			if (!follow(m, b, &b->in[j], 0))
				return;
			c = &m->blocks[b->in[j].block];
			if (b->virt || c->kind != BK_BUSCREATOR)
				continue;
			if (b->kind == BK_TERMINATOR) {
				/* it uses nothing: any element will do */
				for (k = 0; c->kind == BK_BUSCREATOR && k <= m->nblocks;
				     k++) {
					b->in[j].block = c->in[0].block;
					b->in[j].port = c->in[0].port;
					if (!follow(m, b, &b->in[j], 0))
						return;
					c = &m->blocks[b->in[j].block];
				}
				continue;
			}
			diag_error(b->in[j].loc, "input %d of %s '%s' is a bus (from "
			           "BusCreator '%s'); only a subsystem's ports, Goto, "
			           "From, BusCreator, BusSelector and Terminator take "
			           "a bus", j + 1, block_type(b->kind), b->path,
			           c->path);
			diag_note(c->loc, "pick its elements out with a BusSelector "
			          "(outputmode=\"vector\" for all of them in one "
			          "vector)");
		}
	}
}

/* 1 if b is an If or SwitchCase, whose outputs are action signals. */
static int
is_action_source(const Block *b)
{
	return b->kind == BK_IF || b->kind == BK_SWITCHCASE;
}

/* The ActionPort of the innermost action subsystem around b, or -1. */
static int
action_of(const Model *m, const Block *b)
{
	int g;
	for (g = b->gate; g >= 0; g = m->blocks[g].gate)
		if (m->blocks[g].kind == BK_ACTIONPORT)
			return g;
	return -1;
}

/* Checks the wiring of conditional execution, once every input names
 * its real driver: an action signal (an If or SwitchCase output) drives
 * ActionPorts and nothing else, and an ActionPort is driven by one.
 * Each input of a Merge must come from inside an action subsystem:
 * blockc evaluates every block at every step, so the Merge chooses by
 * the action signals, which this appends to its inputs, input N + k
 * the action signal of input k's subsystem (blocks_action.c). */
static void
actions(Model *m)
{
	int i, j, nerr = diag_nerr;

	for (i = 0; i < m->nblocks; i++) {
		Block *b = &m->blocks[i];
		if (b->kind == BK_NKINDS || b->virt)
			continue;
		for (j = 0; j < b->nin; j++) {
			const Block *src = &m->blocks[b->in[j].block];
			if (b->kind == BK_ACTIONPORT && !is_action_source(src)) {
				diag_error(b->in[j].loc, "the action input of subsystem "
				           "'%.*s' (ActionPort '%s') is driven by %s '%s'; "
				           "an action subsystem runs on an If or "
				           "SwitchCase output",
				           (int)(strrchr(b->path, '/') - b->path), b->path,
				           b->path, block_type(src->kind), src->path);
				diag_note(src->loc, "'%s' is here", src->path);
			} else if (b->kind != BK_ACTIONPORT && is_action_source(src)) {
				diag_error(b->in[j].loc, "output %d of %s '%s' is an action "
				           "signal: it can only drive the action input of an "
				           "action subsystem (one with an ActionPort), not "
				           "input %d of %s '%s'", b->in[j].port + 1,
				           block_type(src->kind), src->path, j + 1,
				           block_type(b->kind), b->path);
				diag_note(src->loc, "'%s' is here", src->path);
			}
		}
	}
	if (diag_nerr != nerr)
		return;
	for (i = 0; i < m->nblocks; i++) {
		Block *b = &m->blocks[i];
		int n = b->nin;
		Input *in;
		if (b->kind != BK_MERGE)
			continue;
		in = xalloc((size_t)(2 * n) * sizeof *in);
		memcpy(in, b->in, (size_t)n * sizeof *in);
		for (j = 0; j < n; j++) {
			const Block *src = &m->blocks[b->in[j].block];
			int a = action_of(m, src);
			if (a < 0) {
				diag_error(b->in[j].loc, "input %d of Merge '%s' comes from "
				           "%s '%s', not from an action subsystem; blockc "
				           "runs every block at every step, so a Merge "
				           "chooses among the outputs of action subsystems "
				           "by which one ran", j + 1, b->path,
				           block_type(src->kind), src->path);
				continue;
			}
			in[n + j] = m->blocks[a].in[0];
			in[n + j].loc = b->in[j].loc;
		}
		b->in = in;
		b->nin = 2 * n;
		b->ft = xalloc((size_t)b->nin + 1);
	}
}

static int
live(const Block *b)
{
	return !b->virt && b->kind != BK_NKINDS;
}

/* A kind with BlockOps.late_port (SixDofEcef) computes its outputs from
 * late_port on from its inputs, the earlier ones from its states alone.
 * Where some block reads a late output, a second block of late_kind
 * (path "<block>/accel") takes those outputs over: its inputs are the
 * block's inputs, then its first late_port outputs, and the readers are
 * rewired to it.  The block itself then has no feedthrough at all, so a
 * loop from its positions through gravity back to its forces is not an
 * algebraic loop.  Either way the block keeps only its first late_port
 * outputs. */
static void
split_late(Elab *E)
{
	Model *m = E->m;
	int n = m->nblocks, i, j, k;

	for (i = 0; i < n; i++) {
		const BlockOps *ops;
		Block *b = &m->blocks[i], *c;
		int read = 0, late;

		if (!live(b) || !block_ops[b->kind]->late_port)
			continue;
		ops = block_ops[b->kind];
		late = ops->late_port;
		for (j = 0; j < m->nblocks && !read; j++)
			for (k = 0; k < m->blocks[j].nin; k++)
				if (m->blocks[j].in[k].block == i &&
				    m->blocks[j].in[k].port >= late)
					read = 1;
		if (!read) {
			b->nout = late;   /* its late outputs are nobody's */
			continue;
		}
		m->blocks = xrealloc_arr(m->blocks, (size_t)m->nblocks,
		                         (size_t)m->nblocks + 1, sizeof *m->blocks);
		b = &m->blocks[i];
		c = &m->blocks[m->nblocks];
		*c = *b;
		c->index = m->nblocks++;
		c->kind = (BlockKind)ops->late_kind;
		c->path = xprintf("%s/accel", b->path);
		c->virt = 0;
		c->pv = NULL;
		c->coef = NULL;
		c->ncoef = 0;
		c->nx = c->nd = 0;
		cname(c);
		c->data = b;   /* re-pointed below, once the array stops moving */
		c->nin = b->nin + late;
		c->in = xalloc((size_t)c->nin * sizeof *c->in);
		for (j = 0; j < b->nin; j++)
			c->in[j] = b->in[j];
		for (j = 0; j < late; j++) {
			c->in[b->nin + j].block = i;
			c->in[b->nin + j].port = j;
			c->in[b->nin + j].loc = b->loc;
		}
		c->nout = b->nout - late;
		c->out_width = xalloc((size_t)c->nout * sizeof *c->out_width);
		c->ft = xalloc((size_t)c->nin + 1);
		for (j = 0; j < m->nblocks - 1; j++)
			for (k = 0; k < m->blocks[j].nin; k++)
				if (m->blocks[j].in[k].block == i &&
				    m->blocks[j].in[k].port >= late) {
					m->blocks[j].in[k].block = c->index;
					m->blocks[j].in[k].port -= late;
				}
		m->blocks[i].nout = late;
	}
	/* the companion knows its block by index: Block.port holds it */
	for (i = n; i < m->nblocks; i++) {
		Block *c = &m->blocks[i];
		c->port = c->in[c->nin - 1].block;
		c->data = NULL;
	}
}

/* An Integrator with a state port (stateport="yes") gives its output to
 * a second block, an IntegratorOutput ("<block>/output"), which reads
 * its inputs and then its state port, and the readers of output 1 are
 * rewired to it; the Integrator keeps output 2, the state before a
 * reset, as its only output, with no feedthrough, so that the reset's
 * initial condition may come from the state itself (a bouncing ball's
 * rebound) without an algebraic loop. */
static void
split_stateport(Elab *E)
{
	Model *m = E->m;
	int n = m->nblocks, i, j, k;

	for (i = 0; i < n; i++) {
		Block *b = &m->blocks[i], *c;

		if (!live(b) || b->kind != BK_INTEGRATOR || !bk_int_stateport(b))
			continue;
		m->blocks = xrealloc_arr(m->blocks, (size_t)m->nblocks,
		                         (size_t)m->nblocks + 1, sizeof *m->blocks);
		b = &m->blocks[i];
		c = &m->blocks[m->nblocks];
		*c = *b;
		c->index = m->nblocks++;
		c->kind = BK_INTEGRATOROUTPUT;
		c->path = xprintf("%s/output", b->path);
		c->coef = NULL;
		c->ncoef = 0;
		c->nx = c->nd = 0;
		cname(c);
		c->nin = b->nin + 1;
		c->in = xalloc((size_t)c->nin * sizeof *c->in);
		for (j = 0; j < b->nin; j++)
			c->in[j] = b->in[j];
		c->in[b->nin].block = i;
		c->in[b->nin].port = 0;
		c->in[b->nin].loc = b->loc;
		c->nout = 1;
		c->out_width = xalloc(sizeof *c->out_width);
		c->ft = xalloc((size_t)c->nin + 1);
		for (j = 0; j < m->nblocks - 1; j++)
			for (k = 0; k < m->blocks[j].nin; k++) {
				Input *in = &m->blocks[j].in[k];
				if (in->block == i && in->port == 0) {
					in->block = c->index;
				} else if (in->block == i && in->port == 1)
					in->port = 0;
			}
		m->blocks[i].nout = 1;
	}
}

static int
someknown(const Model *m, const Block *b)
{
	int j;
	for (j = 0; j < b->nin; j++)
		if (m->blocks[b->in[j].block].out_width[b->in[j].port])
			return 1;
	return 0;
}

/* Runs b's width rule.  A rule may add up its input widths (a Mux), so
 * inputs wider together than BLOCKC_MAX_SIGNALS are refused first, and
 * an output wider than BLOCKC_MAX_WIDTH after: each with an error at b,
 * its outputs then 1 wide so that propagation goes on (elab_model stops
 * after it).  Returns what the rule returns. */
static int
widths(Block *b, int force)
{
	long long sum = 0;
	int j, r;

	for (j = 0; j < b->nin; j++)
		sum += b->in[j].width;
	if (sum > BLOCKC_MAX_SIGNALS) {
		diag_error(b->loc, "the inputs of %s '%s' have %lld elements "
		           "together; the limit for all signals together is %d",
		           block_type(b->kind), b->path, sum, BLOCKC_MAX_SIGNALS);
		for (j = 0; j < b->nout; j++)
			b->out_width[j] = 1;
		return 1;
	}
	r = block_ops[b->kind]->widths(b, force);
	for (j = 0; j < b->nout; j++)
		if (b->out_width[j] > BLOCKC_MAX_WIDTH) {
			diag_error(b->loc, "output %d of %s '%s' is %d wide; the "
			           "limit for a signal is %d", j + 1,
			           block_type(b->kind), b->path, b->out_width[j],
			           BLOCKC_MAX_WIDTH);
			b->out_width[j] = 1;
		}
	return r;
}

/* Sets b's input widths from its drivers and runs its width rule. */
static int
settle(Model *m, int i, int force)
{
	Block *b = &m->blocks[i];
	int j;
	for (j = 0; j < b->nin; j++)
		b->in[j].width = m->blocks[b->in[j].block].out_width[b->in[j].port];
	return widths(b, force);
}

/* Refuses a model whose signals have more than BLOCKC_MAX_SIGNALS
 * elements together, at the block (in document order) that passes it. */
static void
signal_total(const Model *m)
{
	long long sum = 0;
	int i, j;

	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (!live(b))
			continue;
		for (j = 0; j < b->nout; j++)
			sum += b->out_width[j];
		if (sum > BLOCKC_MAX_SIGNALS) {
			diag_error(b->loc, "with %s '%s' the model's signals have more "
			           "than %d elements together; the limit is %d",
			           block_type(b->kind), b->path, BLOCKC_MAX_SIGNALS,
			           BLOCKC_MAX_SIGNALS);
			return;
		}
	}
}

/* Worklist form of the fixpoint: a block's rule runs again only when one
 * of its drivers has settled, so the fixpoint costs O(blocks + lines)
 * instead of a sweep over the whole model per step of progress.  When
 * stuck, the choice is made as before: the first unsettled block in
 * document order that knows some input width, else the first one. */
static void
propagate(Model *m)
{
	int n = m->nblocks, i, j, head = 0, count = 0, first = 0, pass;
	unsigned char *done = xalloc((size_t)n + 1);
	unsigned char *queued = xalloc((size_t)n + 1);
	int *start = xalloc(((size_t)n + 1) * sizeof *start);
	int *fill = xalloc(((size_t)n + 1) * sizeof *fill);
	int *queue = xalloc(((size_t)n + 1) * sizeof *queue);
	int *cons;

	for (i = 0; i < n; i++)
		if (live(&m->blocks[i]))
			for (j = 0; j < m->blocks[i].nin; j++)
				start[m->blocks[i].in[j].block + 1]++;
	for (i = 0; i < n; i++)
		start[i + 1] += start[i];
	cons = xalloc(((size_t)start[n] + 1) * sizeof *cons);
	for (i = 0; i < n; i++)
		if (live(&m->blocks[i]))
			for (j = 0; j < m->blocks[i].nin; j++) {
				int d = m->blocks[i].in[j].block;
				cons[start[d] + fill[d]++] = i;
			}
#define PUSH(k) do { if (!done[k] && !queued[k]) { queued[k] = 1; \
	queue[(head + count++) % n] = (k); } } while (0)
#define SETTLED(k) do { int c_; done[k] = 1; \
	for (c_ = start[k]; c_ < start[(k) + 1]; c_++) PUSH(cons[c_]); } while (0)
	for (i = 0; i < n; i++)
		if (live(&m->blocks[i]))
			PUSH(i);
	for (;;) {
		while (count > 0) {
			i = queue[head];
			head = (head + 1) % n;
			count--;
			queued[i] = 0;
			if (!done[i] && settle(m, i, 0) != 0)
				SETTLED(i);
		}
		while (first < n && (done[first] || !live(&m->blocks[first])))
			first++;
		if (first == n)
			break;
		for (pass = 0; pass < 2; pass++) {
			for (i = first; i < n; i++) {
				if (done[i] || !live(&m->blocks[i]))
					continue;
				if (pass == 0 && !someknown(m, &m->blocks[i]))
					continue;
				if (widths(&m->blocks[i], 1))
					break;
			}
			if (i < n)
				break;
		}
		if (i < n) {
			SETTLED(i);
			continue;
		}
		/* Only blocks with direct feedthrough inherit widths without
		 * a way to choose one, so what is left is an algebraic loop
		 * (or fed by one); sort.c reports it. */
		for (i = 0; i < n; i++)
			if (!done[i] && live(&m->blocks[i])) {
				Block *b = &m->blocks[i];
				b->unsized = 1;
				for (j = 0; j < b->nout; j++)
					if (!b->out_width[j])
						b->out_width[j] = 1;
				for (j = 0; j < b->nin; j++)
					b->ft[j] = 1;
				done[i] = 1;
			}
		break;
	}
#undef PUSH
#undef SETTLED
	for (i = 0; i < n; i++) {
		Block *b = &m->blocks[i];
		if (!live(b))
			continue;
		for (j = 0; j < b->nin; j++)
			b->in[j].width = m->blocks[b->in[j].block]
			                     .out_width[b->in[j].port];
	}
}

/* A subsystem's Inport with an explicit width must get that width. */
static void
portwidths(Model *m)
{
	int i;
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		int w;
		if (!b->virt || b->kind != BK_INPORT || !raw_attr(b->raw, "width"))
			continue;
		w = (int)b->pv[block_param_index(BK_INPORT, "width")].e[0]->val;
		if (b->in[0].block >= 0 &&
		    m->blocks[b->in[0].block].kind != BK_BUSCREATOR &&
		    m->blocks[b->in[0].block].out_width[b->in[0].port] != w)
			diag_error(b->loc, "wrong vector size: Inport '%s' has width "
			           "%d but its subsystem input is driven with width %d",
			           b->path, w,
			           m->blocks[b->in[0].block].out_width[b->in[0].port]);
	}
}

/* Numbers the Inports (or Outports) of one system: an explicit `port`
 * keeps its number, the others take the free numbers from 1 up in
 * document order; the numbers must come out as 1..n. */
static void
number(Elab *E, const SysInfo *si, BlockKind kind)
{
	Model *m = E->m;
	int i, n = 0, next = 1, pi = block_param_index(kind, "port");
	Map used = {0};

	for (i = 0; i < si->sys->nblocks; i++) {
		Block *b;
		int f = si->flat[i], j;
		char key[16];
		if (f < 0 || m->blocks[f].kind != kind)
			continue;
		b = &m->blocks[f];
		n++;
		b->port = (int)b->pv[pi].e[0]->val;
		if (!b->port)
			continue;
		snprintf(key, sizeof key, "%d", b->port);
		j = map_get(&used, key, strlen(key));
		if (j >= 0) {
			diag_error(b->loc, "%s '%s' has the same port number %d as "
			           "'%s'", block_type(kind), b->path, b->port,
			           m->blocks[j].path);
			diag_note(m->blocks[j].loc, "'%s' is here", m->blocks[j].path);
		} else
			map_put(&used, xstrdup(key), f);
	}
	for (i = 0; i < si->sys->nblocks; i++) {
		Block *b;
		int f = si->flat[i];
		char key[16];
		if (f < 0 || m->blocks[f].kind != kind || m->blocks[f].port)
			continue;
		b = &m->blocks[f];
		for (;; next++) {
			snprintf(key, sizeof key, "%d", next);
			if (map_get(&used, key, strlen(key)) < 0)
				break;
		}
		b->port = next++;
		map_put(&used, xstrdup(key), f);
	}
	for (i = 0; i < si->sys->nblocks; i++) {
		int f = si->flat[i];
		if (f >= 0 && m->blocks[f].kind == kind && m->blocks[f].port > n)
			diag_error(m->blocks[f].loc, "%s '%s' has port %d but its "
			           "system has only %d %ss", block_type(kind),
			           m->blocks[f].path, m->blocks[f].port, n,
			           block_type(kind));
	}
}

static void
numberall(Elab *E, const SysInfo *si)
{
	int i;
	for (i = 0; i < si->sys->nblocks; i++)
		if (si->sub[i])
			numberall(E, si->sub[i]);
	number(E, si, BK_INPORT);
	number(E, si, BK_OUTPORT);
}

/* The model's structure without its values: blocks, wiring, widths,
 * states, tunable fields.  Its hash tells whether two builds (MPI ranks,
 * say) come from the same diagram, while a parameter change, which shows
 * as one line in the generated code, leaves it alone. */
static void
structure(Buf *b, const Model *m)
{
	int i, j;

	buf_printf(b, "%s %d\n", m->name, m->method);
	for (i = 0; i < m->nparams; i++)
		buf_printf(b, "param %s %d %dx%d\n", m->params[i].name,
		           m->params[i].tunable, m->params[i].value.rows,
		           m->params[i].value.cols);
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		buf_printf(b, "%s %s %d %d", k->path, block_type(k->kind), k->nx,
		           k->port);
		for (j = 0; j < k->nin; j++)
			buf_printf(b, " %d:%d/%d", k->in[j].block, k->in[j].port,
			           k->in[j].width);
		for (j = 0; j < k->nout; j++)
			buf_printf(b, " w%d", k->out_width[j]);
		/* only when present, so models without memory keep their hash */
		if (k->nd)
			buf_printf(b, " m%d", k->nd);
		if (k->sample[0] != -1)
			buf_printf(b, " s%.17g/%.17g", k->sample[0], k->sample[1]);
		buf_putc(b, '\n');
	}
}

Model *
elab_model(const Diagram *d)
{
	Elab E = {0};
	Model *m = xalloc(sizeof *m);
	SysInfo *root;
	Buf dump = {0};
	const double inherit[2] = {-1, 0};
	int i, n, nerr = diag_nerr;

	E.d = d;
	E.m = m;
	m->name = d->name;
	m->file = d->file;
	params(d, m);
	if (diag_nerr != nerr)
		return NULL;   /* every later value may depend on a broken one */
	solver(d, m);
	n = countblocks(&d->root);
	m->blocks = xalloc((size_t)n * sizeof *m->blocks);
	root = flatten(&E, &d->root, NULL, 1, -1, inherit);
	if (diag_nerr != nerr)
		return NULL;
	numberall(&E, root);
	for (i = 0; i < d->root.nblocks; i++)
		if (root->flat[i] >= 0 &&
		    (BK_ENABLING(m->blocks[root->flat[i]].kind) ||
		     m->blocks[root->flat[i]].kind == BK_TRIGGERPORT))
			diag_error(m->blocks[root->flat[i]].loc, "%s '%s' belongs in "
			           "a subsystem: it makes the subsystem %s",
			           block_type(m->blocks[root->flat[i]].kind),
			           m->blocks[root->flat[i]].path,
			           m->blocks[root->flat[i]].kind == BK_ACTIONPORT
			           ? "an action subsystem" : "enabled or triggered");
	if (diag_nerr == nerr)
		for (i = 0; i < d->root.nblocks; i++)
			if (root->sub[i])
				gates(&E, root->sub[i], -1);
	if (diag_nerr != nerr)
		return NULL;
	wireall(&E, root);
	if (diag_nerr == nerr)
		tags(&E, root);
	if (diag_nerr != nerr)
		return NULL;
	unvirtualize(m);
	if (diag_nerr != nerr)
		return NULL;
	actions(m);
	if (diag_nerr != nerr)
		return NULL;
	split_late(&E);
	split_stateport(&E);
	propagate(m);
	if (diag_nerr == nerr)
		signal_total(m);
	if (diag_nerr != nerr)
		return NULL;
	portwidths(m);
	for (i = 0; i < m->nblocks; i++)
		if (live(&m->blocks[i]) && !m->blocks[i].unsized)
			block_ops[m->blocks[i].kind]->realize(&m->blocks[i]);
	if (diag_nerr != nerr)
		return NULL;
	names_assign(m);
	structure(&dump, m);
	snprintf(m->hash, sizeof m->hash, "%016llx",
	         fnv1a(dump.s, dump.len, FNV_OFFSET));
	free(dump.s);
	return m;
}
