/*
 * test_widths.c - unit tests of elaboration (elaborate.c, elab_model, and
 * the width and realization rules of blocks.c): signal widths, subsystem
 * flattening, tunable parameters in coefficients, TransferFcn
 * realization, and the errors of each.
 *
 * Each case is a small diagram written to a temporary file; the expected
 * widths, wiring and coefficients were worked out by hand from the
 * diagram and docs/blocks.md, not copied from the compiler's output.
 * Messages are captured from stderr to check their text and line.
 *
 * The compiler keeps global state (diag_nerr, the arena): each test starts
 * with diag_nerr = 0 and ends with xfree_all().
 */
#define _POSIX_C_SOURCE 200809L
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "blockc.h"
#include "testutil.h"

/* ---- helpers ------------------------------------------------------------ */

/* Reads, checks (both must pass) and elaborates text; the messages of
 * elaboration go to *err.  Returns elab_model's result. */
static Model *
elab(const char *text, char **err)
{
	Diagram *d;
	Model *m;

	capture();
	d = readtmp(text);
	if (d && !check_diagram(d))
		d = NULL;
	*err = captured();
	ck_assert_msg(d != NULL, "the diagram does not read or check:\n%s", *err);
	capture();
	m = elab_model(d);
	*err = captured();
	return m;
}

/* Elaborates text that must elaborate without any message. */
static Model *
elab_ok(const char *text)
{
	char *err;
	Model *m = elab(text, &err);
	ck_assert_msg(m != NULL && diag_nerr == 0,
	              "elaboration failed:\n%s", err);
	ck_assert_str_eq(err, "");
	return m;
}

/* Elaborates text that must fail; returns the messages. */
static char *
elab_fails(const char *text)
{
	char *err;
	Model *m = elab(text, &err);
	ck_assert_msg(m == NULL, "elaboration succeeded");
	ck_assert_int_gt(diag_nerr, 0);
	return err;
}

static void
has_msg(const char *err, int line, const char *rest)
{
	char *want = xprintf("%s:%d: %s", tmppath, line, rest);
	ck_assert_msg(strstr(err, want) != NULL,
	              "expected \"%s\" in the messages:\n%s", want, err);
}

static Block *
blk(Model *m, const char *path)
{
	int i;
	for (i = 0; i < m->nblocks; i++)
		if (strcmp(m->blocks[i].path, path) == 0)
			return &m->blocks[i];
	ck_abort_msg("no block '%s'", path);
	return NULL;
}

static int
idx(Model *m, const char *path)
{
	return blk(m, path)->index;
}

/* The coefficient `name` ("a" for <cname>_a) of b. */
static const Coef *
coef(const Block *b, const char *name)
{
	char *full = xprintf("%s_%s", b->cname, name);
	int i;
	for (i = 0; i < b->ncoef; i++)
		if (strcmp(b->coef[i].name, full) == 0)
			return &b->coef[i];
	ck_abort_msg("block '%s' has no coefficient '%s'", b->path, full);
	return NULL;
}

/* Asserts that coefficient `name` of b is constant and holds the n values
 * v, to rounding. */
static void
coef_is(const Block *b, const char *name, int n, const double *v)
{
	const Coef *c = coef(b, name);
	int i;

	ck_assert_int_eq(c->n, n);
	ck_assert_int_eq(c->derived, 0);
	for (i = 0; i < n; i++) {
		ck_assert_int_eq(c->t[i]->kind, TM_CONST);
		ck_assert_msg(fabs(c->t[i]->val - v[i]) <= 1e-12,
		              "%s[%d] = %.17g, expected %.17g", c->name, i,
		              c->t[i]->val, v[i]);
	}
}

/* ---- widths ------------------------------------------------------------- */

START_TEST(widths_mux_demux)
{
	Model *m = elab_ok(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"a\" value=\"[1 2]\"/>\n"
		"  <block type=\"Constant\" name=\"b\" value=\"3\"/>\n"
		"  <block type=\"Constant\" name=\"c\" value=\"[4; 5; 6; 7]\"/>\n"
		"  <block type=\"Mux\" name=\"mx\" inputs=\"3\"/>\n"
		"  <block type=\"Demux\" name=\"d2\" outputs=\"[2 5]\"/>\n"
		"  <block type=\"Demux\" name=\"dn\" outputs=\"7\"/>\n"
		"  <block type=\"Mux\" name=\"m3\" inputs=\"3\"/>\n"
		"  <block type=\"Demux\" name=\"half\"/>\n"
		"  <block type=\"Demux\" name=\"one\" outputs=\"1\"/>\n"
		"  <line from=\"a\" to=\"mx:1\"/>\n"
		"  <line from=\"b\" to=\"mx:2\"/>\n"
		"  <line from=\"c\" to=\"mx:3\"/>\n"
		"  <line from=\"mx\" to=\"d2\"/>\n"
		"  <line from=\"mx\" to=\"dn\"/>\n"
		"  <line from=\"d2:1\" to=\"m3:1\"/>\n"
		"  <line from=\"dn:7\" to=\"m3:2\"/>\n"
		"  <line from=\"dn:1\" to=\"m3:3\"/>\n"
		"  <line from=\"m3\" to=\"half\"/>\n"
		"  <line from=\"d2:2\" to=\"one\"/>\n"
		"</diagram>\n");
	Block *b;
	int i;

	b = blk(m, "mx");
	ck_assert_int_eq(b->nin, 3);
	ck_assert_int_eq(b->in[0].width, 2);
	ck_assert_int_eq(b->in[1].width, 1);
	ck_assert_int_eq(b->in[2].width, 4);
	ck_assert_int_eq(b->out_width[0], 7);
	for (i = 0; i < 3; i++)
		ck_assert_int_eq(b->ft[i], 1);
	b = blk(m, "d2");
	ck_assert_int_eq(b->nout, 2);
	ck_assert_int_eq(b->in[0].width, 7);
	ck_assert_int_eq(b->out_width[0], 2);
	ck_assert_int_eq(b->out_width[1], 5);
	b = blk(m, "dn");
	ck_assert_int_eq(b->nout, 7);
	for (i = 0; i < 7; i++)
		ck_assert_int_eq(b->out_width[i], 1);
	b = blk(m, "m3");
	ck_assert_int_eq(b->in[0].block, idx(m, "d2"));
	ck_assert_int_eq(b->in[0].port, 0);
	ck_assert_int_eq(b->in[1].block, idx(m, "dn"));
	ck_assert_int_eq(b->in[1].port, 6);
	ck_assert_int_eq(b->in[2].port, 0);
	ck_assert_int_eq(b->out_width[0], 4);       /* 2 + 1 + 1 */
	b = blk(m, "half");
	ck_assert_int_eq(b->nout, 2);
	ck_assert_int_eq(b->out_width[0], 2);
	ck_assert_int_eq(b->out_width[1], 2);
	b = blk(m, "one");
	ck_assert_int_eq(b->nout, 1);
	ck_assert_int_eq(b->out_width[0], 5);
}
END_TEST

