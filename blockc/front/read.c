/*
 * read.c - reads a diagram file into a Diagram.  The only file that uses
 * libxml2.
 *
 * The file is parsed with a private parser context, no network, no DTD
 * loading and no entity substitution; a document with a DOCTYPE is refused
 * outright, before libxml2 sees the text, which rules out external
 * entities and entity-expansion bombs.  The other limits (docs/diagram-
 * format.md, "Limits") bound what a hostile file can make any later pass
 * do: the file's size, its number of elements (counted in the text before
 * parsing), the size of one attribute and the nesting of subsystems, so
 * that no recursive pass after this one (check.c, elaborate.c, dump.c)
 * can run out of stack; libxml2 itself stops at 256 nested elements.
 * Required attributes are checked first (libxml2's schema message would
 * not name the missing one); then the document is validated against the
 * RELAX NG schema (diagram.rng, compiled
 * into the binary as blockc_schema_rng), so structural mistakes get
 * libxml2's precise messages with their lines.  Only then is the tree
 * copied into the compiler's own structures, each element keeping its line:
 * nothing after this pass sees libxml2.  xml_read_tree() reads a file the
 * same way, with the same refusals, but keeps it as a plain tree with its
 * comments, for blockc fmt (cmd_fmt.c), which must write back what it read.
 * xml_read_data() reads other XML data (DAVE-ML models, daveml.c) the same
 * way, under the same limits, but with no schema, with each element's text,
 * and allowing a DOCTYPE that only names an external DTD (which is never
 * fetched: its internal subset, where entities would be declared, must be
 * empty).  xml_read() then has daveml.c read the models its DaveML blocks
 * name.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <libxml/parser.h>
#include <libxml/relaxng.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include "../blockc.h"

extern const char blockc_schema_rng[];

enum {
	MAX_FILE_BYTES = 64 << 20,
	MAX_ELEMENTS = 1000000,       /* elements of every kind together */
	MAX_ATTR_BYTES = 1 << 20,     /* one attribute's value */
	MAX_NESTING = 64,             /* subsystems within subsystems */
	XML_MAX_DEPTH = 256           /* libxml2's xmlParserMaxDepth */
};

static const char *curfile;
static int reported;      /* libxml2 errors after the first are echoes */
static int plain;         /* xml_read_data: no schema, a DOCTYPE without
                           * an internal subset allowed, element text kept */

/* The attributes each element must have, as diagram.rng says; used only
 * to name the missing one, which libxml2's message does not. */
static const char *const required[][3] = {
	{"diagram", "name", NULL}, {"param", "name", "value"},
	{"block", "type", "name"}, {"subsystem", "name", NULL},
	{"line", "from", "to"},
};

static Loc locof(xmlNode *n);

/* Reports every element that lacks a required attribute; returns how
 * many.  Runs before the schema, whose message would not name it. */
static int
missingattrs(xmlNode *n)
{
	xmlNode *c;
	size_t i;
	int j, bad = 0;

	for (i = 0; i < sizeof required / sizeof *required; i++) {
		if (strcmp((const char *)n->name, required[i][0]) != 0)
			continue;
		for (j = 1; j < 3 && required[i][j]; j++)
			if (!xmlHasProp(n, (const xmlChar *)required[i][j])) {
				diag_error(locof(n), "element '%s' is missing its "
				           "attribute '%s'", required[i][0],
				           required[i][j]);
				bad++;
			}
	}
	for (c = n->children; c; c = c->next)
		if (c->type == XML_ELEMENT_NODE)
			bad += missingattrs(c);
	return bad;
}

/* Reports the first subsystem nested deeper than MAX_NESTING (giving the
 * depth its chain reaches) and every attribute longer than
 * MAX_ATTR_BYTES.  'depth' counts the subsystems around n, n included.
 * Returns how many errors it reported.  Recursion is bounded by libxml2's
 * own depth limit. */
