/*
 * test_read.c - unit tests of the reader (read.c, xml_read) and of the
 * checks on the diagram as read (check.c, check_diagram).
 *
 * The reader's fixture is data/read_basic.xml; every expected value below
 * was worked out from that file by hand (its line numbers included), not
 * taken from the compiler's output.  Error cases are small diagrams
 * written to temporary files, and their messages are captured from
 * stderr so the `file:line: error:` form can be checked.
 *
 * The compiler keeps global state: diag_nerr counts errors and every
 * allocation lives in one arena.  Each test starts with diag_nerr = 0 and
 * ends with xfree_all(); Check runs each test in its own process as well.
 */
#define _POSIX_C_SOURCE 200809L
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "blockc.h"
#include "testutil.h"

/* ---- helpers ------------------------------------------------------------ */

/* Reads text as a diagram file, capturing the messages into *err. */
static Diagram *
readtext(const char *text, char **err)
{
	Diagram *d;
	capture();
	d = readtmp(text);
	*err = captured();
	return d;
}

/* Reads and checks text; returns check_diagram's result. */
static int
checktext(const char *text, char **err)
{
	Diagram *d;
	int ok;

	d = readtmp(text);
	ck_assert_msg(d != NULL, "the diagram does not read");
	capture();
	ok = check_diagram(d);
	*err = captured();
	return ok;
}

/* Asserts that err holds the line "<tmppath>:<line>: <rest>". */
static void
has_msg(const char *err, int line, const char *rest)
{
	char *want = line > 0 ? xprintf("%s:%d: %s", tmppath, line, rest)
	                      : xprintf("%s: %s", tmppath, rest);
	ck_assert_msg(strstr(err, want) != NULL,
	              "expected \"%s\" in the messages:\n%s", want, err);
}

static const RawBlock *
rawblock(const System *s, int i, const char *type, const char *name,
         int line)
{
	const RawBlock *b;
	ck_assert_int_lt(i, s->nblocks);
	b = &s->blocks[i];
	ck_assert_str_eq(b->type, type);
	ck_assert_str_eq(b->name, name);
	ck_assert_int_eq(b->loc.line, line);
	return b;
}

static void
attr(const RawBlock *b, int i, const char *name, const char *value)
{
	ck_assert_int_lt(i, b->nattrs);
	ck_assert_str_eq(b->attrs[i].name, name);
	ck_assert_str_eq(b->attrs[i].value, value);
}

static void
rawline(const System *s, int i, const char *from, const char *to, int line)
{
	ck_assert_int_lt(i, s->nlines);
	ck_assert_str_eq(s->lines[i].from, from);
	ck_assert_str_eq(s->lines[i].to, to);
	ck_assert_int_eq(s->lines[i].loc.line, line);
	ck_assert_str_eq(s->lines[i].loc.file, "data/read_basic.xml");
}

/* ---- xml_read: the diagram as read -------------------------------------- */

START_TEST(read_header)
{
	Diagram *d = xml_read("data/read_basic.xml");

	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(diag_nerr, 0);
	ck_assert_str_eq(d->file, "data/read_basic.xml");
	ck_assert_str_eq(d->name, "basic");
	ck_assert_int_eq(d->loc.line, 3);
	ck_assert_str_eq(d->root.name, "basic");
	ck_assert_str_eq(d->method, "heun");
	ck_assert_str_eq(d->step, "h/2");
	ck_assert_str_eq(d->stop, "5");
	ck_assert_int_eq(d->solver_loc.line, 5);
	ck_assert_str_eq(d->solver_loc.file, "data/read_basic.xml");
}
END_TEST

