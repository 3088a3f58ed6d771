/*
 * expr.c - parameter expressions: parses the text of a parameter and
 * evaluates it to a Value, a matrix of scalar Terms.
 *
 * The language is the part of MATLAB that block parameters use:
 *
 *   expr    = term { ("+" | "-") term }
 *   term    = unary { ("*" | "/" | ".*" | "./") unary }
 *   unary   = ("-" | "+") unary | power
 *   power   = postfix [ ("^" | ".^") unary ]         right-associative
 *   postfix = primary { "'" | ".'" }
 *   primary = number | name | name "(" [ expr { "," expr } ] ")"
 *           | "(" expr ")" | "[" rows "]"
 *   rows    = row { (";" | newline) row }             empty rows skipped
 *   row     = [ expr { [","] expr } [","] ]
 *
 * So -2^2 is -4, 2^3^2 is 512, 2^-1 is 0.5 and a'^2 is (a')^2.  Numbers
 * are decimal (1, 1.5, .5, 1., 1e-3, 2.5E+4); "1.*2" is 1 .* 2.  pi, inf,
 * Inf, nan and NaN are built in and win over parameters of those names;
 * other names go to the caller's ParamLookup.  A name followed by "(" is a
 * function: sqrt exp log log10 sin cos tan asin acos atan abs floor ceil of
 * one argument, atan2 min max pow of two, all elementwise with scalar
 * broadcast (no indexing).  + - .* ./ .^ take equal sizes or a 1x1 on
 * either side; * scales by a 1x1 or is the matrix product; / divides by a
 * 1x1 only; ^ takes 1x1 operands only; ' and .' transpose.  Inside
 * brackets MATLAB's whitespace rule holds: a space ends an element before
 * a number, a name, "(" or "[", and before a "+" or "-" that has no space
 * after it, so "[1 -2]" has two elements while "[1 - 2]" and "[1-2]" have
 * one; "[f (x)]" is two elements too.  0x0 elements ("[]") vanish from a
 * concatenation.  Newlines separate rows inside brackets (directly, not
 * inside parentheses there) and are blanks elsewhere.  In the Fcn block's
 * `expr` (EXPR_INPUTS_IN) the input is u: u[k] or u(k) with k a constant
 * integer >= 1, or u alone for u[1]; u shadows a parameter of that name
 * there, and "[u [1]]" is still two elements.  Errors give the
 * 1-based column within the text, or "line L, column C" when the text has
 * several lines, and a note with that line and a caret under the column.
 *
 * There is no syntax tree: the parser evaluates as it goes, and the Terms
 * are the tree.  Every operation goes through term_unary/term_binary/
 * term_call, which fold constant operands, so an expression that uses no
 * tunable parameter comes out as plain TM_CONST numbers, while one that
 * does keeps exactly the operations that involve it, in source order, for
 * the emitter to print as C.  Each val is computed with the same double
 * operations in the same order as the printed C, so compiled code
 * reproduces it.  The first error longjmps out of the parser, as Lua's
 * luaD_throw does: one report per expression, and nothing to unwind since
 * the arena owns all memory.
 */
#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"

enum {
	TK_EOF = 256, TK_NUM, TK_NAME, TK_NL,
	TK_DOTMUL, TK_DOTDIV, TK_DOTPOW, TK_DOTTR
};

enum { MAXDEPTH = 200 };

typedef struct {
	const char *src;
	Loc loc;
	const char *what;
	ParamLookup look;
	void *ctx;
	jmp_buf jb;
	const char *p;        /* scan position, just past the token */
	int tk;               /* the current token, its text ... */
	const char *tok;
	size_t len;
	double num;           /* ... and its value when TK_NUM */
	int space;            /* blanks came before the token */
	int brack;            /* innermost bracket is '[' */
	int depth;
	int inputs;           /* u names the block's input (EXPR_INPUTS_IN) */
} Parser;

typedef struct {
	const char *name, *cname;
	int nargs;
	double (*f1)(double);
	double (*f2)(double, double);
} Func;