static int
limits(xmlNode *n, int depth, int *maxdepth, xmlNode **deep)
{
	xmlNode *c;
	xmlAttr *a;
	int bad = 0;

	if (strcmp((const char *)n->name, "subsystem") == 0 &&
	    ++depth > MAX_NESTING && !*deep)
		*deep = n;
	if (depth > *maxdepth)
		*maxdepth = depth;
	for (a = n->properties; a; a = a->next) {
		xmlChar *v = xmlNodeListGetString(n->doc, a->children, 1);
		size_t len = v ? strlen((const char *)v) : 0;
		xmlFree(v);
		if (len > MAX_ATTR_BYTES) {
			diag_error(locof(n), "attribute '%s' of '%s' is %zu bytes long; "
			           "the limit is %d", (const char *)a->name,
			           (const char *)n->name, len, MAX_ATTR_BYTES);
			bad++;
		}
	}
	for (c = n->children; c; c = c->next)
		if (c->type == XML_ELEMENT_NODE)
			bad += limits(c, depth, maxdepth, deep);
	return bad;
}

/* libxml2 reports through here.  Only its first error is shown: the
 * parser and the validator both go on to report consequences of it. */
static void
onerror(void *ctx, xmlErrorPtr e)
{
	char *msg;
	size_t n;
	Loc loc;

	(void)ctx;
	if (!e || e->level == XML_ERR_WARNING || reported++)
		return;
	msg = xstrdup(e->message ? e->message : "malformed input");
	n = strlen(msg);
	while (n > 0 && (msg[n - 1] == '\n' || msg[n - 1] == ' '))
		msg[--n] = 0;
	loc.file = curfile;
	loc.line = e->line;
	/* libxml2's own words name its API or span two lines */
	if (strncmp(msg, "Excessive depth in document", 27) == 0) {
		diag_error(loc, "elements nested more than %d deep; the limit for "
		           "subsystems is %d", XML_MAX_DEPTH, MAX_NESTING);
		return;
	}
	if (strncmp(msg, "Input is not proper UTF-8", 25) == 0) {
		const char *b = strstr(msg, "Bytes: ");
		diag_error(loc, "malformed XML: the text is not UTF-8 (byte %.4s); "
		           "convert the file to UTF-8 or declare its encoding",
		           b ? b + 7 : "?");
		return;
	}
	for (n = 0; msg[n]; n++)
		if (msg[n] == '\n')
			msg[n] = ' ';
	if (e->domain == XML_FROM_RELAXNGV) {
		if (e->node && !loc.line)
			loc = locof(e->node);
		diag_error(loc, "does not match the diagram schema: %s", msg);
	} else
		diag_error(loc, "malformed XML: %s", msg);
}

static const char *
prop(xmlNode *n, const char *name)
{
	xmlChar *v = xmlGetProp(n, (const xmlChar *)name);
	char *s;
	if (!v)
		return NULL;
	s = xstrdup((const char *)v);
	xmlFree(v);
	return s;
}

/* An element's line is where its start tag begins.  libxml2 records
 * where the tag ends (and, without XML_PARSE_BIG_LINES, stops counting at
 * 65535), so startlines() finds the beginnings in the text and stores
 * them in the nodes' _private fields. */
static Loc
locof(xmlNode *n)
{
	Loc l;
	l.file = curfile;
	l.line = n->_private ? (int)(size_t)n->_private : (int)xmlGetLineNo(n);
	return l;
}

/* Scans the text for start tags, skipping comments, CDATA, processing
 * instructions and declarations.  Sets *doctype to the line of a
 * "<!DOCTYPE" outside comments (0 if none).  Returns the array of lines
 * of the start tags in document order and sets *n to their count. */