START_TEST(read_params)
{
	Diagram *d = xml_read("data/read_basic.xml");

	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(d->nparams, 3);
	ck_assert_str_eq(d->params[0].name, "h");
	ck_assert_str_eq(d->params[0].value, "0.02");
	ck_assert_int_eq(d->params[0].tunable, 1);      /* default */
	ck_assert_int_eq(d->params[0].loc.line, 4);
	ck_assert_str_eq(d->params[1].name, "kmax");
	ck_assert_str_eq(d->params[1].value, "[1 2; 3 4]");
	ck_assert_int_eq(d->params[1].tunable, 0);      /* tunable="false" */
	ck_assert_int_eq(d->params[1].loc.line, 6);
	ck_assert_str_eq(d->params[2].name, "on");
	ck_assert_str_eq(d->params[2].value, "1");
	ck_assert_int_eq(d->params[2].tunable, 1);      /* tunable="true" */
	ck_assert_int_eq(d->params[2].loc.line, 7);
}
END_TEST

START_TEST(read_blocks)
{
	Diagram *d = xml_read("data/read_basic.xml");
	const RawBlock *b;

	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(d->root.nblocks, 4);
	b = rawblock(&d->root, 0, "Step", "src", 8);
	ck_assert_ptr_null(b->sub);
	ck_assert_int_eq(b->nattrs, 2);
	attr(b, 0, "time", "1");
	attr(b, 1, "after", "2*h");
	b = rawblock(&d->root, 1, "Subsystem", "ctl", 10);
	ck_assert_ptr_nonnull(b->sub);
	ck_assert_int_eq(b->nattrs, 0);
	/* type and name are not attributes, wherever they are written */
	b = rawblock(&d->root, 2, "Saturation", "sat", 18);
	ck_assert_int_eq(b->nattrs, 2);
	attr(b, 0, "upper", "1");
	attr(b, 1, "lower", "-1");
	b = rawblock(&d->root, 3, "Outport", "y", 21);
	ck_assert_int_eq(b->nattrs, 0);
	ck_assert_str_eq(b->loc.file, "data/read_basic.xml");
}
END_TEST

START_TEST(read_subsystems)
{
	Diagram *d = xml_read("data/read_basic.xml");
	const System *ctl, *inner;
	const RawBlock *b;

	ck_assert_ptr_nonnull(d);
	ctl = d->root.blocks[1].sub;
	ck_assert_ptr_nonnull(ctl);
	ck_assert_str_eq(ctl->name, "ctl");
	ck_assert_int_eq(ctl->loc.line, 10);
	ck_assert_int_eq(ctl->nblocks, 3);
	b = rawblock(ctl, 0, "Inport", "e", 11);
	ck_assert_int_eq(b->nattrs, 1);
	attr(b, 0, "port", "1");
	b = rawblock(ctl, 1, "Subsystem", "inner", 12);
	inner = b->sub;
	ck_assert_ptr_nonnull(inner);
	ck_assert_str_eq(inner->name, "inner");
	ck_assert_int_eq(inner->nblocks, 1);
	ck_assert_int_eq(inner->nlines, 0);
	b = rawblock(inner, 0, "Gain", "k", 13);
	ck_assert_int_eq(b->nattrs, 1);
	attr(b, 0, "k", "kmax");
	rawblock(ctl, 2, "Outport", "u", 15);
	ck_assert_int_eq(ctl->nlines, 1);
	rawline(ctl, 0, "e", "u", 16);
}
END_TEST

START_TEST(read_lines)
{
	Diagram *d = xml_read("data/read_basic.xml");

	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(d->root.nlines, 3);
	rawline(&d->root, 0, "src", "ctl:1", 9);
	rawline(&d->root, 2, "sat:1", "y", 25);
}
END_TEST

/* The element's line is where its start tag begins, as for every other
 * element, even when its attributes are wrapped over several lines. */
START_TEST(read_multiline_element_line)
{
	Diagram *d = xml_read("data/read_basic.xml");

	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(d->root.nlines, 3);
	rawline(&d->root, 1, "ctl", "sat", 22);
}
END_TEST

