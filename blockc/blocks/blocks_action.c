/*
 * blocks_action.c - conditional execution: the If and SwitchCase blocks,
 * whose outputs are action signals (1.0 for the one branch taken, 0.0
 * for the others), and the Merge, which gives the output of the action
 * subsystem that ran.  The ActionPort itself is an EnablePort (blocks.c)
 * that the emitters treat alike (BK_ENABLING); elaborate.c checks the
 * wiring (actions()): action signals drive ActionPorts and nothing else,
 * an ActionPort is driven by an If or SwitchCase, and every input of a
 * Merge comes from inside an action subsystem, whose action signal it
 * appends to the Merge as a hidden input after the data inputs.
 *
 * The one non-obvious choice: blockc evaluates every block at every
 * step, so a Merge cannot see which of its inputs "wrote" last, as
 * Simulink's does; it is a priority select over the action signals of
 * its inputs' subsystems instead, with memory for the steps where none
 * ran.  The If and SwitchCase keep the branch taken as memory, so that
 * they decide at major steps and hold that decision over the stages of
 * a step, as the ActionPorts they drive do (EnablePort's memory).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

static const char *const yesno[] = {"yes", "no", NULL};

/* ---- If conditions --------------------------------------------------------- */

/* A condition over the inputs u1..uN, parsed by precedence climbing:
 *
 *   or    = and { ("||" | "|") and }
 *   and   = rel { ("&&" | "&") rel }
 *   rel   = sum { ("==" | "~=" | "!=" | "<" | "<=" | ">" | ">=") sum }
 *   sum   = prod { ("+" | "-") prod }
 *   prod  = unary { ("*" | "/") unary }
 *   unary = ("-" | "+" | "~" | "!") unary | primary
 *   primary = number | "u" digits | "(" or ")"
 *
 * A comparison or a logical operator gives 1 or 0, as in MATLAB. */
enum { C_NUM, C_IN, C_NEG, C_NOT, C_BIN };

typedef struct Cond Cond;
struct Cond {
	int kind;
	const char *op;       /* C_BIN: the C operator */
	Cond *a, *b;
	double num;           /* C_NUM */
	int in;               /* C_IN: input index, 0-based */
};

typedef struct {
	const char *s, *p;
	const char *err;      /* the first error, or NULL */
	const char *at;
	int nin;
} CondParser;

static Cond *cor(CondParser *cp);

static Cond *
mk(int kind, const char *op, Cond *a, Cond *b)
{
	Cond *c = xalloc(sizeof *c);
	c->kind = kind;
	c->op = op;
	c->a = a;
	c->b = b;
	return c;
}

static void
blanks(CondParser *cp)
{
	while (*cp->p == ' ' || *cp->p == '\t' || *cp->p == '\n' || *cp->p == '\r')
		cp->p++;
}

static Cond *
cfail(CondParser *cp, const char *msg)
{
	if (!cp->err) {
		cp->err = msg;
		cp->at = cp->p;
	}
	return mk(C_NUM, NULL, NULL, NULL);
}

/* If the text at cp->p starts with tok (and, for a one-character
 * token, not with one of the two-character tokens it begins), skips it
 * and returns 1. */
static int
accept(CondParser *cp, const char *tok)
{
	size_t n = strlen(tok);
	blanks(cp);
	if (strncmp(cp->p, tok, n) != 0)
		return 0;
	if (n == 1 && cp->p[1] == '=' && strchr("<>=~!", tok[0]))
		return 0;
	if (n == 1 && (tok[0] == '|' || tok[0] == '&') && cp->p[1] == tok[0])
		return 0;
	cp->p += n;
	return 1;
}

