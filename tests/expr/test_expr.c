/*
 * test_expr.c - unit tests of expr.c, the parameter-expression evaluator.
 *
 * Every expected number here is worked out by hand (or written as the C
 * expression it must equal), never taken from the code under test.  The
 * parameters the expressions see are fixed: a tunable scalar k = 3, a
 * tunable 1x3 den = [1 2 3], a constant g = 9.81 and a constant 2x2
 * A = [1 2; 3 4].  Error tests capture stderr through a temporary file
 * and compare the message, its column and the caret note exactly.
 */
#define _POSIX_C_SOURCE 200809L
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "blockc.h"

static Param pk, pden, pg, pA;
static Param *params[] = {&pk, &pden, &pg, &pA, NULL};
static const Loc loc = {"diagrams/x.xml", 12};
static const Param *look(void *ctx, const char *name, size_t len);
static ParamLookup curlook = look;

static void
mkparam(Param *p, const char *name, int tunable, int rows, int cols,
        const double *v)
{
	int i;

	p->name = p->cname = name;   /* the C name names.c gives a plain one */
	p->tunable = tunable;
	p->loc = loc;
	p->value.rows = rows;
	p->value.cols = cols;
	p->value.e = xalloc(sizeof(Term *) * (size_t)(rows * cols));
	for (i = 0; i < rows * cols; i++)
		p->value.e[i] = term_const(v[i]);
	if (tunable)
		for (i = 0; i < rows * cols; i++)
			p->value.e[i] = term_param(p, i);
}

static const Param *
look(void *ctx, const char *name, size_t len)
{
	Param **p;

	(void)ctx;
	for (p = params; *p; p++)
		if (strlen((*p)->name) == len && memcmp((*p)->name, name, len) == 0)
			return *p;
	return NULL;
}

static Value
ok(const char *src)
{
	Value v = {0, 0, NULL};
	int n = diag_nerr;

	ck_assert_msg(expr_eval(src, loc, "num", curlook, NULL, &v),
	              "'%s' did not evaluate", src);
	ck_assert_int_eq(diag_nerr, n);
	return v;
}

/* src evaluates to a rows x cols value equal to want, element for element
 * (exactly, or within rel when rel > 0). */
static void
is_near(const char *src, int rows, int cols, const double *want, double rel)
{
	Value v = ok(src);
	int i;

	ck_assert_msg(v.rows == rows && v.cols == cols, "'%s' is %dx%d, not %dx%d",
	              src, v.rows, v.cols, rows, cols);
	for (i = 0; i < rows * cols; i++) {
		double got = v.e[i]->val;
		if (isnan(want[i]))
			ck_assert_msg(isnan(got), "'%s'[%d] = %.17g, not nan", src, i,
			              got);
		else if (rel > 0)
			ck_assert_msg(fabs(got - want[i]) <= rel * fabs(want[i]),
			              "'%s'[%d] = %.17g, not %.17g", src, i, got,
			              want[i]);
		else
			ck_assert_msg(got == want[i], "'%s'[%d] = %.17g, not %.17g",
			              src, i, got, want[i]);
	}
}

#define IS(src, r, c, ...) is_near(src, r, c, (const double[]){__VA_ARGS__}, 0)
#define NEAR(src, r, c, ...) \
	is_near(src, r, c, (const double[]){__VA_ARGS__}, 1e-15)

static void
is_empty(const char *src)
{
	Value v = ok(src);
	ck_assert_msg(v.rows == 0 && v.cols == 0, "'%s' is %dx%d, not 0x0", src,
	              v.rows, v.cols);
}

/* Runs expr_eval on src with stderr going to a temporary file; returns
 * what was written there (malloc'd) and sets *ret. */
