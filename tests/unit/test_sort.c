/*
 * test_sort.c - unit tests of the execution order and of algebraic-loop
 * detection (sort.c, sort_model; dump_order).
 *
 * Small diagrams are written to temporary files; data/sort_order.xml is the
 * fixture of the dump.  Expected orders were worked out by hand from the
 * rule in sort.c's header: a block runs after the drivers of its
 * direct-feedthrough inputs, and among the blocks that are ready the one
 * first in the document runs first.  Loop messages are captured from
 * stderr.  Two diagrams of 100 000 blocks are generated in memory to check
 * that neither the order nor the loop search recurses.
 *
 * The compiler keeps global state (diag_nerr, the arena): each test starts
 * with diag_nerr = 0 and ends with xfree_all().
 */
#define _POSIX_C_SOURCE 200809L
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "blockc.h"
#include "testutil.h"

enum { BIG = 100000 };

/* ---- helpers ------------------------------------------------------------ */

/* Reads, checks and elaborates the file at path; all must pass quietly. */
static Model *
model_file(const char *path)
{
	Diagram *d;
	Model *m = NULL;
	char *err;

	capture();
	d = xml_read(path);
	if (path == tmppath)
		unlink(tmppath);
	if (d && check_diagram(d))
		m = elab_model(d);
	err = captured();
	ck_assert_msg(m != NULL && diag_nerr == 0,
	              "the diagram does not elaborate:\n%s", err);
	return m;
}

static Model *
model(const char *text)
{
	return model_file(writetmp(text));
}

/* Sorts m; the messages go to *err.  Returns sort_model's result. */
static int
sort(Model *m, char **err)
{
	int ok;
	capture();
	ok = sort_model(m);
	*err = captured();
	return ok;
}

/* Asserts that the order is a permutation of the live blocks in which
 * every block comes after the drivers of its feedthrough inputs. */
static void
order_valid(const Model *m)
{
	int *pos = xalloc((size_t)m->nblocks * sizeof *pos);
	int i, j, nlive = 0;

	for (i = 0; i < m->nblocks; i++)
		pos[i] = -1;
	for (i = 0; i < m->norder; i++) {
		int b = m->order[i];
		ck_assert_int_ge(b, 0);
		ck_assert_int_lt(b, m->nblocks);
		ck_assert_int_eq(pos[b], -1);
		pos[b] = i;
	}
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (b->virt || b->kind == BK_NKINDS) {
			ck_assert_int_eq(pos[i], -1);
			continue;
		}
		nlive++;
		ck_assert_int_ge(pos[i], 0);
		for (j = 0; j < b->nin; j++)
			if (b->ft[j])
				ck_assert_int_lt(pos[b->in[j].block], pos[i]);
	}
	ck_assert_int_eq(m->norder, nlive);
}

/* Asserts that the order, as paths separated by spaces, is want. */
static void
order_is(const Model *m, const char *want)
{
	Buf b = {0};
	int i;

	order_valid(m);
	buf_puts(&b, "");
	for (i = 0; i < m->norder; i++)
		buf_printf(&b, "%s%s", i ? " " : "", m->blocks[m->order[i]].path);
	ck_assert_str_eq(b.s, want);
	free(b.s);
}

/* Asserts that err holds "<tmppath>:<line>: <rest>" after *at, and moves
 * *at past it, so successive calls check the order of the messages. */
static void
next_msg(const char *err, const char **at, int line, const char *rest)
{
	char *want = xprintf("%s:%d: %s", tmppath, line, rest);
	const char *p = strstr(*at, want);
	ck_assert_msg(p != NULL, "expected \"%s\" after offset %d in:\n%s",
	              want, (int)(*at - err), err);
	*at = p + strlen(want);
}

/* The number of times part occurs in s, not overlapping.  (Not a loop of
 * strstr: ASan's strstr measures the whole rest of s at every call, which
 * made the 100 000-line messages of big_cycle quadratic.) */
static int
count_lines(const char *s, const char *part)
{
	size_t k = strlen(part);
	int n = 0;
	const char *p;
	for (p = s; *p; p++)
		if (strncmp(p, part, k) == 0) {
			n++;
			p += k - 1;
		}
	return n;
}

/* Asserts that the line starting at *at ends with want (want holds its
 * newline), and moves *at to the next line. */
