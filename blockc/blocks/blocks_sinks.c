/*
 * blocks_sinks.c - blocks that end in the runtime rather than in a
 * signal: StopSimulation, Display and ToFile; and FromWorkspace, the
 * time table that is the source matching ToFile.
 *
 * A StopSimulation block writes its input into a field of the Outputs
 * struct that is no output (brt_Model.stop_fields), in the outputs
 * function, as a root Outport writes its own (emit.c); need.c evaluates
 * it with the root Outports and partition.c keeps it on rank 0 beside
 * them.  The runtime looks at the field after the outputs of every major
 * step and ends the run there when an element is nonzero, as Simulink's
 * Stop Simulation block does at the end of the step (the step's outputs
 * are written, no step is taken after).  A Display's field
 * (brt_Model.display_fields) the runtime prints once, after the last
 * major time; a ToFile's (brt_Model.tofiles) it writes to a CSV of its
 * own, with the main trace's writer.
 *
 * FromWorkspace is Simulink's From Workspace: a table of times and rows
 * of values, read at any stage time, interpolated as NumPy's interp does
 * (the reference of its test), each element one conditional expression
 * over the table's pieces, as RepeatingSequence's (blocks_sources.c), so
 * that it needs no memory and every backend computes it alike.  FromFile
 * is the same with its table read from a CSV file when the code is
 * generated (lookup_csv.c, the reader of the lookup tables' files).
 */
#include <errno.h>
#include <math.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "lookup.h"
#include "../emit/emit.h"

static int
stop_ports(Block *b)
{
	b->nin = 1;
	b->nout = 0;
	return 1;
}

static int
stop_widths(Block *b, int force)
{
	(void)b, (void)force;
	return 1;   /* no output */
}

static int
stop_realize(Block *b)
{
	bk_allft(b);
	return 1;
}

/* If text parameter `param` of b (a Display's label, a ToFile's file,
 * which go into the generated descriptor as C strings) is printable
 * ASCII without quotes or backslashes, returns 1; otherwise reports it
 * and returns 0. */
static int
plaintext(const Block *b, const char *param)
{
	const char *s = block_text(b, param);

	for (; *s; s++)
		if (*s < ' ' || *s > '~' || *s == '"' || *s == '\\') {
			diag_error(b->loc, "the %s of %s '%s' may hold only printable "
			           "ASCII characters other than '\"' and '\\'", param,
			           bk_typename(b), b->path);
			return 0;
		}
	return 1;
}

static int
display_realize(Block *b)
{
	bk_allft(b);
	return plaintext(b, "label");
}

static int
tofile_realize(Block *b)
{
	int d;

	bk_allft(b);
	if (!plaintext(b, "file") || !bk_intparam(b, "decimation", 1, &d))
		return 0;
	if (!*block_text(b, "file")) {
		diag_error(b->loc, "ToFile '%s' has an empty file name", b->path);
		return 0;
	}
	return 1;
}

const BlockOps bk_ops_STOPSIMULATION = {
	.ports = stop_ports,
	.widths = stop_widths,
	.realize = stop_realize,
};

const BlockOps bk_ops_DISPLAY = {
	.ports = stop_ports,
	.widths = stop_widths,
	.realize = display_realize,
};

const BlockOps bk_ops_TOFILE = {
	.ports = stop_ports,
	.widths = stop_widths,
	.realize = tofile_realize,
};

/* ---- FromWorkspace ---------------------------------------------------- */

enum { FW_TIME, FW_VALUES };
static const char *const fw_interps[] = {"linear", "hold", NULL};
static const char *const fw_extraps[] = {"hold", "zero", "linear", NULL};
enum { FW_LINEAR, FW_HOLD };
enum { FX_HOLD, FX_ZERO, FX_LINEAR };

static int
fw_ports(Block *b)
{
	int i = bk_word(b, "interp", fw_interps);
	int x = bk_word(b, "extrap", fw_extraps);
	if (i < 0 || x < 0)
		return 0;
	if (i == FW_HOLD && x == FX_LINEAR) {
		diag_error(b->loc, "%s '%s' holds its values between its "
		           "times (interp=hold), so it cannot extrapolate them "
		           "linearly: extrap=hold or extrap=zero", bk_typename(b),
		           b->path);
		return 0;
	}
	return bk_ports_src(b);
}

/* The width of a row of values: values is n x w for n times, or a
 * vector of n (w = 1). */