START_TEST(widths_demux_count_does_not_divide)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"[1 2 3]\"/>\n"
		"  <block type=\"Demux\" name=\"d\" outputs=\"2\"/>\n"
		"  <line from=\"c\" to=\"d\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 4, "error: wrong vector size: Demux 'd' cannot split its "
	        "input of width 3 into 2 equal outputs\n");
}
END_TEST

START_TEST(widths_demux_more_outputs_than_elements)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"[1 2]\"/>\n"
		"  <block type=\"Demux\" name=\"d\" outputs=\"3\"/>\n"
		"  <line from=\"c\" to=\"d\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 4, "error: wrong vector size: Demux 'd' cannot split its "
	        "input of width 2 into 3 equal outputs\n");
}
END_TEST

START_TEST(widths_demux_zero_width)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"[1 2 3]\"/>\n"
		"  <block type=\"Demux\" name=\"d\" outputs=\"[2 2]\"/>\n"
		"  <block type=\"Demux\" name=\"z\" outputs=\"[2 0]\"/>\n"
		"  <line from=\"c\" to=\"d\"/>\n"
		"  <line from=\"c\" to=\"z\"/>\n"
		"</diagram>\n");

	/* z is broken at its ports, before any width is known */
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 4, "error: Demux 'z': output widths must be integers "
	        ">= 1\n");
}
END_TEST

START_TEST(widths_demux_vector_sum)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"[1 2 3]\"/>\n"
		"  <block type=\"Demux\" name=\"d\" outputs=\"[2 2]\"/>\n"
		"  <line from=\"c\" to=\"d\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 4, "error: wrong vector size: Demux 'd' splits width 3 "
	        "into outputs of total width 4\n");
}
END_TEST

START_TEST(widths_gain)
{
	Model *m = elab_ok(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"s\" value=\"5\"/>\n"
		"  <block type=\"Constant\" name=\"v\" value=\"[1 2 3]\"/>\n"
		"  <block type=\"Gain\" name=\"gs\" k=\"2\"/>\n"
		"  <block type=\"Gain\" name=\"gv\" k=\"[1 2 3]\"/>\n"
		"  <block type=\"Gain\" name=\"gvv\" k=\"[1; 2; 3]\"/>\n"
		"  <block type=\"Gain\" name=\"gm\" k=\"[1 2 3; 4 5 6]\"/>\n"
		"  <block type=\"Gain\" name=\"gm2\" k=\"[1 0; 0 1; 1 1]\"/>\n"
		"  <block type=\"Gain\" name=\"g1\" k=\"4\"/>\n"
		"  <line from=\"v\" to=\"gs\"/>\n"
		"  <line from=\"s\" to=\"gv\"/>\n"
		"  <line from=\"v\" to=\"gvv\"/>\n"
		"  <line from=\"v\" to=\"gm\"/>\n"
		"  <line from=\"gm\" to=\"gm2\"/>\n"
		"  <line from=\"s\" to=\"g1\"/>\n"
		"</diagram>\n");
	static const double km[] = {1, 2, 3, 4, 5, 6};
	static const double k2[] = {2};
	Block *b;

	b = blk(m, "gs");
	ck_assert_int_eq(b->in[0].width, 3);
	ck_assert_int_eq(b->out_width[0], 3);
	ck_assert_int_eq(b->ft[0], 1);
	ck_assert_int_eq(b->nx, 0);
	coef_is(b, "k", 1, k2);
	b = blk(m, "gv");
	ck_assert_int_eq(b->in[0].width, 1);
	ck_assert_int_eq(b->out_width[0], 3);
	ck_assert_int_eq(blk(m, "gvv")->out_width[0], 3);
	b = blk(m, "gm");
	ck_assert_int_eq(b->in[0].width, 3);
	ck_assert_int_eq(b->out_width[0], 2);
	coef_is(b, "k", 6, km);
	b = blk(m, "gm2");
	ck_assert_int_eq(b->in[0].width, 2);
	ck_assert_int_eq(b->out_width[0], 3);
	ck_assert_int_eq(blk(m, "g1")->out_width[0], 1);
}
END_TEST

START_TEST(widths_gain_matrix_mismatch)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"v\" value=\"[1 2]\"/>\n"
		"  <block type=\"Gain\" name=\"gm\" k=\"[1 2 3; 4 5 6]\"/>\n"
		"  <block type=\"Gain\" name=\"gv\" k=\"[1 2 3]\"/>\n"
		"  <line from=\"v\" to=\"gm\"/>\n"
		"  <line from=\"v\" to=\"gv\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 2);
	has_msg(err, 5, "error: wrong vector size: the 2x3 gain of 'gm' needs "
	        "an input of width 3, not 2\n");
	has_msg(err, 6, "error: wrong vector size: Gain 'gv' has 3 gains but "
	        "its input has width 2\n");
}
END_TEST

