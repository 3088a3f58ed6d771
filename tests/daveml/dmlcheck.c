/*
 * dmlcheck.c - NASA's check data of a DAVE-ML file as a test of blockc.
 *
 * Reads the file's <checkData> with libxml2 directly, not through
 * blockc's reader, so that the expected values and tolerances are NASA's
 * (the file's staticShots), independent of the code under test:
 *
 *   dmlcheck diagram MODEL.dml FILE NAME    a diagram on stdout: a root
 *       Inport per input variable (named after its name attribute, the
 *       checkInputs' signalName), a DaveML block of file FILE, a root
 *       Outport per output variable; staticShot k is at time k
 *   dmlcheck inputs MODEL.dml OUT.csv [varid]  the shots' inputs as an
 *       --input CSV, row k at time k (columns by name, or by varID: the
 *       Inports of blockc import-dml's diagram)
 *   dmlcheck compare MODEL.dml TRACE.csv    every checkOutputs signal of
 *       every shot against the trace's row at time k, within the shot's
 *       <tol> (absolute): prints per output the largest error and its
 *       ratio to the tolerance, and exits 1 if any value is outside it
 *   dmlcheck compare MODEL.dml TRACE.csv internal  the same, and every
 *       internalValues signal of a variable that is no input against the
 *       trace's column of its varID (import-dml --internal), within
 *       INTERNAL_TOL: NASA gives internal values no tolerance, so this
 *       one is ours
 *   dmlcheck count MODEL.dml                the number of staticShots
 *
 * With -s SHOTS.xml first, the staticShots come from that file's
 * <checkData> (its root, or a child of its root) instead: check data
 * written for a model that has none (tests/daveml/NAME.shots.xml).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

typedef struct {
	char *name, *varid;
	int input, output;
} Var;

typedef struct {
	char *name;
	double value, tol;
	int hastol;
} Sig;

typedef struct {
	char *name;
	Sig *in, *out, *iv;
	int nin, nout, niv;
} Shot;

/* absolute, for the internal values (NASA's have none) */
#define INTERNAL_TOL 1e-9

static Var vars[4096];
static int nvars;
static Shot shots[1024];
static int nshots;

static int
is(xmlNode *n, const char *name)
{
	return n->type == XML_ELEMENT_NODE &&
	       strcmp((const char *)n->name, name) == 0;
}

static xmlNode *
kid(xmlNode *n, const char *name)
{
	xmlNode *c;
	for (c = n->children; c; c = c->next)
		if (is(c, name))
			return c;
	return NULL;
}

static char *
text(xmlNode *n)
{
	xmlChar *s = xmlNodeGetContent(n);
	char *t = strdup(s ? (const char *)s : ""), *a = t, *e;
	xmlFree(s);
	while (*a == ' ' || *a == '\t' || *a == '\n' || *a == '\r')
		a++;
	e = a + strlen(a);
	while (e > a && strchr(" \t\n\r", e[-1]))
		*--e = 0;
	memmove(t, a, strlen(a) + 1);   /* the caller frees what it gets */
	return t;
}

static char *
prop(xmlNode *n, const char *name)
{
	xmlChar *s = xmlGetProp(n, (const xmlChar *)name);
	char *t = s ? strdup((const char *)s) : NULL;
	xmlFree(s);
	return t;
}

static double
number(xmlNode *n, const char *what)
{
	char *s = text(n), *end;
	double v = strtod(s, &end);
	if (end == s || *end) {
		fprintf(stderr, "dmlcheck: line %ld: %s '%s' is not a number\n",
		        xmlGetLineNo(n), what, s);
		exit(2);
	}
	free(s);
	return v;
}

static int
signals(xmlNode *n, Sig **out)
{
	xmlNode *c;
	int k = 0;
	Sig *s;

	for (c = n ? n->children : NULL; c; c = c->next)
		k += is(c, "signal");
	s = calloc((size_t)k + 1, sizeof *s);
	k = 0;
	for (c = n ? n->children : NULL; c; c = c->next) {
		xmlNode *nm, *v, *t;
		if (!is(c, "signal"))
			continue;
		nm = kid(c, "signalName");
		if (!nm)
			nm = kid(c, "varID");
		v = kid(c, "signalValue");
		t = kid(c, "tol");
		if (!nm || !v) {
			fprintf(stderr, "dmlcheck: line %ld: a signal without "
			        "signalName (or varID) or signalValue\n",
			        xmlGetLineNo(c));
			exit(2);
		}
		s[k].name = text(nm);
		s[k].value = number(v, "signalValue");
		if (t) {
			s[k].tol = number(t, "tol");
			s[k].hastol = 1;
		}
		k++;
	}
	*out = s;
	return k;
}