static int *
startlines(const char *text, size_t len, int *n, int *doctype)
{
	const char *s = text, *end = text + len;
	int line = 1, cap = 1024, k = 0;
	int *lines = malloc((size_t)cap * sizeof *lines);

	*doctype = 0;
	*n = 0;
	if (!lines)
		return NULL;
	while (s < end) {
		const char *skip = NULL;
		if (*s == '\n') {
			line++;
			s++;
			continue;
		}
		if (*s != '<') {
			s++;
			continue;
		}
		if (end - s >= 4 && memcmp(s, "<!--", 4) == 0)
			skip = "-->";
		else if (end - s >= 9 && memcmp(s, "<![CDATA[", 9) == 0)
			skip = "]]>";
		else if (end - s >= 2 && s[1] == '?')
			skip = "?>";
		else if (end - s >= 2 && (s[1] == '!' || s[1] == '/')) {
			if (end - s >= 9 && memcmp(s, "<!DOCTYPE", 9) == 0 && !*doctype)
				*doctype = line;
			s++;
			continue;
		}
		if (skip) {
			size_t m = strlen(skip);
			for (s += 2; s < end && !(end - s >= (long)m &&
			                          memcmp(s, skip, m) == 0); s++)
				line += *s == '\n';
			s += m;
			continue;
		}
		if (k == cap) {
			int *more = realloc(lines, (size_t)(cap *= 2) * sizeof *lines);
			if (!more)
				break;
			lines = more;
		}
		lines[k++] = line;
		s++;
	}
	*n = k;
	return lines;
}

/* Stores the start-tag lines in the elements' _private, in document
 * order.  Returns the next index. */
static int
marklines(xmlNode *n, const int *lines, int nlines, int k)
{
	xmlNode *c;
	if (n->type != XML_ELEMENT_NODE)
		return k;
	if (k < nlines)
		/* NOLINTNEXTLINE(performance-no-int-to-ptr): a line number */
		n->_private = (void *)(size_t)lines[k];
	k++;
	for (c = n->children; c; c = c->next)
		k = marklines(c, lines, nlines, k);
	return k;
}

/* Reads the whole file; NULL (after reporting) on failure. */
static char *
slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	char *buf;
	long n;
	Loc l = {path, 0};

	if (!f || fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 ||
	    fseek(f, 0, SEEK_SET) != 0) {
		diag_error(l, "cannot read: %s", strerror(errno));
		if (f)
			fclose(f);
		return NULL;
	}
	buf = xalloc((size_t)n + 1);
	if (fread(buf, 1, (size_t)n, f) != (size_t)n) {
		diag_error(l, "cannot read: %s", strerror(errno));
		fclose(f);
		return NULL;
	}
	fclose(f);
	*len = (size_t)n;
	return buf;
}

static int
is(xmlNode *n, const char *name)
{
	return n->type == XML_ELEMENT_NODE &&
	       strcmp((const char *)n->name, name) == 0;
}

static int
count(xmlNode *parent, const char *name)
{
	xmlNode *c;
	int k = 0;
	for (c = parent->children; c; c = c->next)
		k += is(c, name);
	return k;
}

static void readsystem(System *s, xmlNode *n);

static void
readblock(RawBlock *b, xmlNode *n)
{
	xmlAttr *a;
	int k = 0;

	b->loc = locof(n);
	b->name = prop(n, "name");
	if (is(n, "subsystem")) {
		b->type = "Subsystem";
		b->sub = xalloc(sizeof *b->sub);
		readsystem(b->sub, n);
		b->sub->name = b->name;
	} else
		b->type = prop(n, "type");
	for (a = n->properties; a; a = a->next)
		k++;
	b->attrs = xalloc((size_t)k * sizeof *b->attrs);
	for (a = n->properties; a; a = a->next) {
		const char *an = (const char *)a->name;
		if (strcmp(an, "type") == 0 || strcmp(an, "name") == 0)
			continue;
		b->attrs[b->nattrs].name = xstrdup(an);
		b->attrs[b->nattrs].value = prop(n, an);
		b->nattrs++;
	}
}

