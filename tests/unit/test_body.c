/*
 * test_body.c - unit tests of the statement list and its pruning
 * (body.c): bodies are built by hand, the way the accessors of emit.c
 * build them (a name is read before the text that holds it is written),
 * and the text body_write keeps is compared with what the rule says,
 * worked out by hand: a declaration stays if a statement kept after it
 * reads its name; other statements always stay; a comment goes with the
 * statement after it; a blank line stays only between two kept
 * statements; an element of a vector nothing reads whole is 0.0 unless
 * a kept statement reads that element.
 */
#include <check.h>
#include <stdlib.h>
#include <string.h>

#include "blockc.h"
#include "emit/emit.h"
#include "testutil.h"

/* Appends the declaration "\tconst double name = expr;\n" to e's body,
 * after reading the n names in reads (as bk_decl's arguments are read
 * before it is called). */
static void
decl(Emit *e, const char *name, const char *expr, int n,
     const char *const *reads)
{
	int i;
	for (i = 0; i < n; i++)
		emit_read(e, reads[i], -1);
	emit_decl(e);
	buf_printf(e->b, "\tconst double %s = %s;\n", name, expr);
	emit_decl_end(e, name);
}

/* body_write's text of y, no hit flags. */
static char *
written(Body *y)
{
	Buf o = {0};
	char *r;
	body_write(&o, y, NULL, NULL, NULL);
	r = xstrdup(o.s ? o.s : "");
	free(o.s);
	return r;
}

START_TEST(unread_declarations_go)
{
	Buf b = {0};
	Body y;
	Emit e = {0};
	const char *ra[] = {"a"}, *rb[] = {"b"};

	body_start(&y, &b, &e);
	decl(&e, "a", "1.0", 0, NULL);
	decl(&e, "b", "a + 1.0", 1, ra);
	emit_note(&e, "\t/* c, read by nothing */\n");
	decl(&e, "c", "b * 2.0", 1, rb);
	emit_read(&e, "b", -1);
	buf_puts(&b, "\ty->out = b;\n");
	ck_assert_str_eq(written(&y),
	                 "\tconst double a = 1.0;\n"
	                 "\tconst double b = a + 1.0;\n"
	                 "\ty->out = b;\n");
	ck_assert(map_get(&y.used, "a", 1) >= 0);
	ck_assert(map_get(&y.used, "b", 1) >= 0);
	ck_assert(map_get(&y.used, "c", 1) < 0);
	free(b.s);
}
END_TEST

START_TEST(a_dropped_declaration_takes_its_reads)
{
	/* d reads a; nothing reads d: both go, though a comes first */
	Buf b = {0};
	Body y;
	Emit e = {0};
	const char *ra[] = {"a"};

	body_start(&y, &b, &e);
	decl(&e, "a", "1.0", 0, NULL);
	decl(&e, "d", "a", 1, ra);
	buf_puts(&b, "\tx = 0.0;\n");
	ck_assert_str_eq(written(&y), "\tx = 0.0;\n");
	free(b.s);
}
END_TEST

/* Appends "\tconst double v[3] = {\n" with element i "x<i>", each
 * reading x<i>. */
static void
vector(Emit *e)
{
	int i;
	emit_decl(e);
	buf_puts(e->b, "\tconst double v[3] = {\n");
	for (i = 0; i < 3; i++) {
		emit_elem(e);
		emit_read(e, xprintf("x%d", i), -1);
		buf_printf(e->b, "\t\tx%d%s\n", i, i < 2 ? "," : "");
		emit_elem_end(e);
	}
	buf_puts(e->b, "\t};\n");
	emit_decl_end(e, "v");
}

START_TEST(unread_elements_are_zero)
{
	Buf b = {0};
	Body y;
	Emit e = {0};
	int i;

	body_start(&y, &b, &e);
	for (i = 0; i < 3; i++)
		decl(&e, xprintf("x%d", i), "t", 0, NULL);
	vector(&e);
	emit_read(&e, "v", 1);
	buf_puts(&b, "\ty->out = v[1];\n");
	ck_assert_str_eq(written(&y),
	                 "\tconst double x1 = t;\n"
	                 "\tconst double v[3] = {\n"
	                 "\t\t0.0 /* not read */,\n"
	                 "\t\tx1,\n"
	                 "\t\t0.0 /* not read */\n"
	                 "\t};\n"
	                 "\ty->out = v[1];\n");
	free(b.s);
}
END_TEST