START_TEST(read_no_solver)
{
	char *err;
	Diagram *d = readtext("<diagram name=\"m\"/>\n", &err);

	ck_assert_ptr_nonnull(d);
	ck_assert_str_eq(err, "");
	ck_assert_ptr_null(d->method);
	ck_assert_ptr_null(d->step);
	ck_assert_ptr_null(d->stop);
	ck_assert_int_eq(d->nparams, 0);
	ck_assert_int_eq(d->root.nblocks, 0);
	ck_assert_int_eq(d->root.nlines, 0);
	ck_assert_int_eq(d->loc.line, 1);
}
END_TEST

/* Entities of XML itself are decoded in attribute values. */
START_TEST(read_attribute_entities)
{
	char *err;
	Diagram *d = readtext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" name=\"g\" k=\"&#50;*&quot;\"/>\n"
		"</diagram>\n", &err);

	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(d->root.blocks[0].nattrs, 1);
	attr(&d->root.blocks[0], 0, "k", "2*\"");
}
END_TEST

START_TEST(read_dump)
{
	char *err;
	Buf b = {0};
	Diagram *d = readtext(
		"<diagram name=\"m\">\n"
		"  <param name=\"k\" value=\"[1 2]\" tunable=\"false\"/>\n"
		"  <param name=\"w\" value=\"2*pi\"/>\n"
		"  <solver stop=\"3\"/>\n"
		"  <subsystem name=\"s\">\n"
		"    <block type=\"Inport\" name=\"i\"/>\n"
		"    <block type=\"Outport\" name=\"o\"/>\n"
		"    <line from=\"i\" to=\"o\"/>\n"
		"  </subsystem>\n"
		"  <block type=\"Sine\" name=\"u\" frequency=\"w\" bias=\"1\"/>\n"
		"  <line from=\"u\" to=\"s\"/>\n"
		"</diagram>\n", &err);

	ck_assert_ptr_nonnull(d);
	dump_diagram(&b, d);
	ck_assert_str_eq(b.s,
		"diagram m\n"
		"solver method=- step=- stop=3 @4\n"
		"param k = [1 2] fixed @2\n"
		"param w = 2*pi @3\n"
		"subsystem s @5\n"
		"  block Inport i @6\n"
		"  block Outport o @7\n"
		"  line i -> o @8\n"
		"block Sine u @10 frequency=\"w\" bias=\"1\"\n"
		"line u -> s @11\n");
	free(b.s);
}
END_TEST

/* Beyond line 65535 libxml2 stores lines in 16 bits unless asked for big
 * lines: an element on line 70001 must still be reported there. */
START_TEST(read_line_numbers_past_65535)
{
	Buf b = {0};
	Diagram *d;
	int i;

	buf_puts(&b, "<diagram name=\"m\">\n");
	for (i = 2; i <= 70000; i++)
		buf_puts(&b, "  <!-- filler -->\n");
	buf_puts(&b, "  <block type=\"Clock\" name=\"c\"/>\n");   /* 70001 */
	buf_puts(&b, "  <line from=\"c\" to=\"y\"/>\n");          /* 70002 */
	buf_puts(&b, "  <block type=\"Outport\" name=\"y\"/>\n"); /* 70003 */
	buf_puts(&b, "</diagram>\n");
	d = readtmp(b.s);
	free(b.s);
	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(d->root.nblocks, 2);
	ck_assert_int_eq(d->root.blocks[0].loc.line, 70001);
	ck_assert_int_eq(d->root.lines[0].loc.line, 70002);
	ck_assert_int_eq(d->root.blocks[1].loc.line, 70003);
}
END_TEST

/* ---- xml_read: errors --------------------------------------------------- */

START_TEST(read_malformed_tag_mismatch)
{
	char *err;
	Diagram *d = readtext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" name=\"g\" k=\"1\">\n"
		"</diagram>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_gt(diag_nerr, 0);
	/* the mismatch is found at </diagram>, on line 3 */
	has_msg(err, 3, "error: malformed XML: ");
}
END_TEST