static const Func funcs[] = {
	{"sqrt", "sqrt", 1, sqrt, NULL},
	{"exp", "exp", 1, exp, NULL},
	{"log", "log", 1, log, NULL},
	{"log10", "log10", 1, log10, NULL},
	{"sin", "sin", 1, sin, NULL},
	{"cos", "cos", 1, cos, NULL},
	{"tan", "tan", 1, tan, NULL},
	{"asin", "asin", 1, asin, NULL},
	{"acos", "acos", 1, acos, NULL},
	{"atan", "atan", 1, atan, NULL},
	{"abs", "fabs", 1, fabs, NULL},
	{"floor", "floor", 1, floor, NULL},
	{"ceil", "ceil", 1, ceil, NULL},
	{"atan2", "atan2", 2, NULL, atan2},
	{"min", "fmin", 2, NULL, fmin},
	{"max", "fmax", 2, NULL, fmax},
	{"pow", "pow", 2, NULL, pow},
};

static const Value none;

/* ---- terms --------------------------------------------------------------- */

Term *
term_const(double v)
{
	Term *t = xalloc(sizeof *t);
	t->kind = TM_CONST;
	t->val = v;
	return t;
}

/* The caller fills p->value with constants first, then replaces each
 * element by term_param(p, i), which takes its val from that constant. */
Term *
term_param(const Param *p, int index)
{
	Term *t;

	if (index < 0 || index >= value_len(&p->value) || !p->value.e[index])
		ICE("term_param: '%s' has no element %d", p->name, index);
	t = xalloc(sizeof *t);
	t->kind = TM_PARAM;
	t->val = p->value.e[index]->val;
	t->param = p;
	t->index = index;
	return t;
}

static Term *
node(TermKind k, double val, Term *a, Term *b)
{
	Term *t = xalloc(sizeof *t);
	t->kind = k;
	t->val = val;
	t->a = a;
	t->b = b;
	return t;
}

Term *
term_unary(TermKind k, Term *a)
{
	if (k != TM_NEG)
		ICE("term_unary: kind %d", (int)k);
	if (term_is_const(a))
		return term_const(-a->val);
	return node(TM_NEG, -a->val, a, NULL);
}

Term *
term_binary(TermKind k, Term *a, Term *b)
{
	double x = a->val, y = b->val, v = 0;

	switch (k) {
	case TM_ADD: v = x + y; break;
	case TM_SUB: v = x - y; break;
	case TM_MUL: v = x * y; break;
	case TM_DIV: v = x / y; break;
	case TM_POW: v = pow(x, y); break;
	default: ICE("term_binary: kind %d", (int)k);
	}
	if (term_is_const(a) && term_is_const(b))
		return term_const(v);
	return node(k, v, a, b);
}

int
expr_reserved(const char *name)
{
	static const char *const constants[] = {"pi", "inf", "Inf", "nan", "NaN"};
	size_t i;
	for (i = 0; i < sizeof constants / sizeof *constants; i++)
		if (strcmp(name, constants[i]) == 0)
			return 1;
	for (i = 0; i < sizeof funcs / sizeof funcs[0]; i++)
		if (strcmp(name, funcs[i].name) == 0)
			return 1;
	return 0;
}

/* Finds a function by its expression name, or by its C name when cname. */
static const Func *
func(const char *s, size_t n, int cname)
{
	size_t i;
	const char *fname;

	for (i = 0; i < sizeof funcs / sizeof funcs[0]; i++) {
		fname = cname ? funcs[i].cname : funcs[i].name;
		if (strlen(fname) == n && memcmp(fname, s, n) == 0)
			return &funcs[i];
	}
	return NULL;
}

/* fn is an expression name ("abs") or a C name ("fabs"); the term keeps
 * the C name.  pow becomes TM_POW. */
Term *
term_call(const char *fn, Term *a, Term *b)
{
	const Func *f = func(fn, strlen(fn), 0);
	double v;
	Term *t;

	if (!f)
		f = func(fn, strlen(fn), 1);
	if (!f || f->nargs != (b ? 2 : 1))
		ICE("term_call: no function %s of %d arguments", fn, b ? 2 : 1);
	if (b && f->f2 == pow)
		return term_binary(TM_POW, a, b);
	v = b ? f->f2(a->val, b->val) : f->f1(a->val);
	if (term_is_const(a) && (!b || term_is_const(b)))
		return term_const(v);
	t = node(TM_CALL, v, a, b);
	t->fn = f->cname;
	return t;
}