static char *
capture(const char *src, int *ret)
{
	FILE *tf = tmpfile();
	Value v;
	long n;
	char *s;
	int saved;

	ck_assert_ptr_nonnull(tf);
	fflush(stderr);
	saved = dup(2);
	dup2(fileno(tf), 2);
	*ret = expr_eval(src, loc, "num", curlook, NULL, &v);
	fflush(stderr);
	dup2(saved, 2);
	close(saved);
	fseek(tf, 0, SEEK_END);
	n = ftell(tf);
	rewind(tf);
	s = malloc((size_t)n + 1);
	ck_assert_int_eq(fread(s, 1, (size_t)n, tf), n);
	s[n] = 0;
	fclose(tf);
	return s;
}

static int
count(const char *s, const char *sub)
{
	int n = 0;

	while ((s = strstr(s, sub)) != NULL) {
		n++;
		s++;
	}
	return n;
}

/* src fails with one error "msg" at col ("at" names the position, for
 * multi-line texts), then the text's line and a caret at col. */
static void
fails_at(const char *src, const char *msg, const char *at, int col,
         const char *line)
{
	char want[512], caret[256];
	int ret, n = diag_nerr, i;
	char *s = capture(src, &ret);

	ck_assert_msg(!ret, "'%s' evaluated", src);
	ck_assert_int_eq(diag_nerr, n + 1);
	snprintf(want, sizeof want,
	         "diagrams/x.xml:12: error: in 'num': %s at %s%d\n"
	         "diagrams/x.xml:12: note: %s\n",
	         msg, at, col, line);
	for (i = 0; i < col - 1; i++)
		caret[i] = line[i] == '\t' ? '\t' : ' ';
	caret[i] = 0;
	snprintf(want + strlen(want), sizeof want - strlen(want),
	         "diagrams/x.xml:12: note: %s^\n", caret);
	ck_assert_str_eq(s, want);
	ck_assert_int_eq(count(s, "error:"), 1);
	free(s);
}

static void
fails(const char *src, const char *msg, int col)
{
	fails_at(src, msg, "column ", col, src);
}

static char *
print(const char *src, int i)
{
	Value v = ok(src);
	Buf b = {0};
	char *s;

	ck_assert_int_lt(i, value_len(&v));
	term_print_c(&b, v.e[i], "p->");
	s = xstrdup(b.s);
	free(b.s);
	return s;
}

#define PRINTS(src, i, want) ck_assert_str_eq(print(src, i), want)

/* ---- tests -------------------------------------------------------------- */

START_TEST(literals)
{
	IS("1", 1, 1, 1);
	IS("1.5", 1, 1, 1.5);
	IS(".5", 1, 1, 0.5);
	IS("1.", 1, 1, 1);
	IS("1e-3", 1, 1, 0.001);
	IS("2.5E+4", 1, 1, 25000);
	IS("2.5e4", 1, 1, 25000);
	IS("  42  ", 1, 1, 42);
	IS("0.1", 1, 1, 0.1);
	IS("1.*2", 1, 1, 2);
	IS("1e400", 1, 1, INFINITY);
	NEAR("pi", 1, 1, 3.14159265358979323846);
	IS("inf", 1, 1, INFINITY);
	IS("Inf", 1, 1, INFINITY);
	IS("-inf", 1, 1, -INFINITY);
	IS("nan", 1, 1, NAN);
	IS("NaN", 1, 1, NAN);
	IS("g", 1, 1, 9.81);
	IS("A", 2, 2, 1, 2, 3, 4);
}
END_TEST

START_TEST(precedence)
{
	IS("1+2*3", 1, 1, 7);
	IS("(1+2)*3", 1, 1, 9);
	IS("1-2-3", 1, 1, -4);
	IS("8/2/2", 1, 1, 2);
	IS("-2^2", 1, 1, -4);
	IS("(-2)^2", 1, 1, 4);
	IS("2^3^2", 1, 1, 512);
	IS("2^-1", 1, 1, 0.5);
	IS("2^-2^2", 1, 1, 0.0625);
	IS("2*-3", 1, 1, -6);
	IS("-3+5", 1, 1, 2);
	IS("+-+1", 1, 1, -1);
	IS("- - 1", 1, 1, 1);
	IS("2 * 3 + 4 * 5", 1, 1, 26);
	IS("10 - 2 * 3 ^ 2", 1, 1, -8);
	IS("1 + 2\n+ 3", 1, 1, 6);
	IS("0.1 + 0.2", 1, 1, 0.1 + 0.2);
}
END_TEST

