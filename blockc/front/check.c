/*
 * check.c - the checks that need only the diagram as read: names, block
 * types, parameter names, and that every line names blocks that exist.
 *
 * It reports every error it finds before returning, so a user sees all of
 * a file's naming and wiring mistakes at once.  What needs values (port
 * counts, widths, ranges) is left to elaborate.c, which evaluates them.
 * Names must be C identifiers (and not C keywords) because they become the
 * names of struct fields and locals in the generated code.
 */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"

static const char *const keywords[] = {
	"auto", "break", "case", "char", "const", "continue", "default", "do",
	"double", "else", "enum", "extern", "float", "for", "goto", "if",
	"inline", "int", "long", "register", "restrict", "return", "short",
	"signed", "sizeof", "static", "struct", "switch", "typedef", "union",
	"unsigned", "void", "volatile", "while", "_Bool", "_Complex",
	"_Imaginary",
};

static int
isletter(int c)
{
	return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

int
is_identifier(const char *s)
{
	size_t i;
	if (!s || !isletter(s[0]))
		return 0;
	for (i = 1; s[i]; i++)
		if (!isletter(s[i]) && !(s[i] >= '0' && s[i] <= '9'))
			return 0;
	for (i = 0; i < sizeof keywords / sizeof *keywords; i++)
		if (strcmp(s, keywords[i]) == 0)
			return 0;
	return 1;
}

static void
checkname(const char *what, const char *name, Loc loc)
{
	if (!is_identifier(name))
		diag_error(loc, "invalid %s name '%s': names are C identifiers "
		           "(letters, digits, '_', not starting with a digit, "
		           "not a C keyword)", what, name ? name : "");
}

static void
checkend(const Map *names, const RawLine *l, const char *end,
         const char *which)
{
	const char *colon = strchr(end, ':');
	size_t len = colon ? (size_t)(colon - end) : strlen(end);

	if (colon) {
		const char *q = colon + 1;
		int number = *q >= '0' && *q <= '9';
		if (number ? strspn(q, "0123456789") != strlen(q) || *q == '0' ||
		             strlen(q) > 7
		           : !is_identifier(q)) {
			diag_error(l->loc, "bad port in %s=\"%s\": expected "
			           "'block', 'block:N' with 1 <= N <= 9999999, or "
			           "'block:NAME' (a port of a subsystem or DaveML block "
			           "by its Inport's or Outport's name)", which, end);
			return;
		}
	}
	if (map_get(names, end, len) < 0)
		diag_error(l->loc, "line %s missing block '%.*s'",
		           strcmp(which, "from") == 0 ? "from" : "to",
		           (int)len, end);
}

/* Edit distance between a and b, ignoring case: insertions, deletions,
 * substitutions and swaps of neighbours (optimal string alignment), for
 * names up to 32 characters: enough to suggest a block type. */
static int
distance(const char *a, const char *b)
{
	int d[33][33], i, j;
	int n = (int)strlen(a), m = (int)strlen(b);

	if (n > 32 || m > 32)
		return 99;
	for (i = 0; i <= n; i++)
		d[i][0] = i;
	for (j = 0; j <= m; j++)
		d[0][j] = j;
	for (i = 1; i <= n; i++)
		for (j = 1; j <= m; j++) {
			int c = tolower((unsigned char)a[i - 1]) !=
			        tolower((unsigned char)b[j - 1]);
			int v = d[i - 1][j - 1] + c;
			if (d[i - 1][j] + 1 < v)
				v = d[i - 1][j] + 1;
			if (d[i][j - 1] + 1 < v)
				v = d[i][j - 1] + 1;
			if (i > 1 && j > 1 && tolower((unsigned char)a[i - 1]) ==
			    tolower((unsigned char)b[j - 2]) &&
			    tolower((unsigned char)a[i - 2]) ==
			    tolower((unsigned char)b[j - 1]) && d[i - 2][j - 2] + 1 < v)
				v = d[i - 2][j - 2] + 1;   /* two letters swapped */
			d[i][j] = v;
		}
	return d[n][m];
}

/* Simulink block types that blockc knows and refuses, with the reason
 * and the way around it: no placeable kind, no blocks.def line. */
static const struct {
	const char *type, *why, *fix;
} refused[] = {
	{"AlgebraicConstraint", "it makes its output z whatever drives its "
	 "input f(z) to 0, an algebraic equation; blockc's generated code "
	 "integrates ordinary differential equations with explicit fixed-step "
	 "methods and has no DAE solver to find z at every step",
	 "solve f(z) = 0 for z and write z as blocks (a Fcn), or let a fast "
	 "stable state settle it: an Integrator with z' = -k*f(z), k large "
	 "against the model's dynamics and small enough for the step"},
};

static void
checkblock(const RawBlock *b, const char *path)
{
	int kind, i, j, n;
	const ParamSpec *ps;

	kind = block_kind(b->type);
	if (kind == BK_SUBSYSTEM && !b->sub) {
		diag_error(b->loc, "block '%s' has type Subsystem: write a "
		           "<subsystem> element instead", path);
		return;
	}
	for (j = 0; kind < 0 && j < (int)(sizeof refused / sizeof *refused);
	     j++)
		if (strcmp(b->type, refused[j].type) == 0) {
			diag_error(b->loc, "%s is not supported: %s", b->type,
			           refused[j].why);
			diag_note(b->loc, "%s", refused[j].fix);
			return;
		}
	if (kind < 0) {
		/* a near miss (3 edits, less than half the name) is suggested */
		int best = -1, bestd = 4;
		for (j = 0; j < BK_NKINDS; j++) {
			int d = distance(b->type, block_type(j));
			if (j != BK_SUBSYSTEM && d < bestd &&
			    2 * d < (int)strlen(b->type)) {
				best = j;
				bestd = d;
			}
		}
		diag_error(b->loc, "unknown block type '%s' for block '%s'",
		           b->type, path);
		if (best >= 0)
			diag_note(b->loc, "did you mean '%s'?", block_type(best));
		else
			diag_note(b->loc, "docs/blocks.md lists the block types");
		return;
	}
	n = block_params(kind, &ps);
	for (i = 0; i < b->nattrs; i++) {
		if (strcmp(b->attrs[i].name, "partition") == 0 ||
		    strcmp(b->attrs[i].name, "sample") == 0)
			continue;   /* where and when it runs: every block has them */
		if (block_param_index(kind, b->attrs[i].name) < 0) {
			Buf known = {0};
			for (j = 0; j < n; j++)
				buf_printf(&known, "%s%s", j ? ", " : "", ps[j].name);
			diag_error(b->loc, "unknown parameter '%s' for %s block '%s'",
			           b->attrs[i].name, b->type, path);
			if (n)
				diag_note(b->loc, "%s takes: %s", b->type, known.s);
			else
				diag_note(b->loc, "%s takes no parameters", b->type);
			free(known.s);
		}
	}
	for (j = 0; j < n; j++) {
		if (ps[j].dflt)
			continue;
		for (i = 0; i < b->nattrs; i++)
			if (strcmp(b->attrs[i].name, ps[j].name) == 0)
				break;
		if (i == b->nattrs)
			diag_error(b->loc, "%s block '%s' is missing its parameter "
			           "'%s'", b->type, path, ps[j].name);
	}
}

static void
checksystem(const System *s, const char *prefix)
{
	Map names = {0};
	int i, j;

	for (i = 0; i < s->nblocks; i++) {
		const RawBlock *b = &s->blocks[i];
		checkname("block", b->name, b->loc);
		j = map_get(&names, b->name, strlen(b->name));
		if (j >= 0) {
			diag_error(b->loc, "duplicate block name '%s'", b->name);
			diag_note(s->blocks[j].loc, "'%s' was first defined here",
			          b->name);
		} else
			map_put(&names, b->name, i);
		{
			char *path = prefix ? xprintf("%s/%s", prefix, b->name)
			                    : xstrdup(b->name ? b->name : "");
			checkblock(b, path);
			if (b->sub)
				checksystem(b->sub, path);
		}
	}
	for (i = 0; i < s->nlines; i++) {
		checkend(&names, &s->lines[i], s->lines[i].from, "from");
		checkend(&names, &s->lines[i], s->lines[i].to, "to");
	}
}

int
check_diagram(const Diagram *d)
{
	int nerr = diag_nerr, i, j;

	checkname("diagram", d->name, d->loc);
	if (d->name && (strcmp(d->name, "brt") == 0 ||
	                strncmp(d->name, "brt_", 4) == 0))
		diag_error(d->loc, "diagram name '%s' would clash with the "
		           "runtime's symbols (prefix brt_)", d->name);
	if (d->name && strlen(d->name) > NAMES_MODEL_MAX)
		diag_error(d->loc, "diagram name '%s' is longer than %d "
		           "characters: the C names made from it would pass the "
		           "63 that C99 tells apart", d->name, NAMES_MODEL_MAX);
	for (i = 0; i < d->nparams; i++) {
		const RawParam *p = &d->params[i];
		checkname("parameter", p->name, p->loc);
		if (p->name && expr_reserved(p->name))
			diag_error(p->loc, "parameter name '%s' is reserved: it is a "
			           "built-in constant or function of expressions",
			           p->name);
		for (j = 0; j < i && p->name; j++)
			if (d->params[j].name &&
			    strcmp(d->params[j].name, p->name) == 0) {
				diag_error(p->loc, "duplicate parameter name '%s'", p->name);
				diag_note(d->params[j].loc, "'%s' was first defined here",
				          p->name);
				break;
			}
	}
	checksystem(&d->root, NULL);
	return diag_nerr == nerr;
}