START_TEST(widths_sum_scalar_expansion)
{
	Model *m = elab_ok(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c3\" value=\"[1 2 3]\"/>\n"
		"  <block type=\"Constant\" name=\"c1\" value=\"10\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+-+\"/>\n"
		"  <block type=\"Sum\" name=\"ss\" signs=\"|+ -\"/>\n"
		"  <block type=\"Product\" name=\"p\" ops=\"*/\"/>\n"
		"  <line from=\"c1\" to=\"s:1\"/>\n"
		"  <line from=\"c3\" to=\"s:2\"/>\n"
		"  <line from=\"c1\" to=\"s:3\"/>\n"
		"  <line from=\"c1\" to=\"ss:1\"/>\n"
		"  <line from=\"c1\" to=\"ss:2\"/>\n"
		"  <line from=\"c3\" to=\"p:1\"/>\n"
		"  <line from=\"c1\" to=\"p:2\"/>\n"
		"</diagram>\n");
	Block *b;

	b = blk(m, "s");
	ck_assert_int_eq(b->nin, 3);
	ck_assert_int_eq(b->in[0].width, 1);
	ck_assert_int_eq(b->in[1].width, 3);
	ck_assert_int_eq(b->in[2].width, 1);
	ck_assert_int_eq(b->out_width[0], 3);
	ck_assert_int_eq(b->ft[0] && b->ft[1] && b->ft[2], 1);
	b = blk(m, "ss");
	ck_assert_int_eq(b->nin, 2);            /* '|' and ' ' are spacers */
	ck_assert_int_eq(b->out_width[0], 1);
	ck_assert_int_eq(blk(m, "p")->out_width[0], 3);
}
END_TEST

START_TEST(widths_sum_mismatch)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c2\" value=\"[1 2]\"/>\n"
		"  <block type=\"Constant\" name=\"c3\" value=\"[1 2 3]\"/>\n"
		"  <block type=\"Sum\" name=\"s\"/>\n"
		"  <line from=\"c2\" to=\"s:1\"/>\n"
		"  <line from=\"c3\" to=\"s:2\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 5, "error: wrong vector size: input 1 of Sum 's' has "
	        "width 2, expected 3 or 1\n");
}
END_TEST

/* x' = -0.5 x with x(0) = [1 2 3]: the loop's width comes from ic. */
START_TEST(widths_integrator_loop_vector_ic)
{
	Model *m = elab_ok(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" name=\"g\" k=\"-0.5\"/>\n"
		"  <block type=\"Integrator\" name=\"x\" ic=\"[1 2 3]\"/>\n"
		"  <block type=\"Outport\" name=\"y\"/>\n"
		"  <line from=\"x\" to=\"g\"/>\n"
		"  <line from=\"g\" to=\"x\"/>\n"
		"  <line from=\"x\" to=\"y\"/>\n"
		"</diagram>\n");
	static const double ic[] = {1, 2, 3};
	Block *x = blk(m, "x"), *g = blk(m, "g");

	ck_assert_int_eq(x->out_width[0], 3);
	ck_assert_int_eq(x->in[0].width, 3);
	ck_assert_int_eq(x->nx, 3);
	ck_assert_int_eq(x->ft[0], 0);
	coef_is(x, "ic", 3, ic);
	ck_assert_int_eq(g->in[0].width, 3);
	ck_assert_int_eq(g->out_width[0], 3);
	ck_assert_int_eq(blk(m, "y")->in[0].width, 3);
}
END_TEST

/* With a scalar ic and nothing else to go by, the loop is scalar. */
START_TEST(widths_integrator_loop_scalar)
{
	Model *m = elab_ok(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" name=\"g\" k=\"-1\"/>\n"
		"  <block type=\"Integrator\" name=\"x\" ic=\"1\"/>\n"
		"  <line from=\"x\" to=\"g\"/>\n"
		"  <line from=\"g\" to=\"x\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(blk(m, "x")->nx, 1);
	ck_assert_int_eq(blk(m, "g")->out_width[0], 1);
}
END_TEST

/* x' = c - x with c of width 3 and a scalar ic (which docs/blocks.md
 * allows for any width): the width is 3, whichever of the Sum and the
 * Integrator comes first in the file. */
START_TEST(widths_integrator_loop_order_independent)
{
	static const char *const texts[2] = {
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"[1 2 3]\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+-\"/>\n"
		"  <block type=\"Integrator\" name=\"x\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"x\" to=\"s:2\"/>\n"
		"  <line from=\"s\" to=\"x\"/>\n"
		"</diagram>\n",
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"[1 2 3]\"/>\n"
		"  <block type=\"Integrator\" name=\"x\"/>\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+-\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"x\" to=\"s:2\"/>\n"
		"  <line from=\"s\" to=\"x\"/>\n"
		"</diagram>\n",
	};
	int i;

	for (i = 0; i < 2; i++) {
		char *err;
		Model *m = elab(texts[i], &err);
		ck_assert_msg(m != NULL, "order %d:\n%s", i + 1, err);
		ck_assert_int_eq(blk(m, "x")->nx, 3);
		ck_assert_int_eq(blk(m, "s")->out_width[0], 3);
	}
}
END_TEST

/* A loop of blocks that all inherit their width has none to inherit; it
 * is an algebraic loop too, which sort_model reports, once, instead of one
 * width error per block (g3, fed by the loop, is unsized as well). */
START_TEST(widths_loop_undetermined)
{
	char *err;
	Model *m = elab(
		"<diagram name=\"m\">\n"
		"  <block type=\"Gain\" name=\"g1\" k=\"2\"/>\n"
		"  <block type=\"Gain\" name=\"g2\" k=\"3\"/>\n"
		"  <block type=\"Gain\" name=\"g3\" k=\"4\"/>\n"
		"  <block type=\"Outport\" name=\"y\"/>\n"
		"  <line from=\"g1\" to=\"g2\"/>\n"
		"  <line from=\"g2\" to=\"g1\"/>\n"
		"  <line from=\"g2\" to=\"g3\"/>\n"
		"  <line from=\"g3\" to=\"y\"/>\n"
		"</diagram>\n", &err);
	int ok;

	ck_assert_msg(m != NULL, "%s", err);
	ck_assert_int_eq(diag_nerr, 0);
	ck_assert_int_eq(blk(m, "g1")->unsized, 1);
	ck_assert_int_eq(blk(m, "g2")->unsized, 1);
	ck_assert_int_eq(blk(m, "g3")->unsized, 1);
	capture();
	ok = sort_model(m);
	err = captured();
	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 2, "error: algebraic loop: 2 blocks feed each other "
	        "directly, starting at 'g1'\n");
	ck_assert_msg(strstr(err, "cannot determine") == NULL, "%s", err);
}
END_TEST

