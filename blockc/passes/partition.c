/*
 * partition.c - which MPI rank computes each block, and what crosses
 * between ranks.
 *
 * A rank owns blocks: it computes their outputs and, for state blocks,
 * their derivatives and states.  The owners come from the diagram (the
 * partition attribute of a block or of a subsystem around it; unmarked
 * blocks belong to rank 0), or, with --ranks N, from the estimate below.
 * Root Outports always belong to rank 0, which writes the trace.
 *
 * Each kind of evaluation (the derivatives at a stage, the outputs at a
 * major time, the memory update at the start of a major step) computes
 * the blocks that need_of() lists, in execution order, in phases: a
 * block runs in the phase after the last exchange that brings it a
 * direct-feedthrough input from another rank,
 *
 *   phase(k) = max over feedthrough inputs j of
 *              phase(src_j) + (owner(src_j) != owner(k)),
 *
 * so a chain A(rank 1) -> B(rank 2) -> C(rank 1) of feedthrough blocks
 * takes two exchanges, and the outputs of blocks without feedthrough
 * (states' outputs) always move in the first.  A signal that one rank
 * computes and another reads (a feedthrough input, or any input of a
 * derivative or of a memory update) crosses in exchange phase(src).  At
 * the stages a held block reads its memory, not its inputs: there it
 * has no feedthrough.  Each rank updates the memory of its own blocks,
 * in its own copy of the States struct, so a held value that another
 * rank reads at the stages crosses in the derivatives like any output.
 *
 * The automatic partition keeps a block with direct feedthrough together
 * with every block that reads it, since cutting there would add an
 * exchange to every evaluation; it prefers to cut only signals without
 * feedthrough, sources' and states' outputs, which cost a message but no
 * extra round, and cuts others (with a warning) only when that leaves
 * fewer groups than ranks.  The groups so
 * formed go, largest estimated cost first, to the least loaded rank
 * (longest-processing-time scheduling), ties to the rank that already
 * holds a neighbour, then to the lowest rank.  When that leaves the
 * busiest rank with more than 1.5 times an even share, it also cuts
 * through blocks without direct feedthrough (their inputs cross in the
 * derivatives, at most one more round per stage) if that lowers the
 * busiest rank's cost by a tenth: a feedback loop through a heavy state
 * block, the 6DoF body with its gravity, atmosphere and drag, can only
 * be split there.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "../emit/emit.h"
#include "../../runtime/brt_model.h"

static int
live(const Block *b)
{
	return !b->virt && b->kind != BK_NKINDS;
}

/* Estimated floating-point operations of one evaluation of b: an output
 * element, a multiply-add per coefficient element, two per state. */
static double
cost(const Block *b)
{
	double c = 0;
	int i;

	if (!live(b))
		return 0;
	for (i = 0; i < b->nout; i++)
		c += b->out_width[i];
	for (i = 0; i < b->ncoef; i++)
		c += b->coef[i].n;
	if (b->kind == BK_OUTPORT || b->kind == BK_STOPSIMULATION
	 || b->kind == BK_DISPLAY || b->kind == BK_TOFILE)
		c += b->nin ? b->in[0].width : 0;
	return c + 2.0 * b->nx;
}

static int
pinned(const Block *b)
{
	return emit_sink(b);   /* rank 0 computes the Outputs struct */
}

static int
hasft(const Block *b)
{
	int j;
	for (j = 0; j < b->nin; j++)
		if (b->ft[j])
			return 1;
	return 0;
}

static int
find(int *up, int i)
{
	while (up[i] != i)
		i = up[i] = up[up[i]];
	return i;
}

typedef struct {
	int root;             /* union-find representative */
	int first;            /* lowest block index */
	double cost;
	int pin;
} Unit;

static int
unitcmp(const void *a, const void *b)
{
	const Unit *u = a, *v = b;
	if (u->cost != v->cost)
		return u->cost > v->cost ? -1 : 1;
	return u->first - v->first;
}

