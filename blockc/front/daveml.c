/*
 * daveml.c - translates a DAVE-ML model (AIAA S-119, DAVE-ML 2.0's static
 * content) into blockc blocks that already exist, so that the compiler
 * never sees DAVE-ML after this file: a DaveML block of a diagram becomes
 * a subsystem of these blocks (daveml_expand, called by xml_read), and
 * `blockc import-dml` writes the same blocks as a diagram
 * (tools/cmd_importdml.c).  There is one translation for both.
 *
 * The file is read by read.c (xml_read_data: the diagram's limits, no
 * schema, a DOCTYPE only if it names an external DTD, which is never
 * fetched) as an XNode tree.  Then, per variableDef, in document order:
 *
 *   isInput                      Inport, port = its rank among the inputs
 *   initialValue (nothing else)  Constant
 *   calculation (MathML-2)       arithmetic subtrees: one Fcn each, its
 *                                input the Mux of the signals it reads;
 *                                lt gt leq geq eq neq: RelationalOperator;
 *                                and or xor not: Logic; piecewise: a chain
 *                                of Switch blocks (criteria u2~=0)
 *   dependentVarRef of function  LookupND over its breakpoints and table
 *   minValue / maxValue          a Saturation after the value
 *   isOutput                     Outport, port = its rank among the outputs
 *
 * Each variable's value is the block named after its varID (made a C
 * identifier if need be); the blocks a variable needs besides carry its
 * name and a suffix.  Every block keeps the line of the element it comes
 * from, so that a later error (a table's breakpoints not increasing) points
 * into the .dml file.
 *
 * The one non-obvious choice is how DAVE-ML's per-dimension table options
 * reach LookupND's single `extrap`: an independentVarRef's min and max
 * clamp the input (a Saturation before the table); extrapolate="neither"
 * (the default) on a side clamps there to the end breakpoint; the table
 * extrapolates linearly (extrap=linear) only if some side of some
 * dimension asks to, and clips otherwise.  Clamping an input to its end
 * breakpoint gives exactly the end value, so the mixture is exact.
 *
 * Before anything is made, the references are resolved (ci to variables,
 * bpRef to breakpointDefs, griddedTableRef to griddedTableDefs) and the
 * variables' dependencies are searched for a cycle, which is an error with
 * a note per variable on it.  Every error of a file is reported, each as
 * "file:line: error: ...", and then nothing is returned.
 * docs/daveml.md is the element-by-element table.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"

enum { MAX_DIMS = 4 };

typedef struct {
	const char *id;       /* varID */
	const char *vname;    /* the name attribute */
	const char *units;
	const char *block;    /* the block whose output is its value */
	const char *inport;   /* an input's Inport (block, or before the
	                       * Saturation of its limits) */
	const char *outport;  /* an output's Outport */
	const XNode *def;     /* the variableDef */
	const XNode *math;    /* the calculation's expression, or NULL */
	const XNode *fn;      /* the function that defines it, or NULL */
	const char *init;     /* initialValue, or NULL */
	int input, output;
	double lo, hi;        /* minValue, maxValue (-inf, inf if absent) */
	int mark;             /* cycle search: 0 new, 1 on the path, 2 done */
} Var;

typedef struct {
	const char *id;
	const XNode *node;
	double *v;
	int n;
} Bp;

typedef struct {
	const char *file;
	Var *vars;
	int nvars;
	Map varmap;
	Bp *bps;
	int nbps;
	Map bpmap;
	const XNode **gts;    /* top-level griddedTableDefs */
	int ngts;
	Map gtmap;
	Map names;            /* block names taken */
	RawBlock *blocks;
	int nblocks, capb;
	RawLine *lines;
	int nlines, capl;
	const char **notes;
	int internal;         /* every other variable an Outport too */
	int nerr;
} Dml;

static Loc
at(const Dml *D, const XNode *n)
{
	Loc l;
	l.file = D->file;
	l.line = n ? n->loc.line : 0;
	return l;
}

static void
error(Dml *D, const XNode *n, const char *fmt, ...)
{
	va_list ap;
	Buf b = {0};
	va_start(ap, fmt);
	buf_vprintf(&b, fmt, ap);
	va_end(ap);
	diag_error(at(D, n), "%s", b.s);
	free(b.s);
	D->nerr++;
}

static const char *
attr(const XNode *n, const char *name)
{
	int i;
	for (i = 0; i < n->nattrs; i++)
		if (strcmp(n->attrs[i].name, name) == 0)
			return n->attrs[i].value;
	return NULL;
}

static int
is(const XNode *n, const char *name)
{
	return n->kind == XN_ELEMENT && strcmp(n->name, name) == 0;
}

/* The first child element named name, or NULL. */
static const XNode *
child(const XNode *n, const char *name)
{
	int i;
	for (i = 0; i < n->nkids; i++)
		if (is(&n->kids[i], name))
			return &n->kids[i];
	return NULL;
}

/* The element children of n into kids (at most max); returns how many
 * there are (perhaps more than max). */
static int
elements(const XNode *n, const XNode **kids, int max)
{
	int i, k = 0;
	for (i = 0; i < n->nkids; i++)
		if (n->kids[i].kind == XN_ELEMENT) {
			if (k < max)
				kids[k] = &n->kids[i];
			k++;
		}
	return k;
}