START_TEST(widths_loop_undetermined_sum)
{
	char *err;
	Model *m = elab(
		"<diagram name=\"m\">\n"
		"  <block type=\"Sum\" name=\"s\" signs=\"+\"/>\n"
		"  <block type=\"Mux\" name=\"mx\" inputs=\"1\"/>\n"
		"  <line from=\"s\" to=\"mx\"/>\n"
		"  <line from=\"mx\" to=\"s\"/>\n"
		"</diagram>\n", &err);
	int ok;

	ck_assert_msg(m != NULL, "%s", err);
	ck_assert_int_eq(blk(m, "s")->unsized, 1);
	ck_assert_int_eq(blk(m, "mx")->unsized, 1);
	capture();
	ok = sort_model(m);
	err = captured();
	ck_assert_int_eq(ok, 0);
	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 2, "error: algebraic loop: 2 blocks feed each other "
	        "directly, starting at 's'\n");
}
END_TEST

/* A loop that a Sum's other input sizes is not unsized. */
START_TEST(widths_loop_sized_by_input)
{
	Model *m = elab_ok(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"[1 2]\"/>\n"
		"  <block type=\"Sum\" name=\"s\"/>\n"
		"  <block type=\"Gain\" name=\"g\" k=\"0.5\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"g\" to=\"s:2\"/>\n"
		"  <line from=\"s\" to=\"g\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(blk(m, "s")->unsized, 0);
	ck_assert_int_eq(blk(m, "s")->out_width[0], 2);
	ck_assert_int_eq(blk(m, "g")->in[0].width, 2);
	ck_assert_int_eq(blk(m, "g")->out_width[0], 2);
}
END_TEST

START_TEST(widths_statespace)
{
	Model *m = elab_ok(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"u\" value=\"1\"/>\n"
		"  <block type=\"StateSpace\" name=\"ss\" A=\"[0 1; -2 -3]\" "
		"B=\"[0; 1]\" C=\"[1 0; 0 1; 1 1]\" D=\"[0; 0; 0]\" x0=\"[1 -1]\"/>\n"
		"  <block type=\"Mux\" name=\"mx\"/>\n"
		"  <block type=\"StateSpace\" name=\"ss2\" A=\"-1\" B=\"[1 2]\" "
		"C=\"1\" D=\"[0 0.5]\"/>\n"
		"  <line from=\"u\" to=\"ss\"/>\n"
		"  <line from=\"u\" to=\"mx:1\"/>\n"
		"  <line from=\"u\" to=\"mx:2\"/>\n"
		"  <line from=\"mx\" to=\"ss2\"/>\n"
		"</diagram>\n");
	static const double x0[] = {1, -1};
	static const double c[] = {1, 0, 0, 1, 1, 1};
	Block *b;

	b = blk(m, "ss");
	ck_assert_int_eq(b->in[0].width, 1);
	ck_assert_int_eq(b->out_width[0], 3);
	ck_assert_int_eq(b->nx, 2);
	ck_assert_int_eq(b->ft[0], 0);          /* D = 0 */
	coef_is(b, "x0", 2, x0);
	coef_is(b, "C", 6, c);
	b = blk(m, "ss2");
	ck_assert_int_eq(b->in[0].width, 2);
	ck_assert_int_eq(b->out_width[0], 1);
	ck_assert_int_eq(b->nx, 1);
	ck_assert_int_eq(b->ft[0], 1);          /* D = [0 0.5] */
}
END_TEST

START_TEST(widths_statespace_errors)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"u\" value=\"[1 2]\"/>\n"
		"  <block type=\"StateSpace\" name=\"bad\" A=\"[0 1 0; -2 -3 0]\" "
		"B=\"[0; 1]\" C=\"[1 0]\" D=\"0\"/>\n"
		"  <block type=\"StateSpace\" name=\"narrow\" A=\"[0 1; -2 -3]\" "
		"B=\"[0; 1]\" C=\"[1 0]\" D=\"0\"/>\n"
		"  <line from=\"u\" to=\"bad\"/>\n"
		"  <line from=\"u\" to=\"narrow\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 2);
	has_msg(err, 3, "error: wrong matrix sizes in StateSpace 'bad': A is "
	        "2x3, B 2x1, C 1x2, D 1x1\n");
	has_msg(err, 6, "error: wrong vector size: StateSpace 'narrow' has 1 "
	        "input (columns of B) but its input has width 2\n");
}
END_TEST

/* ---- subsystems --------------------------------------------------------- */