static Cond *
primary(CondParser *cp)
{
	blanks(cp);
	if (accept(cp, "(")) {
		Cond *c = cor(cp);
		if (!accept(cp, ")"))
			return cfail(cp, "')' expected");
		return c;
	}
	if (*cp->p == 'u' && cp->p[1] >= '1' && cp->p[1] <= '9') {
		const char *q = cp->p + 1;
		long k = strtol(q, (char **)&q, 10);
		Cond *c;
		if ((*q >= 'a' && *q <= 'z') || (*q >= 'A' && *q <= 'Z') ||
		    *q == '_' || (*q >= '0' && *q <= '9'))
			return cfail(cp, "unknown name (the inputs are u1, u2, ...)");
		if (k > cp->nin)
			return cfail(cp, xprintf("u%ld, but the If has %d input%s", k,
			                         cp->nin, cp->nin == 1 ? "" : "s"));
		c = mk(C_IN, NULL, NULL, NULL);
		c->in = (int)k - 1;
		cp->p = q;
		return c;
	}
	if ((*cp->p >= '0' && *cp->p <= '9') || *cp->p == '.') {
		const char *q = cp->p;
		Cond *c;
		while (*q >= '0' && *q <= '9')
			q++;
		if (*q == '.')
			for (q++; *q >= '0' && *q <= '9'; q++)
				;
		if ((*q == 'e' || *q == 'E') &&
		    ((q[1] >= '0' && q[1] <= '9') ||
		     ((q[1] == '+' || q[1] == '-') && q[2] >= '0' && q[2] <= '9')))
			for (q += 2; *q >= '0' && *q <= '9'; q++)
				;
		if (q == cp->p + 1 && *cp->p == '.')
			return cfail(cp, "number expected");
		c = mk(C_NUM, NULL, NULL, NULL);
		c->num = strtod(xstrndup(cp->p, (size_t)(q - cp->p)), NULL);
		cp->p = q;
		return c;
	}
	if (!*cp->p)
		return cfail(cp, "unexpected end");
	if ((*cp->p >= 'a' && *cp->p <= 'z') || (*cp->p >= 'A' && *cp->p <= 'Z'))
		return cfail(cp, "unknown name (the inputs are u1, u2, ...)");
	return cfail(cp, "unexpected character");
}

static Cond *
unary(CondParser *cp)
{
	if (accept(cp, "-"))
		return mk(C_NEG, NULL, unary(cp), NULL);
	if (accept(cp, "+"))
		return unary(cp);
	if (accept(cp, "~") || accept(cp, "!"))
		return mk(C_NOT, NULL, unary(cp), NULL);
	return primary(cp);
}

/* One level of left-associative binary operators: ops[k] in the text,
 * cops[k] in C. */
static Cond *
level(CondParser *cp, Cond *(*next)(CondParser *), const char *const *ops,
      const char *const *cops)
{
	Cond *c = next(cp);
	int k;
again:
	for (k = 0; ops[k] && !cp->err; k++)
		if (accept(cp, ops[k])) {
			c = mk(C_BIN, cops[k], c, next(cp));
			goto again;
		}
	return c;
}

static Cond *
prod(CondParser *cp)
{
	static const char *const o[] = {"*", "/", NULL};
	return level(cp, unary, o, o);
}

static Cond *
sum(CondParser *cp)
{
	static const char *const o[] = {"+", "-", NULL};
	return level(cp, prod, o, o);
}

static Cond *
rel(CondParser *cp)
{
	static const char *const o[] = {"==", "~=", "!=", "<=", ">=", "<", ">", NULL};
	static const char *const c[] = {"==", "!=", "!=", "<=", ">=", "<", ">", NULL};
	return level(cp, sum, o, c);
}

static Cond *
cand(CondParser *cp)
{
	static const char *const o[] = {"&&", "&", NULL};
	static const char *const c[] = {"&&", "&&", NULL};
	return level(cp, rel, o, c);
}

static Cond *
cor(CondParser *cp)
{
	static const char *const o[] = {"||", "|", NULL};
	static const char *const c[] = {"||", "||", NULL};
	return level(cp, cand, o, c);
}