START_TEST(read_malformed_attribute)
{
	char *err;
	Diagram *d = readtext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" name=g k=\"1\"/>\n"
		"</diagram>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_gt(diag_nerr, 0);
	has_msg(err, 2, "error: malformed XML: ");
}
END_TEST

START_TEST(read_malformed_empty_file)
{
	char *err;
	Diagram *d = readtext("", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_gt(diag_nerr, 0);
	ck_assert_msg(strstr(err, "error: malformed XML") != NULL, "%s", err);
	ck_assert_msg(strncmp(err, tmppath, strlen(tmppath)) == 0, "%s", err);
}
END_TEST

START_TEST(read_schema_unknown_element)
{
	char *err;
	Diagram *d = readtext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Clock\" name=\"c\"/>\n"
		"  <wire from=\"c\" to=\"c\"/>\n"
		"</diagram>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_gt(diag_nerr, 0);
	has_msg(err, 3, "error: does not match the diagram schema: ");
	ck_assert_msg(strstr(err, "wire") != NULL, "%s", err);
}
END_TEST

START_TEST(read_schema_missing_attribute)
{
	char *err;
	Diagram *d = readtext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" k=\"1\"/>\n"
		"</diagram>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 2, "error: element 'block' is missing its attribute "
	        "'name'\n");
}
END_TEST