static void
line_ends(const char **at, const char *want)
{
	const char *eol = strchr(*at, '\n');
	size_t len, k = strlen(want);
	ck_assert_msg(eol != NULL, "no line where \"%s\" should be", want);
	len = (size_t)(eol + 1 - *at);
	ck_assert_msg(len >= k && memcmp(eol + 1 - k, want, k) == 0,
	              "\"%.*s\" is not \"...%s\"", (int)len, *at, want);
	*at = eol + 1;
}

static const char hint[] = "note: break the loop with a block that has no "
	"direct feedthrough: an Integrator, a strictly proper TransferFcn, or a "
	"StateSpace with D = 0\n";

/* ---- execution order ---------------------------------------------------- */

START_TEST(order_against_document)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Outport\" name=\"y\"/>\n"
		"  <block type=\"Gain\" name=\"g\" k=\"2\"/>\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <line from=\"c\" to=\"g\"/>\n"
		"  <line from=\"g\" to=\"y\"/>\n"
		"</diagram>\n");
	char *err;

	ck_assert_int_eq(sort(m, &err), 1);
	ck_assert_str_eq(err, "");
	order_is(m, "c g y");
}
END_TEST

/* c feeds g2 and g1, which both feed s: g2 is first in the document. */
START_TEST(order_ties_by_document)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Sum\" name=\"s\"/>\n"
		"  <block type=\"Gain\" name=\"g2\" k=\"2\"/>\n"
		"  <block type=\"Gain\" name=\"g1\" k=\"1\"/>\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <line from=\"c\" to=\"g1\"/>\n"
		"  <line from=\"c\" to=\"g2\"/>\n"
		"  <line from=\"g1\" to=\"s:1\"/>\n"
		"  <line from=\"g2\" to=\"s:2\"/>\n"
		"</diagram>\n");
	char *err;

	ck_assert_int_eq(sort(m, &err), 1);
	order_is(m, "c g2 g1 s");
}
END_TEST

/* Ready at first: a1 and b1.  After a1, a2 is ready and comes before b1
 * in the document, so it runs before b1. */
START_TEST(order_ready_block_first_in_document)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" name=\"a2\" k=\"1\"/>\n"
		"  <block type=\"Gain\" name=\"b2\" k=\"1\"/>\n"
		"  <block type=\"Constant\" name=\"a1\" value=\"1\"/>\n"
		"  <block type=\"Constant\" name=\"b1\" value=\"1\"/>\n"
		"  <line from=\"a1\" to=\"a2\"/>\n"
		"  <line from=\"b1\" to=\"b2\"/>\n"
		"</diagram>\n");
	char *err;

	ck_assert_int_eq(sort(m, &err), 1);
	order_is(m, "a1 a2 b1 b2");
}
END_TEST

/* x' = c - g(x): the Integrator's output is a state, so x is ready at
 * once; g reads x; s reads c and g. */
START_TEST(order_integrator_free)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Integrator\" name=\"x\"/>\n"
		"  <block type=\"Gain\" name=\"g\" k=\"2\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+-\"/>\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"g\" to=\"s:2\"/>\n"
		"  <line from=\"s\" to=\"x\"/>\n"
		"  <line from=\"x\" to=\"g\"/>\n"
		"</diagram>\n");
	char *err;

	ck_assert_int_eq(sort(m, &err), 1);
	ck_assert_str_eq(err, "");
	order_is(m, "x g c s");
}
END_TEST

/* A strictly proper TransferFcn and a StateSpace with D = 0 read only
 * their states at output time: both break the loop. */
START_TEST(order_no_feedthrough_blocks)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"TransferFcn\" name=\"tf\" num=\"1\" den=\"[1 1]\"/>\n"
		"  <block type=\"StateSpace\" name=\"ss\" A=\"-1\" B=\"1\" C=\"1\" "
		"D=\"0\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+-\"/>\n"
		"  <block type=\"Sum\" name=\"t\" signs=\"+-\"/>\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"tf\" to=\"s:2\"/>\n"
		"  <line from=\"s\" to=\"tf\"/>\n"
		"  <line from=\"c\" to=\"t:1\"/>\n"
		"  <line from=\"ss\" to=\"t:2\"/>\n"
		"  <line from=\"t\" to=\"ss\"/>\n"
		"</diagram>\n");
	char *err;

	ck_assert_int_eq(sort(m, &err), 1);
	ck_assert_str_eq(err, "");
	ck_assert_int_eq(m->blocks[0].ft[0], 0);
	ck_assert_int_eq(m->blocks[1].ft[0], 0);
	order_is(m, "tf ss c s t");
}
END_TEST