static int
fw_widths(Block *b, int force)
{
	const Value *tv = bk_pval(b, "time"), *vv = bk_pval(b, "values");
	int n = value_len(tv);

	(void)force;
	if (!value_is_vector(tv) || n < 1 ||
	    (vv->rows != n && !(value_is_vector(vv) && value_len(vv) == n))) {
		diag_error(b->loc, "FromWorkspace '%s' needs a vector 'time' of n "
		           ">= 1 times and 'values' of n rows, not %dx%d and %dx%d",
		           b->path, tv->rows, tv->cols, vv->rows, vv->cols);
		return -1;
	}
	b->out_width[0] = value_len(vv) / n;
	return 1;
}

static int
fw_realize(Block *b)
{
	const Value *tv = bk_pval(b, "time");
	int n = value_len(tv), k;

	if (!bk_finite(b, "time") || !bk_finite(b, "values"))
		return 0;
	for (k = 0; k < n; k++)
		if (!term_is_const(tv->e[k])) {
			diag_error(b->loc, "the times of FromWorkspace '%s' must be "
			           "constants (its values may be tunable)", b->path);
			return 0;
		}
	for (k = 1; k < n; k++)
		if (!(tv->e[k]->val >= tv->e[k - 1]->val)) {
			diag_error(b->loc, "the times of FromWorkspace '%s' decrease at "
			           "element %d", b->path, k + 1);
			return 0;
		}
	bk_valcoef(b, "time");
	bk_valcoef(b, "values");
	return 1;
}

/* The times and values of a FromFile (Block.data), as read. */
typedef struct {
	int n, w;
	double *t, *v;        /* [n], [n*w] row-major */
	int *line;            /* [n]: each row's line in the file */
	const char *path;
} FileTable;

/* The file's path: relative to the diagram's directory, as a lookup
 * table's (blocks_lookup.c). */
static const char *
beside(const Block *b, const char *file)
{
	const char *slash = b->loc.file ? strrchr(b->loc.file, '/') : NULL;
	if (file[0] == '/' || !slash)
		return file;
	return xprintf("%.*s%s", (int)(slash - b->loc.file + 1), b->loc.file,
	               file);
}

/* Reads FromFile b's table into b->data: rows "t, v1, ..., vw", all of
 * one length >= 2, a first row whose first cell is no number a header.
 * Returns 1, or 0 after reporting (each bad cell at its line). */
static int
ff_read(Block *b)
{
	const char *path = beside(b, block_text(b, "file"));
	FileTable *T;
	Csv f;
	double v;
	int r, r0, c, ok = 1, nerr = diag_nerr;

	if (!csv_read(path, &f)) {
		if (diag_nerr > nerr)
			diag_note(b->loc, "in the file of FromFile '%s'", b->path);
		else
			diag_error(b->loc, "cannot read the file '%s' of FromFile '%s': "
			           "%s", path, b->path, strerror(errno));
		return 0;
	}
	r0 = f.nrows > 0 && !csv_number(f.row[0].cell[0], &v);
	if (f.nrows - r0 < 1 || f.row[r0].ncells < 2) {
		diag_error(b->loc, "the file '%s' of FromFile '%s' needs rows "
		           "'t, v1, v2, ...' (at least one, of two cells or more)",
		           path, b->path);
		return 0;
	}
	T = xalloc(sizeof *T);
	T->path = path;
	T->n = f.nrows - r0;
	T->w = f.row[r0].ncells - 1;
	T->t = xalloc((size_t)T->n * sizeof *T->t);
	T->v = xalloc((size_t)T->n * (size_t)T->w * sizeof *T->v);
	T->line = xalloc((size_t)T->n * sizeof *T->line);
	for (r = r0; r < f.nrows; r++) {
		const CsvRow *row = &f.row[r];
		T->line[r - r0] = row->line;
		if (row->ncells != T->w + 1) {
			diag_error((Loc){path, row->line}, "%d cells where the first "
			           "row has %d", row->ncells, T->w + 1);
			ok = 0;
			continue;
		}
		for (c = 0; c < row->ncells; c++) {
			double *dst = c ? &T->v[(r - r0) * T->w + c - 1] : &T->t[r - r0];
			if (!csv_number(row->cell[c], dst)) {
				diag_error((Loc){path, row->line}, "cell %d, '%s', is not a "
				           "number", c + 1, row->cell[c]);
				ok = 0;
			}
		}
	}
	if (!ok)
		diag_note(b->loc, "in the file of FromFile '%s'", b->path);
	b->data = T;
	return ok;
}

static int
ff_widths(Block *b, int force)
{
	(void)force;
	if (!b->data && !ff_read(b))
		return -1;
	b->out_width[0] = ((FileTable *)b->data)->w;
	return 1;
}

