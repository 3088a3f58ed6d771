/*
 * cmd_importdml.c - blockc import-dml: writes a DAVE-ML model as the
 * blockc diagram of the blocks it becomes, for review and diffing.
 *
 * The blocks are exactly those a DaveML block of a diagram stands for
 * (daveml.c makes both), at the root: the model's inputs are the
 * diagram's Inports and its outputs its Outports, so the written diagram
 * compiles and runs as it is.  Each block whose variable has a name or
 * units gets a comment saying so.  The text is put in canonical form by
 * the code of blockc fmt (diagram_canonical, through a temporary file),
 * so that `blockc fmt --check` accepts it and one changed number in the
 * model shows as one changed line.  The blocks are checked and elaborated
 * first, as the compiler would, so that a mistake in the model (a table's
 * breakpoints out of order) is reported at its line in the .dml file.
 * Nothing is written on an error.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"

static void
usage(FILE *f)
{
	fputs("usage: blockc import-dml MODEL.dml [-o DIAGRAM.xml] [--name NAME]\n"
	      "                         [--internal]\n"
	      "\n"
	      "Writes the DAVE-ML model as the blockc diagram of the blocks a\n"
	      "DaveML block stands for (docs/daveml.md), in canonical form:\n"
	      "its input variables as Inports, its outputs as Outports, in\n"
	      "document order.\n"
	      "\n"
	      "  -o FILE      write the diagram into FILE (default: standard\n"
	      "               output)\n"
	      "  --name NAME  the diagram's name (default: the file's name\n"
	      "               without .dml, made a C identifier)\n"
	      "  --internal   an Outport for every other variable too, named\n"
	      "               after its varID (to compare a run with the\n"
	      "               file's internalValues)\n"
	      "  -h, --help   print this help\n"
	      "\n"
	      "Exit status: 0 success, 1 errors in the model, 2 bad command\n"
	      "line.\n", f);
}

/* Appends s as comment text: "--" may not occur in one. */
static void
commenttext(Buf *b, const char *s)
{
	for (; *s; s++) {
		buf_putc(b, *s);
		if (*s == '-' && s[1] == '-')
			buf_putc(b, ' ');
	}
	if (b->len && b->s[b->len - 1] == '-')
		buf_putc(b, ' ');
}

static void
attrval(Buf *b, const char *s)
{
	for (; *s; s++)
		switch (*s) {
		case '&': buf_puts(b, "&amp;"); break;
		case '<': buf_puts(b, "&lt;"); break;
		case '>': buf_puts(b, "&gt;"); break;
		case '"': buf_puts(b, "&quot;"); break;
		default: buf_putc(b, *s);
		}
}

/* The diagram name made from the file's name. */
static const char *
nameof(const char *path)
{
	const char *base = strrchr(path, '/');
	size_t n;
	char *s;
	int i;

	base = base ? base + 1 : path;
	n = strlen(base);
	if (n > 4 && strcmp(base + n - 4, ".dml") == 0)
		n -= 4;
	if (n > NAMES_MODEL_MAX)
		n = NAMES_MODEL_MAX;
	s = xstrndup(base, n);
	for (i = 0; s[i]; i++)
		if (!(s[i] == '_' || (s[i] >= 'a' && s[i] <= 'z') ||
		      (s[i] >= 'A' && s[i] <= 'Z') || (s[i] >= '0' && s[i] <= '9')))
			s[i] = '_';
	if (!is_identifier(s))
		s = xprintf("m_%.*s", NAMES_MODEL_MAX - 2, s);
	return s;
}