/* Subsystem ports are virtual: not in the order, and their readers wait
 * for the real drivers. */
START_TEST(order_dump_fixture)
{
	Model *m = model_file("data/sort_order.xml");
	Buf b = {0};
	char *err;

	ck_assert_int_eq(sort(m, &err), 1);
	ck_assert_str_eq(err, "");
	order_valid(m);
	dump_order(&b, m);
	ck_assert_str_eq(b.s,
		"order ordered\n"
		"  plant\n"
		"  y\n"
		"  ref\n"
		"  ctl/e\n"
		"  ctl/kp\n");
	free(b.s);
}
END_TEST

/* ---- algebraic loops ---------------------------------------------------- */

START_TEST(loop_self)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Sum\" name=\"s\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"s\" to=\"s:2\"/>\n"
		"</diagram>\n");
	char *err;
	const char *at;

	ck_assert_int_eq(sort(m, &err), 0);
	ck_assert_int_eq(diag_nerr, 1);
	at = err;
	next_msg(err, &at, 3, "error: algebraic loop: block 's' feeds itself "
	         "directly\n");
	next_msg(err, &at, 3, "note: 's' (Sum) feeds 's' directly\n");
	next_msg(err, &at, 3, hint);
	ck_assert_str_eq(at, "");
}
END_TEST

START_TEST(loop_two_blocks)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+-\"/>\n"
		"  <block type=\"Gain\" name=\"g\" k=\"2\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"g\" to=\"s:2\"/>\n"
		"  <line from=\"s\" to=\"g\"/>\n"
		"</diagram>\n");
	char *err;
	const char *at;

	ck_assert_int_eq(sort(m, &err), 0);
	ck_assert_int_eq(diag_nerr, 1);
	at = err;
	next_msg(err, &at, 3, "error: algebraic loop: 2 blocks feed each other "
	         "directly, starting at 's'\n");
	next_msg(err, &at, 3, "note: 's' (Sum) feeds 'g' directly\n");
	next_msg(err, &at, 4, "note: 'g' (Gain) feeds 's' directly\n");
	next_msg(err, &at, 3, hint);
	ck_assert_str_eq(at, "");
}
END_TEST

/* lead -> s -> ctl/kp -> lead, through the subsystem's virtual ports; the
 * biproper TransferFcn has feedthrough.  The report starts at the loop's
 * first block in the document (lead) and follows the lines from there. */
START_TEST(loop_three_blocks_through_subsystem)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Clock\" name=\"c\"/>\n"
		"  <block type=\"TransferFcn\" name=\"lead\" num=\"[1 2]\" "
		"den=\"[1 1]\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+-\"/>\n"
		"  <subsystem name=\"ctl\">\n"
		"    <block type=\"Inport\" name=\"e\"/>\n"
		"    <block type=\"Gain\" name=\"kp\" k=\"2\"/>\n"
		"    <block type=\"Outport\" name=\"u\"/>\n"
		"    <line from=\"e\" to=\"kp\"/>\n"
		"    <line from=\"kp\" to=\"u\"/>\n"
		"  </subsystem>\n"
		"  <block type=\"Outport\" name=\"y\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"s\" to=\"ctl\"/>\n"
		"  <line from=\"ctl\" to=\"lead\"/>\n"
		"  <line from=\"lead\" to=\"s:2\"/>\n"
		"  <line from=\"lead\" to=\"y\"/>\n"
		"</diagram>\n");
	char *err;
	const char *at;

	ck_assert_int_eq(sort(m, &err), 0);
	ck_assert_int_eq(diag_nerr, 1);
	at = err;
	next_msg(err, &at, 3, "error: algebraic loop: 3 blocks feed each other "
	         "directly, starting at 'lead'\n");
	next_msg(err, &at, 3, "note: 'lead' (TransferFcn) feeds 's' directly\n");
	next_msg(err, &at, 4, "note: 's' (Sum) feeds 'ctl/kp' directly\n");
	next_msg(err, &at, 7, "note: 'ctl/kp' (Gain) feeds 'lead' directly\n");
	next_msg(err, &at, 3, hint);
	ck_assert_str_eq(at, "");
}
END_TEST