static void
loadshots(xmlNode *cd)
{
	xmlNode *c;
	for (c = cd ? cd->children : NULL; c; c = c->next) {
		Shot *s;
		if (!is(c, "staticShot") || nshots == 1024)
			continue;
		s = &shots[nshots++];
		s->name = prop(c, "name");
		s->nin = signals(kid(c, "checkInputs"), &s->in);
		s->nout = signals(kid(c, "checkOutputs"), &s->out);
		s->niv = signals(kid(c, "internalValues"), &s->iv);
	}
}

static xmlNode *
rootof(const char *path)
{
	xmlDoc *doc = xmlReadFile(path, NULL, XML_PARSE_NONET);
	xmlNode *root;
	if (!doc || !(root = xmlDocGetRootElement(doc))) {
		fprintf(stderr, "dmlcheck: cannot read %s\n", path);
		exit(2);
	}
	return root;
}

static void
load(const char *path, const char *shotfile)
{
	xmlNode *root = rootof(path), *c;

	for (c = root->children; c; c = c->next) {
		if (!is(c, "variableDef") || nvars == 4096)
			continue;
		vars[nvars].name = prop(c, "name");
		vars[nvars].varid = prop(c, "varID");
		vars[nvars].input = kid(c, "isInput") != NULL;
		vars[nvars].output = kid(c, "isOutput") != NULL;
		nvars++;
	}
	if (shotfile) {
		xmlNode *sr = rootof(shotfile);
		loadshots(is(sr, "checkData") ? sr : kid(sr, "checkData"));
		xmlFreeDoc(sr->doc);
	} else
		loadshots(kid(root, "checkData"));
	xmlFreeDoc(root->doc);   /* what it holds is copied out */
}


static int
diagram(const char *file, const char *name)
{
	int i, ni = 0, no = 0;

	printf("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
	       "<diagram name=\"%s\">\n"
	       "  <solver method=\"rk4\" step=\"1\" stop=\"%d\"/>\n",
	       name, nshots > 0 ? nshots - 1 : 0);
	printf("  <block type=\"DaveML\" name=\"model\" file=\"%s\"/>\n", file);
	for (i = 0; i < nvars; i++) {
		if (vars[i].input) {
			printf("  <block type=\"Inport\" name=\"%s\"/>\n", vars[i].name);
			printf("  <line from=\"%s\" to=\"model:%d\"/>\n", vars[i].name,
			       ++ni);
		}
	}
	for (i = 0; i < nvars; i++) {
		if (vars[i].output) {
			printf("  <block type=\"Outport\" name=\"%s\"/>\n", vars[i].name);
			printf("  <line from=\"model:%d\" to=\"%s\"/>\n", ++no,
			       vars[i].name);
		}
	}
	printf("</diagram>\n");
	return 0;
}

static int
inputs(const char *out, int varid)
{
	FILE *f = fopen(out, "w");
	int i, j, k;

	if (!f) {
		perror(out);
		return 2;
	}
	fputs("time", f);
	for (i = 0; i < nvars; i++)
		if (vars[i].input)
			fprintf(f, ",%s", varid ? vars[i].varid : vars[i].name);
	fputc('\n', f);
	for (k = 0; k < nshots; k++) {
		fprintf(f, "%d", k);
		for (i = 0; i < nvars; i++) {
			if (!vars[i].input)
				continue;
			for (j = 0; j < shots[k].nin; j++)
				if (strcmp(shots[k].in[j].name, vars[i].name) == 0)
					break;
			if (j == shots[k].nin) {
				fprintf(stderr, "dmlcheck: shot '%s' gives no value for "
				        "input '%s'\n", shots[k].name, vars[i].name);
				return 2;
			}
			fprintf(f, ",%.17g", shots[k].in[j].value);
		}
		fputc('\n', f);
	}
	return fclose(f) == 0 ? 0 : 2;
}

static const Var *
byvarid(const char *varid)
{
	int i;
	for (i = 0; i < nvars; i++)
		if (vars[i].varid && strcmp(vars[i].varid, varid) == 0)
			return &vars[i];
	return NULL;
}