/* Groups the blocks at one level of cutting into u[] (nu of them), up[]
 * being the union-find forest: level 0 joins a block with direct
 * feedthrough to every block that reads it, level 1 only to those that
 * read it with feedthrough (so a block without, an Integrator or the 6DoF
 * body, is cut through: its inputs cross in the derivatives), level 2
 * joins nothing.  An enabled or triggered subsystem stays with its port
 * block at every level.  Returns the groups that ranks can share out:
 * those with root Outports count as one, since they all go to rank 0. */
static int
group(const Model *m, int level, int *up, Unit *u, int *nu)
{
	int i, j, pins;

	for (i = 0; i < m->nblocks; i++)
		up[i] = i;
	for (i = 0; i < m->nblocks; i++)
		if (live(&m->blocks[i]) && m->blocks[i].gate >= 0)
			up[find(up, m->blocks[i].gate)] = find(up, i);
	for (i = 0; i < m->nblocks && level < 2; i++) {
		const Block *k = &m->blocks[i];
		if (!live(k))
			continue;
		for (j = 0; j < k->nin; j++) {
			int s = k->in[j].block;
			if (s >= 0 && hasft(&m->blocks[s]) && (level == 0 || k->ft[j]))
				up[find(up, s)] = find(up, i);
		}
	}
	memset(u, 0, (size_t)m->nblocks * sizeof *u);
	for (i = 0, *nu = 0; i < m->nblocks; i++) {
		int root = find(up, i);
		if (!live(&m->blocks[i]))
			continue;
		for (j = 0; j < *nu && u[j].root != root; j++)
			;
		if (j == *nu) {
			u[*nu].root = root;
			u[*nu].first = i;
			(*nu)++;
		}
		u[j].cost += cost(&m->blocks[i]);
		u[j].pin |= pinned(&m->blocks[i]);
	}
	for (j = 0, pins = 0; j < *nu; j++)
		pins += u[j].pin;
	return *nu - pins + (pins > 0);
}

/* Shares the nu groups of u[] (sorted here) out over `ranks` ranks into
 * owner[]: the pinned ones on rank 0, then the rest largest first, each
 * to the least loaded rank, ties to the rank that holds a neighbour,
 * then to the lowest; no rank left empty. */
static void
schedule(const Model *m, int ranks, int *up, Unit *u, int nu, int *owner)
{
	int *unitof = xalloc((size_t)m->nblocks * sizeof *unitof + sizeof *unitof);
	double *load = xalloc((size_t)ranks * sizeof *load);
	int *used = xalloc((size_t)ranks * sizeof *used);
	int i, j, r;

	for (i = 0; i < m->nblocks; i++)
		unitof[i] = -1;
	qsort(u, (size_t)nu, sizeof *u, unitcmp);
	for (i = 0; i < m->nblocks; i++)
		if (live(&m->blocks[i]))
			for (j = 0; j < nu; j++)
				if (u[j].root == find(up, i))
					unitof[i] = j;
	/* pinned groups first, on rank 0 */
	for (j = 0; j < nu; j++)
		if (u[j].pin) {
			load[0] += u[j].cost;
			used[0] = 1;
			for (i = 0; i < m->nblocks; i++)
				if (unitof[i] == j)
					owner[i] = 0;
		}
	for (j = 0; j < nu; j++) {
		int best = -1, bestnb = -1, free_ranks = 0, left = 0, l;
		if (u[j].pin)
			continue;
		for (r = 0; r < ranks; r++)
			free_ranks += !used[r];
		for (l = j; l < nu; l++)
			left += !u[l].pin;
		for (r = 0; r < ranks; r++) {
			int nb = 0;
			/* every rank must get something: once the groups left are
			 * as few as the empty ranks, only those qualify */
			if (used[r] && free_ranks >= left)
				continue;
			for (i = 0; i < m->nblocks; i++) {
				const Block *k = &m->blocks[i];
				int e;
				if (unitof[i] != j)
					continue;
				for (e = 0; e < k->nin; e++) {
					int s = k->in[e].block;
					nb += s >= 0 && unitof[s] >= 0 && unitof[s] != j &&
					      owner[s] == r;
				}
			}
			if (best < 0 || load[r] < load[best] ||
			    (load[r] == load[best] && nb > bestnb)) {
				best = r;
				bestnb = nb;
			}
		}
		load[best] += u[j].cost;
		used[best] = 1;
		for (i = 0; i < m->nblocks; i++)
			if (unitof[i] == j)
				owner[i] = best;
	}
}