static const char *const passthrough =
	"<diagram name=\"m\">\n"
	"  <block type=\"Constant\" name=\"c\" value=\"[1 2 3]\"/>\n"
	"  <subsystem name=\"sub\">\n"
	"    <block type=\"Inport\" name=\"i\"/>\n"
	"    <block type=\"Gain\" name=\"g\" k=\"2\"/>\n"
	"    <block type=\"Outport\" name=\"o\"/>\n"
	"    <subsystem name=\"wire\">\n"
	"      <block type=\"Outport\" name=\"wo\"/>\n"
	"      <block type=\"Inport\" name=\"wi\"/>\n"
	"      <line from=\"wi\" to=\"wo\"/>\n"
	"    </subsystem>\n"
	"    <line from=\"i\" to=\"wire\"/>\n"
	"    <line from=\"wire\" to=\"g\"/>\n"
	"    <line from=\"g\" to=\"o\"/>\n"
	"  </subsystem>\n"
	"  <block type=\"Outport\" name=\"y\"/>\n"
	"  <line from=\"c\" to=\"sub\"/>\n"
	"  <line from=\"sub\" to=\"y\"/>\n"
	"</diagram>\n";

START_TEST(subsystem_flattened)
{
	Model *m = elab_ok(passthrough);
	static const char *const paths[] = {"c", "sub/i", "sub/g", "sub/o",
	                                    "sub/wire/wo", "sub/wire/wi", "y"};
	static const int virt[] = {0, 1, 0, 1, 1, 1, 0};
	int i;

	ck_assert_int_eq(m->nblocks, 7);
	for (i = 0; i < 7; i++) {
		ck_assert_str_eq(m->blocks[i].path, paths[i]);
		ck_assert_int_eq(m->blocks[i].index, i);
		ck_assert_int_eq(m->blocks[i].virt, virt[i]);
	}
	ck_assert_str_eq(m->blocks[4].cname, "sub_wire_wo");
	ck_assert_int_eq(m->blocks[0].root, 1);
	ck_assert_int_eq(m->blocks[2].root, 0);
	ck_assert_int_eq(m->blocks[6].root, 1);
	ck_assert_int_eq(m->blocks[6].port, 1);
	ck_assert_int_eq(m->blocks[2].loc.line, 5);
}
END_TEST

/* The Gain reads the Constant itself, through two Inports and an Outport;
 * the root Outport reads the Gain. */
START_TEST(subsystem_rewired)
{
	Model *m = elab_ok(passthrough);
	Block *g = blk(m, "sub/g"), *y = blk(m, "y");

	ck_assert_int_eq(g->in[0].block, idx(m, "c"));
	ck_assert_int_eq(g->in[0].port, 0);
	ck_assert_int_eq(g->in[0].width, 3);
	ck_assert_int_eq(g->out_width[0], 3);
	ck_assert_int_eq(y->in[0].block, idx(m, "sub/g"));
	ck_assert_int_eq(y->in[0].port, 0);
	ck_assert_int_eq(y->in[0].width, 3);
}
END_TEST

/* Explicit port numbers win; the others take the free numbers in document
 * order.  Port 2 of the subsystem carries the width-2 signal through. */
START_TEST(subsystem_port_numbers)
{
	Model *m = elab_ok(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c1\" value=\"1\"/>\n"
		"  <block type=\"Constant\" name=\"c2\" value=\"[1 2]\"/>\n"
		"  <subsystem name=\"s\">\n"
		"    <block type=\"Inport\" name=\"b\" port=\"2\"/>\n"
		"    <block type=\"Inport\" name=\"a\"/>\n"
		"    <block type=\"Outport\" name=\"ob\"/>\n"
		"    <block type=\"Outport\" name=\"oa\" port=\"1\"/>\n"
		"    <line from=\"a\" to=\"oa\"/>\n"
		"    <line from=\"b\" to=\"ob\"/>\n"
		"  </subsystem>\n"
		"  <block type=\"Outport\" name=\"y1\"/>\n"
		"  <block type=\"Outport\" name=\"y2\"/>\n"
		"  <line from=\"c1\" to=\"s:1\"/>\n"
		"  <line from=\"c2\" to=\"s:2\"/>\n"
		"  <line from=\"s:1\" to=\"y1\"/>\n"
		"  <line from=\"s:2\" to=\"y2\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(blk(m, "s/b")->port, 2);
	ck_assert_int_eq(blk(m, "s/a")->port, 1);
	ck_assert_int_eq(blk(m, "s/ob")->port, 2);
	ck_assert_int_eq(blk(m, "s/oa")->port, 1);
	ck_assert_int_eq(blk(m, "y1")->in[0].block, idx(m, "c1"));
	ck_assert_int_eq(blk(m, "y1")->in[0].width, 1);
	ck_assert_int_eq(blk(m, "y2")->in[0].block, idx(m, "c2"));
	ck_assert_int_eq(blk(m, "y2")->in[0].width, 2);
	ck_assert_int_eq(blk(m, "y1")->port, 1);
	ck_assert_int_eq(blk(m, "y2")->port, 2);
}
END_TEST

START_TEST(subsystem_missing_port)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <subsystem name=\"s\">\n"
		"    <block type=\"Inport\" name=\"i\"/>\n"
		"    <block type=\"Outport\" name=\"o\"/>\n"
		"    <line from=\"i\" to=\"o\"/>\n"
		"  </subsystem>\n"
		"  <block type=\"Outport\" name=\"y\"/>\n"
		"  <line from=\"c\" to=\"s:2\"/>\n"
		"  <line from=\"s:3\" to=\"y\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 2);
	has_msg(err, 9, "error: subsystem 's' has no input port 2 (it has 1)\n");
	has_msg(err, 10, "error: subsystem 's' has no output port 3 (it has "
	        "1)\n");
}
END_TEST

/* docs/blocks.md: a `width` given on a subsystem's Inport must agree with
 * the signal that drives the port. */
START_TEST(subsystem_inport_width_disagrees)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <subsystem name=\"s\">\n"
		"    <block type=\"Inport\" name=\"i\" width=\"3\"/>\n"
		"    <block type=\"Outport\" name=\"o\"/>\n"
		"    <line from=\"i\" to=\"o\"/>\n"
		"  </subsystem>\n"
		"  <block type=\"Outport\" name=\"y\"/>\n"
		"  <line from=\"c\" to=\"s\"/>\n"
		"  <line from=\"s\" to=\"y\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 1);
	ck_assert_msg(strstr(err, "error: ") != NULL, "%s", err);
}
END_TEST

