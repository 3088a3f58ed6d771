/*
 * cmd_graph.c - blockc graph: the flattened diagram as a Graphviz DOT
 * graph, for pictures of a model and of what is wrong with it.
 *
 * The diagram goes through the compiler's front end as blockc runs it
 * (read, check, elaborate, sort).  Every block that computes something is
 * a node, labelled with its name, its type and the first parameters its
 * diagram gives, as written there; subsystems are clusters, nested as in
 * the diagram; lines are edges from the real driver to the reader, since
 * elaboration wires a subsystem's ports through (the ports are not
 * drawn), and a block that elaboration splits in two (a 6DoF block and
 * the SixDofAccel that computes its accelerations) is drawn as the one
 * block of the diagram.  Nodes come in document order inside their
 * clusters and edges
 * in the order of the reading block and its input, so the output is
 * stable.  If sort.c finds an algebraic loop the graph is written all the
 * same, with the blocks and lines of each loop in red: the picture of the
 * error.  The loops are found again here (Tarjan's strongly connected
 * components over the same feedthrough edges as sort.c, SIAM J. Comput.
 * 1(2), 1972), since sort.c reports them but keeps nothing.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"

enum {
	MAX_PARAMS = 3,       /* parameters shown on a node */
	MAX_VALUE = 24        /* columns of a value shown; longer ones end in ... */
};

typedef struct {
	const Model *m;
	const int *loop;      /* per block: its loop's number, or -1 */
	int next;             /* the next block of the diagram, in document order */
	int *twin;            /* per block: the block that elaboration made from
	                       * it (a 6DoF block's SixDofAccel, placed after
	                       * the diagram's blocks), or -1 */
	int *of;              /* per block: the one it was made from, or -1 */
	Buf *b;
} Graph;

static int
live(const Block *b)
{
	return !b->virt && b->kind != BK_NKINDS;
}

static int
countblocks(const System *s)
{
	int i, n = 0;
	for (i = 0; i < s->nblocks; i++)
		n += s->blocks[i].sub ? countblocks(s->blocks[i].sub) : 1;
	return n;
}

/* Appends s inside a DOT string: quotes and backslashes escaped, line
 * breaks made spaces; at most `max` columns (0: no limit), a longer
 * text cut short with "...". */
static void
dotstr(Buf *b, const char *s, size_t max)
{
	size_t col = 0, cut = max && utf8_columns(s, strlen(s)) > max ? max - 3 : (size_t)-1;

	for (; *s; s++) {
		if (((unsigned char)*s & 0xC0) != 0x80 && col++ == cut) {
			buf_puts(b, "...");
			return;
		}
		if (*s == '"' || *s == '\\')
			buf_putc(b, '\\');
		buf_putc(b, *s == '\n' || *s == '\r' || *s == '\t' ? ' ' : *s);
	}
}

/* One node: its name (the last part of its path: the clusters show the
 * rest), its type ("Inport 2" for a root port, with the number it got),
 * then the parameters the diagram gives, in blocks.def order, at most
 * MAX_PARAMS of them and a line that counts the others. */
static void
node(Graph *g, int i, int depth)
{
	const Block *k = &g->m->blocks[i];
	const char *name = strrchr(k->path, '/');
	const ParamSpec *ps;
	int port = k->root && (k->kind == BK_INPORT || k->kind == BK_OUTPORT);
	int n = block_params(k->kind, &ps), j, shown = 0, more = 0;
	Buf *b = g->b;

	if (!live(k))
		return;
	buf_indent(b, depth);
	buf_putc(b, '"');
	dotstr(b, k->path, 0);
	buf_puts(b, "\" [label=\"");
	dotstr(b, name ? name + 1 : k->path, 0);
	buf_printf(b, "\\n%s", block_type(k->kind));
	if (port)
		buf_printf(b, " %d", k->port);
	for (j = 0; j < n; j++) {
		const char *v = raw_attr(k->raw, ps[j].name);
		if (!v || (port && strcmp(ps[j].name, "port") == 0))
			continue;
		if (shown == MAX_PARAMS) {
			more++;
			continue;
		}
		buf_printf(b, "\\n%s = ", ps[j].name);
		dotstr(b, v, MAX_VALUE);
		shown++;
	}
	if (more)
		buf_printf(b, "\\n(%d more)", more);
	buf_putc(b, '"');
	if (port)
		buf_puts(b, k->kind == BK_INPORT ? ", shape=ellipse"
		                                 : ", shape=ellipse, peripheries=2");
	if (g->loop[i] >= 0 || (g->twin[i] >= 0 && g->loop[g->twin[i]] >= 0))
		buf_puts(b, ", color=red, fontcolor=red, penwidth=2");
	buf_puts(b, "];\n");
}