/* The automatic partition.  Level 0 (cut only signals without
 * feedthrough) is kept when it leaves enough groups and balances well
 * enough: its busiest rank holds at most BALANCED times an even share.
 * Otherwise, with enough groups, level 1 (cut through blocks without
 * feedthrough too) is taken if it lowers the busiest rank's load by a
 * tenth or more: a feedback loop through a heavy state block (gravity,
 * atmosphere and drag around a 6DoF body) sticks to that block at level
 * 0, and only a cut through the block can split it, at the price of at
 * most one more exchange per stage (its inputs cross after the loop). */
#define BALANCED 1.5

/* The busiest rank's cost of one derivative evaluation under owner[]
 * (what the cut report's balance line shows), the total in *total. */
static double
busiest(const Model *m, const Partition *pt, const int *owner,
        double *total)
{
	double *load = xalloc((size_t)pt->nranks * sizeof *load), max = 0;
	int i;

	*total = 0;
	for (i = 0; i < m->nblocks; i++)
		if (pt->eval[EV_DERIVS].block[i] || m->blocks[i].nx) {
			load[owner[i]] += cost(&m->blocks[i]);
			*total += cost(&m->blocks[i]);
		}
	for (i = 0; i < pt->nranks; i++)
		if (load[i] > max)
			max = load[i];
	return max;
}

static int
autopartition(const Model *m, Partition *pt, int ranks)
{
	int *up = xalloc((size_t)m->nblocks * sizeof *up + sizeof *up);
	Unit *u = xalloc((size_t)m->nblocks * sizeof *u + sizeof *u);
	int nu = 0, level, groups = 0;
	double max, total = 0;

	/* level 0 cuts only signals without feedthrough; when that leaves
	 * fewer groups than ranks, level 1 also cuts the inputs of
	 * derivatives, level 2 anything */
	for (level = 0; level < 3; level++)
		if ((groups = group(m, level, up, u, &nu)) >= ranks)
			break;
	if (groups < ranks) {
		diag_error((Loc){m->file, 0}, "--ranks %d: '%s' has only %d "
		           "group%s of blocks to share out", ranks, m->name, groups,
		           groups == 1 ? "" : "s");
		return 0;
	}
	if (level > 0)
		diag_warning((Loc){m->file, 0}, "--ranks %d: '%s' has too few "
		             "groups of blocks joined by direct feedthrough; cutting "
		             "%s, which adds exchanges (see the report)", ranks,
		             m->name, level == 1 ? "the inputs of derivatives" :
		             "signals with feedthrough too");
	schedule(m, ranks, up, u, nu, pt->owner);
	max = busiest(m, pt, pt->owner, &total);
	if (level == 0 && ranks > 1 && max > BALANCED * total / ranks &&
	    group(m, 1, up, u, &nu) >= ranks) {
		int *owner = xalloc((size_t)m->nblocks * sizeof *owner + 1);
		double max1;
		schedule(m, ranks, up, u, nu, owner);
		max1 = busiest(m, pt, owner, &total);
		if (max1 <= 0.9 * max) {
			memcpy(pt->owner, owner, (size_t)m->nblocks * sizeof *owner);
			pt->cut_through = 1;
		}
	}
	return 1;
}