START_TEST(loop_statespace_with_d)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+-\"/>\n"
		"  <block type=\"StateSpace\" name=\"ss\" A=\"-1\" B=\"1\" C=\"1\" "
		"D=\"0.5\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"ss\" to=\"s:2\"/>\n"
		"  <line from=\"s\" to=\"ss\"/>\n"
		"</diagram>\n");
	char *err;
	const char *at;

	ck_assert_int_eq(sort(m, &err), 0);
	ck_assert_int_eq(diag_nerr, 1);
	at = err;
	next_msg(err, &at, 3, "error: algebraic loop: 2 blocks feed each other "
	         "directly, starting at 's'\n");
	next_msg(err, &at, 3, "note: 's' (Sum) feeds 'ss' directly\n");
	next_msg(err, &at, 4, "note: 'ss' (StateSpace) feeds 's' directly\n");
}
END_TEST

/* Every loop is reported, each once; the blocks behind a loop (y) are
 * not. */
START_TEST(loop_two_loops)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Sum\" name=\"a\"/>\n"
		"  <block type=\"Sum\" name=\"b\"/>\n"
		"  <block type=\"Gain\" name=\"g\" k=\"1\"/>\n"
		"  <block type=\"Outport\" name=\"y\"/>\n"
		"  <line from=\"c\" to=\"a:1\"/>\n"
		"  <line from=\"a\" to=\"a:2\"/>\n"
		"  <line from=\"c\" to=\"b:1\"/>\n"
		"  <line from=\"g\" to=\"b:2\"/>\n"
		"  <line from=\"b\" to=\"g\"/>\n"
		"  <line from=\"g\" to=\"y\"/>\n"
		"</diagram>\n");
	char *err;

	ck_assert_int_eq(sort(m, &err), 0);
	ck_assert_int_eq(diag_nerr, 2);
	ck_assert_int_eq(count_lines(err, ": error: "), 2);
	ck_assert_int_eq(count_lines(err, "algebraic loop: "), 2);
	ck_assert_msg(strstr(err, "block 'a' feeds itself directly") != NULL,
	              "%s", err);
	ck_assert_msg(strstr(err, "2 blocks feed each other directly, starting "
	                     "at 'b'") != NULL, "%s", err);
	ck_assert_msg(strstr(err, "'y'") == NULL, "%s", err);
}
END_TEST

/* s feeds a and b, both feed s back: one loop of three blocks, reported
 * by its shortest cycle s -> a -> s and a count of the rest. */
START_TEST(loop_more_blocks_in_component)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+++\"/>\n"
		"  <block type=\"Gain\" name=\"a\" k=\"1\"/>\n"
		"  <block type=\"Gain\" name=\"b\" k=\"2\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"a\" to=\"s:2\"/>\n"
		"  <line from=\"b\" to=\"s:3\"/>\n"
		"  <line from=\"s\" to=\"a\"/>\n"
		"  <line from=\"s\" to=\"b\"/>\n"
		"</diagram>\n");
	char *err;
	const char *at;

	ck_assert_int_eq(sort(m, &err), 0);
	ck_assert_int_eq(diag_nerr, 1);
	at = err;
	next_msg(err, &at, 3, "error: algebraic loop: 2 blocks feed each other "
	         "directly, starting at 's'\n");
	next_msg(err, &at, 3, "note: 's' (Sum) feeds 'a' directly\n");
	next_msg(err, &at, 4, "note: 'a' (Gain) feeds 's' directly\n");
	next_msg(err, &at, 3, "note: 1 more block belongs to the same loop\n");
	next_msg(err, &at, 3, hint);
}
END_TEST

