/*
 * sort.c - chooses the execution order of the flat model and finds
 * algebraic loops.
 *
 * A block must run after every block that drives one of its
 * direct-feedthrough inputs, and after the port block of an enabled or
 * triggered subsystem around it; inputs without feedthrough (an
 * Integrator's, a strictly proper TransferFcn's) read states and impose
 * no order.  The
 * order is Kahn's topological sort (Kahn, CACM 5(11), 1962) taking, among
 * the blocks that are ready, the one first in the document (a binary heap),
 * so the order, and with it the generated code, is stable under edits
 * elsewhere in the diagram.  O((V + E) log V).
 *
 * Blocks left over lie on or behind a cycle of feedthrough edges.  Tarjan's
 * strongly connected components (SIAM J. Comput. 1(2), 1972), run without
 * recursion so deep chains cannot overflow the stack, isolate each loop;
 * each is reported once, with the blocks of one cycle through it in order.
 */
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"

typedef struct {
	int n;
	int *start;   /* CSR adjacency: succ[start[v] .. start[v+1]) */
	int *succ;
} Graph;

static int
live(const Block *b)
{
	return !b->virt && b->kind != BK_NKINDS;
}

/* Feedthrough edges driver -> reader. */
static Graph
graph(const Model *m)
{
	Graph g;
	int i, j;
	int *fill;

	g.n = m->nblocks;
	g.start = xalloc((size_t)(g.n + 1) * sizeof *g.start);
	for (i = 0; i < g.n; i++) {
		const Block *b = &m->blocks[i];
		if (!live(b))
			continue;
		for (j = 0; j < b->nin; j++)
			if (b->ft[j])
				g.start[b->in[j].block + 1]++;
		if (b->gate >= 0)
			g.start[b->gate + 1]++;
	}
	for (i = 0; i < g.n; i++)
		g.start[i + 1] += g.start[i];
	g.succ = xalloc((size_t)g.start[g.n] * sizeof *g.succ + 1);
	fill = xalloc((size_t)g.n * sizeof *fill);
	for (i = 0; i < g.n; i++) {
		const Block *b = &m->blocks[i];
		if (!live(b))
			continue;
		for (j = 0; j < b->nin; j++)
			if (b->ft[j]) {
				int s = b->in[j].block;
				g.succ[g.start[s] + fill[s]++] = i;
			}
		/* a block in an enabled or triggered subsystem runs after its
		 * port block decides whether it runs */
		if (b->gate >= 0)
			g.succ[g.start[b->gate] + fill[b->gate]++] = i;
	}
	return g;
}

static void
heappush(int *h, int *n, int v)
{
	int i = (*n)++;
	while (i > 0 && h[(i - 1) / 2] > v) {
		h[i] = h[(i - 1) / 2];
		i = (i - 1) / 2;
	}
	h[i] = v;
}

static int
heappop(int *h, int *n)
{
	int top = h[0], v = h[--*n], i = 0;
	for (;;) {
		int c = 2 * i + 1;
		if (c >= *n)
			break;
		if (c + 1 < *n && h[c + 1] < h[c])
			c++;
		if (h[c] >= v)
			break;
		h[i] = h[c];
		i = c;
	}
	if (*n > 0)
		h[i] = v;
	return top;
}

/* Finds a shortest cycle through v inside the component comp[] == c by a
 * breadth-first search; fills cyc and returns its length. */
static int
cycle(const Graph *g, const int *comp, int c, int v, int *cyc)
{
	int *prev = xalloc((size_t)g->n * sizeof *prev);
	int *queue = xalloc((size_t)g->n * sizeof *queue);
	int head = 0, tail = 0, i, k, n = 0, end = -1;

	for (i = 0; i < g->n; i++)
		prev[i] = -1;
	queue[tail++] = v;
	while (head < tail && end < 0) {
		int u = queue[head++];
		for (k = g->start[u]; k < g->start[u + 1]; k++) {
			int w = g->succ[k];
			if (comp[w] != c)
				continue;
			if (w == v) {
				end = u;
				break;
			}
			if (prev[w] < 0) {
				prev[w] = u;
				queue[tail++] = w;
			}
		}
	}
	for (i = end; i != v && i >= 0; i = prev[i])
		cyc[n++] = i;
	cyc[n++] = v;
	for (i = 0; i < n / 2; i++) {
		int t = cyc[i];
		cyc[i] = cyc[n - 1 - i];
		cyc[n - 1 - i] = t;
	}
	return n;
}

static void
report(const Model *m, const Graph *g, const int *comp, int c, int size,
       int first)
{
	int *cyc = xalloc((size_t)size * sizeof *cyc + sizeof *cyc);
	int n = cycle(g, comp, c, first, cyc), i;
	const Block *b0 = &m->blocks[cyc[0]];

	if (n == 1)
		diag_error(b0->loc, "algebraic loop: block '%s' feeds itself "
		           "directly", b0->path);
	else
		diag_error(b0->loc, "algebraic loop: %d blocks feed each other "
		           "directly, starting at '%s'", n, b0->path);
	for (i = 0; i < n; i++) {
		const Block *b = &m->blocks[cyc[i]];
		const Block *next = &m->blocks[cyc[(i + 1) % n]];
		diag_note(b->loc, "'%s' (%s) feeds '%s' directly", b->path,
		          block_type(b->kind), next->path);
	}
	if (size > n)
		diag_note(b0->loc, "%d more block%s to the same loop", size - n,
		          size - n == 1 ? " belongs" : "s belong");
	diag_note(b0->loc, "break the loop with a block that has no direct "
	          "feedthrough: an Integrator, a strictly proper TransferFcn, "
	          "or a StateSpace with D = 0");
}