/* Each pass counts its own errors from where diag_nerr stood: errors that
 * a caller reported before (another diagram, say) change nothing. */
START_TEST(subsystem_rewired_after_earlier_errors)
{
	Diagram *d = readtmp(passthrough);
	Model *m;
	char *err;

	ck_assert_ptr_nonnull(d);
	ck_assert_int_eq(check_diagram(d), 1);
	diag_nerr = 5;
	capture();
	m = elab_model(d);
	err = captured();
	ck_assert_msg(m != NULL, "%s", err);
	ck_assert_int_eq(diag_nerr, 5);
	ck_assert_int_eq(blk(m, "sub/g")->in[0].block, idx(m, "c"));
	ck_assert_int_eq(blk(m, "sub/g")->out_width[0], 3);
	ck_assert_int_eq(blk(m, "y")->in[0].block, idx(m, "sub/g"));
}
END_TEST

START_TEST(wiring_errors)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Sum\" name=\"s\"/>\n"
		"  <block type=\"Gain\" name=\"g\" k=\"1\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"  <line from=\"c:2\" to=\"g\"/>\n"
		"  <line from=\"c\" to=\"g:2\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 3);
	has_msg(err, 6, "error: input 1 of block 's' is driven twice\n");
	has_msg(err, 5, "note: it is first driven here\n");
	has_msg(err, 7, "error: block 'c' has no output port 2 (it has 1)\n");
	has_msg(err, 8, "error: block 'g' has no input port 2 (it has 1)\n");
}
END_TEST

START_TEST(wiring_unconnected)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Sum\" name=\"s\"/>\n"
		"  <subsystem name=\"sub\">\n"
		"    <block type=\"Inport\" name=\"i\"/>\n"
		"    <block type=\"Outport\" name=\"o\"/>\n"
		"    <line from=\"i\" to=\"o\"/>\n"
		"  </subsystem>\n"
		"  <line from=\"c\" to=\"s:1\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 2);
	has_msg(err, 3, "error: input 2 of block 's' is not connected\n");
	has_msg(err, 5, "error: input port 1 of subsystem 'sub' is not "
	        "connected\n");
}
END_TEST

/* ---- tunable parameters ------------------------------------------------- */

static const char *const tunables =
	"<diagram name=\"m\">\n"
	"  <param name=\"k\" value=\"3\"/>\n"
	"  <param name=\"kf\" value=\"4\" tunable=\"false\"/>\n"
	"  <param name=\"k2\" value=\"2*k\"/>\n"
	"  <param name=\"M\" value=\"[1 2; 3 4]\"/>\n"
	"  <block type=\"Constant\" name=\"c\" value=\"[1 1]\"/>\n"
	"  <block type=\"Gain\" name=\"g1\" k=\"k\"/>\n"
	"  <block type=\"Gain\" name=\"g2\" k=\"kf\"/>\n"
	"  <block type=\"Gain\" name=\"g3\" k=\"k2\"/>\n"
	"  <block type=\"Gain\" name=\"g4\" k=\"[k 1]\"/>\n"
	"  <block type=\"Gain\" name=\"g5\" k=\"M\"/>\n"
	"  <block type=\"Gain\" name=\"g6\" k=\"kf*2 + 1\"/>\n"
	"  <line from=\"c\" to=\"g1\"/>\n"
	"  <line from=\"c\" to=\"g2\"/>\n"
	"  <line from=\"c\" to=\"g3\"/>\n"
	"  <line from=\"c\" to=\"g4\"/>\n"
	"  <line from=\"c\" to=\"g5\"/>\n"
	"  <line from=\"c\" to=\"g6\"/>\n"
	"</diagram>\n";

START_TEST(tunable_params)
{
	Model *m = elab_ok(tunables);
	const Param *p = m->params;
	int i;

	ck_assert_int_eq(m->nparams, 4);
	ck_assert_str_eq(p[0].name, "k");
	ck_assert_int_eq(p[0].tunable, 1);
	ck_assert_int_eq(p[0].loc.line, 2);
	ck_assert_int_eq(p[0].value.e[0]->kind, TM_PARAM);
	ck_assert_ptr_eq(p[0].value.e[0]->param, &p[0]);
	ck_assert_int_eq(p[0].value.e[0]->val, 3);
	ck_assert_int_eq(p[1].tunable, 0);
	ck_assert_int_eq(p[1].value.e[0]->kind, TM_CONST);
	ck_assert_int_eq(p[1].value.e[0]->val, 4);
	/* k2 is derived: not a field of its own, an expression in k */
	ck_assert_int_eq(p[2].tunable, 0);
	ck_assert_int_eq(term_is_const(p[2].value.e[0]), 0);
	ck_assert_int_eq(p[2].value.e[0]->val, 6);
	ck_assert_int_eq(p[3].tunable, 1);
	ck_assert_int_eq(p[3].value.rows, 2);
	ck_assert_int_eq(p[3].value.cols, 2);
	for (i = 0; i < 4; i++) {
		ck_assert_int_eq(p[3].value.e[i]->kind, TM_PARAM);
		ck_assert_ptr_eq(p[3].value.e[i]->param, &p[3]);
		ck_assert_int_eq(p[3].value.e[i]->index, i);
		ck_assert_int_eq(p[3].value.e[i]->val, i + 1);
	}
}
END_TEST