static int
fromdiagram(const Model *m, Partition *pt)
{
	int i, max = 0, ok = 1;
	unsigned char *has;

	if (!m->partitioned) {
		diag_error((Loc){m->file, 0}, "diagram '%s' marks no partitions: set "
		           "partition attributes on blocks or subsystems, or give "
		           "--ranks N", m->name);
		return 0;
	}
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int r = k->partition < 0 ? 0 : k->partition;
		if (pinned(k) && r != 0) {
			diag_error(k->loc, "%s '%s' is in partition %d, but "
			           "rank 0 writes the trace: only partition 0 can hold "
			           "it", k->kind == BK_OUTPORT ? "root Outport"
			           : block_type(k->kind), k->path, r);
			ok = 0;
		}
		pt->owner[i] = r;
		if (live(k) && r > max)
			max = r;
	}
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (live(k) && k->gate >= 0 && pt->owner[i] != pt->owner[k->gate]) {
			const Block *g = &m->blocks[k->gate];
			diag_error(k->loc, "'%s' is in partition %d, but the %s '%s' "
			           "that controls its subsystem is in partition %d: an "
			           "enabled or triggered subsystem runs on one rank",
			           k->path, pt->owner[i], block_type(g->kind), g->path,
			           pt->owner[k->gate]);
			ok = 0;
		}
	}
	pt->nranks = max + 1;
	has = xalloc((size_t)pt->nranks);
	for (i = 0; i < m->nblocks; i++)
		if (live(&m->blocks[i]))
			has[pt->owner[i]] = 1;
	for (i = 0; i < pt->nranks; i++)
		if (!has[i]) {
			diag_error((Loc){m->file, 0}, "partition %d holds no block; the "
			           "partitions must be numbered 0 to %d without gaps", i,
			           pt->nranks - 1);
			ok = 0;
		}
	return ok;
}

/* 1 if block k, in an evaluation of `kind`, reads input j for its
 * outputs: a feedthrough input, unless k is held and this is a stage. */
static int
reads(const Block *k, int kind, int j)
{
	return k->ft[j] && !(kind == EV_DERIVS &&
	                     (emit_held(k) || BK_ENABLING(k->kind)));
}

/* phase[] for the blocks of one kind of evaluation, in execution order. */
static void
phases(const Model *m, Partition *pt, int kind)
{
	const Need *n = &pt->eval[kind];
	int *ph = pt->phase[kind];
	int i, j;

	for (i = 0; i < m->norder; i++) {
		const Block *k = &m->blocks[m->order[i]];
		int p = 0;
		if (!n->block[k->index])
			continue;
		for (j = 0; j < k->nin; j++) {
			int s = k->in[j].block;
			if (!reads(k, kind, j) || s < 0 || !n->block[s])
				continue;
			if (ph[s] + (pt->owner[s] != pt->owner[k->index]) > p)
				p = ph[s] + (pt->owner[s] != pt->owner[k->index]);
		}
		/* after the flag of its subsystem's port (on the same rank) */
		if (k->gate >= 0 && n->block[k->gate] && pt->phase[kind][k->gate] > p)
			p = pt->phase[kind][k->gate];
		ph[k->index] = p;
		if (p > pt->maxphase[kind])
			pt->maxphase[kind] = p;
	}
}

static int *position;   /* per block: its place in execution order */

static int
crosscmp(const void *a, const void *b)
{
	const Crossing *x = a, *y = b;
	if (x->kind != y->kind)
		return x->kind - y->kind;
	if (x->phase != y->phase)
		return x->phase - y->phase;
	if (x->from != y->from)
		return x->from - y->from;
	if (x->to != y->to)
		return x->to - y->to;
	if (x->block != y->block)
		return position[x->block] - position[y->block];
	return x->port - y->port;
}

/* The crossings of one kind: inputs that a block of that evaluation
 * reads (for its output: feedthrough ones; for its derivative or its
 * memory update: all) from a block of another rank, once per signal and
 * reading rank. */
static void
crossings(const Model *m, Partition *pt, int kind, int *cap)
{
	const Need *n = &pt->eval[kind];
	int i, j, c;

	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		int all = (kind == EV_DERIVS && k->nx > 0) ||
		          (kind == EV_UPDATE && k->nd > 0);
		if (!live(k) || !(n->block[i] || all))
			continue;
		for (j = 0; j < k->nin; j++) {
			const Input *in = &k->in[j];
			int to = pt->owner[i], dup = 0;
			if (!((n->block[i] && reads(k, kind, j)) || all) ||
			    in->block < 0 ||
			    pt->owner[in->block] == to)
				continue;
			for (c = 0; c < pt->nx && !dup; c++)
				dup = pt->x[c].kind == kind && pt->x[c].block == in->block &&
				      pt->x[c].port == in->port && pt->x[c].to == to;
			if (dup)
				continue;
			if (pt->nx == *cap)
				pt->x = xrealloc_arr(pt->x, (size_t)pt->nx,
				                     (size_t)(*cap = *cap ? 2 * *cap : 16),
				                     sizeof *pt->x);
			pt->x[pt->nx].block = in->block;
			pt->x[pt->nx].port = in->port;
			pt->x[pt->nx].width = m->blocks[in->block].out_width[in->port];
			pt->x[pt->nx].kind = kind;
			pt->x[pt->nx].phase = pt->phase[kind][in->block];
			pt->x[pt->nx].from = pt->owner[in->block];
			pt->x[pt->nx].to = to;
			pt->nx++;
		}
	}
}

