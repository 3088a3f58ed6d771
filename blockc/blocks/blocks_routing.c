/*
 * blocks_routing.c - signal routing that costs nothing at run time: Goto
 * and From (a line drawn by name), GotoTagVisibility, which marks the
 * subsystem that scopes a scoped tag, and buses: BusCreator gathers
 * named signals on one line, BusSelector picks them out again.
 *
 * These kinds are virtual, as a subsystem's Inport and Outport are: they
 * stay in Model.blocks so that dumps and messages can name them, but
 * elaborate.c (tags()) gives each From the Goto it sees as its one
 * hidden input and unvirtualize() then rewires every reader of the From
 * to the block that drives the Goto.  Later passes never see them, and
 * the generated code is that of the same diagram drawn with lines.  Here
 * are only their ports and the checks of their parameters; the
 * visibility rules (Simulink's) are elaborate.c's.
 *
 * A bus is virtual in the same way: BusCreator is a virtual block whose
 * inputs are the bus's elements, in order, under its names, and
 * elaborate.c (buses()) rewires each output of a BusSelector to the
 * element it names, through any subsystem ports, Goto/From pairs and
 * nested BusCreators on the way.  Only a BusSelector with
 * outputmode=vector is a real block: its inputs become the selected
 * elements and it concatenates them as a Mux does.
 *
 * Reshape, Assignment and IndexVector are ordinary stateless blocks
 * that move elements about: a copy, a copy with some elements replaced,
 * one element picked by an index input (Simulink's Index Vector, a
 * MultiportSwitch with one data input, and written as blocks_math.c
 * writes MultiportSwitch: a chain of tests, the index truncated and
 * clamped, NaN giving the first element).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

static const char *const visibilities[] = {"local", "scoped", "global", NULL};

/* The tag of b: a non-empty word of letters, digits and '_'. */
static int
tagged(const Block *b)
{
	const char *t = block_text(b, "tag");
	size_t i;

	for (i = 0; t[i]; i++)
		if (!(t[i] == '_' || (t[i] >= '0' && t[i] <= '9') ||
		      (t[i] >= 'a' && t[i] <= 'z') || (t[i] >= 'A' && t[i] <= 'Z')))
			break;
	if (i == 0 || t[i]) {
		diag_error(b->loc, "tag '%s' of %s '%s' must be a word of letters, "
		           "digits and '_'", t, bk_typename(b), b->path);
		return 0;
	}
	return 1;
}

static int
goto_ports(Block *b)
{
	if (!tagged(b) || bk_word(b, "visibility", visibilities) < 0)
		return 0;
	b->nin = 1;
	b->nout = 0;
	return 1;
}

/* The one input is hidden: elaborate.c wires it to the Goto. */
static int
from_ports(Block *b)
{
	if (!tagged(b))
		return 0;
	b->nin = 1;
	b->nout = 1;
	return 1;
}

static int
visibility_ports(Block *b)
{
	if (!tagged(b))
		return 0;
	b->nin = b->nout = 0;
	return 1;
}

const BlockOps bk_ops_GOTO = {
	.ports = goto_ports,
};

const BlockOps bk_ops_FROM = {
	.ports = from_ports,
};

const BlockOps bk_ops_GOTOTAGVISIBILITY = {
	.ports = visibility_ports,
};

/* ---- buses -------------------------------------------------------------- */

/* A BusCreator's element names or a BusSelector's signals, split once
 * (Block.data), so that looking one up costs no scan of the text. */
typedef struct {
	const char **w;
	int n;
	Map index;            /* word -> its first position */
} Words;

/* Splits list at blanks and commas, in one pass. */
static Words *
split(const char *list)
{
	Words *ws = xalloc(sizeof *ws);
	const char *s = list;
	int cap = 0;

	for (;;) {
		size_t len;
		s += strspn(s, " \t\n,");
		len = strcspn(s, " \t\n,");
		if (!len)
			return ws;
		if (ws->n == cap) {
			int c = cap ? 2 * cap : 8;
			ws->w = xrealloc_arr(ws->w, (size_t)cap, (size_t)c, sizeof *ws->w);
			cap = c;
		}
		ws->w[ws->n++] = xstrndup(s, len);
		s += len;
	}
}

const char *
bk_busname(const Block *b, int i)
{
	const Words *ws = b->data;
	return ws->w[i];
}

int
bk_buselement(const Block *b, const char *name, size_t len)
{
	const Words *ws = b->data;
	return map_get(&ws->index, name, len);
}

int
bk_nselected(const Block *b)
{
	const Words *ws = b->data;
	return ws->n;
}

const char *
bk_selected(const Block *b, int i)
{
	const Words *ws = b->data;
	return ws->w[i];
}

static const char *const outputmodes[] = {"ports", "vector", NULL};

/* 1 if s is a word of letters, digits and '_', starting with a letter
 * or '_'; with dots set, several such words joined by single dots. */