START_TEST(tunable_coefficients)
{
	Model *m = elab_ok(tunables);
	const Param *k = &m->params[0], *M = &m->params[3];
	const Coef *c;
	const Term *t;
	static const double four[] = {4}, nine[] = {9};

	c = coef(blk(m, "g1"), "k");
	ck_assert_str_eq(c->name, "g1_k");
	ck_assert_int_eq(c->n, 1);
	ck_assert_int_eq(c->derived, 1);
	ck_assert_int_eq(c->t[0]->kind, TM_PARAM);
	ck_assert_ptr_eq(c->t[0]->param, k);
	ck_assert_int_eq(c->t[0]->index, 0);
	ck_assert_int_eq(c->t[0]->val, 3);

	coef_is(blk(m, "g2"), "k", 1, four);        /* tunable="false" */
	coef_is(blk(m, "g6"), "k", 1, nine);        /* kf*2 + 1, folded */

	c = coef(blk(m, "g3"), "k");                /* k2 = 2*k */
	ck_assert_int_eq(c->derived, 1);
	t = c->t[0];
	ck_assert_int_eq(t->kind, TM_MUL);
	ck_assert_int_eq(t->val, 6);
	ck_assert_int_eq(t->a->kind, TM_CONST);
	ck_assert_int_eq(t->a->val, 2);
	ck_assert_int_eq(t->b->kind, TM_PARAM);
	ck_assert_ptr_eq(t->b->param, k);

	c = coef(blk(m, "g4"), "k");                /* [k 1] */
	ck_assert_int_eq(c->n, 2);
	ck_assert_int_eq(c->derived, 1);
	ck_assert_int_eq(c->t[0]->kind, TM_PARAM);
	ck_assert_int_eq(c->t[1]->kind, TM_CONST);
	ck_assert_int_eq(c->t[1]->val, 1);
	ck_assert_int_eq(blk(m, "g4")->out_width[0], 2);

	c = coef(blk(m, "g5"), "k");                /* M, a 2x2 matrix gain */
	ck_assert_int_eq(c->n, 4);
	ck_assert_int_eq(c->derived, 1);
	ck_assert_int_eq(c->t[3]->kind, TM_PARAM);
	ck_assert_ptr_eq(c->t[3]->param, M);
	ck_assert_int_eq(c->t[3]->index, 3);
	ck_assert_int_eq(c->t[3]->val, 4);
	ck_assert_int_eq(blk(m, "g5")->out_width[0], 2);
}
END_TEST

START_TEST(tunable_param_clashes_with_coefficient)
{
	/* the field p->g_k of coefficient k of g: the parameter is renamed
	 * in C (names.c), and keeps its name for --param */
	Model *m = elab_ok(
		"<diagram name=\"m\">\n"
		"  <param name=\"g_k\" value=\"2\"/>\n"
		"  <block type=\"Constant\" name=\"c\" value=\"1\"/>\n"
		"  <block type=\"Gain\" name=\"g\" k=\"g_k\"/>\n"
		"  <line from=\"c\" to=\"g\"/>\n"
		"</diagram>\n");

	ck_assert_str_eq(m->params[0].name, "g_k");
	ck_assert_str_eq(coef(blk(m, "g"), "k")->name, "g_k");
	ck_assert_str_ne(m->params[0].cname, "g_k");
	ck_assert_int_eq(strncmp(m->params[0].cname, "g_k_", 4), 0);
}
END_TEST

/* ---- TransferFcn realization -------------------------------------------- */

static Block *
tf(const char *num, const char *den, Model **mp)
{
	char *text = xprintf(
		"<diagram name=\"m\">\n"
		"  <param name=\"tau\" value=\"0.5\"/>\n"
		"  <block type=\"Step\" name=\"u\"/>\n"
		"  <block type=\"TransferFcn\" name=\"tf\" num=\"%s\" den=\"%s\"/>\n"
		"  <line from=\"u\" to=\"tf\"/>\n"
		"</diagram>\n", num, den);
	*mp = elab_ok(text);
	return blk(*mp, "tf");
}

/* (s + 2)/(s^2 + 3s + 2): x1' = x2, x2' = u - 2 x1 - 3 x2, y = 2 x1 + x2. */
START_TEST(tf_strictly_proper)
{
	Model *m;
	Block *b = tf("[1 2]", "[1 3 2]", &m);
	static const double a[] = {3, 2}, c[] = {2, 1}, d[] = {0};

	ck_assert_int_eq(b->nx, 2);
	ck_assert_int_eq(b->ft[0], 0);
	ck_assert_int_eq(b->out_width[0], 1);
	ck_assert_int_eq(b->ncoef, 3);
	coef_is(b, "a", 2, a);
	coef_is(b, "c", 2, c);
	coef_is(b, "d", 1, d);
}
END_TEST

/* Leading zeros of num are dropped: the same block as above. */
START_TEST(tf_leading_zeros)
{
	Model *m;
	Block *b = tf("[0 0 1 2]", "[1 3 2]", &m);
	static const double a[] = {3, 2}, c[] = {2, 1};

	ck_assert_int_eq(b->nx, 2);
	ck_assert_int_eq(b->ft[0], 0);
	coef_is(b, "a", 2, a);
	coef_is(b, "c", 2, c);
}
END_TEST

/* (2s + 1)/(s + 3) = 2 + (1 - 3*2)/(s + 3): d = 2, c = -5. */
START_TEST(tf_biproper)
{
	Model *m;
	Block *b = tf("[2 1]", "[1 3]", &m);
	static const double a[] = {3}, c[] = {-5}, d[] = {2};

	ck_assert_int_eq(b->nx, 1);
	ck_assert_int_eq(b->ft[0], 1);
	coef_is(b, "a", 1, a);
	coef_is(b, "c", 1, c);
	coef_is(b, "d", 1, d);
}
END_TEST

/* 2/(2s + 4) = 1/(s + 2): den made monic, num divided by the same 2. */
START_TEST(tf_not_monic)
{
	Model *m;
	Block *b = tf("2", "[2 4]", &m);
	static const double a[] = {2}, c[] = {1}, d[] = {0};

	ck_assert_int_eq(b->nx, 1);
	ck_assert_int_eq(b->ft[0], 0);
	coef_is(b, "a", 1, a);
	coef_is(b, "c", 1, c);
	coef_is(b, "d", 1, d);
}
END_TEST