/* Appends the diagram of model m, read from path, named name. */
static void
writediagram(Buf *b, const DavemlModel *m, const char *path, const char *name)
{
	const char *base = strrchr(path, '/');
	int i, j;

	base = base ? base + 1 : path;
	buf_puts(b, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!--\n  ");
	commenttext(b, m->name ? m->name : base);
	buf_puts(b, "\n  written by blockc import-dml from ");
	commenttext(b, base);
	buf_printf(b, ": %d input%s, %d output%s (docs/daveml.md)\n-->\n",
	           m->ninputs, m->ninputs == 1 ? "" : "s", m->noutputs,
	           m->noutputs == 1 ? "" : "s");
	buf_printf(b, "<diagram name=\"%s\">\n", name);
	for (i = 0; i < m->sys.nblocks; i++) {
		const RawBlock *rb = &m->sys.blocks[i];
		if (m->notes[i]) {
			buf_puts(b, "<!-- ");
			commenttext(b, m->notes[i]);
			buf_puts(b, " -->\n");
		}
		buf_printf(b, "<block type=\"%s\" name=\"%s\"", rb->type, rb->name);
		for (j = 0; j < rb->nattrs; j++) {
			buf_printf(b, " %s=\"", rb->attrs[j].name);
			attrval(b, rb->attrs[j].value);
			buf_putc(b, '"');
		}
		buf_puts(b, "/>\n");
	}
	for (i = 0; i < m->sys.nlines; i++)
		buf_printf(b, "<line from=\"%s\" to=\"%s\"/>\n", m->sys.lines[i].from,
		           m->sys.lines[i].to);
	buf_puts(b, "</diagram>\n");
}

/* The canonical form of text (blockc fmt's), through a temporary file.
 * Returns 1, or 0 after reporting. */
static int
canonical(const Buf *text, Buf *out)
{
	const char *dir = getenv("TMPDIR");
	char *tmp = xprintf("%s/blockc-import-XXXXXX", dir && *dir ? dir : "/tmp");
	int fd = mkstemp(tmp), ok;
	Loc l = {tmp, 0};

	if (fd < 0) {
		diag_error(l, "cannot make a temporary file: %s", strerror(errno));
		return 0;
	}
	ok = write(fd, text->s, text->len) == (ssize_t)text->len;
	if (close(fd) != 0 || !ok) {
		diag_error(l, "cannot write: %s", strerror(errno));
		unlink(tmp);
		return 0;
	}
	ok = diagram_canonical(tmp, out);
	unlink(tmp);
	if (!ok)
		ICE("import-dml wrote a diagram that does not read back");
	return 1;
}

int
cmd_import_dml(int argc, char **argv)
{
	const char *path = NULL, *outpath = NULL, *name = NULL;
	DavemlModel *m;
	Diagram d = {0};
	Buf text = {0}, canon = {0};
	int i, rc = 0, internal = 0;

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			usage(stdout);
			return 0;
		} else if (strcmp(a, "-o") == 0 && i + 1 < argc)
			outpath = argv[++i];
		else if (strcmp(a, "--name") == 0 && i + 1 < argc) {
			name = argv[++i];
			if (!is_identifier(name) || strlen(name) > NAMES_MODEL_MAX) {
				fprintf(stderr, "blockc: error: --name takes a C identifier "
				        "of at most %d characters, not '%s'\n",
				        NAMES_MODEL_MAX, name);
				return EXIT_USAGE;
			}
		} else if (strcmp(a, "--internal") == 0)
			internal = 1;
		else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "blockc: error: unknown or incomplete option "
			        "'%s'\n", a);
			usage(stderr);
			return EXIT_USAGE;
		} else if (path) {
			fprintf(stderr, "blockc: error: more than one model given\n");
			return EXIT_USAGE;
		} else
			path = a;
	}
	if (!path) {
		usage(stderr);
		return EXIT_USAGE;
	}
	protect_input(path, "DAVE-ML model");
	if (!(m = daveml_read(path, internal)))
		return EXIT_USER;
	/* the blocks must compile: a table's breakpoints out of order is
	 * found here, at its line in the model, not in the diagram later */
	d.file = path;
	d.name = name ? name : nameof(path);
	d.root = m->sys;
	d.root.name = d.name;
	d.loc = m->sys.loc;
	if (!check_diagram(&d) || !elab_model(&d))
		return EXIT_USER;
	writediagram(&text, m, path, name ? name : nameof(path));
	if (!canonical(&text, &canon))
		rc = EXIT_USER;
	else if (outpath) {
		if (!write_files_atomic(1, &outpath, &canon))
			rc = EXIT_USER;
	} else
		fputs(canon.s, stdout);
	free(text.s);
	free(canon.s);
	return rc;
}