int
term_is_const(const Term *t)
{
	return t->kind == TM_CONST;
}

int
value_len(const Value *v)
{
	return v->rows * v->cols;
}

int
value_is_const(const Value *v)
{
	int i;

	for (i = 0; i < value_len(v); i++)
		if (!term_is_const(v->e[i]))
			return 0;
	return 1;
}

int
value_is_vector(const Value *v)
{
	return v->rows == 1 || v->cols == 1;
}

/* ---- values -------------------------------------------------------------- */

static Value
mkval(int rows, int cols)
{
	Value v;

	v.rows = rows;
	v.cols = cols;
	v.e = xalloc(sizeof(Term *) * (size_t)rows * (size_t)cols);
	return v;
}

static Value
scalar(Term *t)
{
	Value v = mkval(1, 1);
	v.e[0] = t;
	return v;
}

static int
is_scalar(Value v)
{
	return v.rows == 1 && v.cols == 1;
}

/* Whether a and b have equal sizes or one stands in for any size. */
static int
fits(Value a, Value b)
{
	return (a.rows == b.rows && a.cols == b.cols) || is_scalar(a) ||
	       is_scalar(b);
}

/* Applies k, or the function fn when not NULL, to the elements of a and b,
 * which fit(); a 1x1 operand is repeated. */
static Value
zip(Value a, Value b, TermKind k, const char *fn)
{
	Value v = is_scalar(a) ? mkval(b.rows, b.cols) : mkval(a.rows, a.cols);
	Term *x, *y;
	int i;

	for (i = 0; i < value_len(&v); i++) {
		x = a.e[is_scalar(a) ? 0 : i];
		y = b.e[is_scalar(b) ? 0 : i];
		v.e[i] = fn ? term_call(fn, x, y) : term_binary(k, x, y);
	}
	return v;
}

/* Applies the one-argument function fn, or negation when fn is NULL. */
static Value
map(Value a, const char *fn)
{
	Value v = mkval(a.rows, a.cols);
	int i;

	for (i = 0; i < value_len(&v); i++)
		v.e[i] = fn ? term_call(fn, a.e[i], NULL) :
		              term_unary(TM_NEG, a.e[i]);
	return v;
}

/* The matrix product; a.cols == b.rows.  Sums run left to right. */
static Value
product(Value a, Value b)
{
	Value v = mkval(a.rows, b.cols);
	Term *s, *p;
	int i, j, k;

	for (i = 0; i < a.rows; i++)
		for (j = 0; j < b.cols; j++) {
			s = NULL;
			for (k = 0; k < a.cols; k++) {
				p = term_binary(TM_MUL, a.e[i * a.cols + k],
				                b.e[k * b.cols + j]);
				s = s ? term_binary(TM_ADD, s, p) : p;
			}
			v.e[i * v.cols + j] = s ? s : term_const(0);
		}
	return v;
}

static Value
transpose(Value a)
{
	Value v = mkval(a.cols, a.rows);
	int i, j;

	for (i = 0; i < a.rows; i++)
		for (j = 0; j < a.cols; j++)
			v.e[j * v.cols + i] = a.e[i * a.cols + j];
	return v;
}

/* ---- errors -------------------------------------------------------------- */

/* Reports the error at 'at' (a position in the text): the message with
 * its column, then the text's line and a caret under the column.  Does
 * not return. */
static void
fail(Parser *ps, const char *at, const char *fmt, ...)
{
	Buf msg = {0}, caret = {0};
	const char *line = ps->src, *end, *q;
	int lineno = 1, col;
	va_list ap;

	for (q = ps->src; q < at; q++)
		if (*q == '\n') {
			line = q + 1;
			lineno++;
		}
	end = line + strcspn(line, "\n");
	if (end > line && end[-1] == '\r')
		end--;
	col = (int)(at - line) + 1;
	va_start(ap, fmt);
	buf_vprintf(&msg, fmt, ap);
	va_end(ap);
	if (strchr(ps->src, '\n'))
		diag_error(ps->loc, "in '%s': %s at line %d, column %d",
		           ps->what, msg.s, lineno, col);
	else
		diag_error(ps->loc, "in '%s': %s at column %d", ps->what, msg.s,
		           col);
	diag_note(ps->loc, "%.*s", (int)(end - line), line);
	for (q = line; q < at; q++)
		buf_putc(&caret, *q == '\t' ? '\t' : ' ');
	buf_putc(&caret, '^');
	diag_note(ps->loc, "%s", caret.s);
	free(msg.s);
	free(caret.s);
	longjmp(ps->jb, 1);
}