static void
readsystem(System *s, xmlNode *n)
{
	xmlNode *c;

	s->loc = locof(n);
	s->blocks = xalloc((size_t)(count(n, "block") + count(n, "subsystem")) *
	                   sizeof *s->blocks);
	s->lines = xalloc((size_t)count(n, "line") * sizeof *s->lines);
	for (c = n->children; c; c = c->next) {
		if (is(c, "block") || is(c, "subsystem"))
			readblock(&s->blocks[s->nblocks++], c);
		else if (is(c, "line")) {
			RawLine *l = &s->lines[s->nlines++];
			l->loc = locof(c);
			l->from = prop(c, "from");
			l->to = prop(c, "to");
		}
	}
}

static void
readdiagram(Diagram *d, xmlNode *root)
{
	xmlNode *c;
	int k = 0;

	d->loc = locof(root);
	d->name = prop(root, "name");
	d->params = xalloc((size_t)count(root, "param") * sizeof *d->params);
	for (c = root->children; c; c = c->next) {
		if (is(c, "solver")) {
			if (d->solver_loc.line) {
				Loc here = locof(c);
				diag_error(here, "more than one 'solver' element");
				diag_note(d->solver_loc, "the first 'solver' is here");
				continue;
			}
			d->solver_loc = locof(c);
			d->method = prop(c, "method");
			d->step = prop(c, "step");
			d->stop = prop(c, "stop");
			d->solvers = prop(c, "solvers");
		} else if (is(c, "param")) {
			RawParam *p = &d->params[k++];
			const char *t = prop(c, "tunable");
			p->loc = locof(c);
			p->name = prop(c, "name");
			p->value = prop(c, "value");
			p->tunable = !t || strcmp(t, "true") == 0;
			if (t && strcmp(t, "true") != 0 && strcmp(t, "false") != 0)
				diag_error(p->loc, "attribute 'tunable' of 'param' must be "
				           "'true' or 'false', not '%s'", t);
		}
	}
	d->nparams = k;
	readsystem(&d->root, root);
	d->root.name = d->name;
}

/* Validates doc against the built-in schema.  Returns 1 if it matches. */
static int
validate(xmlDoc *doc)
{
	xmlRelaxNGParserCtxtPtr pc;
	xmlRelaxNGPtr schema;
	xmlRelaxNGValidCtxtPtr vc;
	int rc, nerr = diag_nerr;

	pc = xmlRelaxNGNewMemParserCtxt(blockc_schema_rng,
	                                (int)strlen(blockc_schema_rng));
	schema = pc ? xmlRelaxNGParse(pc) : NULL;
	if (pc)
		xmlRelaxNGFreeParserCtxt(pc);
	if (!schema)
		ICE("the built-in diagram schema does not compile");
	vc = xmlRelaxNGNewValidCtxt(schema);
	xmlRelaxNGSetValidStructuredErrors(vc, onerror, NULL);
	rc = xmlRelaxNGValidateDoc(vc, doc);
	xmlRelaxNGFreeValidCtxt(vc);
	xmlRelaxNGFree(schema);
	if (rc != 0 && diag_nerr == nerr) {
		Loc l = {curfile, 0};
		diag_error(l, "does not match the diagram schema");
	}
	return rc == 0;
}

/* The document's tree from n's children: elements, comments and
 * processing instructions, and for each whether a blank line or no line
 * break at all separates it from what comes before it. */