static int
ff_realize(Block *b)
{
	const FileTable *T = b->data;
	Term **t = xalloc((size_t)T->n * sizeof *t);
	Term **v = xalloc((size_t)T->n * (size_t)T->w * sizeof *v);
	int k;

	for (k = 0; k < T->n * T->w; k++)
		if (!isfinite(T->v[k])) {
			diag_error((Loc){T->path, T->line[k / T->w]}, "a value of "
			           "FromFile '%s' is not finite", b->path);
			return 0;
		}
	for (k = 0; k < T->n; k++) {
		if (!isfinite(T->t[k]) || (k > 0 && !(T->t[k] >= T->t[k - 1]))) {
			diag_error((Loc){T->path, T->line[k]}, "the times of FromFile "
			           "'%s' must be finite and not decrease", b->path);
			return 0;
		}
		t[k] = term_const(T->t[k]);
	}
	for (k = 0; k < T->n * T->w; k++)
		v[k] = term_const(T->v[k]);
	bk_addcoef(b, "time", t, T->n);     /* FW_TIME */
	bk_addcoef(b, "values", v, T->n * T->w);
	return 1;
}

/* The time of point k, and element i of its row of values. */
static const char *
fw_t(Emit *e, const Block *b, int k)
{
	return emit_coef(e, b, FW_TIME, k);
}

static const char *
fw_v(Emit *e, const Block *b, int k, int i)
{
	return emit_coef(e, b, FW_VALUES, k * b->out_width[0] + i);
}

/* Appends piece k's line at t: v_k + (v_k+1 - v_k) (t - t_k)/(t_k+1 - t_k). */
static void
fw_piece(Emit *e, const Block *b, int k, int i, const char *t)
{
	const char *v0 = fw_v(e, b, k, i), *v1 = fw_v(e, b, k + 1, i);
	const char *t0 = fw_t(e, b, k), *t1 = fw_t(e, b, k + 1);
	buf_printf(e->b, "%s + (%s - %s) * (%s - %s) / (%s - %s)", v0, v1, v0,
	           t, t0, t1, t0);
}

/* "(t < t_1 ? before : t < t_2 ? piece 1 : ... t < t_n ? piece n-1 :
 * t > t_n ? after : v_n)": the pieces between equal times (jumps) left
 * out, the hold's pieces the value at their start; before and after as
 * extrap says, a linear one along the first or last piece that is no
 * jump (the value held where every piece is one). */
static void
fw_output(Emit *e, const Block *b, int port, int i)
{
	Term *const *tv = b->coef[FW_TIME].t;
	int n = b->coef[FW_TIME].n, k, first = -1, last = -1;
	int interp = bk_theword(b, "interp", fw_interps);
	int extrap = bk_theword(b, "extrap", fw_extraps);
	const char *t = emit_time(e);

	(void)port;
	for (k = 0; k + 1 < n; k++)
		if (tv[k]->val < tv[k + 1]->val) {
			if (first < 0)
				first = k;
			last = k;
		}
	buf_printf(e->b, "(%s < %s ? ", t, fw_t(e, b, 0));
	if (extrap == FX_ZERO)
		buf_puts(e->b, "0.0");
	else if (extrap == FX_LINEAR && first >= 0)
		fw_piece(e, b, first, i, t);
	else
		buf_puts(e->b, fw_v(e, b, 0, i));
	for (k = 0; k + 1 < n; k++) {
		if (!(tv[k]->val < tv[k + 1]->val))
			continue;
		buf_printf(e->b, " : %s < %s ? ", t, fw_t(e, b, k + 1));
		if (interp == FW_HOLD)
			buf_puts(e->b, fw_v(e, b, k, i));
		else
			fw_piece(e, b, k, i, t);
	}
	if (extrap != FX_HOLD) {
		buf_printf(e->b, " : %s > %s ? ", t, fw_t(e, b, n - 1));
		if (extrap == FX_ZERO)
			buf_puts(e->b, "0.0");
		else if (last >= 0)
			fw_piece(e, b, last, i, t);
		else
			buf_puts(e->b, fw_v(e, b, n - 1, i));
	}
	buf_printf(e->b, " : %s)", fw_v(e, b, n - 1, i));
}

const BlockOps bk_ops_FROMWORKSPACE = {
	.ports = fw_ports,
	.widths = fw_widths,
	.realize = fw_realize,
	.emit_output = fw_output,
};

const BlockOps bk_ops_FROMFILE = {
	.ports = fw_ports,
	.widths = ff_widths,
	.realize = ff_realize,
	.emit_output = fw_output,
};