START_TEST(brackets)
{
	IS("[1 -2]", 1, 2, 1, -2);
	IS("[1 - 2]", 1, 1, -1);
	IS("[1-2]", 1, 1, -1);
	IS("[1- 2]", 1, 1, -1);
	IS("[1 +2]", 1, 2, 1, 2);
	IS("[1 + 2]", 1, 1, 3);
	IS("[1 -2 + 3]", 1, 2, 1, 1);
	IS("[1 - -2]", 1, 1, 3);
	IS("[-1 2]", 1, 2, -1, 2);
	IS("[ -1 -2 ]", 1, 2, -1, -2);
	IS("[g -g]", 1, 2, 9.81, -9.81);
	IS("[g - g]", 1, 1, 0);
	IS("[(1 -2)]", 1, 1, -1);
	IS("[1 (2)]", 1, 2, 1, 2);
	IS("[1 .5]", 1, 2, 1, 0.5);
	IS("[1 2*3]", 1, 2, 1, 6);
	IS("[1 *3]", 1, 1, 3);
	IS("[2 ^ 2]", 1, 1, 4);
	IS("[1 -sqrt(4)]", 1, 2, 1, -2);
	IS("[abs(-1) 2]", 1, 2, 1, 2);
	IS("[1, 2, 3]", 1, 3, 1, 2, 3);
	IS("[1,2;3,4]", 2, 2, 1, 2, 3, 4);
	IS("[1 2; 3 4]", 2, 2, 1, 2, 3, 4);
	IS("[1 2\n3 4]", 2, 2, 1, 2, 3, 4);
	IS("[1 2\r\n3 4]", 2, 2, 1, 2, 3, 4);
	IS("[1 2;\n 3 4\n]", 2, 2, 1, 2, 3, 4);
	IS("[1 2;;3 4;]", 2, 2, 1, 2, 3, 4);
	IS("[1, 2,]", 1, 2, 1, 2);
	IS("[(1 +\n 2) 4]", 1, 2, 3, 4);
	IS("[1\n-2]", 2, 1, 1, -2);
	IS("[1;2;3]", 3, 1, 1, 2, 3);
}
END_TEST

START_TEST(concatenation)
{
	is_empty("[]");
	is_empty("[ ]");
	is_empty("[;]");
	is_empty("[[] []]");
	IS("[[] 1]", 1, 1, 1);
	IS("[1; []]", 1, 1, 1);
	IS("[[1 2] 3]", 1, 3, 1, 2, 3);
	IS("[[1 2] [3 4]]", 1, 4, 1, 2, 3, 4);
	IS("[[1 2]; [3 4]]", 2, 2, 1, 2, 3, 4);
	IS("[A [5;6]]", 2, 3, 1, 2, 5, 3, 4, 6);
	IS("[A; 5 6]", 3, 2, 1, 2, 3, 4, 5, 6);
	IS("[A A]", 2, 4, 1, 2, 1, 2, 3, 4, 3, 4);
	IS("[A; A]", 4, 2, 1, 2, 3, 4, 1, 2, 3, 4);
	IS("[[1 2]' [3 4]']", 2, 2, 1, 3, 2, 4);
	IS("[[1;2] [3;4] [5;6]]", 2, 3, 1, 3, 5, 2, 4, 6);
	IS("[den; 2*den]", 2, 3, 1, 2, 3, 2, 4, 6);
}
END_TEST