START_TEST(read_schema_wrong_root)
{
	char *err;
	Diagram *d = readtext("<model name=\"m\"/>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_gt(diag_nerr, 0);
	has_msg(err, 1, "error: does not match the diagram schema: ");
}
END_TEST

START_TEST(read_schema_param_in_subsystem)
{
	char *err;
	Diagram *d = readtext(
		"<diagram name=\"m\">\n"
		"  <subsystem name=\"s\">\n"
		"    <param name=\"k\" value=\"1\"/>\n"
		"  </subsystem>\n"
		"</diagram>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_gt(diag_nerr, 0);
	ck_assert_msg(strstr(err, "does not match the diagram schema") != NULL,
	              "%s", err);
}
END_TEST

START_TEST(read_two_solvers)
{
	char *err;
	Diagram *d = readtext(
		"<diagram name=\"m\">\n"
		"  <solver method=\"rk4\"/>\n"
		"  <solver method=\"euler\"/>\n"
		"</diagram>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 3, "error: more than one 'solver' element\n");
	has_msg(err, 2, "note: the first 'solver' is here\n");
}
END_TEST

START_TEST(read_bad_tunable)
{
	char *err;
	Diagram *d = readtext(
		"<diagram name=\"m\">\n"
		"  <param name=\"k\" value=\"1\" tunable=\"no\"/>\n"
		"</diagram>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 2, "error: attribute 'tunable' of 'param' must be 'true' "
	        "or 'false', not 'no'\n");
}
END_TEST

/* An internal subset could declare entities: refused, with its line. */
START_TEST(read_doctype_refused)
{
	char *err;
	Diagram *d = readtext(
		"<?xml version=\"1.0\"?>\n"
		"<!DOCTYPE diagram [\n"
		"  <!ENTITY k \"2\">\n"
		"]>\n"
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" name=\"g\" k=\"&k;\"/>\n"
		"</diagram>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_eq(diag_nerr, 1);
	ck_assert_msg(strstr(err, "error: a DOCTYPE is not allowed in a diagram")
	              != NULL, "%s", err);
	has_msg(err, 2, "error: a DOCTYPE is not allowed in a diagram");
}
END_TEST

/* Even a DOCTYPE that only names the root is refused. */
START_TEST(read_doctype_plain)
{
	char *err;
	Diagram *d = readtext(
		"<!DOCTYPE diagram SYSTEM \"http://example.invalid/d.dtd\">\n"
		"<diagram name=\"m\"/>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_eq(diag_nerr, 1);
	ck_assert_msg(strstr(err, "a DOCTYPE is not allowed") != NULL, "%s", err);
}
END_TEST

/* The line is that of the DOCTYPE itself, not of the text "<!DOCTYPE"
 * in a comment above it. */
START_TEST(read_doctype_line_after_comment)
{
	char *err;
	Diagram *d = readtext(
		"<?xml version=\"1.0\"?>\n"
		"<!-- a diagram never has a <!DOCTYPE ...> -->\n"
		"<!DOCTYPE diagram>\n"
		"<diagram name=\"m\"/>\n", &err);

	ck_assert_ptr_null(d);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 3, "error: a DOCTYPE is not allowed in a diagram\n");
}
END_TEST

START_TEST(read_missing_file)
{
	Diagram *d;
	char *err;

	capture();
	d = xml_read("data/no_such_file.xml");
	err = captured();
	ck_assert_ptr_null(d);
	ck_assert_int_eq(diag_nerr, 1);
	ck_assert_str_eq(err, "data/no_such_file.xml: error: cannot open: "
	                 "No such file or directory\n");
}
END_TEST

START_TEST(read_directory)
{
	Diagram *d;
	char *err;

	capture();
	d = xml_read("data");
	err = captured();
	ck_assert_ptr_null(d);
	ck_assert_int_eq(diag_nerr, 1);
	ck_assert_str_eq(err, "data: error: not a regular file\n");
}
END_TEST

/* A reader error leaves the counter for the next file's caller: a second
 * read of a good file after a failed one succeeds and adds nothing. */
START_TEST(read_after_error)
{
	Diagram *d;
	char *err;

	capture();
	d = xml_read("data/no_such_file.xml");
	err = captured();
	(void)err;
	ck_assert_ptr_null(d);
	ck_assert_int_eq(diag_nerr, 1);
	d = xml_read("data/read_basic.xml");
	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(diag_nerr, 1);
}
END_TEST

/* ---- check_diagram ------------------------------------------------------ */

START_TEST(check_good)
{
	Diagram *d = xml_read("data/read_basic.xml");
	char *err;
	int ok;

	ck_assert_ptr_nonnull(d);
	capture();
	ok = check_diagram(d);
	err = captured();
	ck_assert_int_eq(ok, 1);
	ck_assert_int_eq(diag_nerr, 0);
	ck_assert_str_eq(err, "");
}
END_TEST

START_TEST(check_duplicate_block)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Clock\" name=\"g\"/>\n"
		"  <block type=\"Gain\" name=\"g\" k=\"1\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 3, "error: duplicate block name 'g'\n");
	has_msg(err, 2, "note: 'g' was first defined here\n");
}
END_TEST

START_TEST(check_duplicate_subsystem_and_block)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <subsystem name=\"s\"/>\n"
		"  <block type=\"Clock\" name=\"s\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 3, "error: duplicate block name 's'\n");
	has_msg(err, 2, "note: 's' was first defined here\n");
}
END_TEST

/* Names are unique within one system only. */
START_TEST(check_same_name_other_system)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Clock\" name=\"c\"/>\n"
		"  <subsystem name=\"s\">\n"
		"    <block type=\"Clock\" name=\"c\"/>\n"
		"    <subsystem name=\"s\"/>\n"
		"  </subsystem>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 1);
	ck_assert_int_eq(diag_nerr, 0);
	ck_assert_str_eq(err, "");
}
END_TEST

START_TEST(check_duplicate_param)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <param name=\"k\" value=\"1\"/>\n"
		"  <param name=\"k\" value=\"2\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 3, "error: duplicate parameter name 'k'\n");
	has_msg(err, 2, "note: 'k' was first defined here\n");
}
END_TEST