/* The text of n without its leading and trailing blanks. */
static const char *
trimmed(const XNode *n)
{
	const char *s = n->text ? n->text : "";
	size_t len;
	while (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r')
		s++;
	len = strlen(s);
	while (len > 0 && strchr(" \t\n\r", s[len - 1]))
		len--;
	return xstrndup(s, len);
}

/* Reports every child element of n that is not in the NULL-ended list
 * ok; returns how many. */
static int
onlykids(Dml *D, const XNode *n, const char *const *ok)
{
	int i, j, bad = 0;
	for (i = 0; i < n->nkids; i++) {
		const XNode *c = &n->kids[i];
		if (c->kind != XN_ELEMENT)
			continue;
		for (j = 0; ok[j] && strcmp(ok[j], c->name) != 0; j++)
			;
		if (!ok[j] && strncmp(c->name, "ungriddedTable", 14) == 0) {
			error(D, c, "DAVE-ML element '%s' is not supported: blockc's "
			      "tables are gridded (docs/daveml.md)", c->name);
			bad++;
		} else if (!ok[j]) {
			error(D, c, "DAVE-ML element '%s' in '%s' is not supported "
			      "(docs/daveml.md)", c->name, n->name);
			bad++;
		}
	}
	return bad;
}

/* Parses a number as DAVE-ML writes one ("-.083", "10.", "1e3").  Returns
 * 1 and sets *v, or 0. */
static int
number(const char *s, double *v)
{
	char *end;
	errno = 0;
	*v = strtod(s, &end);
	return end != s && !*end && errno != ERANGE && isfinite(*v);
}

/* The numbers of a bpVals or dataTable: separated by commas and blanks.
 * Sets *out and returns their count, or -1 after reporting. */
static int
numbers(Dml *D, const XNode *n, double **out)
{
	const char *s = n->text ? n->text : "";
	int cap = 16, k = 0;
	double *v = xalloc((size_t)cap * sizeof *v);

	for (;;) {
		const char *e;
		char *word;
		while (*s && strchr(" \t\n\r,", *s))
			s++;
		if (!*s)
			break;
		for (e = s; *e && !strchr(" \t\n\r,", *e); e++)
			;
		if (k == BLOCKC_MAX_VALUE) {
			error(D, n, "'%s' holds more than %d numbers, the limit of a "
			      "parameter value", n->name, BLOCKC_MAX_VALUE);
			return -1;
		}
		word = xstrndup(s, (size_t)(e - s));
		if (k == cap) {
			v = xrealloc_arr(v, (size_t)cap, (size_t)cap * 2, sizeof *v);
			cap *= 2;
		}
		if (!number(word, &v[k])) {
			error(D, n, "'%s' in '%s' is not a finite number", word, n->name);
			return -1;
		}
		k++;
		s = e;
	}
	*out = v;
	return k;
}

/* ---- names and blocks ---------------------------------------------------- */

/* A block name made from base, a C identifier that no other block of the
 * model has: other characters become '_', a leading digit or a keyword
 * gets a 'v_' prefix, a taken name a suffix _2, _3, ... */
static const char *
uniq(Dml *D, const char *base)
{
	char *s = xstrdup(*base ? base : "v"), *t;
	int i, k;

	for (i = 0; s[i]; i++)
		if (!(s[i] == '_' || (s[i] >= 'a' && s[i] <= 'z') ||
		      (s[i] >= 'A' && s[i] <= 'Z') || (s[i] >= '0' && s[i] <= '9')))
			s[i] = '_';
	if (!is_identifier(s))
		s = xprintf("v_%s", s);
	for (t = s, k = 2; map_get(&D->names, t, strlen(t)) >= 0; k++)
		t = xprintf("%s_%d", s, k);
	map_put(&D->names, t, 1);
	return t;
}

/* Appends a block with up to two attributes, k1=v1 and k2=v2 (a NULL
 * name: none). */
static RawBlock *
block(Dml *D, const XNode *at_, const char *type, const char *name,
      const char *k1, const char *v1, const char *k2, const char *v2)
{
	RawBlock *b;

	if (D->nblocks == D->capb) {
		int cap = D->capb ? 2 * D->capb : 64;
		D->blocks = xrealloc_arr(D->blocks, (size_t)D->capb, (size_t)cap,
		                         sizeof *D->blocks);
		D->notes = xrealloc_arr(D->notes, (size_t)D->capb, (size_t)cap,
		                        sizeof *D->notes);
		D->capb = cap;
	}
	b = &D->blocks[D->nblocks++];
	b->type = type;
	b->name = name;
	b->loc = at(D, at_);
	b->attrs = xalloc(2 * sizeof *b->attrs);
	if (k1) {
		b->attrs[b->nattrs].name = k1;
		b->attrs[b->nattrs++].value = v1;
	}
	if (k2) {
		b->attrs[b->nattrs].name = k2;
		b->attrs[b->nattrs++].value = v2;
	}
	return b;
}

static void
line(Dml *D, const XNode *at_, const char *from, const char *to, int port)
{
	RawLine *l;
	if (D->nlines == D->capl) {
		int cap = D->capl ? 2 * D->capl : 64;
		D->lines = xrealloc_arr(D->lines, (size_t)D->capl, (size_t)cap,
		                        sizeof *D->lines);
		D->capl = cap;
	}
	l = &D->lines[D->nlines++];
	l->from = from;
	l->to = xprintf("%s:%d", to, port);
	l->loc = at(D, at_);
}

static const char *
num(double v)
{
	Buf b = {0};
	char *s;
	buf_num(&b, v);
	s = xstrdup(b.s);
	free(b.s);
	return s;
}

static const char *
vector(const double *v, int n)
{
	Buf b = {0};
	char *s;
	int i;
	buf_putc(&b, '[');
	for (i = 0; i < n; i++) {
		if (i)
			buf_putc(&b, ' ');
		buf_num(&b, v[i]);
	}
	buf_putc(&b, ']');
	s = xstrdup(b.s);
	free(b.s);
	return s;
}

/* ---- MathML -------------------------------------------------------------- */

typedef struct {
	const char *mathml, *fn;  /* fn: the expr function; NULL for an operator */
	int nargs;                /* -1: any number, at least 1 */
} Op;

static const Op arith_ops[] = {
	{"plus", NULL, -1}, {"minus", NULL, -1}, {"times", NULL, -1},
	{"divide", NULL, 2}, {"power", NULL, 2}, {"abs", "abs", 1},
	{"sin", "sin", 1}, {"cos", "cos", 1}, {"tan", "tan", 1},
	{"arcsin", "asin", 1}, {"arccos", "acos", 1}, {"arctan", "atan", 1},
	{"exp", "exp", 1}, {"ln", "log", 1}, {"log", "log10", 1},
	{"root", "sqrt", 1}, {"floor", "floor", 1}, {"ceiling", "ceil", 1},
	{"min", "min", -1}, {"max", "max", -1},
};

static const char *const rel_ops[][2] = {
	{"lt", "<"}, {"leq", "<="}, {"gt", ">"}, {"geq", ">="}, {"eq", "=="},
	{"neq", "~="},
};

static const char *const logic_ops[][2] = {
	{"and", "AND"}, {"or", "OR"}, {"xor", "XOR"}, {"not", "NOT"},
};

/* The constants of MathML, as expr spells them. */
static const char *const constants[][2] = {
	{"pi", "pi"}, {"exponentiale", "exp(1)"}, {"true", "1"},
	{"false", "0"}, {"notanumber", "nan"}, {"infinity", "inf"},
};

static const Op *
arithop(const XNode *n)
{
	size_t i;
	if (is(n, "csymbol")) {
		const char *u = attr(n, "definitionURL");
		static const Op atan2op = {"csymbol", "atan2", 2};
		if ((u && strlen(u) >= 6 && strcmp(u + strlen(u) - 6, "#atan2") == 0) ||
		    strcmp(trimmed(n), "atan2") == 0)
			return &atan2op;
		return NULL;
	}
	for (i = 0; i < sizeof arith_ops / sizeof *arith_ops; i++)
		if (is(n, arith_ops[i].mathml))
			return &arith_ops[i];
	return NULL;
}

static const char *
tableword(const XNode *n, const char *const (*tab)[2], size_t len)
{
	size_t i;
	for (i = 0; i < len; i++)
		if (is(n, tab[i][0]))
			return tab[i][1];
	return NULL;
}

#define WORD(n, tab) tableword((n), (tab), sizeof(tab) / sizeof *(tab))

/* An Fcn under construction: its expression and the signals it reads. */
typedef struct {
	const char **leaf;
	int nleaf, cap;
} Leaves;

static const char *signal(Dml *D, const XNode *n, const char *want,
                          const char *base);

/* The variable that ci n names, or NULL after reporting. */
static Var *
civar(Dml *D, const XNode *n)
{
	const char *id = trimmed(n);
	int k = map_get(&D->varmap, id, strlen(id));
	if (k < 0) {
		error(D, n, "<ci>%s</ci> names no variableDef", id);
		return NULL;
	}
	return &D->vars[k];
}

/* The operands of apply n (its element children after the first) into
 * args; returns their count. */
static int
operands(const XNode *n, const XNode ***args)
{
	int k = elements(n, NULL, 0);
	const XNode **all = xalloc((size_t)(k + 1) * sizeof *all);
	elements(n, all, k);
	*args = all + 1;
	return k - 1;
}

/* How tightly an expr text binds, for the parentheses of its operands. */
enum { P_ADD = 1, P_MUL, P_NEG, P_POW, P_ATOM };

/* Appends to e the expr text of arithmetic MathML n; a subterm that is
 * not arithmetic becomes an input u[k] of the Fcn, its signal made by
 * signal().  Sets *prec to how tightly the text binds (P_*).  Returns 0
 * after reporting. */
static int
arith(Dml *D, const XNode *n, Buf *e, Leaves *L, int *prec, const char *base)
{
	const char *sig = NULL, *c;
	const Op *op;
	const XNode **args = NULL, *first = NULL;
	int na, i;

	*prec = P_ATOM;
	if (is(n, "cn")) {
		double v;
		const char *t = trimmed(n);
		if (elements(n, NULL, 0) || (attr(n, "type") &&
		    strcmp(attr(n, "type"), "real") != 0 &&
		    strcmp(attr(n, "type"), "integer") != 0)) {
			error(D, n, "<cn> of type '%s' is not supported: write the "
			      "number alone", attr(n, "type") ? attr(n, "type") : "");
			return 0;
		}
		if (!number(t, &v)) {
			error(D, n, "<cn>%s</cn> is not a finite number", t);
			return 0;
		}
		buf_num(e, v);
		*prec = v < 0 || (v == 0 && signbit(v)) ? P_NEG : P_ATOM;
		return 1;
	}
	if ((c = WORD(n, constants)) != NULL) {
		buf_puts(e, c);
		return 1;
	}
	if (is(n, "apply") && elements(n, NULL, 0) >= 1) {
		elements(n, &first, 1);
		op = arithop(first);
		na = operands(n, &args);
		if (op) {
			Buf sub[64];
			int ps[64], k;
			if (na < 1 || (op->nargs > 0 && na != op->nargs) || na > 64) {
				if (is(first, "root") || is(first, "log"))
					goto qualified;
				error(D, first, "MathML '%s' applied to %d operand%s%s",
				      first->name, na, na == 1 ? "" : "s",
				      na > 64 ? " (blockc takes at most 64)" : "");
				return 0;
			}
			if (is(first, "root") || is(first, "log"))
				for (i = 0; i < na; i++)
					if (is(args[i], "degree") || is(args[i], "logbase"))
						goto qualified;
			if (is(first, "minus") && na > 2) {
				error(D, first, "MathML 'minus' applied to %d operands (it "
				      "takes 1 or 2)", na);
				return 0;
			}
			memset(sub, 0, sizeof sub);
			for (i = 0; i < na; i++)
				if (!arith(D, args[i], &sub[i], L, &ps[i], base)) {
					for (; i >= 0; i--)   /* an error: what was written */
						free(sub[i].s);
					return 0;
				}
			if (op->fn && (strcmp(op->fn, "min") == 0 ||
			               strcmp(op->fn, "max") == 0) && na > 1) {
				/* max(a, b, c) = max(max(a, b), c) */
				for (k = 1; k < na; k++)
					buf_printf(e, "%s(", op->fn);
				buf_puts(e, sub[0].s);
				for (k = 1; k < na; k++)
					buf_printf(e, ", %s)", sub[k].s);
			} else if (op->fn) {
				buf_printf(e, "%s(%s", op->fn, sub[0].s);
				for (k = 1; k < na; k++)
					buf_printf(e, ", %s", sub[k].s);
				buf_putc(e, ')');
			} else if (na == 1 && is(first, "minus")) {
				int paren = ps[0] < P_NEG;
				buf_printf(e, "-%s%s%s", paren ? "(" : "", sub[0].s,
				           paren ? ")" : "");
				*prec = P_NEG;
			} else if (na == 1) {   /* (plus a), (times a): a */
				buf_puts(e, sub[0].s);
				*prec = ps[0];
			} else {
				/* the least each operand must bind, first and later */
				int lvl = is(first, "plus") || is(first, "minus") ? P_ADD :
				          is(first, "power") ? P_POW : P_MUL;
				int need0 = lvl == P_POW ? P_ATOM : lvl;
				int need1 = is(first, "plus") ? P_ADD :
				            is(first, "minus") || is(first, "times") ?
				            P_MUL : P_NEG;
				const char *sym = is(first, "plus") ? " + " :
				                  is(first, "minus") ? " - " :
				                  is(first, "times") ? "*" :
				                  is(first, "divide") ? "/" : "^";
				for (k = 0; k < na; k++) {
					int paren = ps[k] < (k ? need1 : need0);
					buf_printf(e, "%s%s%s%s", k ? sym : "", paren ? "(" : "",
					           sub[k].s, paren ? ")" : "");
				}
				*prec = lvl;
			}
			for (i = 0; i < na; i++)
				free(sub[i].s);
			return 1;
		}
		if (na == 0 && !arithop(first) && !WORD(first, rel_ops) &&
		    !WORD(first, logic_ops) && elements(n, NULL, 0) == 1)
			return arith(D, first, e, L, prec, base);   /* (apply x) = x */
		goto leaf;
	qualified: {
			/* root with a degree, log with a logbase */
			const XNode *q = NULL, *x = NULL;
			Buf qs = {0}, xs = {0};
			int qa, xa;
			for (i = 0; i < na; i++) {
				if (is(args[i], "degree") || is(args[i], "logbase"))
					q = args[i];
				else if (!x)
					x = args[i];
			}
			if (!first)
				ICE("a qualifier outside an apply");
			if (!x || na != (q ? 2 : 1)) {
				error(D, first, "MathML '%s' takes one operand", first->name);
				return 0;
			}
			if (!q) {
				if (!arith(D, x, &xs, L, &xa, base))
					return 0;
				buf_printf(e, "%s(%s)", is(first, "root") ? "sqrt" : "log10",
				           xs.s);
				free(xs.s);
				return 1;
			}
			{
				const XNode *qv[2];
				if (elements(q, qv, 2) != 1) {
					error(D, q, "'%s' holds one expression", q->name);
					return 0;
				}
				if (!arith(D, qv[0], &qs, L, &qa, base) ||
				    !arith(D, x, &xs, L, &xa, base))
					return 0;
			}
			if (is(first, "root")) {
				buf_printf(e, "%s%s%s^(1/%s%s%s)", xa < P_ATOM ? "(" : "",
				           xs.s, xa < P_ATOM ? ")" : "", qa < P_NEG ? "(" : "",
				           qs.s, qa < P_NEG ? ")" : "");
				*prec = P_POW;
			} else {
				buf_printf(e, "log(%s)/log(%s)", xs.s, qs.s);
				*prec = P_MUL;
			}
			free(qs.s);
			free(xs.s);
			return 1;
		}
	}
leaf:
	if (is(n, "ci")) {
		Var *v = civar(D, n);
		if (!v)
			return 0;
		sig = v->block;
	} else if (!(sig = signal(D, n, NULL, base)))
		return 0;
	for (i = 0; i < L->nleaf && strcmp(L->leaf[i], sig) != 0; i++)
		;
	if (i == L->nleaf) {
		if (L->nleaf == L->cap) {
			int cap = L->cap ? 2 * L->cap : 8;
			L->leaf = xrealloc_arr(L->leaf, (size_t)L->cap, (size_t)cap,
			                       sizeof *L->leaf);
			L->cap = cap;
		}
		L->leaf[L->nleaf++] = sig;
	}
	buf_printf(e, "u[%d]", i + 1);
	return 1;
}

/* A block that passes signal from on, named want: Fcn u. */
static const char *
alias(Dml *D, const XNode *n, const char *from, const char *want)
{
	block(D, n, "Fcn", want, "expr", "u", NULL, NULL);
	line(D, n, from, want, 1);
	return want;
}

/* The block whose output is the value of MathML expression n, named
 * want (or a fresh name from base when want is NULL: an existing
 * variable's block may be returned then).  NULL after reporting. */
static const char *
signal(Dml *D, const XNode *n, const char *want, const char *base)
{
	const char *w, *s;
	const XNode *first = NULL;
	int i;

	if (is(n, "math") || (is(n, "apply") && elements(n, NULL, 0) == 1)) {
		const XNode *kids[2];
		if (elements(n, kids, 2) != 1) {
			error(D, n, "'%s' holds one expression", n->name);
			return NULL;
		}
		if (is(n, "apply") && (arithop(kids[0]) || WORD(kids[0], rel_ops) ||
		                       WORD(kids[0], logic_ops))) {
			error(D, kids[0], "MathML '%s' applied to no operands",
			      kids[0]->name);
			return NULL;
		}
		return signal(D, kids[0], want, base);
	}
	if (is(n, "ci")) {
		Var *v = civar(D, n);
		if (!v)
			return NULL;
		return want ? alias(D, n, v->block, want) : v->block;
	}
	if (is(n, "apply"))
		elements(n, &first, 1);
	if (first && ((w = WORD(first, rel_ops)) != NULL ||
	              (w = WORD(first, logic_ops)) != NULL)) {
		const XNode **args;
		int na = operands(n, &args), rel = WORD(first, rel_ops) != NULL;
		const char *name = want ? want : uniq(D, xprintf("%s_%s", base,
		                                               first->name));
		const char **in;
		if ((rel && na != 2) || (!rel && na < 1) ||
		    (is(first, "not") && na != 1)) {
			error(D, first, "MathML '%s' applied to %d operand%s",
			      first->name, na, na == 1 ? "" : "s");
			return NULL;
		}
		in = xalloc((size_t)na * sizeof *in);
		for (i = 0; i < na; i++)
			if (!(in[i] = signal(D, args[i], NULL, base)))
				return NULL;
		if (rel)
			block(D, first, "RelationalOperator", name, "operator", w, NULL,
			      NULL);
		else
			block(D, first, "Logic", name, "operator",
			      na == 1 && !is(first, "not") ? "OR" : w, "inputs",
			      xprintf("%d", na));
		for (i = 0; i < na; i++)
			line(D, first, in[i], name, i + 1);
		return name;
	}
	if (is(n, "piecewise")) {
		int nk = elements(n, NULL, 0), np = 0, k;
		const XNode **all = xalloc((size_t)(nk + 1) * sizeof *all);
		const char *rest = NULL, *name;
		elements(n, all, nk);
		for (i = 0; i < nk; i++) {
			if (is(all[i], "piece"))
				np++;
			else if (!is(all[i], "otherwise") || i != nk - 1) {
				error(D, all[i], "'%s' in 'piecewise': only 'piece' "
				      "elements and a last 'otherwise' belong there",
				      all[i]->name);
				return NULL;
			}
		}
		if (np == 0) {
			error(D, n, "'piecewise' without a 'piece'");
			return NULL;
		}
		if (np < nk) {
			const XNode *ov[2];
			if (elements(all[nk - 1], ov, 2) != 1) {
				error(D, all[nk - 1], "'otherwise' holds one expression");
				return NULL;
			}
			if (!(rest = signal(D, ov[0], NULL, base)))
				return NULL;
		} else {
			/* no otherwise: the value is undefined, NaN */
			rest = uniq(D, xprintf("%s_none", base));
			block(D, n, "Constant", rest, "value", "nan", NULL, NULL);
		}
		for (k = np - 1; k >= 0; k--) {
			const XNode *pv[3];
			const char *val, *cond;
			if (elements(all[k], pv, 3) != 2) {
				error(D, all[k], "'piece' holds a value and a condition");
				return NULL;
			}
			if (!(val = signal(D, pv[0], NULL, base)) ||
			    !(cond = signal(D, pv[1], NULL, base)))
				return NULL;
			name = k == 0 && want ? want : uniq(D, xprintf("%s_piece%d",
			                                               base, k + 1));
			block(D, all[k], "Switch", name, "criteria", "u2~=0", NULL, NULL);
			line(D, all[k], val, name, 1);
			line(D, all[k], cond, name, 2);
			line(D, all[k], rest, name, 3);
			rest = name;
		}
		return rest;
	}
	if (is(n, "cn") || WORD(n, constants) || (first && arithop(first))) {
		Buf e = {0};
		Leaves L = {0};
		int prec;
		const char *name;
		if (!arith(D, n, &e, &L, &prec, base))
			return NULL;
		name = want ? want : uniq(D, xprintf("%s_%s", base,
		                          L.nleaf ? "fcn" : "const"));
		if (L.nleaf == 0)
			block(D, n, "Constant", name, "value", xstrdup(e.s), NULL, NULL);
		else {
			block(D, n, "Fcn", name, "expr", xstrdup(e.s), NULL, NULL);
			if (L.nleaf == 1)
				line(D, n, L.leaf[0], name, 1);
			else {
				const char *mux = uniq(D, xprintf("%s_in", name));
				block(D, n, "Mux", mux, "inputs", xprintf("%d", L.nleaf),
				      NULL, NULL);
				for (i = 0; i < L.nleaf; i++)
					line(D, n, L.leaf[i], mux, i + 1);
				line(D, n, mux, name, 1);
			}
		}
		free(e.s);
		return name;
	}
	s = first ? first->name : n->name;
	error(D, first ? first : n, "MathML element '%s' is not supported "
	      "(docs/daveml.md lists what is)", s);
	return NULL;
}

/* ---- reading the model --------------------------------------------------- */

static const char *const var_kids[] = {
	"description", "provenance", "provenanceRef", "calculation", "isInput",
	"isControl", "isDisturbance", "isState", "isStateDeriv", "isOutput",
	"isStdAIAA", "uncertainty", NULL
};

static double
limit(Dml *D, const XNode *n, const char *name, double dflt)
{
	const char *s = attr(n, name);
	double v;
	if (!s)
		return dflt;
	if (!number(trimmed(&(XNode){.text = s}), &v)) {
		error(D, n, "%s=\"%s\" is not a finite number", name, s);
		return dflt;
	}
	return v;
}

static void
readvar(Dml *D, const XNode *n)
{
	Var *v = &D->vars[D->nvars];
	const char *id = attr(n, "varID");
	const XNode *calc = child(n, "calculation");

	onlykids(D, n, var_kids);
	if (!id) {
		error(D, n, "variableDef without a varID");
		return;
	}
	if (map_get(&D->varmap, id, strlen(id)) >= 0) {
		error(D, n, "duplicate varID '%s'", id);
		diag_note(at(D, D->vars[map_get(&D->varmap, id, strlen(id))].def),
		          "'%s' was first defined here", id);
		return;
	}
	v->id = id;
	v->vname = attr(n, "name") ? attr(n, "name") : id;
	v->units = attr(n, "units");
	v->def = n;
	v->init = attr(n, "initialValue");
	v->input = child(n, "isInput") != NULL;
	v->output = child(n, "isOutput") != NULL;
	v->lo = limit(D, n, "minValue", -INFINITY);
	v->hi = limit(D, n, "maxValue", INFINITY);
	if (v->lo > v->hi)
		error(D, n, "variable '%s' has minValue %g above its maxValue %g",
		      id, v->lo, v->hi);
	if (calc) {
		const XNode *m = child(calc, "math"), *e[2];
		static const char *const calc_kids[] = {"math", NULL};
		onlykids(D, calc, calc_kids);
		if (!m || elements(m, e, 2) != 1)
			error(D, calc, "'calculation' holds one 'math' element with one "
			      "expression");
		else
			v->math = e[0];
	}
	if (v->init) {
		double x;
		if (!number(trimmed(&(XNode){.text = v->init}), &x))
			error(D, n, "initialValue=\"%s\" of '%s' is not a finite number",
			      v->init, id);
	}
	map_put(&D->varmap, id, D->nvars);
	D->nvars++;
}

static void
readbp(Dml *D, const XNode *n)
{
	static const char *const ok[] = {"description", "bpVals", NULL};
	const char *id = attr(n, "bpID");
	const XNode *vals = child(n, "bpVals");
	Bp *b = &D->bps[D->nbps];

	onlykids(D, n, ok);
	if (!id || !vals) {
		error(D, n, "breakpointDef needs a bpID and a 'bpVals'");
		return;
	}
	if (map_get(&D->bpmap, id, strlen(id)) >= 0) {
		error(D, n, "duplicate bpID '%s'", id);
		return;
	}
	b->id = id;
	b->node = n;
	if ((b->n = numbers(D, vals, &b->v)) < 0)
		return;
	map_put(&D->bpmap, id, D->nbps++);
}

static const char *const gt_kids[] = {
	"description", "provenance", "provenanceRef", "breakpointRefs",
	"confidenceBound", "dataTable", "uncertainty", NULL
};

/* Makes the LookupND (and the Saturations before it) that function f
 * defines, its output named want.  Returns 1, or 0 after reporting. */
static int
table(Dml *D, const XNode *f, Var *dv, const char *want)
{
	const XNode *ivr[MAX_DIMS + 1], *gt = NULL, *dt;
	const double *bp[MAX_DIMS];
	int nbp[MAX_DIMS], dims = 0, i, nv;
	long long size = 1;
	double *vals;
	const char *in[MAX_DIMS], *interp = NULL, *ext = "clip";
	int below[MAX_DIMS], above[MAX_DIMS];
	const XNode *simple = child(f, "independentVarPts");

	if (simple) {   /* DAVE-ML's simple 1-D form */
		const XNode *dep = child(f, "dependentVarPts");
		double *x;
		ivr[0] = simple;
		dims = 1;
		if (!dep) {
			error(D, f, "function with 'independentVarPts' but no "
			      "'dependentVarPts'");
			return 0;
		}
		if ((nbp[0] = numbers(D, simple, &x)) < 0 ||
		    (nv = numbers(D, dep, &vals)) < 0)
			return 0;
		bp[0] = x;
		if (child(f, "independentVarRef") || child(f, "functionDefn")) {
			error(D, f, "function mixes 'independentVarPts' with "
			      "'independentVarRef' or 'functionDefn'");
			return 0;
		}
		dt = dep;
		gt = f;
	} else {
		const XNode *fd = child(f, "functionDefn"), *ref, *bps;
		static const char *const fd_kids[] = {"griddedTableDef",
			"griddedTableRef", NULL};
		int k, nb;
		for (i = 0; i < f->nkids; i++)
			if (is(&f->kids[i], "independentVarRef")) {
				if (dims == MAX_DIMS) {
					error(D, &f->kids[i], "function of more than %d "
					      "independent variables: LookupND takes at most %d",
					      MAX_DIMS, MAX_DIMS);
					return 0;
				}
				ivr[dims++] = &f->kids[i];
			}
		if (!fd) {
			error(D, f, "function without a 'functionDefn'");
			return 0;
		}
		if (onlykids(D, fd, fd_kids))
			return 0;
		if ((ref = child(fd, "griddedTableRef")) != NULL) {
			const char *id = attr(ref, "gtID");
			int g = id ? map_get(&D->gtmap, id, strlen(id)) : -1;
			if (g < 0) {
				error(D, ref, "griddedTableRef names no griddedTableDef "
				      "'%s'", id ? id : "");
				return 0;
			}
			gt = D->gts[g];
		} else if (!(gt = child(fd, "griddedTableDef"))) {
			error(D, fd, "functionDefn without a griddedTableDef or "
			      "griddedTableRef");
			return 0;
		}
		if (onlykids(D, gt, gt_kids))
			return 0;
		if (!(bps = child(gt, "breakpointRefs")) ||
		    !(dt = child(gt, "dataTable"))) {
			error(D, gt, "griddedTableDef needs 'breakpointRefs' and a "
			      "'dataTable'");
			return 0;
		}
		nb = 0;
		for (k = 0; k < bps->nkids; k++) {
			const XNode *r = &bps->kids[k];
			const char *id;
			int b;
			if (r->kind != XN_ELEMENT)
				continue;
			if (!is(r, "bpRef")) {
				error(D, r, "'%s' in 'breakpointRefs' is not supported",
				      r->name);
				return 0;
			}
			id = attr(r, "bpID");
			if ((b = id ? map_get(&D->bpmap, id, strlen(id)) : -1) < 0) {
				error(D, r, "bpRef names no breakpointDef '%s'",
				      id ? id : "");
				return 0;
			}
			if (nb < MAX_DIMS) {
				bp[nb] = D->bps[b].v;
				nbp[nb] = D->bps[b].n;
			}
			nb++;
		}
		if (nb != dims) {
			error(D, f, "function has %d independentVarRef%s but its table "
			      "%d breakpoint set%s", dims, dims == 1 ? "" : "s", nb,
			      nb == 1 ? "" : "s");
			return 0;
		}
		if (dims == 0) {
			error(D, f, "function without an independentVarRef");
			return 0;
		}
		if ((nv = numbers(D, dt, &vals)) < 0)
			return 0;
	}
	for (i = 0; i < dims; i++)
		size *= nbp[i];
	if (size != nv) {
		error(D, dt, "the table holds %d value%s; its breakpoints make %lld",
		      nv, nv == 1 ? "" : "s", size);
		return 0;
	}
	/* interpolation and extrapolation, per dimension */
	for (i = 0; i < dims; i++) {
		const char *ip = attr(ivr[i], "interpolate");
		const char *ex = attr(ivr[i], "extrapolate");
		const char *m;
		if (!ip || strcmp(ip, "linear") == 0)
			m = "linear";
		else if (strcmp(ip, "floor") == 0)
			m = "flat";
		else if (strcmp(ip, "discrete") == 0)
			m = "nearest";
		else if (strcmp(ip, "cubicSpline") == 0)
			m = "spline";
		else {
			error(D, ivr[i], "interpolate=\"%s\" is not supported (linear, "
			      "floor, discrete and cubicSpline are)", ip);
			return 0;
		}
		if (interp && strcmp(interp, m) != 0) {
			error(D, ivr[i], "interpolate=\"%s\" differs from the other "
			      "dimensions': LookupND takes one method for all", ip);
			return 0;
		}
		interp = m;
		below[i] = ex && (strcmp(ex, "min") == 0 || strcmp(ex, "both") == 0);
		above[i] = ex && (strcmp(ex, "max") == 0 || strcmp(ex, "both") == 0);
		if (ex && !below[i] && !above[i] && strcmp(ex, "neither") != 0) {
			error(D, ivr[i], "extrapolate=\"%s\" is not one of neither, "
			      "min, max, both", ex);
			return 0;
		}
		if ((below[i] || above[i]) && strcmp(m, "linear") != 0 &&
		    strcmp(m, "spline") != 0) {
			error(D, ivr[i], "extrapolate=\"%s\" with interpolate=\"%s\": "
			      "blockc extrapolates only the linear and spline methods",
			      ex, ip);
			return 0;
		}
		if (below[i] || above[i])
			ext = "linear";
	}
	/* the inputs, clamped where they must be */
	for (i = 0; i < dims; i++) {
		const char *id = attr(ivr[i], "varID");
		int k = id ? map_get(&D->varmap, id, strlen(id)) : -1;
		double lo, hi;
		if (k < 0) {
			error(D, ivr[i], "%s names no variableDef '%s'", ivr[i]->name,
			      id ? id : "");
			return 0;
		}
		in[i] = D->vars[k].block;
		lo = limit(D, ivr[i], "min", -INFINITY);
		hi = limit(D, ivr[i], "max", INFINITY);
		if (strcmp(ext, "linear") == 0 && !below[i] && bp[i][0] > lo)
			lo = bp[i][0];
		if (strcmp(ext, "linear") == 0 && !above[i] && bp[i][nbp[i] - 1] < hi)
			hi = bp[i][nbp[i] - 1];
		if (lo > hi) {
			error(D, ivr[i], "min %g is above max %g", lo, hi);
			return 0;
		}
		/* with the table clipping there, limits outside its
		 * breakpoints change nothing */
		if (strcmp(ext, "clip") == 0 && lo <= bp[i][0])
			lo = -INFINITY;
		if (strcmp(ext, "clip") == 0 && hi >= bp[i][nbp[i] - 1])
			hi = INFINITY;
		if (lo > -INFINITY || hi < INFINITY) {
			const char *s = uniq(D, xprintf("%s_%s", dv->block,
			                                D->vars[k].block));
			block(D, ivr[i], "Saturation", s, "upper", num(hi), "lower",
			      num(lo));
			line(D, ivr[i], in[i], s, 1);
			in[i] = s;
		}
	}
	{
		RawBlock *b = block(D, gt, "LookupND", want, "dims",
		                    xprintf("%d", dims), NULL, NULL);
		Attr *a = xalloc((size_t)(dims + 4) * sizeof *a);
		int k = 0;
		a[k].name = "dims", a[k++].value = xprintf("%d", dims);
		for (i = 0; i < dims; i++)
			a[k].name = xprintf("bp%d", i + 1), a[k++].value =
			            vector(bp[i], nbp[i]);
		a[k].name = "table", a[k++].value = vector(vals, nv);
		if (strcmp(interp, "linear") != 0)
			a[k].name = "interp", a[k++].value = interp;
		if (strcmp(ext, "clip") != 0)
			a[k].name = "extrap", a[k++].value = ext;
		b->attrs = a;
		b->nattrs = k;
	}
	for (i = 0; i < dims; i++)
		line(D, ivr[i], in[i], want, i + 1);
	return 1;
}

static void
push(int **out, int *nout, int *cap, int k)
{
	if (*nout == *cap) {
		int c = *cap ? 2 * *cap : 8;
		*out = xrealloc_arr(*out, (size_t)*cap, (size_t)c, sizeof **out);
		*cap = c;
	}
	(*out)[(*nout)++] = k;
}

/* Appends to out the variables that MathML n reads. */
static void
deps(Dml *D, const XNode *n, int **out, int *nout, int *cap)
{
	int i;
	if (is(n, "ci")) {
		const char *id = trimmed(n);
		int k = map_get(&D->varmap, id, strlen(id));
		if (k >= 0)
			push(out, nout, cap, k);
		return;
	}
	for (i = 0; i < n->nkids; i++)
		if (n->kids[i].kind == XN_ELEMENT)
			deps(D, &n->kids[i], out, nout, cap);
}

/* Sets out to the variables that variable v's definition reads. */
static void
vardeps(Dml *D, const Var *v, int **out, int *nout, int *cap)
{
	int i;
	*nout = 0;
	if (v->input)
		return;
	if (v->math)
		deps(D, v->math, out, nout, cap);
	else if (v->fn)
		for (i = 0; i < v->fn->nkids; i++) {
			const XNode *r = &v->fn->kids[i];
			const char *id;
			int k;
			if (!(is(r, "independentVarRef") || is(r, "independentVarPts")))
				continue;
			id = attr(r, "varID");
			if (id && (k = map_get(&D->varmap, id, strlen(id))) >= 0)
				push(out, nout, cap, k);
		}
}

/* Reports a cycle among the variables' definitions, one note per
 * variable on it; returns 1 if there is one.  Depth-first, with an
 * explicit stack: a long chain of definitions costs no C stack. */
static int
cycles(Dml *D)
{
	int *stack = xalloc((size_t)D->nvars * sizeof *stack + sizeof *stack);
	int *next = xalloc((size_t)D->nvars * sizeof *next + sizeof *next);
	int **dl = xalloc((size_t)D->nvars * sizeof *dl + sizeof *dl);
	int *dn = xalloc((size_t)D->nvars * sizeof *dn + sizeof *dn);
	int s, i;

	for (i = 0; i < D->nvars; i++) {
		int cap = 0;
		dl[i] = NULL;
		vardeps(D, &D->vars[i], &dl[i], &dn[i], &cap);
	}
	for (s = 0; s < D->nvars; s++) {
		int sp = 0;
		if (D->vars[s].mark)
			continue;
		stack[sp++] = s;
		next[s] = 0;
		D->vars[s].mark = 1;
		while (sp > 0) {
			int v = stack[sp - 1];
			if (next[v] < dn[v]) {
				int w = dl[v][next[v]++];
				if (D->vars[w].mark == 1) {
					int k;
					error(D, D->vars[w].def, "variableDef '%s' depends on "
					      "itself", D->vars[w].id);
					for (k = sp - 1; k >= 0 && stack[k] != w; k--)
						;
					for (k = k < 0 ? 0 : k; k < sp; k++)
						diag_note(at(D, D->vars[stack[k]].def), "'%s' reads "
						          "'%s'", D->vars[stack[k]].id,
						          k + 1 < sp ? D->vars[stack[k + 1]].id :
						          D->vars[w].id);
					return 1;
				}
				if (D->vars[w].mark == 0) {
					D->vars[w].mark = 1;
					next[w] = 0;
					stack[sp++] = w;
				}
			} else {
				D->vars[v].mark = 2;
				sp--;
			}
		}
	}
	return 0;
}

static const char *
note(const Var *v, const char *role)
{
	return xprintf("%s%s%s: %s, %s", role, *role ? " " : "", v->id, v->vname,
	               v->units ? v->units : "no units given");
}

/* Translates the DAVEfunc document root. */
static DavemlModel *
translate(Dml *D, const XNode *root)
{
	static const char *const top[] = {
		"fileHeader", "variableDef", "breakpointDef", "griddedTableDef",
		"function", "checkData", NULL
	};
	DavemlModel *m = xalloc(sizeof *m);
	int i, nin = 0, nout = 0, nv = 0, nb = 0, ng = 0;

	if (!is(root, "DAVEfunc")) {
		error(D, root, "the root element is '%s', not DAVEfunc: not a "
		      "DAVE-ML model", root->name);
		return NULL;
	}
	if (child(root, "fileHeader"))
		m->name = attr(child(root, "fileHeader"), "name");
	onlykids(D, root, top);
	for (i = 0; i < root->nkids; i++) {
		nv += is(&root->kids[i], "variableDef");
		nb += is(&root->kids[i], "breakpointDef");
		ng += is(&root->kids[i], "griddedTableDef");
	}
	D->vars = xalloc((size_t)nv * sizeof *D->vars + 1);
	D->bps = xalloc((size_t)nb * sizeof *D->bps + 1);
	D->gts = xalloc((size_t)ng * sizeof *D->gts + 1);
	for (i = 0; i < root->nkids; i++) {
		const XNode *c = &root->kids[i];
		if (is(c, "variableDef"))
			readvar(D, c);
		else if (is(c, "breakpointDef"))
			readbp(D, c);
		else if (is(c, "griddedTableDef")) {
			const char *id = attr(c, "gtID");
			if (!id)
				error(D, c, "top-level griddedTableDef without a gtID");
			else if (map_get(&D->gtmap, id, strlen(id)) >= 0)
				error(D, c, "duplicate gtID '%s'", id);
			else {
				map_put(&D->gtmap, id, D->ngts);
				D->gts[D->ngts++] = c;
			}
		}
	}
	/* which function defines each variable */
	for (i = 0; i < root->nkids; i++) {
		const XNode *f = &root->kids[i], *dep;
		static const char *const fn_kids[] = {
			"description", "provenance", "provenanceRef", "independentVarPts",
			"dependentVarPts", "independentVarRef", "dependentVarRef",
			"functionDefn", NULL
		};
		const char *id;
		int k;
		if (!is(f, "function"))
			continue;
		onlykids(D, f, fn_kids);
		dep = child(f, "dependentVarRef");
		if (!dep)
			dep = child(f, "dependentVarPts");
		id = dep ? attr(dep, "varID") : NULL;
		if ((k = id ? map_get(&D->varmap, id, strlen(id)) : -1) < 0) {
			error(D, dep ? dep : f, "function's dependent variable '%s' "
			      "has no variableDef", id ? id : "");
			continue;
		}
		if (D->vars[k].fn || D->vars[k].math || D->vars[k].input) {
			error(D, f, "variable '%s' is defined twice: by this function "
			      "and by its %s", id, D->vars[k].fn ? "function" :
			      D->vars[k].math ? "calculation" : "isInput");
			continue;
		}
		D->vars[k].fn = f;
	}
	for (i = 0; i < D->nvars; i++) {
		Var *v = &D->vars[i];
		if (v->input && v->math)
			error(D, v->def, "input variable '%s' has a calculation", v->id);
		else if (!v->input && !v->math && !v->fn && !v->init)
			error(D, v->def, "variable '%s' has no value: no isInput, "
			      "initialValue, calculation or function", v->id);
	}
	if (D->nerr || cycles(D))
		return NULL;
	/* names first: the Outports after the outputs' names (what a trace
	 * of import-dml's diagram calls its columns), then every variable's
	 * block after its varID */
	for (i = 0; i < D->nvars; i++)
		if (D->vars[i].output)
			D->vars[i].outport = uniq(D, D->vars[i].vname);
		else if (D->internal && !D->vars[i].input)
			D->vars[i].outport = uniq(D, D->vars[i].id);
	for (i = 0; i < D->nvars; i++)
		D->vars[i].block = uniq(D, D->vars[i].id);
	for (i = 0; i < D->nvars; i++) {
		Var *v = &D->vars[i];
		if (v->input) {
			v->inport = v->block;
			if (v->lo > -INFINITY || v->hi < INFINITY)
				v->block = uniq(D, xprintf("%s_limited", v->id));
		}
	}
	for (i = 0; i < D->nvars; i++) {
		Var *v = &D->vars[i];
		if (v->input) {
			block(D, v->def, "Inport", v->inport, "port",
			      xprintf("%d", ++nin), NULL, NULL);
			D->notes[D->nblocks - 1] = note(v, "input");
		}
	}
	for (i = 0; i < D->nvars && !D->nerr; i++) {
		Var *v = &D->vars[i];
		int lim = v->lo > -INFINITY || v->hi < INFINITY;
		const char *want = lim && !v->input ?
		                   uniq(D, xprintf("%s_value", v->block)) : v->block;
		int first = D->nblocks;
		if (v->input) {
			if (!lim)
				continue;
			want = v->inport;
		} else if (v->math) {
			if (!signal(D, v->math, want, v->block))
				break;
		} else if (v->fn) {
			if (!table(D, v->fn, v, want))
				break;
		} else
			block(D, v->def, "Constant", want, "value", v->init, NULL, NULL);
		if (lim) {
			block(D, v->def, "Saturation", v->block, "upper", num(v->hi),
			      "lower", num(v->lo));
			line(D, v->def, want, v->block, 1);
		}
		if (D->nblocks > first)
			D->notes[first] = note(v, "");
	}
	for (i = 0; i < D->nvars && !D->nerr; i++) {
		Var *v = &D->vars[i];
		if (v->outport) {
			const char *o = v->outport;
			block(D, v->def, "Outport", o, "port", xprintf("%d", ++nout),
			      NULL, NULL);
			D->notes[D->nblocks - 1] = note(v, v->output ? "output" :
			                                 "internal");
			line(D, v->def, v->block, o, 1);
		}
	}
	if (D->nerr)
		return NULL;
	m->sys.blocks = D->blocks;
	m->sys.nblocks = D->nblocks;
	m->sys.lines = D->lines;
	m->sys.nlines = D->nlines;
	m->sys.loc = at(D, root);
	m->notes = D->notes;
	for (i = 0; i < D->nblocks; i++)   /* for the generated code's comments */
		D->blocks[i].note = D->notes[i];
	m->ninputs = nin;
	m->noutputs = nout;
	return m;
}

DavemlModel *
daveml_read(const char *path, int internal)
{
	XNode *doc = xml_read_data(path);
	Dml *D;
	int i;

	if (!doc)
		return NULL;
	D = xalloc(sizeof *D);
	D->file = path;
	D->internal = internal;
	for (i = 0; i < doc->nkids; i++)
		if (doc->kids[i].kind == XN_ELEMENT)
			return translate(D, &doc->kids[i]);
	diag_error(at(D, NULL), "empty document");
	return NULL;
}

/* The path of file as seen from the directory of diagram path dpath. */
static const char *
besides(const char *dpath, const char *file)
{
	const char *slash = strrchr(dpath, '/');
	if (file[0] == '/' || !slash)
		return file;
	return xprintf("%.*s/%s", (int)(slash - dpath), dpath, file);
}

static int
expand(const Diagram *d, System *s)
{
	int i, ok = 1;
	for (i = 0; i < s->nblocks; i++) {
		RawBlock *b = &s->blocks[i];
		const char *file;
		if (b->sub) {
			ok &= expand(d, b->sub);
			continue;
		}
		if (strcmp(b->type, "DaveML") != 0 || !(file = raw_attr(b, "file")))
			continue;   /* check.c reports a missing file */
		{
			DavemlModel *m = daveml_read(besides(d->file, file), 0);
			if (!m) {
				diag_note(b->loc, "in the model of DaveML block '%s'",
				          b->name);
				ok = 0;
				continue;
			}
			b->sub = &m->sys;
			b->sub->name = b->name;
		}
	}
	return ok;
}

int
daveml_expand(Diagram *d)
{
	return expand(d, &d->root);
}

/* A DaveML block is always a subsystem by the time blocks are made. */
static int
daveml_never(Block *b)
{
	diag_error(b->loc, "DaveML block '%s': its model was not read",
	           b->path);
	return 0;
}

const BlockOps bk_ops_DAVEML = {
	.ports = daveml_never,
};