START_TEST(product_transpose)
{
	IS("A*A", 2, 2, 7, 10, 15, 22);
	IS("[1 2; 3 4]*[5; 6]", 2, 1, 17, 39);
	IS("[1 2 3]*[4;5;6]", 1, 1, 32);
	IS("[1;2]*[3 4]", 2, 2, 3, 4, 6, 8);
	IS("[1 2 3; 4 5 6] * [1 2 3; 4 5 6]'", 2, 2, 14, 32, 32, 77);
	IS("A'", 2, 2, 1, 3, 2, 4);
	IS("A.'", 2, 2, 1, 3, 2, 4);
	IS("A''", 2, 2, 1, 2, 3, 4);
	IS("[1 2 3]'", 3, 1, 1, 2, 3);
	IS("den'", 3, 1, 1, 2, 3);
	IS("(A*[1;1])'", 1, 2, 3, 7);
	IS("den*den'", 1, 1, 14);
	is_empty("[]*[]");
	is_empty("[]'");
}
END_TEST

START_TEST(broadcast)
{
	IS("[1 2 3] + 1", 1, 3, 2, 3, 4);
	IS("1 + [1 2 3]", 1, 3, 2, 3, 4);
	IS("2 - [1 2]", 1, 2, 1, 0);
	IS("[1 2] - [3 5]", 1, 2, -2, -3);
	IS("A + A", 2, 2, 2, 4, 6, 8);
	IS("2*[1 2]", 1, 2, 2, 4);
	IS("A*2", 2, 2, 2, 4, 6, 8);
	IS("[1 2].*[3 4]", 1, 2, 3, 8);
	IS("A.*A", 2, 2, 1, 4, 9, 16);
	IS("[2 4]./2", 1, 2, 1, 2);
	IS("1./[2 4]", 1, 2, 0.5, 0.25);
	IS("[1 2 3]/2", 1, 3, 0.5, 1, 1.5);
	IS("[1 2].^2", 1, 2, 1, 4);
	IS("2.^[1 2 3]", 1, 3, 2, 4, 8);
	IS("[2 3].^[3 2]", 1, 2, 8, 9);
	IS("-[1 2]", 1, 2, -1, -2);
	IS("+[1 2]", 1, 2, 1, 2);
	is_empty("[] + 1");
	IS("1/0", 1, 1, INFINITY);
	IS("-1/0", 1, 1, -INFINITY);
	IS("0/0", 1, 1, NAN);
}
END_TEST

START_TEST(functions)
{
	IS("sqrt(16)", 1, 1, 4);
	IS("sqrt([4 9])", 1, 2, 2, 3);
	IS("exp(0)", 1, 1, 1);
	IS("log(1)", 1, 1, 0);
	IS("log10(1000)", 1, 1, 3);
	IS("sin(0)", 1, 1, 0);
	IS("cos(0)", 1, 1, 1);
	IS("tan(0)", 1, 1, 0);
	NEAR("asin(1)", 1, 1, 1.5707963267948966);
	IS("acos(1)", 1, 1, 0);
	NEAR("atan(1)", 1, 1, 0.78539816339744831);
	IS("abs(-3)", 1, 1, 3);
	IS("abs([-1 2; -3 0])", 2, 2, 1, 2, 3, 0);
	IS("floor(-1.5)", 1, 1, -2);
	IS("ceil(1.2)", 1, 1, 2);
	NEAR("atan2(1, 1)", 1, 1, 0.78539816339744831);
	NEAR("atan2(0, -1)", 1, 1, 3.14159265358979323846);
	IS("min(2, 3)", 1, 1, 2);
	IS("max(2, 3)", 1, 1, 3);
	IS("max([1 5], 3)", 1, 2, 3, 5);
	IS("min([1 5; 7 0], [2 2; 2 2])", 2, 2, 1, 2, 2, 0);
	IS("pow(2, 10)", 1, 1, 1024);
	IS("pow([1 2 3], 2)", 1, 3, 1, 4, 9);
	IS("sqrt(-1)", 1, 1, NAN);
	IS("log(0)", 1, 1, -INFINITY);
	IS("sqrt (4)", 1, 1, 2);
	IS("2*sqrt(abs(-8)*2)+1", 1, 1, 9);
}
END_TEST