/* A scalar den: a static gain num/den, no states, feedthrough. */
START_TEST(tf_static_gain)
{
	Model *m;
	Block *b = tf("3", "2", &m);
	static const double d[] = {1.5};

	ck_assert_int_eq(b->nx, 0);
	ck_assert_int_eq(b->ft[0], 1);
	coef_is(b, "d", 1, d);
}
END_TEST

/* 1/(tau s + 1) with tau tunable: a = 1/tau and c = 1/tau are derived
 * coefficients (2 at tau = 0.5); d stays the constant 0. */
START_TEST(tf_tunable_den)
{
	Model *m;
	Block *b = tf("1", "[tau 1]", &m);
	const Coef *a = coef(b, "a"), *c = coef(b, "c");
	static const double d[] = {0};

	ck_assert_int_eq(b->nx, 1);
	ck_assert_int_eq(b->ft[0], 0);
	ck_assert_int_eq(a->derived, 1);
	ck_assert_int_eq(a->n, 1);
	ck_assert_int_eq(a->t[0]->kind, TM_DIV);
	ck_assert_msg(fabs(a->t[0]->val - 2) < 1e-12, "a = %g", a->t[0]->val);
	ck_assert_int_eq(c->derived, 1);
	ck_assert_msg(fabs(c->t[0]->val - 2) < 1e-12, "c = %g", c->t[0]->val);
	coef_is(b, "d", 1, d);
}
END_TEST

START_TEST(tf_improper)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Step\" name=\"u\"/>\n"
		"  <block type=\"TransferFcn\" name=\"tf\" num=\"[1 0 0]\" "
		"den=\"[1 1]\"/>\n"
		"  <line from=\"u\" to=\"tf\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 1);
	has_msg(err, 3, "error: TransferFcn 'tf' is improper: the numerator has "
	        "degree 2, the denominator 1\n");
	has_msg(err, 3, "note: an improper transfer function differentiates "
	        "its input");
}
END_TEST

START_TEST(tf_errors)
{
	char *err = elab_fails(
		"<diagram name=\"m\">\n"
		"  <block type=\"Step\" name=\"u\"/>\n"
		"  <block type=\"Constant\" name=\"v\" value=\"[1 2]\"/>\n"
		"  <block type=\"TransferFcn\" name=\"z\" num=\"1\" den=\"[0 0]\"/>\n"
		"  <block type=\"TransferFcn\" name=\"w\" num=\"1\" den=\"[1 1]\"/>\n"
		"  <line from=\"u\" to=\"z\"/>\n"
		"  <line from=\"v\" to=\"w\"/>\n"
		"</diagram>\n");

	ck_assert_int_eq(diag_nerr, 2);
	has_msg(err, 4, "error: the denominator of TransferFcn 'z' is zero\n");
	has_msg(err, 7, "error: wrong vector size: TransferFcn 'w' is "
	        "single-input, its input has width 2\n");
}
END_TEST

/* ---- the suite ---------------------------------------------------------- */

static Suite *
suite(void)
{
	Suite *s = suite_create("widths");
	TCase *w = tcase_create("widths");
	TCase *h = tcase_create("subsystems");
	TCase *p = tcase_create("tunable");
	TCase *t = tcase_create("transferfcn");

	tcase_add_checked_fixture(w, setup, teardown);
	tcase_add_checked_fixture(h, setup, teardown);
	tcase_add_checked_fixture(p, setup, teardown);
	tcase_add_checked_fixture(t, setup, teardown);
	tcase_add_test(w, widths_mux_demux);
	tcase_add_test(w, widths_demux_count_does_not_divide);
	tcase_add_test(w, widths_demux_more_outputs_than_elements);
	tcase_add_test(w, widths_demux_zero_width);
	tcase_add_test(w, widths_demux_vector_sum);
	tcase_add_test(w, widths_gain);
	tcase_add_test(w, widths_gain_matrix_mismatch);
	tcase_add_test(w, widths_sum_scalar_expansion);
	tcase_add_test(w, widths_sum_mismatch);
	tcase_add_test(w, widths_integrator_loop_vector_ic);
	tcase_add_test(w, widths_integrator_loop_scalar);
	tcase_add_test(w, widths_integrator_loop_order_independent);
	tcase_add_test(w, widths_loop_undetermined);
	tcase_add_test(w, widths_loop_undetermined_sum);
	tcase_add_test(w, widths_loop_sized_by_input);
	tcase_add_test(w, widths_statespace);
	tcase_add_test(w, widths_statespace_errors);
	tcase_add_test(h, subsystem_flattened);
	tcase_add_test(h, subsystem_rewired);
	tcase_add_test(h, subsystem_port_numbers);
	tcase_add_test(h, subsystem_missing_port);
	tcase_add_test(h, subsystem_inport_width_disagrees);
	tcase_add_test(h, subsystem_rewired_after_earlier_errors);
	tcase_add_test(h, wiring_errors);
	tcase_add_test(h, wiring_unconnected);
	tcase_add_test(p, tunable_params);
	tcase_add_test(p, tunable_coefficients);
	tcase_add_test(p, tunable_param_clashes_with_coefficient);
	tcase_add_test(t, tf_strictly_proper);
	tcase_add_test(t, tf_leading_zeros);
	tcase_add_test(t, tf_biproper);
	tcase_add_test(t, tf_not_monic);
	tcase_add_test(t, tf_static_gain);
	tcase_add_test(t, tf_tunable_den);
	tcase_add_test(t, tf_improper);
	tcase_add_test(t, tf_errors);
	suite_add_tcase(s, w);
	suite_add_tcase(s, h);
	suite_add_tcase(s, p);
	suite_add_tcase(s, t);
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