/* The nodes of system s and its subsystems, in document order. */
static void
system_(Graph *g, const System *s, const char *prefix, int depth)
{
	int i;

	for (i = 0; i < s->nblocks; i++) {
		const RawBlock *rb = &s->blocks[i];
		const char *path = prefix ? xprintf("%s/%s", prefix, rb->name)
		                          : rb->name;
		if (rb->sub) {
			buf_indent(g->b, depth);
			buf_puts(g->b, "subgraph \"cluster_");
			dotstr(g->b, path, 0);
			buf_puts(g->b, "\" {\n");
			buf_indent(g->b, depth + 1);
			buf_puts(g->b, "label=\"");
			dotstr(g->b, rb->name, 0);
			buf_puts(g->b, "\";\n");
			system_(g, rb->sub, path, depth + 1);
			buf_indent(g->b, depth);
			buf_puts(g->b, "}\n");
			continue;
		}
		node(g, g->next++, depth);
	}
}

/* 1 if input j of block i feeds through on an algebraic loop, its own or
 * its twin's. */
static int
red(const Graph *g, int i, int j)
{
	const Block *k = &g->m->blocks[i];
	int d = k->in[j].block, t = g->twin[i];

	if (k->ft[j] && g->loop[i] >= 0 && g->loop[i] == g->loop[d])
		return 1;
	return t >= 0 && j < g->m->blocks[t].nin && g->m->blocks[t].ft[j] &&
	       g->loop[t] >= 0 && g->loop[t] == g->loop[d];
}

/* The edges, by reading block and input.  A twin's inputs are its
 * block's, not drawn again; its outputs are drawn from its block, with
 * the port numbers the diagram gives them. */
static void
edges(Graph *g)
{
	const Model *m = g->m;
	int i, j;

	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (!live(k) || g->of[i] >= 0)
			continue;
		for (j = 0; j < k->nin; j++) {
			const Input *in = &k->in[j];
			const Block *d;
			const char *sep = " [";
			int port, nout;
			if (in->block < 0)
				continue;
			d = &m->blocks[in->block];
			port = in->port + 1;
			nout = d->nout;
			if (g->of[in->block] >= 0) {
				d = &m->blocks[g->of[in->block]];
				port += d->nout;
				nout += d->nout;
			} else if (g->twin[in->block] >= 0)
				nout += m->blocks[g->twin[in->block]].nout;
			buf_puts(g->b, "  \"");
			dotstr(g->b, d->path, 0);
			buf_puts(g->b, "\" -> \"");
			dotstr(g->b, k->path, 0);
			buf_putc(g->b, '"');
			if (nout > 1) {
				buf_printf(g->b, "%staillabel=\"%d\"", sep, port);
				sep = ", ";
			}
			if (k->nin > 1) {
				buf_printf(g->b, "%sheadlabel=\"%d\"", sep, j + 1);
				sep = ", ";
			}
			if (red(g, i, j)) {
				buf_printf(g->b, "%scolor=red, penwidth=2", sep);
				sep = ", ";
			}
			buf_puts(g->b, *sep == ',' ? "];\n" : ";\n");
		}
	}
}

/* Appends the DOT text of m, read from d; loop marks the blocks on
 * algebraic loops (NULL: none). */