START_TEST(constant_folding)
{
	Value v = ok("[2*pi + sqrt(2); g^2 - atan2(1, 2)] * [1 -1] + A");
	int i;

	ck_assert_int_eq(v.rows, 2);
	ck_assert_int_eq(v.cols, 2);
	ck_assert(value_is_const(&v));
	for (i = 0; i < 4; i++)
		ck_assert(term_is_const(v.e[i]));
	v = ok("g*2");
	ck_assert_int_eq(v.e[0]->kind, TM_CONST);
	ck_assert(v.e[0]->val == 9.81 * 2);
	v = ok("A");
	ck_assert(v.e[3] == pA.value.e[3]);
	ck_assert(v.e != pA.value.e);
	ck_assert(term_is_const(term_binary(TM_ADD, term_const(1),
	                                    term_const(2))));
	ck_assert(term_binary(TM_ADD, term_const(1), term_const(2))->val == 3);
	ck_assert(term_unary(TM_NEG, term_const(2))->val == -2);
	ck_assert(term_is_const(term_call("abs", term_const(-2), NULL)));
	ck_assert(term_call("fabs", term_const(-2), NULL)->val == 2);
	ck_assert(term_call("atan2", term_const(0), term_const(1))->val == 0);
}
END_TEST

START_TEST(tunable)
{
	Value v;
	const Term *t;

	v = ok("k");
	ck_assert_int_eq(v.e[0]->kind, TM_PARAM);
	ck_assert(v.e[0]->param == &pk);
	ck_assert(v.e[0]->val == 3);
	ck_assert(!value_is_const(&v));

	v = ok("2*den");
	ck_assert_int_eq(v.rows, 1);
	ck_assert_int_eq(v.cols, 3);
	t = v.e[1];
	ck_assert_int_eq(t->kind, TM_MUL);
	ck_assert(t->val == 4);
	ck_assert_int_eq(t->a->kind, TM_CONST);
	ck_assert(t->a->val == 2);
	ck_assert_int_eq(t->b->kind, TM_PARAM);
	ck_assert(t->b->param == &pden);
	ck_assert_int_eq(t->b->index, 1);

	v = ok("k + g");
	ck_assert_int_eq(v.e[0]->kind, TM_ADD);
	ck_assert(v.e[0]->val == 3 + 9.81);

	v = ok("[k 1]");
	ck_assert_int_eq(v.e[0]->kind, TM_PARAM);
	ck_assert_int_eq(v.e[1]->kind, TM_CONST);
	ck_assert(!value_is_const(&v));

	v = ok("-k");
	ck_assert_int_eq(v.e[0]->kind, TM_NEG);
	ck_assert(v.e[0]->val == -3);

	v = ok("sqrt(k)^2");
	ck_assert_int_eq(v.e[0]->kind, TM_POW);
	ck_assert_int_eq(v.e[0]->a->kind, TM_CALL);
	ck_assert_str_eq(v.e[0]->a->fn, "sqrt");

	v = ok("abs(-k)");
	ck_assert_str_eq(v.e[0]->fn, "fabs");
	ck_assert(v.e[0]->val == 3);

	v = ok("den*den'");
	ck_assert_int_eq(v.e[0]->kind, TM_ADD);
	ck_assert(v.e[0]->val == 14);

	v = ok("k*[1 2; 3 4]/k");
	ck_assert(v.e[3]->val == 4);
	ck_assert(!term_is_const(v.e[3]));
}
END_TEST

START_TEST(sizes)
{
	Value v = ok("[1 2 3]");

	ck_assert_int_eq(value_len(&v), 3);
	ck_assert(value_is_vector(&v));
	v = ok("[1; 2]");
	ck_assert(value_is_vector(&v));
	v = ok("5");
	ck_assert(value_is_vector(&v));
	v = ok("A");
	ck_assert_int_eq(value_len(&v), 4);
	ck_assert(!value_is_vector(&v));
	v = ok("[]");
	ck_assert_int_eq(value_len(&v), 0);
	ck_assert(value_is_const(&v));
}
END_TEST