/* Parses condition text s (what: "if", "elseif 2") of If b into *out.
 * Returns 0 after reporting an error with its column. */
static int
cond_parse(const Block *b, const char *s, const char *what, int nin,
           Cond **out)
{
	CondParser cp = {0};
	cp.s = cp.p = s;
	cp.nin = nin;
	*out = cor(&cp);
	blanks(&cp);
	if (!cp.err && *cp.p)
		cfail(&cp, *cp.p == ')' ? "unbalanced ')'" : "operator expected");
	if (cp.err) {
		diag_error(b->loc, "bad condition %s of If '%s', \"%s\": %s at "
		           "column %d", what, b->path, s, cp.err,
		           (int)(cp.at - cp.s) + 1);
		return 0;
	}
	return 1;
}

/* Appends condition c as C over b's inputs, every operation bracketed. */
static void
cond_print(Emit *e, const Block *b, const Cond *c)
{
	switch (c->kind) {
	case C_NUM:
		buf_double(e->b, c->num);
		break;
	case C_IN:
		buf_puts(e->b, emit_in(e, b, c->in, 0));
		break;
	case C_NEG:
	case C_NOT:
		buf_puts(e->b, c->kind == C_NEG ? "(-" : "(!");
		cond_print(e, b, c->a);
		buf_puts(e->b, ")");
		break;
	default:
		buf_puts(e->b, "(");
		cond_print(e, b, c->a);
		buf_printf(e->b, " %s ", c->op);
		cond_print(e, b, c->b);
		buf_puts(e->b, ")");
	}
}

/* ---- If -------------------------------------------------------------------- */

/* Block.data of an If: its conditions (if, then each elseif), and
 * whether it has an else output after them. */
typedef struct {
	Cond **c;
	int n;
	int hasdefault;
} Branches;

/* Splits s at the commas outside parentheses into *n fresh strings. */
static char **
split_commas(const char *s, int *n)
{
	char **v = xalloc((strlen(s) + 2) * sizeof *v);
	const char *from = s, *p;
	int depth = 0;
	*n = 0;
	for (p = s;; p++) {
		if (*p == '(')
			depth++;
		else if (*p == ')')
			depth--;
		else if ((*p == ',' && depth == 0) || !*p) {
			v[(*n)++] = xstrndup(from, (size_t)(p - from));
			from = p + 1;
			if (!*p)
				break;
		}
	}
	return v;
}

static int
if_ports(Block *b)
{
	Branches *br = xalloc(sizeof *br);
	const char *cif = block_text(b, "if"), *celse = block_text(b, "elseif");
	char **ei = NULL;
	int nin, nei = 0, i, ok = 1, d;

	if (!bk_intparam(b, "inputs", 1, &nin) ||
	    (d = bk_word(b, "else", yesno)) < 0)
		return 0;
	if (!cif) {
		diag_error(b->loc, "If '%s' needs its condition, the 'if' "
		           "attribute (if=\"u1 > 0\")", b->path);
		return 0;
	}
	if (strspn(celse, " \t") != strlen(celse))
		ei = split_commas(celse, &nei);
	br->c = xalloc((size_t)(nei + 1) * sizeof *br->c);
	br->n = nei + 1;
	br->hasdefault = d == 0;
	ok = cond_parse(b, cif, "if", nin, &br->c[0]);
	for (i = 0; i < nei; i++)
		ok &= cond_parse(b, ei[i], xprintf("elseif %d", i + 1), nin,
		                 &br->c[i + 1]);
	if (!ok)
		return 0;
	b->data = br;
	b->nin = nin;
	b->nout = br->n + br->hasdefault;
	return 1;
}

static int
action_widths(Block *b, int force)
{
	int p;
	(void)force;
	for (p = 0; p < b->nout; p++)
		b->out_width[p] = 1;
	return 1;
}

/* The inputs are scalars; every one feeds through; the memory holds the
 * branch taken at the last major step (1-based; 0 none), which makes
 * the outputs held over the stages of a step. */
