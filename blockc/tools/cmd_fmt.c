/*
 * cmd_fmt.c - blockc fmt: rewrites diagrams in canonical form, so that a
 * diagram's diff in review shows only what changed in it.
 *
 * The file is read by read.c (xml_read_tree: the same refusals as the
 * compiler, DOCTYPE, size, schema) as a tree that keeps its comments,
 * and written back with a fixed layout: the XML declaration, one element
 * per line indented two spaces a level, attributes in a fixed order
 * (a block's parameters in blocks.def order), values as written but
 * escaped one way, tags longer than 80 columns wrapped greedily with
 * the attributes aligned under the first.  Nothing is reordered but
 * attributes, and nothing the reader keeps is lost, so fmt(fmt(x)) ==
 * fmt(x) and the compiler sees the same diagram.  docs/diagram-format.md,
 * "Canonical form", states the rules.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"

enum { WIDTH = 80 };

/* Appends attribute value s, escaped for double quotes; '>' and '\''
 * stay as they are (Switch's criteria="u2>=threshold", a transpose). */
static void
escape(Buf *b, const char *s)
{
	for (; *s; s++)
		switch (*s) {
		case '&': buf_puts(b, "&amp;"); break;
		case '<': buf_puts(b, "&lt;"); break;
		case '"': buf_puts(b, "&quot;"); break;
		case '\t': buf_puts(b, "&#9;"); break;
		case '\n': buf_puts(b, "&#10;"); break;
		case '\r': buf_puts(b, "&#13;"); break;
		default: buf_putc(b, *s);
		}
}

/* The attributes of each element, in the order it lists them (the
 * schema's). */
static const char *const known[][5] = {
	{"diagram", "name"},
	{"solver", "method", "step", "stop"},
	{"param", "name", "value", "tunable"},
	{"block", "type", "name", "partition", "sample"},
	{"subsystem", "name", "partition", "sample"},
	{"line", "from", "to"},
};

/* Where attribute `name` of element e goes: after the known ones before
 * it, or past them all (the unknown ones then sort by name).  A block's
 * parameters come between its name and its partition. */
static int
rank(const XNode *e, const char *name)
{
	size_t i;
	int j, k;

	for (i = 0; i < sizeof known / sizeof *known; i++) {
		if (strcmp(e->name, known[i][0]) != 0)
			continue;
		for (j = 1; j < 5 && known[i][j]; j++)
			if (strcmp(name, known[i][j]) == 0)
				return 1000 * j;
		if (strcmp(e->name, "block") != 0)
			break;
		for (j = 0; j < e->nattrs; j++)
			if (strcmp(e->attrs[j].name, "type") == 0 &&
			    (k = block_kind(e->attrs[j].value)) >= 0 &&
			    (k = block_param_index(k, name)) >= 0)
				return 2000 + 1 + k;
	}
	return 1 << 20;
}

/* Sets ord[0..e->nattrs) to e's attributes in canonical order. */
static void
order(const XNode *e, const Attr **ord)
{
	int *r = xalloc((size_t)e->nattrs * sizeof *r + sizeof *r);
	int i, j;

	for (i = 0; i < e->nattrs; i++) {
		const Attr *a = &e->attrs[i];
		int ra = rank(e, a->name);
		for (j = i; j > 0 && (r[j - 1] > ra || (r[j - 1] == ra &&
		                      strcmp(ord[j - 1]->name, a->name) > 0)); j--) {
			ord[j] = ord[j - 1];
			r[j] = r[j - 1];
		}
		ord[j] = a;
		r[j] = ra;
	}
}