START_TEST(check_invalid_identifiers)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"for\">\n"
		"  <param name=\"2x\" value=\"1\"/>\n"
		"  <block type=\"Clock\" name=\"1a\"/>\n"
		"  <block type=\"Clock\" name=\"my-block\"/>\n"
		"  <block type=\"Clock\" name=\"int\"/>\n"
		"  <block type=\"Clock\" name=\"\"/>\n"
		"  <subsystem name=\"a b\"/>\n"
		"  <block type=\"Clock\" name=\"_ok9\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 7);
	has_msg(err, 1, "error: invalid diagram name 'for': names are C "
	        "identifiers");
	has_msg(err, 2, "error: invalid parameter name '2x'");
	has_msg(err, 3, "error: invalid block name '1a'");
	has_msg(err, 4, "error: invalid block name 'my-block'");
	has_msg(err, 5, "error: invalid block name 'int'");
	has_msg(err, 6, "error: invalid block name ''");
	has_msg(err, 7, "error: invalid block name 'a b'");
	ck_assert_msg(strstr(err, "_ok9") == NULL, "%s", err);
}
END_TEST

START_TEST(check_is_identifier)
{
	ck_assert_int_eq(is_identifier("a"), 1);
	ck_assert_int_eq(is_identifier("_"), 1);
	ck_assert_int_eq(is_identifier("A_9z"), 1);
	ck_assert_int_eq(is_identifier("integer"), 1);  /* not a keyword */
	ck_assert_int_eq(is_identifier("9a"), 0);
	ck_assert_int_eq(is_identifier(""), 0);
	ck_assert_int_eq(is_identifier(NULL), 0);
	ck_assert_int_eq(is_identifier("a.b"), 0);
	ck_assert_int_eq(is_identifier("\xc3\xa9"), 0);  /* UTF-8 e-acute */
	ck_assert_int_eq(is_identifier("while"), 0);
	ck_assert_int_eq(is_identifier("_Bool"), 0);
	ck_assert_int_eq(is_identifier("restrict"), 0);
}
END_TEST

START_TEST(check_unknown_type)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gian\" name=\"g\" k=\"1\"/>\n"
		"  <block type=\"gain\" name=\"h\" k=\"1\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	/* one error each: the parameters of an unknown type are not checked */
	ck_assert_int_eq(diag_nerr, 2);
	has_msg(err, 2, "error: unknown block type 'Gian' for block 'g'\n");
	has_msg(err, 3, "error: unknown block type 'gain' for block 'h'\n");
	/* near misses get a suggestion; case does not count as a miss */
	has_msg(err, 2, "note: did you mean 'Gain'?\n");
	has_msg(err, 3, "note: did you mean 'Gain'?\n");
}
END_TEST

START_TEST(check_block_type_subsystem)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Subsystem\" name=\"s\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 2, "error: block 's' has type Subsystem: write a "
	        "<subsystem> element instead\n");
}
END_TEST

START_TEST(check_unknown_parameter)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" name=\"g\" k=\"1\" gian=\"2\"/>\n"
		"  <block type=\"Clock\" name=\"c\" period=\"2\"/>\n"
		"  <block type=\"Integrator\" name=\"x\" x0=\"1\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 3);
	has_msg(err, 2, "error: unknown parameter 'gian' for Gain block 'g'\n");
	has_msg(err, 2, "note: Gain takes: k\n");
	has_msg(err, 3, "error: unknown parameter 'period' for Clock block "
	        "'c'\n");
	has_msg(err, 3, "note: Clock takes no parameters\n");
	has_msg(err, 4, "error: unknown parameter 'x0' for Integrator block "
	        "'x'\n");
	has_msg(err, 4, "note: Integrator takes: ic, upper, lower, reset, icsource, stateport\n");
}
END_TEST