Partition *
partition_model(const Model *m, int ranks)
{
	Partition *pt = xalloc(sizeof *pt);
	int i, k, cap = 0, nerr = diag_nerr;

	pt->owner = xalloc((size_t)m->nblocks * sizeof *pt->owner + 1);
	pt->eval[EV_DERIVS] = need_of(m, NEED_DERIVS, NULL, ALLSTATES);
	pt->eval[EV_OUTPUTS] = need_of(m, NEED_OUTPUTS, NULL, ALLSTATES);
	pt->eval[EV_UPDATE] = need_of(m, NEED_UPDATE, NULL, ALLSTATES);
	if (ranks > 0) {
		if (m->partitioned)
			diag_warning((Loc){m->file, 0}, "--ranks %d: the partition "
			             "attributes of '%s' are ignored", ranks, m->name);
		pt->nranks = ranks;
		pt->chosen = 1;
		if (!autopartition(m, pt, ranks))
			return NULL;
	} else if (!fromdiagram(m, pt))
		return NULL;
	if (diag_nerr != nerr)
		return NULL;

	position = xalloc((size_t)m->nblocks * sizeof *position + 1);
	for (i = 0; i < m->norder; i++)
		position[m->order[i]] = i;
	for (k = 0; k < EV_NKINDS; k++) {
		pt->phase[k] = xalloc((size_t)m->nblocks * sizeof *pt->phase[k] + 1);
		if (k == EV_UPDATE && !m->memory)
			continue;   /* no update: the ranks never call its exchanges */
		phases(m, pt, k);
		crossings(m, pt, k, &cap);
	}
	if (pt->nx)
		qsort(pt->x, (size_t)pt->nx, sizeof *pt->x, crosscmp);
	pt->msg = xalloc((size_t)pt->nx * sizeof *pt->msg + sizeof *pt->msg);
	for (i = 0; i < pt->nx; i++) {
		Crossing *x = &pt->x[i];
		Message *g = &pt->msg[pt->nmsg ? pt->nmsg - 1 : 0];
		if (!pt->nmsg || g->kind != x->kind || g->phase != x->phase ||
		    g->from != x->from || g->to != x->to) {
			g = &pt->msg[pt->nmsg++];
			g->kind = x->kind;
			g->phase = x->phase;
			g->from = x->from;
			g->to = x->to;
			g->offset = pt->nslots;
			g->first = i;
		}
		x->slot = pt->nslots;
		pt->nslots += x->width;
		g->count += x->width;
		g->n++;
		if (x->phase + 1 > pt->nphases[x->kind])
			pt->nphases[x->kind] = x->phase + 1;
	}
	pt->cost = xalloc((size_t)pt->nranks * sizeof *pt->cost);
	for (i = 0; i < m->nblocks; i++)
		if (pt->eval[EV_DERIVS].block[i] || m->blocks[i].nx)
			pt->cost[pt->owner[i]] += cost(&m->blocks[i]);

	return pt;
}

void
partition_hash(Partition *pt, const Model *m, int n, const Buf *code)
{
	Buf h = {0};
	unsigned long long v;
	int i;

	buf_printf(&h, "%s %d\n", m->hash, pt->nranks);
	for (i = 0; i < m->nblocks; i++)
		buf_printf(&h, "%s %d\n", m->blocks[i].path, pt->owner[i]);
	v = fnv1a(h.s, h.len, FNV_OFFSET);
	for (i = 0; i < n; i++)
		v = fnv1a(code[i].s ? code[i].s : "", code[i].len, v);
	snprintf(pt->hash, sizeof pt->hash, "%016llx", v);
	free(h.s);
}