/* Tarjan's strongly connected components of g over the live blocks
 * without skip[i] (skip may be NULL), iteratively, so that long chains
 * cannot overflow the stack.  Returns, per block, the number of the
 * algebraic loop it lies on -- a component of more than one block, or
 * one block that feeds itself -- numbered from 0 in the order the
 * components complete; -1 for the others.  *nloops gets their count. */
static int *
components(const Model *m, const Graph *g, const unsigned char *skip,
           int *nloops)
{
	int n = g->n, i, idx = 0, sp = 0, nl = 0, top = 0;
	int *index = xalloc((size_t)n * sizeof *index + sizeof *index);
	int *low = xalloc((size_t)n * sizeof *low + sizeof *low);
	int *comp = xalloc((size_t)n * sizeof *comp + sizeof *comp);
	int *stack = xalloc((size_t)n * sizeof *stack + sizeof *stack);
	int *call = xalloc((size_t)n * sizeof *call + sizeof *call);  /* DFS: vertex */
	int *edge = xalloc((size_t)n * sizeof *edge + sizeof *edge);  /* next edge */
	unsigned char *on = xalloc((size_t)n + 1);

	for (i = 0; i < n; i++)
		index[i] = -1, comp[i] = -1;
	for (i = 0; i < n; i++) {
		if ((skip && skip[i]) || index[i] >= 0 || !live(&m->blocks[i]))
			continue;
		call[top] = i;
		edge[top++] = g->start[i];
		index[i] = low[i] = idx++;
		stack[sp++] = i;
		on[i] = 1;
		while (top > 0) {
			int v = call[top - 1];
			if (edge[top - 1] < g->start[v + 1]) {
				int w = g->succ[edge[top - 1]++];
				if (skip && skip[w])
					continue;
				if (index[w] < 0) {
					call[top] = w;
					edge[top++] = g->start[w];
					index[w] = low[w] = idx++;
					stack[sp++] = w;
					on[w] = 1;
				} else if (on[w] && index[w] < low[v])
					low[v] = index[w];
				continue;
			}
			top--;
			if (top > 0 && low[v] < low[call[top - 1]])
				low[call[top - 1]] = low[v];
			if (low[v] == index[v]) {
				int w, size = 0, self = 0, k, c;
				do {
					w = stack[--sp];
					on[w] = 0;
					size++;
				} while (w != v);
				for (k = g->start[v]; k < g->start[v + 1]; k++)
					self |= g->succ[k] == v;
				c = size > 1 || self ? nl++ : -1;
				for (k = sp; k < sp + size; k++)   /* just popped */
					comp[stack[k]] = c;
			}
		}
	}
	*nloops = nl;
	return comp;
}

/* Reports each algebraic loop among the blocks not yet ordered. */
static void
loops(const Model *m, const Graph *g, const unsigned char *placed)
{
	int n = g->n, nl, i, c;
	int *comp = components(m, g, placed, &nl);
	int *size = xalloc((size_t)nl * sizeof *size + sizeof *size);
	int *first = xalloc((size_t)nl * sizeof *first + sizeof *first);

	for (c = 0; c < nl; c++)
		first[c] = n;
	for (i = 0; i < n; i++)
		if (comp[i] >= 0) {
			size[comp[i]]++;
			if (i < first[comp[i]])
				first[comp[i]] = i;
		}
	for (c = 0; c < nl; c++)
		report(m, g, comp, c, size[c], first[c]);
}

int *
sort_loops(const Model *m)
{
	Graph g = graph(m);
	int nl;
	return components(m, &g, NULL, &nl);
}

int
sort_model(Model *m)
{
	Graph g = graph(m);
	int n = g.n, i, k, nh = 0, nerr = diag_nerr;
	int *indeg = xalloc((size_t)n * sizeof *indeg);
	int *heap = xalloc((size_t)n * sizeof *heap + sizeof *heap);
	unsigned char *placed = xalloc((size_t)n + 1);
	int nlive = 0;

	for (i = 0; i < n; i++)
		for (k = g.start[i]; k < g.start[i + 1]; k++)
			indeg[g.succ[k]]++;
	m->order = xalloc((size_t)n * sizeof *m->order + sizeof *m->order);
	m->norder = 0;
	for (i = 0; i < n; i++) {
		if (!live(&m->blocks[i]))
			continue;
		nlive++;
		if (indeg[i] == 0)
			heappush(heap, &nh, i);
	}
	while (nh > 0) {
		int v = heappop(heap, &nh);
		placed[v] = 1;
		m->order[m->norder++] = v;
		for (k = g.start[v]; k < g.start[v + 1]; k++)
			if (--indeg[g.succ[k]] == 0)
				heappush(heap, &nh, g.succ[k]);
	}
	if (m->norder < nlive)
		loops(m, &g, placed);
	if (m->norder < nlive && diag_nerr == nerr)
		ICE("blocks left unordered but no loop found");
	for (i = 0; i < n && diag_nerr == nerr; i++)
		if (m->blocks[i].unsized)
			diag_error(m->blocks[i].loc, "cannot determine the width of "
			           "the output of block '%s'", m->blocks[i].path);
	return diag_nerr == nerr;
}