START_TEST(check_missing_parameter)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"TransferFcn\" name=\"tf\" num=\"1\"/>\n"
		"  <block type=\"StateSpace\" name=\"ss\" A=\"1\" C=\"1\"/>\n"
		"  <block type=\"Integrator\" name=\"x\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	/* den of tf, B and D of ss; the Integrator's are all optional */
	ck_assert_int_eq(diag_nerr, 3);
	has_msg(err, 2, "error: TransferFcn block 'tf' is missing its "
	        "parameter 'den'\n");
	has_msg(err, 3, "error: StateSpace block 'ss' is missing its "
	        "parameter 'B'\n");
	has_msg(err, 3, "error: StateSpace block 'ss' is missing its "
	        "parameter 'D'\n");
}
END_TEST

START_TEST(check_line_missing_block)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Clock\" name=\"c\"/>\n"
		"  <subsystem name=\"s\">\n"
		"    <block type=\"Gain\" name=\"g\" k=\"1\"/>\n"
		"  </subsystem>\n"
		"  <line from=\"c\" to=\"nosuch\"/>\n"
		"  <line from=\"ghost:2\" to=\"s\"/>\n"
		"  <line from=\"c\" to=\"g\"/>\n"
		"  <line from=\"c\" to=\"s/g\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 4);
	has_msg(err, 6, "error: line to missing block 'nosuch'\n");
	has_msg(err, 7, "error: line from missing block 'ghost'\n");
	/* a line never reaches into a subsystem */
	has_msg(err, 8, "error: line to missing block 'g'\n");
	has_msg(err, 9, "error: line to missing block 's/g'\n");
}
END_TEST

START_TEST(check_line_bad_port)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Sum\" name=\"a\"/>\n"
		"  <line from=\"a\" to=\"a:0\"/>\n"
		"  <line from=\"a:x.y\" to=\"a\"/>\n"
		"  <line from=\"a:\" to=\"a:2\"/>\n"
		"  <line from=\"a:1\" to=\"a:-1\"/>\n"
		"  <line from=\"a:1x\" to=\"a: 1\"/>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 6);
	has_msg(err, 3, "error: bad port in to=\"a:0\": expected 'block', "
	        "'block:N' with 1 <= N <= 9999999, or 'block:NAME' (a port of a "
	        "subsystem or DaveML block by its Inport's or Outport's name)\n");
	has_msg(err, 4, "error: bad port in from=\"a:x.y\": expected");
	has_msg(err, 5, "error: bad port in from=\"a:\": expected");
	has_msg(err, 6, "error: bad port in to=\"a:-1\": expected");
	has_msg(err, 7, "error: bad port in from=\"a:1x\": expected");
	has_msg(err, 7, "error: bad port in to=\"a: 1\": expected");
}
END_TEST

/* A port number too large for an int must be refused, not wrap around to
 * some other port (4294967297 is 2^32 + 1); 9999999, the largest allowed,
 * passes the check and is then a port the block does not have. */
START_TEST(check_line_port_overflow)
{
	Diagram *d;
	char *err;
	int ok;

	ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Outport\" name=\"y\"/>\n"
		"  <block type=\"Outport\" name=\"z\"/>\n"
		"  <line from=\"c:4294967297\" to=\"y\"/>\n"
		"  <line from=\"c:99999999999999999999\" to=\"z\"/>\n"
		"  <line from=\"c\" to=\"z:10000000\"/>\n"
		"</diagram>\n", &err);
	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 3);
	has_msg(err, 5, "error: bad port in from=\"c:4294967297\": expected");
	has_msg(err, 6, "error: bad port in from=\"c:99999999999999999999\": "
	        "expected");
	has_msg(err, 7, "error: bad port in to=\"z:10000000\": expected");

	diag_nerr = 0;
	d = readtmp(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Outport\" name=\"y\"/>\n"
		"  <line from=\"c:9999999\" to=\"y\"/>\n"
		"</diagram>\n");
	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(check_diagram(d), 1);
	capture();
	ck_assert_ptr_null(elab_model(d));
	err = captured();
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 4, "error: block 'c' has no output port 9999999 (it has "
	        "1)\n");
}
END_TEST