START_TEST(print_c)
{
	PRINTS("2*k", 0, "(2.0 * p->k)");
	PRINTS("-k", 0, "(-p->k)");
	PRINTS("k - -1", 0, "(p->k - (-1.0))");
	PRINTS("k/4e-3", 0, "(p->k / 0.004)");
	PRINTS("k^2", 0, "pow(p->k, 2.0)");
	PRINTS("k.^0.5", 0, "pow(p->k, 0.5)");
	PRINTS("pow(2, k)", 0, "pow(2.0, p->k)");
	PRINTS("sqrt(k) + abs(k)", 0, "(sqrt(p->k) + fabs(p->k))");
	PRINTS("min(k, 1)", 0, "fmin(p->k, 1.0)");
	PRINTS("max(1, k)", 0, "fmax(1.0, p->k)");
	PRINTS("atan2(k, -2)", 0, "atan2(p->k, (-2.0))");
	PRINTS("floor(k) * ceil(k) - log10(k)", 0,
	       "((floor(p->k) * ceil(p->k)) - log10(p->k))");
	PRINTS("den*2", 2, "(p->den[2] * 2.0)");
	PRINTS("den'", 1, "p->den[1]");
	PRINTS("[1 2]*[k; 1]", 0, "((1.0 * p->k) + 2.0)");
	PRINTS("pi*k", 0, "(3.141592653589793 * p->k)");
	PRINTS("inf*k", 0, "(INFINITY * p->k)");
	PRINTS("k - inf", 0, "(p->k - INFINITY)");
	PRINTS("k + nan", 0, "(p->k + NAN)");
	PRINTS("[-inf k]", 0, "(-INFINITY)");
	PRINTS("1e20*k", 0, "(1e+20 * p->k)");
	PRINTS("g + 1", 0, "10.81");
	PRINTS("k*(1 + 2)", 0, "(p->k * 3.0)");
	PRINTS("(k + 1) + 2", 0, "((p->k + 1.0) + 2.0)");
	PRINTS("-(-k)", 0, "(-(-p->k))");
	PRINTS("den*den'", 0,
	       "(((p->den[0] * p->den[0]) + (p->den[1] * p->den[1])) + "
	       "(p->den[2] * p->den[2]))");
}
END_TEST

START_TEST(print_no_prefix)
{
	Value v = ok("2*k");
	Buf b = {0};

	term_print_c(&b, v.e[0], "");
	ck_assert_str_eq(b.s, "(2.0 * k)");
	free(b.s);
}
END_TEST

START_TEST(errors)
{
	fails("1 + $", "unexpected character '$'", 5);
	fails("1 +", "unexpected end of expression", 4);
	fails("(1 + 2", "expected ')'", 7);
	fails("[1 2 3", "expected ']'", 7);
	fails("[1 2 3)", "expected ']'", 7);
	fails("(1 + 2]", "expected ')'", 7);
	fails("1 + 2)", "unexpected ')'", 6);
	fails("1 + 2]", "unexpected ']'", 6);
	fails("kp * 2", "unknown name 'kp'", 1);
	fails("2 * foo(1)", "unknown function 'foo'", 5);
	fails("k(2)", "cannot index parameter 'k'", 1);
	fails("sin", "expected '(' after 'sin'", 4);
	fails("atan2(1)", "function 'atan2' takes 2 arguments, got 1", 1);
	fails("1 + sin(1, 2)", "function 'sin' takes 1 argument, got 2", 5);
	fails("cos()", "function 'cos' takes 1 argument, got 0", 1);
	fails("[1 2 3] + [1 2]", "cannot add 1x3 and 1x2", 9);
	fails("[1 2 3] - [1 2]", "cannot subtract 1x2 from 1x3", 9);
	fails("[1 2 3; 4 5 6] * [1 2 3; 4 5 6]",
	      "inner dimensions differ in 2x3 * 2x3", 16);
	fails("[1 2].*[1 2 3]", "cannot multiply 1x2 and 1x3 elementwise", 6);
	fails("[1 2]./A", "cannot divide 1x2 by 2x2 elementwise", 6);
	fails("A.^den", "cannot raise 2x2 to 1x3 elementwise", 2);
	fails("max([1 2], [1 2 3])", "cannot apply 'max' to 1x2 and 1x3", 1);
	fails("[1 2; 3]", "cannot concatenate 1x2 and 1x1 vertically", 7);
	fails("[1 2; 3 4 5]", "cannot concatenate 1x2 and 1x3 vertically", 7);
	fails("[[1;2] 3]", "cannot concatenate 2x1 and 1x1 horizontally", 8);
	fails("A / A", "cannot divide 2x2 by 2x2 "
	      "(use './' to divide elementwise)", 3);
	fails("1 / [1 2]", "cannot divide 1x1 by 1x2 "
	      "(use './' to divide elementwise)", 3);
	fails("[1 2]^2", "'^' needs 1x1 operands, not 1x2 ^ 1x1 "
	      "(use '.^' to raise elementwise)", 6);
	fails("", "empty expression", 1);
	fails("   ", "empty expression", 1);
	fails("2e", "malformed number '2e'", 1);
	fails("1 + 2e+", "malformed number '2e+'", 5);
	fails("3x", "malformed number '3x'", 1);
	fails("1.5.3", "malformed number '1.5.3'", 1);
	fails("1 2", "unexpected number '2'", 3);
	fails("k g", "unexpected name 'g'", 3);
	fails("[1,,2]", "unexpected ','", 4);
	fails("[,1]", "unexpected ','", 2);
	fails("1;", "unexpected ';'", 2);
	fails("1 * .* 2", "unexpected '.*'", 5);
	fails_at("[1 +\n2]", "unexpected line break", "line 1, column ", 5,
	         "[1 +");
	fails("\x01", "unexpected byte 0x01", 1);
	fails("[sin (1)]", "expected '(' after 'sin'", 6);
}
END_TEST