static int
elementname(const char *s, int dots)
{
	size_t i, n = strlen(s);
	int start = 1;
	for (i = 0; i < n; i++) {
		char c = s[i];
		if (c == '.' && dots && !start && i + 1 < n) {
			start = 1;
			continue;
		}
		if (!(c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
		      (!start && c >= '0' && c <= '9')))
			return 0;
		start = 0;
	}
	return n > 0;
}

static int
buscreator_ports(Block *b)
{
	Words *ws = split(block_text(b, "names"));
	int n, i, ok = 1;

	if (!bk_intparam(b, "inputs", 1, &n))
		return 0;
	if (ws->n && ws->n != n) {
		diag_error(b->loc, "BusCreator '%s' has %d inputs but %d names",
		           b->path, n, ws->n);
		return 0;
	}
	if (!ws->n) {
		ws->w = xalloc((size_t)n * sizeof *ws->w);
		for (i = 0; i < n; i++)
			ws->w[i] = xprintf("signal%d", i + 1);
		ws->n = n;
	}
	for (i = 0; i < n; i++) {
		const char *w = ws->w[i];
		if (!elementname(w, 0)) {
			diag_error(b->loc, "element name '%s' of BusCreator '%s' must "
			           "be a word of letters, digits and '_'", w, b->path);
			ok = 0;
		} else if (map_get(&ws->index, w, strlen(w)) >= 0) {
			diag_error(b->loc, "BusCreator '%s' names two elements '%s'",
			           b->path, w);
			ok = 0;
		} else
			map_put(&ws->index, w, i);
	}
	b->data = ws;
	b->nin = n;
	b->nout = 1;
	return ok;
}

/* One output per selected element, or one (outputmode=vector) for all;
 * one input, the bus, which elaborate.c replaces by the selected
 * elements when the block concatenates them. */
static int
busselector_ports(Block *b)
{
	Words *ws = split(block_text(b, "signals"));
	int i, mode, ok = 1;

	if ((mode = bk_word(b, "outputmode", outputmodes)) < 0)
		return 0;
	for (i = 0; i < ws->n; i++)
		if (!elementname(ws->w[i], 1)) {
			diag_error(b->loc, "signal '%s' of BusSelector '%s' must be "
			           "an element name, or names joined by '.' for an "
			           "element of a nested bus", ws->w[i], b->path);
			ok = 0;
		}
	if (ws->n == 0) {
		diag_error(b->loc, "BusSelector '%s' selects no signals", b->path);
		return 0;
	}
	b->data = ws;
	b->nin = 1;
	b->nout = mode == 1 ? 1 : ws->n;
	b->virt = mode == 0;
	return ok;
}

static int
busselector_realize(Block *b)
{
	bk_allft(b);
	return 1;
}

const BlockOps bk_ops_BUSCREATOR = {
	.ports = buscreator_ports,
};

const BlockOps bk_ops_BUSSELECTOR = {
	.ports = busselector_ports,
	.widths = bk_concat_widths,
	.realize = busselector_realize,
	.emit_output = bk_concat_output,
};

/* ---- Reshape, Assignment, IndexVector ----------------------------------- */

/* The product of Reshape b's dims, or 0 when dims is empty (no check). */
static int
reshape_count(const Block *b)
{
	const Value *v = bk_pval(b, "dims");
	int i;
	double n = 1;

	if (value_len(v) == 0)
		return 0;
	for (i = 0; i < value_len(v); i++)
		n *= v->e[i]->val;
	return (int)n;
}

static int
reshape_ports(Block *b)
{
	const Value *v = bk_pval(b, "dims");
	int i;

	if (!value_is_const(v) || (value_len(v) && !value_is_vector(v)) ||
	    value_len(v) > 2) {
		diag_error(b->loc, "parameter 'dims' of Reshape '%s' must be [] or "
		           "a constant [rows cols] or [n]", b->path);
		return 0;
	}
	for (i = 0; i < value_len(v); i++) {
		double d = v->e[i]->val;
		if (d != floor(d) || d < 1 || d > BLOCKC_MAX_WIDTH) {
			diag_error(b->loc, "parameter 'dims' of Reshape '%s' must hold "
			           "integers from 1 to %d", b->path, BLOCKC_MAX_WIDTH);
			return 0;
		}
	}
	return bk_ports_siso(b);
}

static int
reshape_widths(Block *b, int force)
{
	(void)force;
	if (!b->in[0].width)
		return 0;
	b->out_width[0] = b->in[0].width;
	return 1;
}

static int
reshape_realize(Block *b)
{
	int n = reshape_count(b);

	b->ft[0] = 1;
	if (n && n != b->in[0].width) {
		diag_error(b->in[0].loc, "wrong vector size: the input of Reshape "
		           "'%s' has width %d, but dims has %d elements", b->path,
		           b->in[0].width, n);
		return 0;
	}
	return 1;
}

static void
copy_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	bk_put(e, emit_in(e, b, 0, i));
}

/* Index i (0-based) of Assignment b's indices, 1-based as written. */
static int
assign_index(const Block *b, int i)
{
	return (int)bk_pval(b, "indices")->e[i]->val;
}