static int
compare(const char *path, int internal)
{
	FILE *f = fopen(path, "r");
	/* held to the end of the run (static: still reachable then) */
	static char *cols[512];
	static double *data[1024];
	char line[1 << 16];
	int ncols = 0, row = 0, i, k, bad = 0, checked = 0, failed = 0;
	double worst[512], worstratio[512];
	int worstshot[512];

	if (!f) {
		perror(path);
		return 2;
	}
	while (fgets(line, sizeof line, f)) {
		char *s = line, *tok;
		if (line[0] == '#')
			continue;
		line[strcspn(line, "\r\n")] = 0;
		if (!ncols) {
			for (tok = strtok(s, ","); tok && ncols < 512;
			     tok = strtok(NULL, ","))
				cols[ncols++] = strdup(tok);
			continue;
		}
		if (row == 1024)
			break;
		data[row] = calloc((size_t)ncols, sizeof **data);
		for (i = 0, tok = strtok(s, ","); tok && i < ncols;
		     tok = strtok(NULL, ","), i++)
			data[row][i] = strtod(tok, NULL);
		row++;
	}
	fclose(f);
	for (i = 0; i < ncols; i++) {
		worst[i] = worstratio[i] = 0;
		worstshot[i] = -1;
	}
	for (k = 0; k < nshots; k++) {
		int shotbad = 0;
		if (k >= row || data[k][0] != (double)k) {
			fprintf(stderr, "dmlcheck: the trace has no row at time %d\n", k);
			return 1;
		}
		for (i = 0; i < shots[k].nout + (internal ? shots[k].niv : 0); i++) {
			int iv = i >= shots[k].nout;
			const Sig *s = iv ? &shots[k].iv[i - shots[k].nout] :
			               &shots[k].out[i];
			const Var *v = iv ? byvarid(s->name) : NULL;
			/* an output's column is its name, any other's its varID */
			const char *col = v && v->output ? v->name : s->name;
			double err, tol;
			int c;
			if (v && v->input)
				continue;
			for (c = 1; c < ncols && strcmp(cols[c], col) != 0; c++)
				;
			if (c == ncols) {
				fprintf(stderr, "dmlcheck: the trace has no column '%s'\n",
				        col);
				return 1;
			}
			tol = iv ? INTERNAL_TOL : s->hastol ? s->tol : 0;
			err = fabs(data[k][c] - s->value);
			checked++;
			if (!(err <= tol)) {
				printf("FAIL shot %d '%s': %s = %.17g, expected %.17g, error "
				       "%.3g > tol %.3g\n", k + 1, shots[k].name, s->name,
				       data[k][c], s->value, err, tol);
				shotbad = 1;
				failed++;
			}
			if (worstshot[c] < 0 || (tol > 0 ? err / tol : err) >
			                        worstratio[c]) {
				worst[c] = err;
				worstratio[c] = tol > 0 ? err / tol : err;
				worstshot[c] = k;
			}
		}
		bad += shotbad;
	}
	for (i = 1; i < ncols; i++)
		if (worstshot[i] >= 0)
			printf("%-36s worst error %.3g (%.3g of the tolerance, shot %d "
			       "'%s')\n", cols[i], worst[i], worstratio[i],
			       worstshot[i] + 1, shots[worstshot[i]].name);
	printf("%d of %d staticShots passed (%d values checked, %d outside "
	       "their tolerance)\n", nshots - bad, nshots, checked, failed);
	return bad || nshots == 0 ? 1 : 0;
}

int
main(int argc, char **argv)
{
	const char *shotfile = NULL;

	if (argc > 3 && strcmp(argv[1], "-s") == 0) {
		shotfile = argv[2];
		argc -= 2;
		argv += 2;
	}
	if (argc < 3) {
		fputs("usage: dmlcheck diagram|inputs|compare|count MODEL.dml ...\n",
		      stderr);
		return 2;
	}
	load(argv[2], shotfile);
	if (strcmp(argv[1], "diagram") == 0 && argc == 5)
		return diagram(argv[3], argv[4]);
	if (strcmp(argv[1], "inputs") == 0 && (argc == 4 || argc == 5))
		return inputs(argv[3], argc == 5 && strcmp(argv[4], "varid") == 0);
	if (strcmp(argv[1], "compare") == 0 && (argc == 4 || argc == 5))
		return compare(argv[3], argc == 5 && strcmp(argv[4], "internal") == 0);
	if (strcmp(argv[1], "count") == 0 && argc == 3) {
		printf("%d\n", nshots);
		return 0;
	}
	fputs("dmlcheck: bad arguments\n", stderr);
	return 2;
}
