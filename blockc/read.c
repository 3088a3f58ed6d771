/*
 * read.c - reads a diagram file into a Diagram.  The only file that uses
 * libxml2.
 *
 * The file is parsed with a private parser context, no network, no DTD
 * loading and no entity substitution; a document with a DOCTYPE is refused
 * outright, which rules out external entities and entity-expansion bombs.
 * It is then validated against the RELAX NG schema (diagram.rng, compiled
 * into the binary as blockc_schema_rng), so structural mistakes get
 * libxml2's precise messages with their lines.  Only then is the tree
 * copied into the compiler's own structures, each element keeping its line:
 * nothing after this pass sees libxml2.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include <libxml/parser.h>
#include <libxml/relaxng.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include "blockc.h"

extern const char blockc_schema_rng[];

enum { MAX_FILE_BYTES = 64 << 20 };

static const char *curfile;
static int reported;      /* libxml2 errors after the first are echoes */

/* The attributes each element must have, as diagram.rng says; used only
 * to name the missing one, which libxml2's message does not. */
static const char *const required[][3] = {
	{"diagram", "name", NULL}, {"param", "name", "value"},
	{"block", "type", "name"}, {"subsystem", "name", NULL},
	{"line", "from", "to"},
};

static int
missingattr(xmlNode *n, Loc loc)
{
	size_t i;
	int j;

	if (!n || n->type != XML_ELEMENT_NODE)
		return 0;
	for (i = 0; i < sizeof required / sizeof *required; i++) {
		if (strcmp((const char *)n->name, required[i][0]) != 0)
			continue;
		for (j = 1; j < 3 && required[i][j]; j++)
			if (!xmlHasProp(n, (const xmlChar *)required[i][j])) {
				diag_error(loc, "element '%s' is missing its attribute "
				           "'%s'", required[i][0], required[i][j]);
				return 1;
			}
	}
	return 0;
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
	if (e->domain == XML_FROM_RELAXNGV) {
		if (e->node && !loc.line)
			loc.line = (int)xmlGetLineNo(e->node);
		if (!missingattr(e->node, loc))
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

static Loc
locof(xmlNode *n)
{
	Loc l;
	l.file = curfile;
	l.line = (int)xmlGetLineNo(n);
	return l;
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
	int rc;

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
	if (rc != 0 && diag_nerr == 0) {
		Loc l = {curfile, 0};
		diag_error(l, "does not match the diagram schema");
	}
	return rc == 0;
}

/* The line of "<!DOCTYPE" in the file (libxml2 keeps none for it). */
static int
doctypeline(const char *path)
{
	FILE *f = fopen(path, "rb");
	const char *pat = "<!DOCTYPE";
	int c, line = 1, k = 0, start = 1;

	if (!f)
		return 0;
	while ((c = getc(f)) != EOF) {
		if (k == 0)
			start = line;
		if (c == pat[k]) {
			if (!pat[++k])
				break;
		} else
			k = c == pat[0];
		if (c == '\n')
			line++;
	}
	fclose(f);
	return c == EOF ? 0 : start;
}

Diagram *
xml_read(const char *path)
{
	xmlParserCtxtPtr ctxt;
	xmlDoc *doc;
	Diagram *d = NULL;
	struct stat st;
	Loc l = {path, 0};
	int nerr = diag_nerr;

	curfile = path;
	reported = 0;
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
	xmlSetStructuredErrorFunc(NULL, onerror);
	ctxt = xmlNewParserCtxt();
	if (!ctxt)
		ICE("cannot create an XML parser");
	doc = xmlCtxtReadFile(ctxt, path, NULL,
	                      XML_PARSE_NONET | XML_PARSE_NOCDATA);
	if (doc && doc->intSubset) {
		l.line = doctypeline(path);
		diag_error(l, "a DOCTYPE is not allowed in a diagram");
	} else if (doc && diag_nerr == nerr) {
		if (!xmlDocGetRootElement(doc))
			diag_error(l, "empty document");
		else if (validate(doc)) {
			d = xalloc(sizeof *d);
			d->file = path;
			readdiagram(d, xmlDocGetRootElement(doc));
		}
	} else if (!doc && diag_nerr == nerr)
		diag_error(l, "malformed XML");
	if (doc)
		xmlFreeDoc(doc);
	xmlFreeParserCtxt(ctxt);
	xmlSetStructuredErrorFunc(NULL, NULL);
	return diag_nerr == nerr ? d : NULL;
}