/* Every error of the pass is reported, not only the first. */
START_TEST(check_collects_all)
{
	char *err;
	int ok = checktext(
		"<diagram name=\"m\">\n"
		"  <block type=\"Nope\" name=\"a\"/>\n"
		"  <block type=\"Gain\" name=\"b\"/>\n"
		"  <subsystem name=\"s\">\n"
		"    <block type=\"Clock\" name=\"9\"/>\n"
		"    <line from=\"x\" to=\"y:0\"/>\n"
		"  </subsystem>\n"
		"</diagram>\n", &err);

	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 5);
	has_msg(err, 2, "error: unknown block type 'Nope'");
	has_msg(err, 3, "error: Gain block 'b' is missing its parameter 'k'");
	has_msg(err, 5, "error: invalid block name '9'");
	has_msg(err, 6, "error: line from missing block 'x'");
	has_msg(err, 6, "error: bad port in to=\"y:0\"");
}
END_TEST

/* ---- the suite ---------------------------------------------------------- */

static Suite *
suite(void)
{
	Suite *s = suite_create("read");
	TCase *r = tcase_create("xml_read");
	TCase *e = tcase_create("xml_read_errors");
	TCase *c = tcase_create("check_diagram");

	tcase_add_checked_fixture(r, setup, teardown);
	tcase_add_checked_fixture(e, setup, teardown);
	tcase_add_checked_fixture(c, setup, teardown);
	tcase_set_timeout(r, 30);
	tcase_add_test(r, read_header);
	tcase_add_test(r, read_params);
	tcase_add_test(r, read_blocks);
	tcase_add_test(r, read_subsystems);
	tcase_add_test(r, read_lines);
	tcase_add_test(r, read_multiline_element_line);
	tcase_add_test(r, read_no_solver);
	tcase_add_test(r, read_attribute_entities);
	tcase_add_test(r, read_dump);
	tcase_add_test(r, read_line_numbers_past_65535);
	tcase_add_test(e, read_malformed_tag_mismatch);
	tcase_add_test(e, read_malformed_attribute);
	tcase_add_test(e, read_malformed_empty_file);
	tcase_add_test(e, read_schema_unknown_element);
	tcase_add_test(e, read_schema_missing_attribute);
	tcase_add_test(e, read_schema_wrong_root);
	tcase_add_test(e, read_schema_param_in_subsystem);
	tcase_add_test(e, read_two_solvers);
	tcase_add_test(e, read_bad_tunable);
	tcase_add_test(e, read_doctype_refused);
	tcase_add_test(e, read_doctype_plain);
	tcase_add_test(e, read_doctype_line_after_comment);
	tcase_add_test(e, read_missing_file);
	tcase_add_test(e, read_directory);
	tcase_add_test(e, read_after_error);
	tcase_add_test(c, check_good);
	tcase_add_test(c, check_duplicate_block);
	tcase_add_test(c, check_duplicate_subsystem_and_block);
	tcase_add_test(c, check_same_name_other_system);
	tcase_add_test(c, check_duplicate_param);
	tcase_add_test(c, check_invalid_identifiers);
	tcase_add_test(c, check_is_identifier);
	tcase_add_test(c, check_unknown_type);
	tcase_add_test(c, check_block_type_subsystem);
	tcase_add_test(c, check_unknown_parameter);
	tcase_add_test(c, check_missing_parameter);
	tcase_add_test(c, check_line_missing_block);
	tcase_add_test(c, check_line_bad_port);
	tcase_add_test(c, check_line_port_overflow);
	tcase_add_test(c, check_collects_all);
	suite_add_tcase(s, r);
	suite_add_tcase(s, e);
	suite_add_tcase(s, c);
	return s;
}

int
main(void)
{
	SRunner *sr = srunner_create(suite());
	int nfail;

	srunner_run_all(sr, CK_NORMAL);
	nfail = srunner_ntests_failed(sr);
	srunner_free(sr);
	return nfail ? EXIT_FAILURE : EXIT_SUCCESS;
}