START_TEST(error_multiline)
{
	fails_at("[1 2\n3 4 5]", "cannot concatenate 1x2 and 1x3 vertically",
	         "line 2, column ", 1, "3 4 5]");
	fails_at("[1 2\r\n3 $]", "unexpected character '$'",
	         "line 2, column ", 3, "3 $]");
}
END_TEST

START_TEST(error_tab)
{
	fails("\t1 +\t@", "unexpected character '@'", 6);
}
END_TEST

START_TEST(error_exact)
{
	int ret, n = diag_nerr;
	char *s = capture("[1 2 3; 4 5", &ret);

	ck_assert(!ret);
	ck_assert_int_eq(diag_nerr, n + 1);
	ck_assert_str_eq(s,
	    "diagrams/x.xml:12: error: in 'num': expected ']' at column 12\n"
	    "diagrams/x.xml:12: note: [1 2 3; 4 5\n"
	    "diagrams/x.xml:12: note:            ^\n");
	free(s);
}
END_TEST

START_TEST(error_depth)
{
	char src[1200];
	int ret, i;
	char *s;

	for (i = 0; i < 600; i++)
		src[i] = '(';
	src[i] = '1';
	src[i + 1] = 0;
	s = capture(src, &ret);
	ck_assert(!ret);
	ck_assert_ptr_nonnull(strstr(s, "expression nested too deeply"));
	free(s);
	for (i = 0; i < 100; i++)
		src[i] = '(';
	src[100] = '2';
	for (i = 101; i < 201; i++)
		src[i] = ')';
	src[201] = 0;
	IS(src, 1, 1, 2);
}
END_TEST

START_TEST(errors_count)
{
	int n = diag_nerr, ret;
	char *s;

	free(capture("kp + [1 2", &ret));
	free(capture("1 +", &ret));
	ck_assert_int_eq(diag_nerr, n + 2);
	ok("1");
	ck_assert_int_eq(diag_nerr, n + 2);
	s = capture("1 + 1", &ret);
	ck_assert(ret);
	ck_assert_str_eq(s, "");
	free(s);
}
END_TEST

START_TEST(no_lookup)
{
	int ret;
	char *s;

	curlook = NULL;
	IS("2*pi", 1, 1, 2 * 3.14159265358979323846);
	s = capture("k", &ret);
	ck_assert(!ret);
	ck_assert_ptr_nonnull(strstr(s, "unknown name 'k' at column 1"));
	free(s);
	curlook = look;
}
END_TEST