START_TEST(loop_more_blocks_plural)
{
	Model *m = model(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"++++\"/>\n"
		"  <block type=\"Gain\" name=\"a\" k=\"1\"/>\n"
		"  <block type=\"Gain\" name=\"b\" k=\"2\"/>\n"
		"  <block type=\"Gain\" name=\"d\" k=\"3\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"a\" to=\"s:2\"/>\n"
		"  <line from=\"b\" to=\"s:3\"/>\n"
		"  <line from=\"d\" to=\"s:4\"/>\n"
		"  <line from=\"s\" to=\"a\"/>\n"
		"  <line from=\"s\" to=\"b\"/>\n"
		"  <line from=\"s\" to=\"d\"/>\n"
		"</diagram>\n");
	char *err;
	const char *at;

	ck_assert_int_eq(sort(m, &err), 0);
	ck_assert_int_eq(diag_nerr, 1);
	at = err;
	next_msg(err, &at, 3, "error: algebraic loop: 2 blocks feed each other "
	         "directly, starting at 's'\n");
	next_msg(err, &at, 3, "note: 2 more blocks belong to the same loop\n");
}
END_TEST

/* A subsystem whose output is wired straight back to its input, through
 * nothing but its own ports: a user error, reported as one, not an
 * internal error of the compiler. */
START_TEST(loop_through_ports_only)
{
	Diagram *d;
	Model *m;
	char *err;
	int ok;

	d = readtmp(
		"<diagram name=\"m\">\n"
		"  <subsystem name=\"sub\">\n"
		"    <block type=\"Inport\" name=\"i\"/>\n"
		"    <block type=\"Outport\" name=\"o\"/>\n"
		"    <line from=\"i\" to=\"o\"/>\n"
		"  </subsystem>\n"
		"  <line from=\"sub\" to=\"sub\"/>\n"
		"</diagram>\n");
	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(check_diagram(d), 1);
	capture();
	m = elab_model(d);
	ok = m && sort_model(m);
	err = captured();
	ck_assert_int_eq(ok, 0);
	ck_assert_int_ge(diag_nerr, 1);
	ck_assert_msg(strncmp(err, tmppath, strlen(tmppath)) == 0 &&
	              strstr(err, ": error: ") != NULL, "%s", err);
}
END_TEST

/* ---- 100 000 blocks ----------------------------------------------------- */

/* c -> g1 -> ... -> g100000 -> y: the order is the document's. */
START_TEST(big_chain)
{
	Buf b = {0};
	Model *m;
	char *err;
	int i;

	buf_puts(&b, "<diagram name=\"m\">\n"
	         "  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n");
	for (i = 1; i <= BIG; i++)
		buf_printf(&b, "  <block type=\"Gain\" name=\"g%d\" k=\"2\"/>\n", i);
	buf_puts(&b, "  <block type=\"Outport\" name=\"y\"/>\n"
	         "  <line from=\"c\" to=\"g1\"/>\n");
	for (i = 1; i < BIG; i++)
		buf_printf(&b, "  <line from=\"g%d\" to=\"g%d\"/>\n", i, i + 1);
	buf_printf(&b, "  <line from=\"g%d\" to=\"y\"/>\n</diagram>\n", BIG);
	m = model(b.s);
	free(b.s);
	ck_assert_int_eq(m->nblocks, BIG + 2);
	ck_assert_int_eq(sort(m, &err), 1);
	ck_assert_str_eq(err, "");
	ck_assert_int_eq(m->norder, BIG + 2);
	for (i = 0; i < m->norder; i++)
		ck_assert_int_eq(m->order[i], i);
	order_valid(m);
}
END_TEST

/* The same chain hung behind a two-block loop: the loop search walks the
 * whole chain depth first, and reports the loop alone. */