/* A comment's text as written, less the blanks that end its lines. */
static void
comment(Buf *b, const XNode *n)
{
	const char *s;

	if (n->kind == XN_PI) {
		buf_printf(b, "<?%s%s%s?>", n->name, *n->text ? " " : "", n->text);
		return;
	}
	buf_puts(b, "<!--");
	for (s = n->text; *s; s++) {
		if (*s == '\n')
			while (b->len > 0 && (b->s[b->len - 1] == ' ' ||
			                      b->s[b->len - 1] == '\t'))
				b->s[--b->len] = 0;
		buf_putc(b, *s);
	}
	buf_puts(b, "-->");
}

/* Appends element e's tag, from its indentation to its '>' or '/>': on
 * one line when it fits in WIDTH columns, else with as many attributes
 * on each line as fit, each continuation aligned under the first
 * attribute (which stays on the tag's line, as does any that fits on no
 * line). */
static void
tag(Buf *b, const XNode *e, int depth)
{
	const Attr **ord = xalloc((size_t)e->nattrs * sizeof *ord + 1);
	const char *close = e->nkids ? ">" : "/>";
	Buf *text = xalloc((size_t)e->nattrs * sizeof *text + sizeof *text);
	size_t col0 = (size_t)depth * 2 + 1 + utf8_columns(e->name, strlen(e->name)),
	       all = col0 + strlen(close), col;
	int i;

	order(e, ord);
	for (i = 0; i < e->nattrs; i++) {
		buf_printf(&text[i], "%s=\"", ord[i]->name);
		escape(&text[i], ord[i]->value);
		buf_putc(&text[i], '"');
		all += 1 + utf8_columns(text[i].s, text[i].len);
	}
	buf_indent(b, depth);
	buf_printf(b, "<%s", e->name);
	col = col0;
	for (i = 0; i < e->nattrs; i++) {
		size_t w = utf8_columns(text[i].s, text[i].len);
		size_t end = i == e->nattrs - 1 ? strlen(close) : 0;
		if (all > WIDTH && i > 0 && col + 1 + w + end > WIDTH) {
			size_t k;
			buf_putc(b, '\n');
			for (k = 0; k < col0 + 1; k++)
				buf_putc(b, ' ');
			col = col0 + 1 + w;
		} else {
			buf_putc(b, ' ');
			col += 1 + w;
		}
		buf_puts(b, text[i].s);
		free(text[i].s);
	}
	buf_puts(b, close);
}

static void
node(Buf *b, const XNode *n, int depth)
{
	int i;

	if (n->kind != XN_ELEMENT) {
		buf_indent(b, depth);
		comment(b, n);
		buf_putc(b, '\n');
		return;
	}
	tag(b, n, depth);
	buf_putc(b, '\n');
	if (!n->nkids)
		return;
	for (i = 0; i < n->nkids; i++) {
		const XNode *k = &n->kids[i];
		if (k->kind != XN_ELEMENT && k->same_line) {
			b->s[--b->len] = 0;   /* after what ends the line */
			buf_putc(b, ' ');
			comment(b, k);
			buf_putc(b, '\n');
			continue;
		}
		if (k->blank_before)
			buf_putc(b, '\n');
		node(b, k, depth + 1);
	}
	buf_indent(b, depth);
	buf_printf(b, "</%s>\n", n->name);
}

int
diagram_canonical(const char *path, Buf *out)
{
	XNode *doc = xml_read_tree(path);
	int i;

	if (!doc)
		return 0;
	buf_puts(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
	for (i = 0; i < doc->nkids; i++)
		node(out, &doc->kids[i], 0);
	return 1;
}

/* The bytes of path, or NULL (after reporting). */
static char *
contents(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	Buf b = {0};
	char chunk[8192];
	size_t n;
	char *s;
	Loc l = {path, 0};

	if (!f) {
		diag_error(l, "cannot read: %s", strerror(errno));
		return NULL;
	}
	while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) {
		size_t i;
		for (i = 0; i < n; i++)
			buf_putc(&b, chunk[i]);
	}
	if (ferror(f)) {
		diag_error(l, "cannot read: %s", strerror(errno));
		fclose(f);
		free(b.s);
		return NULL;
	}
	fclose(f);
	*len = b.len;
	s = xstrndup(b.s ? b.s : "", b.len);
	free(b.s);
	return s;
}