static void
treeof(XNode *t, xmlNode *n)
{
	xmlNode *c;
	xmlAttr *a;
	int k = 0, nl = 0, first = 1;
	Buf text = {0};

	if (n->type == XML_ELEMENT_NODE) {   /* else the document */
		t->loc = locof(n);
		for (a = n->properties; a; a = a->next)
			k++;
	}
	t->attrs = xalloc((size_t)k * sizeof *t->attrs);
	for (a = k ? n->properties : NULL; a; a = a->next) {
		t->attrs[t->nattrs].name = xstrdup((const char *)a->name);
		t->attrs[t->nattrs].value = prop(n, (const char *)a->name);
		t->nattrs++;
	}
	k = 0;
	for (c = n->children; c; c = c->next)
		k++;
	t->kids = xalloc((size_t)k * sizeof *t->kids);
	for (c = n->children; c; c = c->next) {
		XNode *kid = &t->kids[t->nkids];
		if (c->type == XML_TEXT_NODE) {
			const char *s = (const char *)c->content;
			if (plain && s)
				buf_puts(&text, s);
			for (; s && *s; s++)
				nl += *s == '\n';
			continue;
		}
		if (c->type == XML_ELEMENT_NODE) {
			kid->kind = XN_ELEMENT;
			kid->name = xstrdup((const char *)c->name);
			treeof(kid, c);
		} else if (c->type == XML_COMMENT_NODE || c->type == XML_PI_NODE) {
			kid->kind = c->type == XML_PI_NODE ? XN_PI : XN_COMMENT;
			kid->name = c->type == XML_PI_NODE ?
			            xstrdup((const char *)c->name) : NULL;
			kid->text = xstrdup(c->content ? (const char *)c->content : "");
			kid->loc.file = curfile;
			kid->loc.line = (int)xmlGetLineNo(c);
		} else
			continue;
		/* whitespace between nodes is kept only in elements */
		if (n->type == XML_ELEMENT_NODE) {
			kid->same_line = nl == 0;
			kid->blank_before = nl >= 2 && !first;
		}
		first = 0;
		nl = 0;
		t->nkids++;
	}
	if (plain && n->type == XML_ELEMENT_NODE)
		t->text = xstrdup(text.s ? text.s : "");
	free(text.s);
}

static void *
diagramof(const char *path, xmlDoc *doc)
{
	Diagram *d = xalloc(sizeof *d);
	d->file = path;
	readdiagram(d, xmlDocGetRootElement(doc));
	return d;
}

static void *
documentof(const char *path, xmlDoc *doc)
{
	XNode *t = xalloc(sizeof *t);
	(void)path;
	t->kind = XN_ELEMENT;
	treeof(t, (xmlNode *)doc);
	return t;
}

/* 1 if the text's DOCTYPE declares an internal subset: a '[' before
 * the '>' that ends it, outside its quoted identifiers. */
static int
internalsubset(const char *text, size_t len)
{
	const char *s = text, *end = text + len;
	char q = 0;

	while (s + 9 <= end && memcmp(s, "<!DOCTYPE", 9) != 0)
		s++;
	for (; s < end; s++) {
		if (q) {
			if (*s == q)
				q = 0;
			continue;
		}
		if (*s == '"' || *s == '\'')
			q = *s;
		else if (*s == '[')
			return 1;
		else if (*s == '>')
			return 0;
	}
	return 1;
}

/* Parses and validates the len bytes of text, read from 'name'; then
 * returns what take() makes of the document, or NULL after reporting.
 * The limits that need no parse (DOCTYPE, element count) come first, so
 * a hostile file costs one scan of its text. */