static int
action_realize(Block *b)
{
	int j;
	for (j = 0; j < b->nin; j++)
		if (b->in[j].width != 1) {
			diag_error(b->in[j].loc, "wrong vector size: input %d of %s "
			           "'%s' has width %d; its inputs are scalars", j + 1,
			           bk_typename(b), b->path, b->in[j].width);
			return 0;
		}
	bk_allft(b);
	b->nd = 1;
	return 1;
}

/* Appends branch p's test of If or SwitchCase b as C. */
typedef void (*BranchTest)(Emit *e, const Block *b, int p);

/* The branch taken, 1-based, as C: "(c1) ? 1.0 : (c2) ? 2.0 : ... 0.0". */
static void
branch_index(Emit *e, const Block *b, int n, int hasdefault, BranchTest test)
{
	int p;
	for (p = 0; p < n; p++) {
		test(e, b, p);
		buf_printf(e->b, " ? %d.0 : ", p + 1);
	}
	buf_printf(e->b, "%d.0", hasdefault ? n + 1 : 0);
}

/* Output p: 1.0 when branch p is the first whose test holds, the
 * default when none does. */
static void
branch_output(Emit *e, const Block *b, int port, int n, BranchTest test)
{
	int p;
	buf_puts(e->b, "(");
	for (p = 0; p < port && p < n; p++) {
		buf_puts(e->b, p ? " && !" : "!");
		test(e, b, p);
	}
	if (port < n) {
		buf_puts(e->b, port ? " && " : "");
		test(e, b, port);
	}
	buf_puts(e->b, ") ? 1.0 : 0.0");
}

static void
if_test(Emit *e, const Block *b, int p)
{
	const Branches *br = b->data;
	cond_print(e, b, br->c[p]);
}

static void
if_output(Emit *e, const Block *b, int port, int i)
{
	const Branches *br = b->data;
	(void)i;
	branch_output(e, b, port, br->n, if_test);
}

static void
if_update(Emit *e, const Block *b)
{
	const Branches *br = b->data;
	buf_printf(e->b, "\t%s = ", emit_mem(e, b, 0));
	branch_index(e, b, br->n, br->hasdefault, if_test);
	buf_puts(e->b, ";\n");
}

const BlockOps bk_ops_IF = {
	.ports = if_ports,
	.widths = action_widths,
	.realize = action_realize,
	.emit_output = if_output,
	.emit_minit = bk_zero_init,
	.emit_update = if_update,
};

/* ---- SwitchCase ------------------------------------------------------------ */

/* Block.data of a SwitchCase: per case its integer values. */
typedef struct {
	double **v;
	int *nv;
	int n;
	int hasdefault;
} Cases;