static const char *const kindname[EV_NKINDS] = {"derivatives", "outputs",
                                                 "update"};

void
partition_report(Buf *b, const Model *m, const Partition *pt)
{
	int nst = rk_tableaux[m->method].stages;
	int nm[EV_NKINDS] = {0}, nb[EV_NKINDS] = {0};
	double maxc = 0, sum = 0;
	int r, i, k;

	buf_printf(b, "Partition of '%s' over %d ranks,\n%s.\n", m->name,
	           pt->nranks, pt->chosen ? "chosen by --ranks from estimated "
	           "costs" : "from the diagram's partition attributes");
	buf_puts(b, "\nrank  states  cost/stage  blocks\n");
	for (r = 0; r < pt->nranks; r++) {
		int nx = 0, nbk = 0, shown = 0;
		Buf names = {0};
		for (i = 0; i < m->nblocks; i++) {
			const Block *bk = &m->blocks[i];
			if (!live(bk) || pt->owner[i] != r)
				continue;
			nx += bk->nx;
			nbk++;
			if (names.len + strlen(bk->path) < 40) {
				buf_printf(&names, "%s%s", shown ? " " : "", bk->path);
				shown++;
			}
		}
		if (nbk > shown)
			buf_printf(&names, " (+%d more)", nbk - shown);
		buf_printf(b, "%4d  %6d  %10.0f  %s\n", r, nx, pt->cost[r],
		           names.s ? names.s : "");
		free(names.s);
		if (pt->cost[r] > maxc)
			maxc = pt->cost[r];
		sum += pt->cost[r];
	}
	buf_puts(b, "\ncost: estimated floating-point operations of one\n"
	         "derivative evaluation\n");
	if (maxc > 0)
		buf_printf(b, "balance: the busiest rank has %.0f%% of the cost\n"
		           "(an even split: %.0f%%)\n", 100 * maxc / sum,
		           100.0 / pt->nranks);
	if (pt->cut_through)
		buf_puts(b, "cut through blocks without direct feedthrough for "
		         "balance:\ntheir inputs cross in the derivatives (up to "
		         "one more\nexchange per stage)\n");
	buf_puts(b, "\nSignals that cross (kind, phase: from -> to: signal "
	         "[slots]):\n");
	if (!pt->nx)
		buf_puts(b, "  none\n");
	for (i = 0; i < pt->nmsg; i++) {
		const Message *g = &pt->msg[i];
		buf_printf(b, "  %s %d: %d -> %d:", kindname[g->kind], g->phase,
		           g->from, g->to);
		/* the first few of a long list, as for the blocks above: a big
		 * model's would fill the screen */
		for (k = g->first; k < g->first + g->n && k < g->first + 12; k++) {
			const Crossing *x = &pt->x[k];
			const Block *s = &m->blocks[x->block];
			if (s->nout > 1)
				buf_printf(b, " %s:%d", s->path, x->port + 1);
			else
				buf_printf(b, " %s", s->path);
			if (x->width > 1)
				buf_printf(b, "[%d]", x->width);
		}
		if (g->n > 12)
			buf_printf(b, " (+%d more)", g->n - 12);
		buf_putc(b, '\n');
		nm[g->kind]++;
		nb[g->kind] += 8 * g->count;
	}
	buf_printf(b, "\nPer %s step (%d stage%s):\n", rk_tableaux[m->method].name,
	           nst, nst == 1 ? "" : "s");
	for (k = 0; k < EV_NKINDS; k++) {
		int times = k == EV_DERIVS ? nst : 1;
		int ne = times * pt->nphases[k];
		if (k == EV_UPDATE && !m->memory)
			continue;   /* a model without memory has no update */
		buf_printf(b, "  %-12s %d exchange%s, %d message%s, %d bytes\n",
		           xprintf("%s:", kindname[k]), ne, ne == 1 ? "" : "s",
		           times * nm[k], times * nm[k] == 1 ? "" : "s", times * nb[k]);
	}
}