/* The Fcn block's expr: u is its input.  Leaves print as "in<k>" and the
 * tunable parameters as "p->name". */
static int
fcn_leaf(void *ctx, Buf *b, const Term *t)
{
	(void)ctx;
	if (t->kind == TM_INPUT)
		buf_printf(b, "in%d", t->index);
	else if (t->kind == TM_PARAM)
		buf_printf(b, "p->%s", t->param->name);
	else
		return 0;
	return 1;
}

static Value
fcn(const char *src)
{
	Value v = {0, 0, NULL};
	ck_assert_msg(expr_eval(src, loc, EXPR_INPUTS_IN, curlook, NULL, &v),
	              "'%s' did not evaluate", src);
	return v;
}

static char *
fcn_print(const char *src, int i)
{
	Value v = fcn(src);
	Buf b = {0};
	char *s;

	term_print(&b, v.e[i], fcn_leaf, NULL);
	s = xstrdup(b.s);
	free(b.s);
	return s;
}

START_TEST(inputs)
{
	Value v = fcn("[u u(3) u[2] u [4]]");
	int ret;
	char *s;

	ck_assert_int_eq(v.cols, 5);     /* "u [4]" in brackets: two elements */
	ck_assert_int_eq(v.e[0]->kind, TM_INPUT);
	ck_assert_int_eq(v.e[0]->index, 0);
	ck_assert_int_eq(v.e[1]->index, 2);
	ck_assert_int_eq(v.e[2]->index, 1);
	ck_assert_int_eq(v.e[3]->index, 0);
	ck_assert(term_is_const(v.e[4]) && v.e[4]->val == 4);
	ck_assert(isnan(fcn("u[1]").e[0]->val));   /* known at run time */
	ck_assert_str_eq(fcn_print("k*u[1]^2 - 2*g", 0),
	                 "((p->k * pow(in0, 2.0)) - 19.62)");
	ck_assert_str_eq(fcn_print("u(1 + 1) / -u", 0), "(in1 / (-in0))");
	/* elsewhere u is a name like any other */
	s = capture("u[1]", &ret);
	ck_assert(!ret);
	ck_assert_ptr_nonnull(strstr(s, "unknown name 'u' at column 1"));
	free(s);
}
END_TEST

static Suite *
suite(void)
{
	Suite *s = suite_create("expr");
	TCase *tc = tcase_create("core");

	tcase_add_test(tc, literals);
	tcase_add_test(tc, precedence);
	tcase_add_test(tc, brackets);
	tcase_add_test(tc, concatenation);
	tcase_add_test(tc, product_transpose);
	tcase_add_test(tc, broadcast);
	tcase_add_test(tc, functions);
	tcase_add_test(tc, constant_folding);
	tcase_add_test(tc, tunable);
	tcase_add_test(tc, sizes);
	tcase_add_test(tc, print_c);
	tcase_add_test(tc, print_no_prefix);
	tcase_add_test(tc, errors);
	tcase_add_test(tc, error_multiline);
	tcase_add_test(tc, error_tab);
	tcase_add_test(tc, error_exact);
	tcase_add_test(tc, error_depth);
	tcase_add_test(tc, errors_count);
	tcase_add_test(tc, no_lookup);
	tcase_add_test(tc, inputs);
	suite_add_tcase(s, tc);
	return s;
}

int
main(void)
{
	SRunner *sr;
	int nfail;

	mkparam(&pk, "k", 1, 1, 1, (const double[]){3});
	mkparam(&pden, "den", 1, 1, 3, (const double[]){1, 2, 3});
	mkparam(&pg, "g", 0, 1, 1, (const double[]){9.81});
	mkparam(&pA, "A", 0, 2, 2, (const double[]){1, 2, 3, 4});
	sr = srunner_create(suite());
	srunner_run_all(sr, CK_NORMAL);
	nfail = srunner_ntests_failed(sr);
	srunner_free(sr);
	return nfail ? EXIT_FAILURE : EXIT_SUCCESS;
}