static void
dot(Buf *b, const Diagram *d, const Model *m, const int *loop)
{
	Graph g;
	int *none = NULL, i;

	if (!loop) {
		none = xalloc((size_t)m->nblocks * sizeof *none + sizeof *none);
		for (i = 0; i < m->nblocks; i++)
			none[i] = -1;
		loop = none;
	}
	g.m = m;
	g.loop = loop;
	g.next = 0;
	g.twin = xalloc((size_t)m->nblocks * sizeof *g.twin + sizeof *g.twin);
	g.of = xalloc((size_t)m->nblocks * sizeof *g.of + sizeof *g.of);
	for (i = 0; i < m->nblocks; i++)
		g.twin[i] = g.of[i] = -1;
	for (i = countblocks(&d->root); i < m->nblocks; i++) {
		g.of[i] = m->blocks[i].port;   /* Block.port: the block it is from */
		g.twin[g.of[i]] = i;
	}
	g.b = b;
	buf_puts(b, "digraph \"");
	dotstr(b, m->name, 0);
	buf_puts(b, "\" {\n"
	         "  rankdir=LR;\n"
	         "  graph [fontname=\"Helvetica\", fontsize=11];\n"
	         "  node [shape=box, fontname=\"Helvetica\", fontsize=10];\n"
	         "  edge [fontname=\"Helvetica\", fontsize=9];\n");
	system_(&g, &d->root, NULL, 1);
	edges(&g);
	buf_puts(b, "}\n");
}

static void
usage(FILE *f)
{
	fputs("usage: blockc graph DIAGRAM.xml [-o FILE.dot]\n"
	      "\n"
	      "Writes the flattened diagram as a Graphviz graph: a node per block\n"
	      "(its name, type and first parameters as written), an edge per\n"
	      "line with the port numbers of blocks that have several, a\n"
	      "cluster per subsystem.  Blocks and lines on an algebraic loop are\n"
	      "red; the loop is reported as blockc reports it, and the graph is\n"
	      "written all the same.  Render it with, for example,\n"
	      "\n"
	      "    blockc graph model.xml | dot -Tsvg -o model.svg\n"
	      "\n"
	      "  -o FILE     write the graph to FILE (default: standard output)\n"
	      "  -h, --help  print this help\n"
	      "\n"
	      "Exit status: 0 success, 1 errors in the diagram (after an\n"
	      "algebraic loop the graph is still written), 2 bad command line.\n",
	      f);
}

int
cmd_graph(int argc, char **argv)
{
	const char *path = NULL, *out = NULL;
	Diagram *d;
	Model *m;
	Buf b = {0};
	int i, sorted, rc;

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			usage(stdout);
			return 0;
		} else if (strcmp(a, "-o") == 0 && i + 1 < argc)
			out = argv[++i];
		else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "blockc graph: error: unknown or incomplete "
			        "option '%s'\n", a);
			usage(stderr);
			return EXIT_USAGE;
		} else if (path) {
			fprintf(stderr, "blockc graph: error: more than one diagram "
			        "given\n");
			return EXIT_USAGE;
		} else
			path = a;
	}
	if (!path) {
		fprintf(stderr, "blockc graph: error: no diagram given\n");
		usage(stderr);
		return EXIT_USAGE;
	}
	protect_input(path, "diagram");
	if (out && same_file(out, path)) {
		fprintf(stderr, "blockc graph: error: -o '%s' is the diagram\n", out);
		return EXIT_USAGE;
	}

	if (!(d = xml_read(path)) || !check_diagram(d) || !(m = elab_model(d)))
		return EXIT_USER;
	verify_model(m, 0);
	sorted = sort_model(m);
	dot(&b, d, m, sorted ? NULL : sort_loops(m));
	if (out)
		rc = write_files_atomic(1, &out, &b) ? 0 : EXIT_USER;
	else
		rc = fputs(b.s, stdout) >= 0 && stdout_flush() ? 0 : EXIT_USER;
	free(b.s);
	return sorted ? rc : EXIT_USER;
}