static void *
readtext(const char *name, const char *text, size_t len,
         void *(*take)(const char *path, xmlDoc *doc))
{
	xmlParserCtxtPtr ctxt;
	xmlDoc *doc;
	void *d = NULL;
	Loc l = {name, 0};
	int nerr = diag_nerr, nlines, doctype, external = 0;
	int *lines;

	curfile = name;
	reported = 0;
	if (len > MAX_FILE_BYTES) {
		diag_error(l, "file is %zu bytes, more than the limit of %d", len,
		           MAX_FILE_BYTES);
		return NULL;
	}
	lines = startlines(text, len, &nlines, &doctype);
	if (doctype && plain && !internalsubset(text, len)) {
		doctype = 0;
		external = 1;
	}
	if (doctype) {
		l.line = doctype;
		diag_error(l, plain ? "a DOCTYPE with an internal subset ('[') is "
		           "not allowed" : "a DOCTYPE is not allowed in a diagram");
		free(lines);
		return NULL;
	}
	if (lines && nlines > MAX_ELEMENTS) {
		l.line = lines[MAX_ELEMENTS];
		diag_error(l, "more than %d elements; the limit is %d (blocks, "
		           "subsystems, lines and params together)", MAX_ELEMENTS,
		           MAX_ELEMENTS);
		free(lines);
		return NULL;
	}
	xmlSetStructuredErrorFunc(NULL, onerror);
	ctxt = xmlNewParserCtxt();
	if (!ctxt)
		ICE("cannot create an XML parser");
	doc = xmlCtxtReadMemory(ctxt, text, (int)len, name, NULL,
	                        XML_PARSE_NONET | XML_PARSE_NOCDATA |
	                        XML_PARSE_BIG_LINES);
	if (doc && diag_nerr == nerr) {
		xmlNode *root = xmlDocGetRootElement(doc);
		if (doc->intSubset && !(external && !doc->intSubset->children)) {
			/* a DOCTYPE the scan missed (UTF-16) */
			l.line = doctype;
			diag_error(l, "a DOCTYPE is not allowed in a diagram");
		} else if (!root)
			diag_error(l, "empty document");
		else {
			int maxdepth = 0;
			xmlNode *deep = NULL;
			if (lines)
				marklines(root, lines, nlines, 0);
			if (!limits(root, 0, &maxdepth, &deep) && deep)
				diag_error(locof(deep), "subsystems nested %d deep; the "
				           "limit is %d", maxdepth, MAX_NESTING);
			/* data files have no schema; diagrams must match theirs */
			if (diag_nerr == nerr &&
			    (plain || (!missingattrs(root) && validate(doc))))
				d = take(name, doc);
		}
	} else if (!doc && diag_nerr == nerr)
		diag_error(l, "malformed XML");
	free(lines);
	if (doc)
		xmlFreeDoc(doc);
	xmlFreeParserCtxt(ctxt);
	xmlSetStructuredErrorFunc(NULL, NULL);
	return diag_nerr == nerr ? d : NULL;
}

/* Reads path whole, refusing what is not a regular file or is too big to
 * read, and passes its text to readtext(). */
static void *
readfile(const char *path, void *(*take)(const char *path, xmlDoc *doc))
{
	struct stat st;
	Loc l = {path, 0};
	char *text;
	size_t len;

	if (stat(path, &st) != 0) {
		diag_error(l, "cannot open: %s", strerror(errno));
		return NULL;
	}
	if (!S_ISREG(st.st_mode)) {
		diag_error(l, "not a regular file");
		return NULL;
	}
	if (st.st_size > MAX_FILE_BYTES) {
		diag_error(l, "file is %lld bytes, more than the limit of %d",
		           (long long)st.st_size, MAX_FILE_BYTES);
		return NULL;
	}
	text = slurp(path, &len);
	return text ? readtext(path, text, len, take) : NULL;
}

Diagram *
xml_read(const char *path)
{
	Diagram *d = readfile(path, diagramof);
	return d && daveml_expand(d) ? d : NULL;
}

/* As xml_read(), from the len bytes at buf, reported as file 'name'
 * (which must outlive the Diagram).  For the fuzz harness
 * (tests/fuzz/fuzz_blockc.c), which declares it itself: no pass of the
 * compiler needs it, so blockc.h does not. */
Diagram *xml_read_mem(const char *name, const char *buf, size_t len);

Diagram *
xml_read_mem(const char *name, const char *buf, size_t len)
{
	Diagram *d = readtext(name, buf, len, diagramof);
	return d && daveml_expand(d) ? d : NULL;
}

XNode *
xml_read_tree(const char *path)
{
	return readfile(path, documentof);
}

XNode *
xml_read_data(const char *path)
{
	XNode *t;
	plain = 1;
	t = readfile(path, documentof);
	plain = 0;
	return t;
}