static void
unexpected(Parser *ps)
{
	if (ps->tk == TK_EOF)
		fail(ps, ps->tok, "unexpected end of expression");
	else if (ps->tk == TK_NL)
		fail(ps, ps->tok, "unexpected line break");
	else
		fail(ps, ps->tok, "unexpected %s'%.*s'",
		     ps->tk == TK_NUM ? "number " :
		     ps->tk == TK_NAME ? "name " : "",
		     (int)ps->len, ps->tok);
}

static void
deeper(Parser *ps)
{
	if (++ps->depth > MAXDEPTH)
		fail(ps, ps->tok, "expression nested too deeply");
}

/* ---- scanner ------------------------------------------------------------- */

static int
isdig(int c)
{
	return c >= '0' && c <= '9';
}

static int
isalpha_(int c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

static int
isalnum_(int c)
{
	return isalpha_(c) || isdig(c);
}

static int
isblank_(int c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

/* Scans the number at s into ps->num and returns its length.  A '.' that
 * starts ".*", "./", ".^" or ".'" is left to the operator. */
static size_t
number(Parser *ps, const char *s)
{
	const char *p = s;
	int bad = 0;

	while (isdig(*p))
		p++;
	if (*p == '.' && !(p[1] && strchr("*/^'", p[1])))
		for (p++; isdig(*p); p++)
			;
	if (*p == 'e' || *p == 'E') {
		p++;
		if (*p == '+' || *p == '-')
			p++;
		bad = !isdig(*p);
		while (isdig(*p))
			p++;
	}
	if (bad || isalnum_(*p) ||
	    (*p == '.' && !(p[1] && strchr("*/^'", p[1])))) {
		while (isalnum_(*p) || *p == '.')
			p++;
		fail(ps, s, "malformed number '%.*s'", (int)(p - s), s);
	}
	ps->num = strtod(xstrndup(s, (size_t)(p - s)), NULL);
	return (size_t)(p - s);
}

/* Reads the next token.  Inside brackets a newline is a token (a row
 * separator); elsewhere it is a blank. */
static void
next(Parser *ps)
{
	const char *p = ps->p, *q;

	ps->space = 0;
	while (isblank_(*p) && (*p != '\n' || !ps->brack)) {
		p++;
		ps->space = 1;
	}
	ps->tok = p;
	ps->len = 1;
	if (!*p) {
		ps->tk = TK_EOF;
		ps->len = 0;
	} else if (*p == '\n') {
		ps->tk = TK_NL;
	} else if (isdig(*p) || (*p == '.' && isdig(p[1]))) {
		ps->tk = TK_NUM;
		ps->len = number(ps, p);
	} else if (isalpha_(*p)) {
		q = p + 1;
		while (isalnum_(*q))
			q++;
		ps->tk = TK_NAME;
		ps->len = (size_t)(q - p);
	} else if (*p == '.' && p[1] && strchr("*/^'", p[1])) {
		ps->tk = p[1] == '*' ? TK_DOTMUL : p[1] == '/' ? TK_DOTDIV :
		         p[1] == '^' ? TK_DOTPOW : TK_DOTTR;
		ps->len = 2;
	} else if (strchr("+-*/^'()[],;", *p)) {
		ps->tk = (unsigned char)*p;
	} else if (*p >= ' ' && *p < 0x7f) {
		fail(ps, p, "unexpected character '%c'", *p);
	} else {
		fail(ps, p, "unexpected byte 0x%02x", (unsigned char)*p);
	}
	ps->p = p + ps->len;
}

/* Whether the current token begins a new element of a bracket row: it
 * follows a blank and could start an operand, and if it is a sign, no
 * blank follows it ("[1 -2]", not "[1 - 2]"). */
static int
starts_element(Parser *ps)
{
	if (!ps->brack || !ps->space)
		return 0;
	switch (ps->tk) {
	case TK_NUM: case TK_NAME: case '(': case '[':
		return 1;
	case '+': case '-':
		return !isblank_(*ps->p);
	}
	return 0;
}

/* Expects the closing bracket c, then restores the bracket context saved
 * at the opening one and moves past c. */
static void
closing(Parser *ps, int c, int saved)
{
	if (ps->tk != c)
		fail(ps, ps->tok, "expected '%c'", c);
	ps->brack = saved;
	next(ps);
}

/* ---- parser -------------------------------------------------------------- */

static Value expr(Parser *ps);

/* Applies the binary operator op, found at 'at', checking sizes. */
static Value
binary(Parser *ps, int op, const char *at, Value a, Value b)
{
	switch (op) {
	case '+':
		if (!fits(a, b))
			fail(ps, at, "cannot add %dx%d and %dx%d",
			     a.rows, a.cols, b.rows, b.cols);
		return zip(a, b, TM_ADD, NULL);
	case '-':
		if (!fits(a, b))
			fail(ps, at, "cannot subtract %dx%d from %dx%d",
			     b.rows, b.cols, a.rows, a.cols);
		return zip(a, b, TM_SUB, NULL);
	case TK_DOTMUL:
		if (!fits(a, b))
			fail(ps, at, "cannot multiply %dx%d and %dx%d elementwise",
			     a.rows, a.cols, b.rows, b.cols);
		return zip(a, b, TM_MUL, NULL);
	case TK_DOTDIV:
		if (!fits(a, b))
			fail(ps, at, "cannot divide %dx%d by %dx%d elementwise",
			     a.rows, a.cols, b.rows, b.cols);
		return zip(a, b, TM_DIV, NULL);
	case TK_DOTPOW:
		if (!fits(a, b))
			fail(ps, at, "cannot raise %dx%d to %dx%d elementwise",
			     a.rows, a.cols, b.rows, b.cols);
		return zip(a, b, TM_POW, NULL);
	case '*':
		if (is_scalar(a) || is_scalar(b))
			return zip(a, b, TM_MUL, NULL);
		if (a.cols != b.rows)
			fail(ps, at, "inner dimensions differ in %dx%d * %dx%d",
			     a.rows, a.cols, b.rows, b.cols);
		if ((long long)a.rows * b.cols > BLOCKC_MAX_VALUE ||
		    (long long)a.rows * b.cols * a.cols > 64LL * BLOCKC_MAX_VALUE)
			fail(ps, at, "%dx%d * %dx%d is too big a product (%lld "
			     "elements, %lld multiplications); the limits are %d "
			     "and %lld", a.rows, a.cols, b.rows, b.cols,
			     (long long)a.rows * b.cols,
			     (long long)a.rows * b.cols * a.cols, BLOCKC_MAX_VALUE,
			     64LL * BLOCKC_MAX_VALUE);
		return product(a, b);
	case '/':
		if (!is_scalar(b))
			fail(ps, at, "cannot divide %dx%d by %dx%d "
			     "(use './' to divide elementwise)",
			     a.rows, a.cols, b.rows, b.cols);
		return zip(a, b, TM_DIV, NULL);
	case '^':
		if (!is_scalar(a) || !is_scalar(b))
			fail(ps, at, "'^' needs 1x1 operands, not %dx%d ^ %dx%d "
			     "(use '.^' to raise elementwise)",
			     a.rows, a.cols, b.rows, b.cols);
		return zip(a, b, TM_POW, NULL);
	}
	ICE("binary: token %d", op);
	return none;
}

static const Param *
lookup(Parser *ps, const char *s, size_t n)
{
	return ps->look ? ps->look(ps->ctx, s, n) : NULL;
}

/* name "(" [ expr { "," expr } ] ")", the current token being "(". */
static Value
call(Parser *ps, const char *s, size_t n)
{
	const Func *f = func(s, n, 0);
	Value arg[2], a;
	int na = 0, saved;

	if (!f) {
		if (lookup(ps, s, n))
			fail(ps, s, "cannot index parameter '%.*s'", (int)n, s);
		fail(ps, s, "unknown function '%.*s'", (int)n, s);
		return none;
	}
	arg[0] = arg[1] = none;
	saved = ps->brack;
	ps->brack = 0;
	next(ps);
	if (ps->tk != ')')
		for (;;) {
			a = expr(ps);
			if (na < 2)
				arg[na] = a;
			na++;
			if (ps->tk != ',')
				break;
			next(ps);
		}
	closing(ps, ')', saved);
	if (na != f->nargs)
		fail(ps, s, "function '%s' takes %d argument%s, got %d",
		     f->name, f->nargs, f->nargs == 1 ? "" : "s", na);
	if (f->nargs == 1)
		return map(arg[0], f->cname);
	if (!fits(arg[0], arg[1]))
		fail(ps, s, "cannot apply '%s' to %dx%d and %dx%d", f->name,
		     arg[0].rows, arg[0].cols, arg[1].rows, arg[1].cols);
	return zip(arg[0], arg[1], TM_CALL, f->cname);
}

/* An input element, the current token being the one after "u": u[k],
 * u(k) or u alone (k = 1).  The index is structure, fixed when the code
 * is generated, so it must be a constant. */
static Value
input(Parser *ps)
{
	Term *t = node(TM_INPUT, NAN, NULL, NULL);
	double k = 1;
	int close, saved;
	const char *at;
	Value v;

	if ((ps->tk == '[' || ps->tk == '(') && !starts_element(ps)) {
		close = ps->tk == '[' ? ']' : ')';
		saved = ps->brack;
		ps->brack = 0;
		next(ps);
		at = ps->tok;
		v = expr(ps);
		if (!is_scalar(v) || !term_is_const(v.e[0]) ||
		    v.e[0]->val != floor(v.e[0]->val) || v.e[0]->val < 1 ||
		    v.e[0]->val > 1e7)
			fail(ps, at, "the index of u must be a constant integer >= 1");
		k = v.e[0]->val;
		closing(ps, close, saved);
	}
	t->index = (int)k - 1;
	return scalar(t);
}

/* A name: a call, a built-in constant, an input or a parameter. */
static Value
name(Parser *ps)
{
	const char *s = ps->tok;
	size_t n = ps->len;
	const Param *p;
	Value v;

	next(ps);
	if (ps->inputs && n == 1 && *s == 'u')
		return input(ps);
	if (ps->tk == '(' && !starts_element(ps))
		return call(ps, s, n);
	if (n == 2 && memcmp(s, "pi", 2) == 0)
		return scalar(term_const(3.14159265358979323846));
	if (n == 3 && (memcmp(s, "inf", 3) == 0 || memcmp(s, "Inf", 3) == 0))
		return scalar(term_const(INFINITY));
	if (n == 3 && (memcmp(s, "nan", 3) == 0 || memcmp(s, "NaN", 3) == 0))
		return scalar(term_const(NAN));
	if ((p = lookup(ps, s, n)) != NULL) {
		v = mkval(p->value.rows, p->value.cols);
		memcpy(v.e, p->value.e, sizeof(Term *) * (size_t)value_len(&v));
		return v;
	}
	if (func(s, n, 0))
		fail(ps, ps->tok, "expected '(' after '%.*s'", (int)n, s);
	fail(ps, s, "unknown name '%.*s'", (int)n, s);
	return none;
}

typedef struct {
	Value *v;
	const char **at;      /* where each element starts, for errors */
	int n, cap;
} List;

static void
push(List *l, Value v, const char *at)
{
	if (l->n == l->cap) {
		l->cap = l->cap ? 2 * l->cap : 8;
		l->v = xrealloc_arr(l->v, (size_t)l->n, (size_t)l->cap,
		                    sizeof *l->v);
		l->at = xrealloc_arr(l->at, (size_t)l->n, (size_t)l->cap,
		                     sizeof *l->at);
	}
	l->v[l->n] = v;
	l->at[l->n++] = at;
}

/* Concatenates l's values side by side (horiz) or one above the other,
 * skipping 0x0 ones. */
static Value
join(Parser *ps, List *l, int horiz)
{
	Value v;
	int i, j, r, c, rows = 0, cols = 0, off = 0;

	for (i = 0; i < l->n; i++) {
		r = l->v[i].rows;
		c = l->v[i].cols;
		if (r == 0 && c == 0)
			continue;
		if (rows == 0 && cols == 0) {
			rows = r;
			cols = c;
		} else if (horiz && r != rows) {
			fail(ps, l->at[i], "cannot concatenate %dx%d and %dx%d "
			     "horizontally", rows, cols, r, c);
		} else if (!horiz && c != cols) {
			fail(ps, l->at[i], "cannot concatenate %dx%d and %dx%d "
			     "vertically", rows, cols, r, c);
		} else if (horiz) {
			cols += c;
		} else {
			rows += r;
		}
		if ((long long)rows * cols > BLOCKC_MAX_VALUE)
			fail(ps, l->at[i], "the concatenation has more than %d "
			     "elements (%dx%d so far); the limit for a value is %d",
			     BLOCKC_MAX_VALUE, rows, cols, BLOCKC_MAX_VALUE);
	}
	v = mkval(rows, cols);
	for (i = 0; i < l->n; i++) {
		r = l->v[i].rows;
		c = l->v[i].cols;
		for (j = 0; j < r * c; j++)
			if (horiz)
				v.e[j / c * cols + off + j % c] = l->v[i].e[j];
			else
				v.e[off * cols + j] = l->v[i].e[j];
		off += horiz ? c : r;
	}
	return v;
}

/* "[" rows "]", the current token being "[". */
static Value
matrix(Parser *ps)
{
	List rows = {0}, row = {0};
	const char *at;
	int saved = ps->brack;

	ps->brack = 1;
	next(ps);
	for (;;) {
		if (ps->tk == ']' || ps->tk == ')' || ps->tk == TK_EOF)
			break;
		if (ps->tk == ';' || ps->tk == TK_NL) {
			if (row.n)
				push(&rows, join(ps, &row, 1), row.at[0]);
			row.n = 0;
			next(ps);
			continue;
		}
		at = ps->tok;
		push(&row, expr(ps), at);
		if (ps->tk == ',')
			next(ps);
		else if (ps->tk != ']' && ps->tk != ';' && ps->tk != TK_NL &&
		         !starts_element(ps))
			break;
	}
	if (row.n)
		push(&rows, join(ps, &row, 1), row.at[0]);
	closing(ps, ']', saved);
	return join(ps, &rows, 0);
}

static Value
primary(Parser *ps)
{
	Value v;
	int saved;

	switch (ps->tk) {
	case TK_NUM:
		v = scalar(term_const(ps->num));
		next(ps);
		return v;
	case TK_NAME:
		return name(ps);
	case '(':
		saved = ps->brack;
		ps->brack = 0;
		next(ps);
		v = expr(ps);
		closing(ps, ')', saved);
		return v;
	case '[':
		return matrix(ps);
	}
	unexpected(ps);
	return none;
}

static Value
postfix(Parser *ps)
{
	Value v = primary(ps);

	while (ps->tk == '\'' || ps->tk == TK_DOTTR) {
		v = transpose(v);
		next(ps);
	}
	return v;
}

static Value unary(Parser *ps);

static Value
power(Parser *ps)
{
	Value v = postfix(ps);
	const char *at = ps->tok;
	int op = ps->tk;

	if (op == '^' || op == TK_DOTPOW) {
		next(ps);
		v = binary(ps, op, at, v, unary(ps));
	}
	return v;
}

static Value
unary(Parser *ps)
{
	Value v;
	int op = ps->tk;

	deeper(ps);
	if (op == '-' || op == '+') {
		next(ps);
		v = unary(ps);
		if (op == '-')
			v = map(v, NULL);
	} else {
		v = power(ps);
	}
	ps->depth--;
	return v;
}

static Value
term(Parser *ps)
{
	Value v = unary(ps);
	const char *at;
	int op;

	while (ps->tk == '*' || ps->tk == '/' || ps->tk == TK_DOTMUL ||
	       ps->tk == TK_DOTDIV) {
		op = ps->tk;
		at = ps->tok;
		next(ps);
		v = binary(ps, op, at, v, unary(ps));
	}
	return v;
}

/* In brackets a "+" or "-" that starts_element() ends the element. */
static Value
expr(Parser *ps)
{
	Value v = term(ps);
	const char *at;
	int op;

	while ((ps->tk == '+' || ps->tk == '-') && !starts_element(ps)) {
		op = ps->tk;
		at = ps->tok;
		next(ps);
		v = binary(ps, op, at, v, term(ps));
	}
	return v;
}

int
expr_eval(const char *src, Loc loc, const char *what,
          ParamLookup look, void *ctx, Value *out)
{
	Parser ps;
	Value v;

	memset(&ps, 0, sizeof ps);
	ps.src = src ? src : "";
	ps.loc = loc;
	ps.what = what ? what : "?";
	ps.look = look;
	ps.ctx = ctx;
	ps.inputs = strcmp(ps.what, EXPR_INPUTS_IN) == 0;
	ps.p = ps.src;
	if (setjmp(ps.jb))
		return 0;
	next(&ps);
	if (ps.tk == TK_EOF)
		fail(&ps, ps.src, "empty expression");
	v = expr(&ps);
	if (ps.tk != TK_EOF)
		unexpected(&ps);
	*out = v;
	return 1;
}

/* ---- C output ------------------------------------------------------------ */

/* Spellings: constants as buf_double() writes them ("2.0", "(-1.0)",
 * "INFINITY", "NAN"); "(a + b)", "(a - b)", "(a * b)", "(a / b)", "(-a)";
 * "pow(a, b)"; calls by their C names: "sqrt(a)", "fabs(a)",
 * "fmin(a, b)", ...  Every operator is parenthesised, so the text never
 * depends on C's precedence. */
void
term_print(Buf *b, const Term *t, TermLeaf leaf, void *ctx)
{
	static const char *const op[] = {
		[TM_ADD] = " + ", [TM_SUB] = " - ", [TM_MUL] = " * ",
		[TM_DIV] = " / "
	};

	if (leaf && leaf(ctx, b, t))
		return;
	switch (t->kind) {
	case TM_CONST:
		buf_double(b, t->val);
		break;
	case TM_PARAM: case TM_INPUT:
		ICE("term_print: a %s term nobody spelled",
		    t->kind == TM_PARAM ? "parameter" : "input");
		break;
	case TM_NEG:
		buf_puts(b, "(-");
		term_print(b, t->a, leaf, ctx);
		buf_putc(b, ')');
		break;
	case TM_ADD: case TM_SUB: case TM_MUL: case TM_DIV:
		buf_putc(b, '(');
		term_print(b, t->a, leaf, ctx);
		buf_puts(b, op[t->kind]);
		term_print(b, t->b, leaf, ctx);
		buf_putc(b, ')');
		break;
	case TM_POW: case TM_CALL:
		buf_printf(b, "%s(", t->kind == TM_POW ? "pow" : t->fn);
		term_print(b, t->a, leaf, ctx);
		if (t->b) {
			buf_puts(b, ", ");
			term_print(b, t->b, leaf, ctx);
		}
		buf_putc(b, ')');
		break;
	}
}

/* term_print_c's leaf: a tunable parameter as <prefix><cname>[i]. */
static int
param_leaf(void *ctx, Buf *b, const Term *t)
{
	const char *prefix = ctx;

	if (t->kind != TM_PARAM)
		return 0;
	buf_printf(b, "%s%s", prefix ? prefix : "", t->param->cname);
	if (value_len(&t->param->value) != 1)
		buf_printf(b, "[%d]", t->index);
	return 1;
}

void
term_print_c(Buf *b, const Term *t, const char *prefix)
{
	term_print(b, t, param_leaf, (void *)prefix);
}

int
term_equal(const Term *a, const Term *b)
{
	if (!a || !b)
		return a == b;
	if (a->kind != b->kind)
		return 0;
	switch (a->kind) {
	case TM_CONST:
		/* the same double, -0 apart from 0 */
		return a->val == b->val && !signbit(a->val) == !signbit(b->val);
	case TM_PARAM:
		return a->param == b->param && a->index == b->index;
	case TM_INPUT:
		return a->index == b->index;
	case TM_CALL:
		if (strcmp(a->fn, b->fn) != 0)
			return 0;
		break;
	default:
		break;
	}
	return term_equal(a->a, b->a) && term_equal(a->b, b->b);
}