static void
usage(FILE *f)
{
	fputs("usage: blockc fmt [--check | --stdout] DIAGRAM.xml...\n"
	      "\n"
	      "Rewrites each diagram in canonical form, in place (through a\n"
	      "temporary file, renamed over it, with its mode and, where allowed,\n"
	      "its owner; a symbolic link's target is the file rewritten, a file\n"
	      "of several hard links is written into; a file already canonical\n"
	      "is not touched): the XML declaration, one element per line, two spaces\n"
	      "per level, attributes in a fixed order (a block's parameters in\n"
	      "the order of docs/blocks.md), values as written, tags over 80\n"
	      "columns wrapped; comments are kept.  docs/diagram-format.md has\n"
	      "the rules.\n"
	      "\n"
	      "  --check     write nothing; list the files that are not in\n"
	      "              canonical form, exit status 1 if there are any\n"
	      "  --stdout    print the canonical text instead of writing it\n"
	      "  -h, --help  print this help\n"
	      "\n"
	      "If any diagram cannot be read or is not a valid diagram, the\n"
	      "errors are reported and no file is written.\n"
	      "\n"
	      "Exit status: 0 success (with --check: all canonical), 1 a file\n"
	      "not canonical (--check) or an invalid diagram, 2 bad command\n"
	      "line.\n", f);
}

int
cmd_fmt(int argc, char **argv)
{
	int check = 0, to_stdout = 0, n = 0, nwrite = 0, bad = 0, i, opts = 1;
	int rc = 0;
	const char **paths = xalloc((size_t)argc * sizeof *paths);
	const char **wpaths = xalloc((size_t)argc * sizeof *wpaths);
	Buf *canon = xalloc((size_t)argc * sizeof *canon);
	Buf *wdata = xalloc((size_t)argc * sizeof *wdata);

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (opts && (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0)) {
			usage(stdout);
			return 0;
		} else if (opts && strcmp(a, "--check") == 0)
			check = 1;
		else if (opts && strcmp(a, "--stdout") == 0)
			to_stdout = 1;
		else if (opts && strcmp(a, "--") == 0)
			opts = 0;
		else if (opts && a[0] == '-' && a[1]) {
			fprintf(stderr, "blockc fmt: error: unknown option '%s'\n", a);
			usage(stderr);
			return EXIT_USAGE;
		} else
			paths[n++] = a;
	}
	if (!n) {
		fprintf(stderr, "blockc fmt: error: no diagram given\n");
		usage(stderr);
		return EXIT_USAGE;
	}
	if (check && to_stdout) {
		fprintf(stderr, "blockc fmt: error: --check and --stdout exclude "
		        "each other\n");
		return EXIT_USAGE;
	}
	for (i = 0; i < n; i++) {
		char *old;
		size_t len;
		if (!diagram_canonical(paths[i], &canon[i]) ||
		    !(old = contents(paths[i], &len)))
			continue;
		if (len == canon[i].len && memcmp(old, canon[i].s, len) == 0)
			continue;
		if (check) {
			printf("%s: not in canonical form\n", paths[i]);
			bad = 1;
		}
		wpaths[nwrite] = paths[i];
		wdata[nwrite++] = canon[i];
	}
	if (diag_nerr)
		rc = EXIT_USER;
	else if (check)
		rc = bad ? EXIT_USER : 0;
	else if (to_stdout) {
		for (i = 0; i < n; i++)
			fputs(canon[i].s, stdout);
		rc = stdout_flush() ? 0 : EXIT_USER;
	} else
		rc = write_files(nwrite, wpaths, wdata, WF_LINKS_IN_PLACE) ? 0
		                                                         : EXIT_USER;
	for (i = 0; i < n; i++)
		free(canon[i].s);
	return rc;
}