static int
assignment_ports(Block *b)
{
	const Value *v = bk_pval(b, "indices");
	int i, j;

	if (!value_is_vector(v) || value_len(v) == 0 || !value_is_const(v)) {
		diag_error(b->loc, "parameter 'indices' of Assignment '%s' must be "
		           "a constant vector of indices, not %dx%d%s", b->path,
		           v->rows, v->cols, value_is_const(v) ? "" : " tunable");
		return 0;
	}
	for (i = 0; i < value_len(v); i++) {
		double d = v->e[i]->val;
		if (d != floor(d) || d < 1 || d > BLOCKC_MAX_WIDTH) {
			Buf s = {0};
			buf_num(&s, d);
			diag_error(b->loc, "parameter 'indices' of Assignment '%s' must "
			           "hold integers >= 1 (indices from 1), not %s", b->path,
			           s.s);
			free(s.s);
			return 0;
		}
		for (j = 0; j < i; j++)
			if (v->e[j]->val == d) {
				diag_error(b->loc, "parameter 'indices' of Assignment '%s' "
				           "names element %d twice", b->path, (int)d);
				return 0;
			}
	}
	b->nin = 2;
	b->nout = 1;
	return 1;
}

static int
assignment_widths(Block *b, int force)
{
	(void)force;
	if (!b->in[0].width)
		return 0;
	b->out_width[0] = b->in[0].width;
	return 1;
}

static int
assignment_realize(Block *b)
{
	int n = value_len(bk_pval(b, "indices")), i, ok = 1;

	bk_allft(b);
	for (i = 0; i < n; i++)
		if (assign_index(b, i) > b->in[0].width) {
			diag_error(b->loc, "index %d in 'indices' of Assignment '%s' is "
			           "out of range: input 1 has width %d",
			           assign_index(b, i), b->path, b->in[0].width);
			ok = 0;
		}
	if (b->in[1].width != n && b->in[1].width != 1) {
		diag_error(b->in[1].loc, "wrong vector size: input 2 of Assignment "
		           "'%s' has width %d; indices names %d elements (or give "
		           "1, for all of them)", b->path, b->in[1].width, n);
		ok = 0;
	}
	return ok;
}

/* y(i) = u2(j) where indices(j) = i + 1, else u1(i). */
static void
assignment_output(Emit *e, const Block *b, int port, int i)
{
	int n = value_len(bk_pval(b, "indices")), j;

	(void)port;
	for (j = 0; j < n; j++)
		if (assign_index(b, j) == i + 1) {
			bk_put(e, emit_in(e, b, 1, b->in[1].width == 1 ? 0 : j));
			return;
		}
	bk_put(e, emit_in(e, b, 0, i));
}

static int
indexvector_ports(Block *b)
{
	const Value *v = bk_pval(b, "base");

	if (value_len(v) != 1 || !value_is_const(v) ||
	    (v->e[0]->val != 0 && v->e[0]->val != 1)) {
		diag_error(b->loc, "parameter 'base' of IndexVector '%s' must be 0 "
		           "(zero-based) or 1 (one-based)", b->path);
		return 0;
	}
	b->nin = 2;
	b->nout = 1;
	return 1;
}

static int
indexvector_realize(Block *b)
{
	bk_allft(b);
	if (b->in[0].width != 1) {
		diag_error(b->in[0].loc, "wrong vector size: the index input of "
		           "IndexVector '%s' has width %d, not 1", b->path,
		           b->in[0].width);
		return 0;
	}
	return 1;
}

/* "(c >= base+n-1 ? u[n-1] : ... c >= base+1 ? u[1] : u[0])", the index
 * truncated toward zero and clamped, as MultiportSwitch writes it: a
 * NaN index fails every test and selects the first element. */
static void
indexvector_output(Emit *e, const Block *b, int port, int i)
{
	const char *c = emit_in(e, b, 0, 0);
	int base = (int)bk_pval(b, "base")->e[0]->val, n = b->in[1].width, k;

	(void)port, (void)i;
	if (n == 1) {
		bk_put(e, emit_in(e, b, 1, 0));
		return;
	}
	buf_putc(e->b, '(');
	for (k = n - 1; k >= 1; k--)
		buf_printf(e->b, "%s >= %d.0 ? %s : ", c, base + k,
		           emit_in(e, b, 1, k));
	buf_printf(e->b, "%s)", emit_in(e, b, 1, 0));
}

const BlockOps bk_ops_RESHAPE = {
	.ports = reshape_ports,
	.widths = reshape_widths,
	.realize = reshape_realize,
	.emit_output = copy_output,
};

const BlockOps bk_ops_ASSIGNMENT = {
	.ports = assignment_ports,
	.widths = assignment_widths,
	.realize = assignment_realize,
	.emit_output = assignment_output,
};

const BlockOps bk_ops_INDEXVECTOR = {
	.ports = indexvector_ports,
	.widths = bk_width_one,
	.realize = indexvector_realize,
	.emit_output = indexvector_output,
};