static int
isblank_(int c)
{
	return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/* Reads one integer at *p into *v.  Returns 0 if there is none. */
static int
integer(const char **p, double *v)
{
	char *end;
	long k;
	if (!((**p >= '0' && **p <= '9') ||
	      ((**p == '-' || **p == '+') && (*p)[1] >= '0' && (*p)[1] <= '9')))
		return 0;
	k = strtol(*p, &end, 10);
	if (*end == '.' || *end == 'e' || *end == 'E' ||
	    (*end >= 'a' && *end <= 'z') || (*end >= 'A' && *end <= 'Z') ||
	    k > 1000000000L || k < -1000000000L)
		return 0;
	*v = (double)k;
	*p = end;
	return 1;
}

/* Parses cases="{1, [2 3], 5}" (or "[1] [2 3] [5]"): outer braces
 * optional, cases separated by commas or blanks, each an integer or a
 * bracketed list of integers.  Returns 0 after reporting. */
static int
cases_parse(const Block *b, const char *s, Cases *cs)
{
	const char *p = s, *msg = NULL;
	int brace = 0, k, j, c2, j2;
	size_t cap = strlen(s) + 1;

	cs->v = xalloc(cap * sizeof *cs->v);
	cs->nv = xalloc(cap * sizeof *cs->nv);
	cs->n = 0;
	while (isblank_(*p))
		p++;
	if (*p == '{') {
		brace = 1;
		p++;
	}
	for (;;) {
		while (isblank_(*p) || (*p == ',' && cs->n > 0))
			p++;
		if (!*p || (brace && *p == '}'))
			break;
		cs->v[cs->n] = xalloc(cap * sizeof **cs->v);
		cs->nv[cs->n] = 0;
		if (*p == '[') {
			p++;
			for (;;) {
				while (isblank_(*p) || (*p == ',' && cs->nv[cs->n] > 0))
					p++;
				if (*p == ']')
					break;
				if (!integer(&p, &cs->v[cs->n][cs->nv[cs->n]])) {
					msg = (*p >= '0' && *p <= '9') || *p == '-' || *p == '+' ||
					      *p == '.' ? "not an integer" : "']' expected";
					goto bad;
				}
				cs->nv[cs->n]++;
			}
			if (cs->nv[cs->n] == 0) {
				msg = "an empty case";
				goto bad;
			}
			p++;
		} else if (!integer(&p, &cs->v[cs->n][0])) {
			msg = (*p >= '0' && *p <= '9') || *p == '-' || *p == '+' ||
			      *p == '.' ? "not an integer" : "an integer or '[' expected";
			goto bad;
		} else
			cs->nv[cs->n] = 1;
		cs->n++;
		if (*p && !isblank_(*p) && *p != ',' && !(brace && *p == '}')) {
			msg = "',' expected";
			goto bad;
		}
	}
	if (brace && *p != '}') {
		msg = "'}' expected";
		goto bad;
	}
	if (brace)
		for (p++; isblank_(*p); p++)
			;
	if (*p) {
		msg = "text after the cases";
		goto bad;
	}
	if (cs->n == 0) {
		diag_error(b->loc, "SwitchCase '%s' has no cases (cases=\"{1, "
		           "[2 3]}\")", b->path);
		return 0;
	}
	for (k = 0; k < cs->n; k++)
		for (j = 0; j < cs->nv[k]; j++)
			for (c2 = 0; c2 <= k; c2++)
				for (j2 = 0; j2 < (c2 == k ? j : cs->nv[c2]); j2++)
					if (cs->v[c2][j2] == cs->v[k][j]) {
						diag_error(b->loc, "SwitchCase '%s' has the value %.0f "
						           "in case %d and again in case %d", b->path,
						           cs->v[k][j], c2 + 1, k + 1);
						return 0;
					}
	return 1;
bad:
	diag_error(b->loc, "bad cases of SwitchCase '%s', \"%s\": %s at column "
	           "%d", b->path, s, msg, (int)(p - s) + 1);
	return 0;
}

static int
switchcase_ports(Block *b)
{
	Cases *cs = xalloc(sizeof *cs);
	const char *s = block_text(b, "cases");
	int d = bk_word(b, "default", yesno);

	if (d < 0)
		return 0;
	if (!s) {
		diag_error(b->loc, "SwitchCase '%s' needs its cases, the 'cases' "
		           "attribute (cases=\"{1, [2 3], 5}\")", b->path);
		return 0;
	}
	if (!cases_parse(b, s, cs))
		return 0;
	cs->hasdefault = d == 0;
	b->data = cs;
	b->nin = 1;
	b->nout = cs->n + cs->hasdefault;
	return 1;
}

static void
switchcase_test(Emit *e, const Block *b, int p)
{
	const Cases *cs = b->data;
	int j;
	buf_puts(e->b, "(");
	for (j = 0; j < cs->nv[p]; j++) {
		buf_printf(e->b, "%strunc(%s) == ", j ? " || " : "",
		           emit_in(e, b, 0, 0));
		buf_double(e->b, cs->v[p][j]);
	}
	buf_puts(e->b, ")");
}

static void
switchcase_output(Emit *e, const Block *b, int port, int i)
{
	const Cases *cs = b->data;
	(void)i;
	branch_output(e, b, port, cs->n, switchcase_test);
}

static void
switchcase_update(Emit *e, const Block *b)
{
	const Cases *cs = b->data;
	buf_printf(e->b, "\t%s = ", emit_mem(e, b, 0));
	branch_index(e, b, cs->n, cs->hasdefault, switchcase_test);
	buf_puts(e->b, ";\n");
}

const BlockOps bk_ops_SWITCHCASE = {
	.ports = switchcase_ports,
	.widths = action_widths,
	.realize = action_realize,
	.emit_output = switchcase_output,
	.emit_minit = bk_zero_init,
	.emit_update = switchcase_update,
};

/* ---- Merge ----------------------------------------------------------------- */

/* Inputs: the N data inputs, then (elaborate.c's actions()) the action
 * signal of each one's subsystem.  y = u_k for the first k whose action
 * signal is on, else the last value (ic at first): memory, Block.nd =
 * the width, computed at every stage (live). */
enum { MERGE_IC };

static int
merge_ports(Block *b)
{
	int n;
	if (!bk_intparam(b, "inputs", 1, &n))
		return 0;
	b->nin = n;
	b->nout = 1;
	return 1;
}

/* The number of data inputs. */
static int
merge_n(const Block *b)
{
	return (int)bk_pval(b, "inputs")->e[0]->val;
}

static int
merge_widths(Block *b, int force)
{
	int n = merge_n(b), j, w = 0, first = -1;
	const Value *ic = bk_pval(b, "ic");

	for (j = 0; j < n; j++) {
		if (!b->in[j].width) {
			if (!force)
				return 0;
			continue;
		}
		if (first < 0) {
			first = j;
			w = b->in[j].width;
		} else if (b->in[j].width != w) {
			diag_error(b->in[j].loc, "wrong vector size: input %d of Merge "
			           "'%s' has width %d, input %d has width %d", j + 1,
			           b->path, b->in[j].width, first + 1, w);
			return -1;
		}
	}
	if (!w)
		w = value_len(ic);
	if (value_len(ic) != 1 && value_len(ic) != w) {
		diag_error(b->loc, "wrong vector size: parameter 'ic' of Merge '%s' "
		           "has %d elements but the inputs have width %d", b->path,
		           value_len(ic), w);
		return -1;
	}
	b->out_width[0] = w;
	return 1;
}

static int
merge_realize(Block *b)
{
	if (!bk_finite(b, "ic"))
		return 0;
	if (b->nin != 2 * merge_n(b))
		ICE("Merge '%s' without its action signals", b->path);
	bk_allft(b);
	b->nd = b->out_width[0];
	bk_valcoef(b, "ic");
	return 1;
}

static void
merge_select(Emit *e, const Block *b, int i)
{
	int n = merge_n(b), j;
	buf_puts(e->b, "(");
	for (j = 0; j < n; j++)
		buf_printf(e->b, "%s > 0.0 ? %s : ", emit_in(e, b, n + j, 0),
		           emit_in(e, b, j, i));
	buf_printf(e->b, "%s)", emit_mem(e, b, i));
}

static void
merge_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	merge_select(e, b, i);
}

static void
merge_minit(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, MERGE_IC, i));
}

static void
merge_update(Emit *e, const Block *b)
{
	int i;
	for (i = 0; i < b->nd; i++) {
		const char *m = emit_mem(e, b, i);
		buf_printf(e->b, "\t%s = ", m);
		merge_select(e, b, i);
		buf_puts(e->b, ";\n");
	}
}

const BlockOps bk_ops_MERGE = {
	.ports = merge_ports,
	.widths = merge_widths,
	.realize = merge_realize,
	.emit_output = merge_output,
	.emit_minit = merge_minit,
	.emit_update = merge_update,
	.live = 1,
};