START_TEST(big_chain_behind_loop)
{
	Buf b = {0};
	Model *m;
	char *err;
	const char *at;
	int i;

	buf_puts(&b, "<diagram name=\"m\">\n"
	         "  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
	         "  <block type=\"Sum\" name=\"s\"/>\n"
	         "  <block type=\"Gain\" name=\"g\" k=\"0.5\"/>\n");
	for (i = 1; i <= BIG; i++)
		buf_printf(&b, "  <block type=\"Gain\" name=\"h%d\" k=\"2\"/>\n", i);
	buf_puts(&b, "  <line from=\"c\" to=\"s:1\"/>\n"
	         "  <line from=\"g\" to=\"s:2\"/>\n"
	         "  <line from=\"s\" to=\"g\"/>\n"
	         "  <line from=\"g\" to=\"h1\"/>\n");
	for (i = 1; i < BIG; i++)
		buf_printf(&b, "  <line from=\"h%d\" to=\"h%d\"/>\n", i, i + 1);
	buf_puts(&b, "</diagram>\n");
	m = model(b.s);
	free(b.s);
	ck_assert_int_eq(sort(m, &err), 0);
	ck_assert_int_eq(diag_nerr, 1);
	at = err;
	next_msg(err, &at, 3, "error: algebraic loop: 2 blocks feed each other "
	         "directly, starting at 's'\n");
	next_msg(err, &at, 3, "note: 's' (Sum) feeds 'g' directly\n");
	next_msg(err, &at, 4, "note: 'g' (Gain) feeds 's' directly\n");
	next_msg(err, &at, 3, hint);
	ck_assert_str_eq(at, "");
}
END_TEST

/* g1 -> g2 -> ... -> g100000 -> g1, all Gains (g1's 2x2 matrix gives the
 * loop its width): one loop of 100 000 blocks, in order. */
START_TEST(big_cycle)
{
	Buf b = {0};
	Model *m;
	char *err;
	const char *at;
	int i;

	buf_puts(&b, "<diagram name=\"m\">\n"
	         "  <block type=\"Gain\" name=\"g1\" k=\"[1 0; 0 1]\"/>\n");
	for (i = 2; i <= BIG; i++)
		buf_printf(&b, "  <block type=\"Gain\" name=\"g%d\" k=\"2\"/>\n", i);
	for (i = 1; i < BIG; i++)
		buf_printf(&b, "  <line from=\"g%d\" to=\"g%d\"/>\n", i, i + 1);
	buf_printf(&b, "  <line from=\"g%d\" to=\"g1\"/>\n</diagram>\n", BIG);
	m = model(b.s);
	free(b.s);
	ck_assert_int_eq(m->blocks[BIG - 1].out_width[0], 2);
	ck_assert_int_eq(sort(m, &err), 0);
	ck_assert_int_eq(diag_nerr, 1);
	at = err;
	next_msg(err, &at, 2, "error: algebraic loop: 100000 blocks feed each "
	         "other directly, starting at 'g1'\n");
	next_msg(err, &at, 2, "note: 'g1' (Gain) feeds 'g2' directly\n");
	for (i = 2; i < BIG; i++)
		line_ends(&at, xprintf("note: 'g%d' (Gain) feeds 'g%d' directly\n",
		                       i, i + 1));
	line_ends(&at, xprintf("note: 'g%d' (Gain) feeds 'g1' directly\n", BIG));
	ck_assert_int_eq(count_lines(err, "\n"), BIG + 2);
	ck_assert_int_eq(count_lines(err, ": error: "), 1);
}
END_TEST

/* ---- the suite ---------------------------------------------------------- */

static Suite *
suite(void)
{
	Suite *s = suite_create("sort");
	TCase *o = tcase_create("order");
	TCase *l = tcase_create("loops");
	TCase *b = tcase_create("big");

	tcase_add_checked_fixture(o, setup, teardown);
	tcase_add_checked_fixture(l, setup, teardown);
	tcase_add_checked_fixture(b, setup, teardown);
	tcase_set_timeout(b, 300);
	tcase_add_test(o, order_against_document);
	tcase_add_test(o, order_ties_by_document);
	tcase_add_test(o, order_ready_block_first_in_document);
	tcase_add_test(o, order_integrator_free);
	tcase_add_test(o, order_no_feedthrough_blocks);
	tcase_add_test(o, order_dump_fixture);
	tcase_add_test(l, loop_self);
	tcase_add_test(l, loop_two_blocks);
	tcase_add_test(l, loop_three_blocks_through_subsystem);
	tcase_add_test(l, loop_statespace_with_d);
	tcase_add_test(l, loop_two_loops);
	tcase_add_test(l, loop_more_blocks_in_component);
	tcase_add_test(l, loop_more_blocks_plural);
	tcase_add_test(l, loop_through_ports_only);
	tcase_add_test(b, big_chain);
	tcase_add_test(b, big_chain_behind_loop);
	tcase_add_test(b, big_cycle);
	suite_add_tcase(s, o);
	suite_add_tcase(s, l);
	suite_add_tcase(s, b);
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