START_TEST(a_whole_read_keeps_every_element)
{
	Buf b = {0};
	Body y;
	Emit e = {0};
	int i;

	body_start(&y, &b, &e);
	for (i = 0; i < 3; i++)
		decl(&e, xprintf("x%d", i), "t", 0, NULL);
	vector(&e);
	emit_read(&e, "v", -1);
	buf_puts(&b, "\tf(v);\n");
	ck_assert_str_eq(written(&y),
	                 "\tconst double x0 = t;\n"
	                 "\tconst double x1 = t;\n"
	                 "\tconst double x2 = t;\n"
	                 "\tconst double v[3] = {\n"
	                 "\t\tx0,\n"
	                 "\t\tx1,\n"
	                 "\t\tx2\n"
	                 "\t};\n"
	                 "\tf(v);\n");
	free(b.s);
}
END_TEST

START_TEST(blank_lines_only_between_kept_statements)
{
	/* groups a, (b dropped), c: one blank line between a and c, none
	 * before or after */
	Buf b = {0};
	Body y;
	Emit e = {0};

	body_start(&y, &b, &e);
	emit_sep(&e);
	emit_note(&e, "\t/* a */\n");
	decl(&e, "a", "1.0", 0, NULL);
	emit_sep(&e);
	emit_note(&e, "\t/* b */\n");
	decl(&e, "b", "2.0", 0, NULL);
	emit_sep(&e);
	emit_note(&e, "\t/* c */\n");
	decl(&e, "c", "3.0", 0, NULL);
	emit_sep(&e);
	emit_read(&e, "a", -1);
	emit_read(&e, "c", -1);
	buf_puts(&b, "\tg(a, c);\n");
	emit_sep(&e);
	ck_assert_str_eq(written(&y),
	                 "\t/* a */\n"
	                 "\tconst double a = 1.0;\n"
	                 "\n"
	                 "\t/* c */\n"
	                 "\tconst double c = 3.0;\n"
	                 "\n"
	                 "\tg(a, c);\n");
	free(b.s);
}
END_TEST

START_TEST(text_in_another_buffer_is_never_pruned)
{
	/* a declaration written to a scratch buffer and pasted is part of
	 * the text around it: kept, and what it reads kept too */
	Buf b = {0}, scratch = {0};
	Body y;
	Emit e = {0};
	const char *ra[] = {"a"};

	body_start(&y, &b, &e);
	decl(&e, "a", "1.0", 0, NULL);
	e.b = &scratch;
	decl(&e, "p", "a", 1, ra);
	e.b = &b;
	buf_puts(&b, scratch.s);
	ck_assert_str_eq(written(&y),
	                 "\tconst double a = 1.0;\n"
	                 "\tconst double p = a;\n");
	free(b.s);
	free(scratch.s);
}
END_TEST

START_TEST(reads_go_into_the_body_pasted_into)
{
	/* the inner body is written into the outer one's text: the outer
	 * declaration the inner text reads stays */
	Buf ob = {0}, ib = {0}, out = {0};
	Body outer, inner;
	Emit oe = {0}, ie = {0};

	body_start(&outer, &ob, &oe);
	decl(&oe, "k", "1.0", 0, NULL);
	decl(&oe, "unread", "2.0", 0, NULL);
	body_start(&inner, &ib, &ie);
	decl(&ie, "q", "3.0", 0, NULL);   /* read by nothing: goes */
	emit_read(&ie, "k", -1);
	buf_puts(&ib, "\tz = k;\n");
	body_write(&out, &inner, NULL, NULL, &outer);
	buf_puts(&ob, out.s);
	ck_assert_str_eq(written(&outer),
	                 "\tconst double k = 1.0;\n"
	                 "\tz = k;\n");
	free(ob.s);
	free(ib.s);
	free(out.s);
}
END_TEST

static Suite *
body_suite(void)
{
	Suite *s = suite_create("body");
	TCase *tc = tcase_create("prune");
	tcase_add_checked_fixture(tc, setup, teardown);
	tcase_add_test(tc, unread_declarations_go);
	tcase_add_test(tc, a_dropped_declaration_takes_its_reads);
	tcase_add_test(tc, unread_elements_are_zero);
	tcase_add_test(tc, a_whole_read_keeps_every_element);
	tcase_add_test(tc, blank_lines_only_between_kept_statements);
	tcase_add_test(tc, text_in_another_buffer_is_never_pruned);
	tcase_add_test(tc, reads_go_into_the_body_pasted_into);
	suite_add_tcase(s, tc);
	return s;
}

int
main(void)
{
	SRunner *r = srunner_create(body_suite());
	int failed;
	srunner_run_all(r, CK_NORMAL);
	failed = srunner_ntests_failed(r);
	srunner_free(r);
	return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
