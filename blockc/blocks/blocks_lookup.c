/*
 * blocks_lookup.c - lookup tables: Lookup1D, Lookup2D and LookupND
 * (up to BRT_LUT_MAXDIMS inputs), interpolated flat, nearest, linear, or
 * with a cubic spline (not-a-knot or natural) or Akima's cubic.
 *
 * A table is fixed when the code is generated: breakpoints and values
 * come from constant parameters or from a CSV file named by the diagram
 * (lookup_csv.c), are checked here (sizes, strictly increasing
 * breakpoints, finite values), and are written into the generated source
 * once, as the constant array behind a static inline accessor
 * <m>_<block>_table() (BlockOps.emit_data; emit_includes calls it in
 * every file that holds block code).  An accessor with a static local,
 * not a file-scope array, because CUDA gives a __host__ __device__
 * function's static local a device copy of its own, so the same text
 * serves the host and the GPU.  Spline tables hold their ppform, the
 * per-piece polynomial coefficients computed here (lookup_pp.c), so a
 * step only finds the piece and evaluates a polynomial; recomputing them
 * at run time would put the spline solver into the runtime, which is
 * why tunable tables are refused rather than supported for some methods
 * only.
 *
 * Each output element is one call into runtime/brt_lookup.h; the inputs
 * are taken elementwise (scalar expansion), so one block looks up a
 * vector of points in one table.
 *
 * Then the kinds that split a lookup or take its data from signals:
 * Prelookup (a piece and fraction per input, no table) and
 * InterpolationUsingPrelookup (a table of values read at such pairs),
 * which together give LookupND's linear result bit for bit since they
 * call the same runtime pieces; DirectLookupTable (a table read at
 * indices); LookupDynamic (linear, the breakpoints and values from
 * inputs, written out inline as a chain of comparisons).  Their tables
 * are stored per block, without search hints.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"
#include "lookup.h"

enum { MAXD = 4 };   /* BRT_LUT_MAXDIMS */
enum { HINT_MIN = 16 };   /* breakpoints of an input without a search hint */

typedef enum {
	LI_FLAT, LI_NEAREST, LI_LINEAR, LI_SPLINE, LI_NATURAL, LI_AKIMA,
	LI_PCHIP, LI_MAKIMA, LI_N
} Interp;

static const char *const interps[LI_N] = {
	"flat", "nearest", "linear", "spline", "natural", "akima", "pchip",
	"makima",
};

static const PpMethod ppof[LI_N] = {
	0, 0, 0, PP_SPLINE, PP_NATURAL, PP_AKIMA, PP_PCHIP, PP_MAKIMA,
};

/* Extrapolation; Lookup1D only from LX_CUBIC on.  LX_CLIP and LX_LINEAR
 * are BRT_LUT_CLIP and BRT_LUT_EXTRAPOLATE, LX_CUBIC BRT_LUT_CUBIC;
 * constant and nan clip and give the fill value outside. */
enum { LX_CLIP, LX_LINEAR, LX_CUBIC, LX_CONSTANT, LX_NAN, LX_N };

/* Spline ends (Lookup1D's ends, for interp=spline). */
static const char *const ends_words[] = {"notaknot", "clamped", "natural",
                                         "periodic", NULL};
static const PpMethod ends_pp[] = {PP_SPLINE, PP_CLAMPED, PP_NATURAL,
                                   PP_PERIODIC};

/* A realized table: the array brt_lookup.h reads, and how. */
typedef struct {
	int D;
	int n[MAXD];          /* breakpoints per input */
	Interp interp;
	PpMethod pp;          /* the cubic methods' */
	int extrap;
	double fill;          /* extrap=constant or nan: the value outside */
	double *d;            /* breakpoints, then values or ppform */
	long nd;
	long ncoef;           /* after the breakpoints */
	int rep;              /* the first block with this very table, whose
	                       * function every such block reads; -1 until
	                       * table_fn looks */
} Lut;

static int
cubic(Interp i)
{
	return i >= LI_SPLINE;
}

/* The name of the breakpoint parameter of input k. */
static const char *
bpname(const Block *b, int k)
{
	return b->kind == BK_LOOKUP1D || b->kind == BK_PRELOOKUP ? "bp" :
	       xprintf("bp%d", k + 1);
}

static int
word(const Block *b, const char *param, const char *const *names, int n,
     const char *list)
{
	const char *s = block_text(b, param);
	int i;
	for (i = 0; i < n; i++)
		if (strcmp(s, names[i]) == 0)
			return i;
	diag_error(b->loc, "unknown %s '%s' for %s '%s': use %s",
	           strcmp(param, "interp") == 0 ? "interpolation" : "extrapolation",
	           s, bk_typename(b), b->path, list);
	return -1;
}

/* Inputs and the methods; the table itself is read at realize. */
static int
lut_ports(Block *b)
{
	static const char *const extraps[LX_N] = {"clip", "linear", "cubic",
	                                          "constant", "nan"};
	Lut *L = xalloc(sizeof *L);
	L->rep = -1;
	int in, ex;

	if (b->kind == BK_LOOKUP1D)
		L->D = 1;
	else if (b->kind == BK_LOOKUP2D)
		L->D = 2;
	else {
		if (!bk_intparam(b, "dims", 1, &L->D))
			return 0;
		if (L->D > MAXD) {
			diag_error(b->loc, "LookupND '%s' has dims %d; it takes at "
			           "most %d inputs", b->path, L->D, MAXD);
			return 0;
		}
	}
	in = word(b, "interp", interps, LI_N, "flat, nearest, linear, spline, "
	          "natural, akima, pchip or makima");
	ex = b->kind == BK_LOOKUP1D
	     ? word(b, "extrap", extraps, LX_N, "clip, linear, cubic, constant "
	            "or nan")
	     : word(b, "extrap", extraps, 2, "clip or linear");
	if (in < 0 || ex < 0)
		return 0;
	L->interp = (Interp)in;
	L->pp = ppof[in];
	L->extrap = ex;
	if (b->kind == BK_LOOKUP1D) {
		int e = bk_word(b, "ends", ends_words);
		if (e < 0)
			return 0;
		if (e != 0 && in != LI_SPLINE) {
			diag_error(b->loc, "Lookup1D '%s' has ends=\"%s\", but the ends "
			           "are the spline's: use interp=\"spline\"", b->path,
			           ends_words[e]);
			return 0;
		}
		if (in == LI_SPLINE)
			L->pp = ends_pp[e];
		if (ex == LX_CONSTANT)
			L->fill = bk_pval(b, "fill")->e[0]->val;
		if (ex == LX_NAN)
			L->fill = NAN;
	}
	if (ex == LX_CUBIC && !cubic(L->interp)) {
		diag_error(b->loc, "Lookup1D '%s' cannot continue the end pieces "
		           "(extrap=\"cubic\") of %s interpolation: use a cubic "
		           "method or extrap=\"linear\"", b->path, interps[in]);
		return 0;
	}
	if (ex == LX_LINEAR && !(in == LI_LINEAR || cubic(L->interp))) {
		diag_error(b->loc, "%s '%s' cannot extrapolate linearly with %s "
		           "interpolation: use extrap=\"clip\"", bk_typename(b),
		           b->path, interps[in]);
		return 0;
	}
	if (in >= LI_AKIMA && L->D > 1) {
		diag_error(b->loc, "%s '%s' has %d inputs, but %s interpolation "
		           "takes one: use spline or natural", bk_typename(b),
		           b->path, L->D, interps[in]);
		return 0;
	}
	b->data = L;
	b->nin = L->D;
	b->nout = 1;
	return 1;
}

/* ---- the data -------------------------------------------------------------- */

/* The first tunable parameter that t depends on, or NULL. */
static const Param *
tunable_in(const Term *t)
{
	const Param *p;
	if (!t)
		return NULL;
	if (t->kind == TM_PARAM)
		return t->param;
	if ((p = tunable_in(t->a)))
		return p;
	return tunable_in(t->b);
}

/* A parameter's value as constant doubles.  Returns 0 after reporting. */
static int
constant(const Block *b, const char *name, double **out)
{
	const Value *v = bk_pval(b, name);
	int i, n = value_len(v);

	*out = xalloc((size_t)(n + 1) * sizeof **out);
	for (i = 0; i < n; i++) {
		const Param *p = tunable_in(v->e[i]);
		if (p) {
			diag_error(b->loc, "parameter '%s' of %s '%s' depends on "
			           "tunable parameter '%s', but a lookup table is "
			           "fixed when the code is generated", name,
			           bk_typename(b), b->path, p->name);
			diag_note(p->loc, "declare '%s' with tunable=\"false\"",
			          p->name);
			return 0;
		}
		(*out)[i] = v->e[i]->val;
	}
	return 1;
}

/* From the parameters: bp[k] (n[k] each) and the values. */
static int
from_params(const Block *b, Lut *L, double **bp, double **val)
{
	const Value *t = bk_pval(b, "table");
	long need = 1;
	int k, ok = 1;

	for (k = 0; k < L->D; k++) {
		const Value *v = bk_pval(b, bpname(b, k));
		if (!value_is_vector(v) || value_len(v) == 0) {
			diag_error(b->loc, "parameter '%s' of %s '%s' must be a vector "
			           "of breakpoints, not %dx%d", bpname(b, k),
			           bk_typename(b), b->path, v->rows, v->cols);
			ok = 0;
			continue;
		}
		L->n[k] = value_len(v);
		need *= L->n[k];
		ok &= constant(b, bpname(b, k), &bp[k]);
	}
	for (k = L->D; b->kind == BK_LOOKUPND && k < MAXD; k++)
		if (value_len(bk_pval(b, bpname(b, k))) != 0) {
			diag_error(b->loc, "LookupND '%s' has dims %d, but parameter "
			           "'%s' is given", b->path, L->D, bpname(b, k));
			ok = 0;
		}
	if (!ok)
		return 0;
	if (L->D == 2 && b->kind == BK_LOOKUP2D &&
	    (t->rows != L->n[0] || t->cols != L->n[1])) {
		diag_error(b->loc, "wrong size: parameter 'table' of Lookup2D '%s' "
		           "is %dx%d, but 'bp1' and 'bp2' need it %dx%d (a row per "
		           "breakpoint of input 1)", b->path, t->rows, t->cols,
		           L->n[0], L->n[1]);
		return 0;
	}
	if (value_len(t) != need || (L->D == 1 && !value_is_vector(t))) {
		Buf s = {0};
		for (k = 0; k < L->D; k++)
			buf_printf(&s, "%s%d", k ? "x" : "", L->n[k]);
		if (L->D == 1)
			diag_error(b->loc, "wrong size: parameter 'table' of %s '%s' "
			           "has %d elements, but '%s' has %d breakpoints",
			           bk_typename(b), b->path, value_len(t), bpname(b, 0),
			           L->n[0]);
		else
			diag_error(b->loc, "wrong size: parameter 'table' of %s '%s' "
			           "has %d elements, but the %s breakpoints need %ld",
			           bk_typename(b), b->path, value_len(t), s.s, need);
		free(s.s);
		return 0;
	}
	return constant(b, "table", val);
}

/* A number from cell c of row r, or an error at its line. */
static int
cell(const Block *b, const Csv *f, const CsvRow *r, int c, double *v)
{
	Loc at;
	if (csv_number(r->cell[c], v))
		return 1;
	at.file = f->path;
	at.line = r->line;
	/* not its text: a file= may name any readable file, whose contents
	 * should not reach a build log */
	diag_error(at, "column %d is not a number", c + 1);
	diag_note(b->loc, "in the table file of %s '%s'", bk_typename(b),
	          b->path);
	return 0;
}

static int
row_width(const Block *b, const Csv *f, const CsvRow *r, int want,
          const char *why)
{
	Loc at;
	if (r->ncells == want)
		return 1;
	at.file = f->path;
	at.line = r->line;
	diag_error(at, "row has %d cells, but %s has %d", r->ncells, why, want);
	diag_note(b->loc, "in the table file of %s '%s'", bk_typename(b),
	          b->path);
	return 0;
}

/* The file's path: as written if absolute, else beside the diagram. */
static const char *
beside(const Block *b, const char *file)
{
	const char *slash = b->loc.file ? strrchr(b->loc.file, '/') : NULL;
	if (file[0] == '/' || !slash)
		return file;
	return xprintf("%.*s%s", (int)(slash - b->loc.file + 1), b->loc.file,
	               file);
}

static int
isheader(const CsvRow *r)
{
	double v;
	return !csv_number(r->cell[0], &v);
}

/* From a table file (docs/diagram-format.md): Lookup1D "bp, value" rows;
 * Lookup2D a matrix with the bp2 row on top and the bp1 column on the
 * left; LookupND "u1, ..., uD, value" rows over the full grid, the last
 * input fastest.  A first row whose first cell is not a number is a
 * header, except in Lookup2D where the first row always is. */
static int
from_file(const Block *b, Lut *L, const char *name, double **bp,
          double **val, int **bpline)
{
	const char *path = beside(b, name);
	Csv f;
	int r0, r, k, c, ok = 1, D = L->D;
	long need, i;

	if (D < 1 || D > MAXD)
		ICE("%s: %d inputs", b->path, D);

	for (k = 0; k < (b->kind == BK_LOOKUPND ? MAXD : D); k++)
		ok &= value_len(bk_pval(b, bpname(b, k))) == 0;
	if (!ok || value_len(bk_pval(b, "table")) != 0) {
		diag_error(b->loc, "%s '%s' takes its data from 'file' or from "
		           "'%s' and 'table', not both", bk_typename(b), b->path,
		           bpname(b, 0));
		return 0;
	}
	{
		int nerr = diag_nerr;
		if (!csv_read(path, &f)) {
			if (diag_nerr > nerr)   /* it said why, at its line */
				diag_note(b->loc, "in the table file of %s '%s'",
				          bk_typename(b), b->path);
			else
				diag_error(b->loc, "cannot read the table file '%s' of %s "
				           "'%s': %s", path, bk_typename(b), b->path,
				           strerror(errno));
			return 0;
		}
	}
	if (f.nrows == 0 || (f.nrows == 1 && (D == 2 || isheader(&f.row[0])))) {
		diag_error(b->loc, "the table file '%s' of %s '%s' has no data "
		           "rows", path, bk_typename(b), b->path);
		return 0;
	}
	if (b->kind == BK_LOOKUP2D) {
		const CsvRow *h = &f.row[0];
		L->n[1] = h->ncells - 1;
		L->n[0] = f.nrows - 1;
		bp[0] = xalloc((size_t)L->n[0] * sizeof **bp);
		bp[1] = xalloc((size_t)(L->n[1] + 1) * sizeof **bp);
		bpline[0] = xalloc((size_t)L->n[0] * sizeof **bpline);
		bpline[1] = xalloc((size_t)(L->n[1] + 1) * sizeof **bpline);
		*val = xalloc((size_t)(L->n[0] * L->n[1] + 1) * sizeof **val);
		for (c = 1; c < h->ncells; c++) {
			ok &= cell(b, &f, h, c, &bp[1][c - 1]);
			bpline[1][c - 1] = h->line;
		}
		for (r = 1; r < f.nrows; r++) {
			const CsvRow *w = &f.row[r];
			if (!row_width(b, &f, w, h->ncells, "the first row")) {
				ok = 0;
				continue;
			}
			ok &= cell(b, &f, w, 0, &bp[0][r - 1]);
			bpline[0][r - 1] = w->line;
			for (c = 1; c < w->ncells; c++)
				ok &= cell(b, &f, w, c, &(*val)[(r - 1) * L->n[1] + c - 1]);
		}
		return ok;
	}
	/* one row per grid point: D coordinates, then the value */
	r0 = isheader(&f.row[0]);
	need = f.nrows - r0;
	{
		double *x = xalloc((size_t)(need * (D + 1)) * sizeof *x);
		int *line = xalloc((size_t)need * sizeof *line);
		for (r = r0; r < f.nrows; r++) {
			const CsvRow *w = &f.row[r];
			if (!row_width(b, &f, w, D + 1, D == 1 ? "a row of "
			               "breakpoint and value" : "a row of coordinates "
			               "and value")) {
				ok = 0;
				continue;
			}
			line[r - r0] = w->line;
			for (c = 0; c <= D; c++)
				ok &= cell(b, &f, w, c, &x[(r - r0) * (D + 1) + c]);
		}
		if (!ok)
			return 0;
		/* the breakpoints: each column's values in order of appearance */
		for (k = 0; k < D; k++) {
			bp[k] = xalloc((size_t)need * sizeof **bp);
			bpline[k] = xalloc((size_t)need * sizeof **bpline);
			L->n[k] = 0;
			for (i = 0; i < need; i++) {
				double v = x[i * (D + 1) + k];
				int j;
				for (j = 0; j < L->n[k] && bp[k][j] != v; j++)
					;
				if (j == L->n[k]) {
					bpline[k][L->n[k]] = line[i];
					bp[k][L->n[k]++] = v;
				}
			}
		}
		{
			long prod = 1;
			for (k = 0; k < D; k++)
				prod *= L->n[k];
			if (prod != need) {
				Buf s = {0};
				for (k = 0; k < D; k++)
					buf_printf(&s, "%s%d", k ? "x" : "", L->n[k]);
				diag_error(b->loc, "the table file '%s' of %s '%s' has %ld "
				           "rows, but its %s grid of breakpoints needs %ld",
				           path, bk_typename(b), b->path, need, s.s, prod);
				free(s.s);
				return 0;
			}
		}
		*val = xalloc((size_t)need * sizeof **val);
		for (i = 0; i < need; i++) {
			long rest = i;
			for (k = D - 1; k >= 0; k--) {
				int j = (int)(rest % L->n[k]);
				rest /= L->n[k];
				if (x[i * (D + 1) + k] != bp[k][j]) {
					Loc at;
					Buf s = {0};
					at.file = path;
					at.line = line[i];
					buf_num(&s, bp[k][j]);
					diag_error(at, "cell %d should be %s: the rows must run "
					           "over the full grid of breakpoints, the last "
					           "input fastest", k + 1, s.s);
					diag_note(b->loc, "in the table file of %s '%s'",
					          bk_typename(b), b->path);
					free(s.s);
					return 0;
				}
			}
			(*val)[i] = x[i * (D + 1) + D];
		}
	}
	return 1;
}

/* Breakpoint and value checks shared by both sources. */
static int
check(const Block *b, const Lut *L, double *const *bp, const double *val,
      int *const *bpline, const char *path)
{
	int k, i, ok = 1, least = cubic(L->interp) ? PP_MINPOINTS : 2;
	long n = 1;

	for (k = 0; k < L->D; k++) {
		n *= L->n[k];
		if (L->n[k] < least) {
			diag_error(b->loc, "%s '%s' has %d breakpoint%s in '%s', but "
			           "%s interpolation needs at least %d", bk_typename(b),
			           b->path, L->n[k], L->n[k] == 1 ? "" : "s",
			           bpname(b, k), interps[L->interp], least);
			ok = 0;
			continue;
		}
		for (i = 0; i < L->n[k]; i++) {
			Loc at = b->loc;
			Buf s = {0}, t = {0};
			if (bpline[k]) {
				at.file = path;
				at.line = bpline[k][i];
			}
			if (!isfinite(bp[k][i])) {
				diag_error(at, "breakpoint %d of '%s' of %s '%s' is not "
				           "finite", i + 1, bpname(b, k), bk_typename(b),
				           b->path);
				ok = 0;
				break;
			}
			if (i == 0 || bp[k][i] > bp[k][i - 1])
				continue;
			buf_num(&s, bp[k][i]);
			buf_num(&t, bp[k][i - 1]);
			diag_error(at, "breakpoints '%s' of %s '%s' are not strictly "
			           "increasing: breakpoint %d is %s, breakpoint %d is %s",
			           bpname(b, k), bk_typename(b), b->path, i, t.s, i + 1,
			           s.s);
			free(s.s);
			free(t.s);
			ok = 0;
			break;
		}
	}
	for (i = 0; ok && i < n; i++)
		if (!isfinite(val[i])) {
			diag_error(b->loc, "element %d of the table of %s '%s' is not "
			           "finite", i + 1, bk_typename(b), b->path);
			ok = 0;
		}
	return ok;
}

static int
lut_realize(Block *b)
{
	Lut *L = b->data;
	const char *file = block_text(b, "file");
	double *bp[MAXD] = {0}, *val = NULL;
	int *bpline[MAXD] = {0};
	long off = 0, cells = 1;
	int k;

	bk_allft(b);
	if (!bk_inputs_fit(b, b->out_width[0]))
		return 0;
	if (*file ? !from_file(b, L, file, bp, &val, bpline)
	          : !from_params(b, L, bp, &val))
		return 0;
	if (!check(b, L, bp, val, bpline, *file ? beside(b, file) : NULL))
		return 0;
	if (L->pp == PP_PERIODIC && val[0] != val[L->n[0] - 1]) {
		Buf s = {0}, t = {0};
		buf_num(&s, val[0]);
		buf_num(&t, val[L->n[0] - 1]);
		diag_error(b->loc, "Lookup1D '%s' has periodic ends, but its first "
		           "value %s and its last %s differ", b->path, s.s, t.s);
		free(s.s);
		free(t.s);
		return 0;
	}
	for (k = 0; k < L->D; k++) {
		off += L->n[k];
		cells *= cubic(L->interp) ? 4 * (L->n[k] - 1) : L->n[k];
	}
	L->ncoef = cells;
	L->nd = off + cells;
	/* memory: the piece found last, per input and element (a hint), for
	 * tables long enough to repay it: a hint is refreshed at every major
	 * step, which evaluates the table's inputs once more, while the
	 * bisection over HINT_MIN breakpoints or fewer is at most four
	 * branch-free halvings (bench/lookup) */
	b->nd = 0;
	for (k = 0; k < L->D; k++)
		if (L->n[k] > HINT_MIN)
			b->nd = L->D * b->out_width[0];
	L->d = xalloc((size_t)L->nd * sizeof *L->d);
	for (k = 0, off = 0; k < L->D; k++) {
		memcpy(L->d + off, bp[k], (size_t)L->n[k] * sizeof *L->d);
		off += L->n[k];
	}
	if (cubic(L->interp))
		memcpy(L->d + off, pp_tensor(L->pp, L->D, L->n,
		                             (const double *const *)bp, val),
		       (size_t)cells * sizeof *L->d);
	else
		memcpy(L->d + off, val, (size_t)cells * sizeof *L->d);
	return 1;
}

/* ---- code ------------------------------------------------------------------- */

/* 1 if a and b hold the same table, read the same way. */
static int
same_table(const Block *a, const Block *b)
{
	const Lut *p = a->data, *q = b->data;
	return a->kind == b->kind && p->D == q->D && p->interp == q->interp &&
	       p->pp == q->pp &&
	       p->extrap == q->extrap && p->nd == q->nd && p->ncoef == q->ncoef &&
	       memcmp(p->n, q->n, sizeof p->n) == 0 &&
	       memcmp(p->d, q->d, (size_t)p->nd * sizeof *p->d) == 0;
}

/* The block whose table function b reads: the first, in document
 * order, with the same table (identical tables are stored once). */
static const Block *
table_of(const Model *m, const Block *b)
{
	Lut *L = b->data;
	int i;

	if (L->rep >= 0)
		return &m->blocks[L->rep];
	L->rep = b->index;
	for (i = 0; i < b->index; i++) {
		const Block *a = &m->blocks[i];
		if ((a->kind == BK_LOOKUP1D || a->kind == BK_LOOKUP2D ||
		     a->kind == BK_LOOKUPND) && a->data &&
		    table_of(m, a) == a && same_table(a, b)) {
			L->rep = i;
			break;
		}
	}
	return &m->blocks[L->rep];
}

static const char *
table_fn(const Emit *e, const Block *b)
{
	return xprintf("%s_%s_table", e->m->name, table_of(e->m, b)->cname);
}

static void
lut_output(Emit *e, const Block *b, int port, int i)
{
	const Lut *L = b->data;
	int k;

	(void)port;
	if (L->extrap >= LX_CONSTANT) {
		/* the fill value outside [bp(1), bp(end)]; a NaN u stays NaN */
		const char *u = emit_in(e, b, 0, i);
		buf_printf(e->b, "(%s < ", u);
		buf_double(e->b, L->d[0]);
		buf_printf(e->b, " || %s > ", u);
		buf_double(e->b, L->d[L->n[0] - 1]);
		buf_puts(e->b, " ? ");
		buf_double(e->b, L->fill);
		buf_puts(e->b, " : ");
	}
	if (cubic(L->interp))
		buf_printf(e->b, "brt_lut_pp%d(", L->D);
	else if (L->D == 1)
		buf_printf(e->b, "brt_lut_%s1(", L->interp == LI_FLAT ? "flat" :
		           L->interp == LI_NEAREST ? "near" : "lin");
	else if (L->D == 2 && L->interp == LI_LINEAR)
		buf_puts(e->b, "brt_lut_lin2(");
	else
		buf_printf(e->b, "brt_lut_grid%d(%s, ", L->D,
		           L->interp == LI_FLAT ? "BRT_LUT_FLAT" :
		           L->interp == LI_NEAREST ? "BRT_LUT_NEAREST" :
		           "BRT_LUT_LINEAR");
	for (k = 0; k < L->D; k++)
		buf_printf(e->b, "%s, ", emit_in(e, b, k, i));
	buf_printf(e->b, "%s(), ", table_fn(e, b));
	for (k = 0; k < L->D; k++)
		buf_printf(e->b, "%d, ", L->n[k]);
	buf_puts(e->b, L->extrap == LX_LINEAR ? "BRT_LUT_EXTRAPOLATE" :
	               L->extrap == LX_CUBIC ? "BRT_LUT_CUBIC" : "BRT_LUT_CLIP");
	for (k = 0; k < L->D; k++)
		if (b->nd)
			buf_printf(e->b, ", (int)%s",
			           emit_mem(e, b, k * b->out_width[0] + i));
		else
			buf_puts(e->b, ", -1");
	buf_putc(e->b, ')');
	if (L->extrap >= LX_CONSTANT)
		buf_putc(e->b, ')');
}

/* At each major step, every input's piece is remembered as the next
 * search's first guess: the next step usually lands in the same one. */
static void
lut_update(Emit *e, const Block *b)
{
	const Lut *L = b->data;
	int w = b->out_width[0], i, k, off;

	for (k = off = 0; k < L->D; off += L->n[k++])
		for (i = 0; i < w; i++) {
			const char *m = emit_mem(e, b, k * w + i);
			buf_printf(e->b, "\t%s = brt_lut_find(%s, %s() + %d, %d, "
			           "(int)%s);\n", m, emit_in(e, b, k, i), table_fn(e, b),
			           off, L->n[k], m);
		}
}

/* Appends v[0..n) as initializers, as many to a line as fit. */
static void
numbers(Buf *o, const double *v, long n)
{
	long i;
	int col = 16;
	buf_puts(o, "\t\t");
	for (i = 0; i < n; i++) {
		Buf s = {0};
		buf_double(&s, v[i]);
		if (s.s[0] == '(') {   /* "(-1.5)": no need in an initializer */
			memmove(s.s, s.s + 1, s.len - 2);
			s.s[s.len -= 2] = 0;
		}
		if (i > 0 && col + 1 + (int)s.len + 1 > 78) {
			buf_puts(o, "\n\t\t");
			col = 16;
		} else if (i > 0) {
			buf_putc(o, ' ');
			col++;
		}
		buf_printf(o, "%s,", s.s);
		col += (int)s.len + 1;
		free(s.s);
	}
	buf_putc(o, '\n');
}

/* "(3, 0)", a piece or table row by its indices. */
static void
indices(Buf *o, long flat, const int *len, int D)
{
	int idx[MAXD], k;
	if (D < 1 || D > MAXD)
		ICE("indices: %d inputs", D);
	for (k = D - 1; k >= 0; k--) {
		idx[k] = (int)(flat % len[k]);
		flat /= len[k];
	}
	buf_putc(o, '(');
	for (k = 0; k < D; k++)
		buf_printf(o, "%s%d", k ? ", " : "", idx[k]);
	buf_putc(o, ')');
}

/* Appends text as a block comment, its words filled to 78 columns. */
static void
comment(Buf *o, const char *text)
{
	const char *s = text;
	int col = 2;

	buf_puts(o, "/*");
	while (*s) {
		size_t n = strcspn(s, " ");
		if (col + 1 + (int)n > 76) {
			buf_puts(o, "\n *");
			col = 2;
		}
		buf_printf(o, " %.*s", (int)n, s);
		col += 1 + (int)n;
		s += n;
		s += strspn(s, " ");
	}
	buf_puts(o, " */\n");
}

static void
lut_data(Emit *e, const Block *b)
{
	static const char *const lin[] = {"linear", "bilinear", "trilinear",
	                                  "quadrilinear"};
	static const char *const cub[] = {"cubic", "bicubic", "tricubic",
	                                  "quadricubic"};
	const Lut *L = b->data;
	const char *file = block_text(b, "file");
	Buf *o = e->b, c = {0};
	long off = 0, group, ngroups, g;
	int k, len[MAXD];

	if (table_of(e->m, b) != b)
		return;   /* the table is another block's */

	buf_printf(&c, "%s '%s': ", bk_typename(b), b->path);
	for (k = 0; k < L->D; k++)
		buf_printf(&c, "%s%d", k ? " x " : "", L->n[k]);
	buf_printf(&c, " breakpoints, ");
	switch (L->interp) {
	case LI_FLAT: buf_puts(&c, "flat (the value at the breakpoint below)"); break;
	case LI_NEAREST: buf_puts(&c, "nearest breakpoint"); break;
	case LI_LINEAR: buf_puts(&c, lin[L->D - 1]); break;
	case LI_SPLINE: buf_printf(&c, "%s spline, %s", cub[L->D - 1],
	                           L->pp == PP_CLAMPED ? "clamped" :
	                           L->pp == PP_PERIODIC ? "periodic" :
	                           L->pp == PP_NATURAL ? "natural ends" :
	                           "not-a-knot"); break;
	case LI_NATURAL: buf_printf(&c, "%s spline, natural", cub[L->D - 1]); break;
	case LI_AKIMA: buf_puts(&c, "Akima cubic"); break;
	case LI_PCHIP: buf_puts(&c, "PCHIP (Fritsch-Carlson) cubic"); break;
	case LI_MAKIMA: buf_puts(&c, "modified Akima cubic"); break;
	case LI_N: break;
	}
	buf_printf(&c, ", %s beyond the ends", L->extrap == LX_CLIP ?
	           "clipped" : L->extrap == LX_LINEAR ? "linearly extrapolated" :
	           L->extrap == LX_CUBIC ? "the end pieces continued" :
	           L->extrap == LX_CONSTANT ? "a constant" : "NaN");
	if (*file)
		buf_printf(&c, "; from %s", file);
	buf_puts(&c, ". d[]: ");
	for (k = 0; k < L->D; k++) {
		buf_printf(&c, "%s%s (%d)", k ? ", " : "", bpname(b, k), L->n[k]);
		len[k] = cubic(L->interp) ? L->n[k] - 1 : L->n[k];
	}
	if (cubic(L->interp) && L->D == 1)
		buf_puts(&c, ", then per piece i the 4 coefficients c[a] of "
		         "(u - bp[i])^(3-a), a = 0 to 3.");
	else if (cubic(L->interp)) {
		buf_puts(&c, ", then per piece (");
		for (k = 0; k < L->D; k++)
			buf_printf(&c, "%si%d", k ? ", " : "", k + 1);
		buf_printf(&c, "), row-major, the %d coefficients c[", 1 << (2 * L->D));
		for (k = 0; k < L->D; k++)
			buf_printf(&c, "%sa%d", k ? "][" : "", k + 1);
		buf_puts(&c, "] of");
		for (k = 0; k < L->D; k++)
			buf_printf(&c, " (u%d - %s[i%d])^(3-a%d)", k + 1, bpname(b, k),
			           k + 1, k + 1);
		buf_puts(&c, ", each a from 0 to 3.");
	} else
		buf_printf(&c, ", then the %ld values%s.", L->ncoef,
		           L->D > 1 ? ", row-major" : "");
	comment(o, c.s);
	free(c.s);
	buf_printf(o, "static inline BLOCKC_HOSTDEV const double *\n%s(void)\n"
	           "{\n\tstatic const double d[%ld] = {\n", table_fn(e, b), L->nd);
	for (k = 0; k < L->D; k++) {
		buf_printf(o, "\t\t/* %s */\n", bpname(b, k));
		numbers(o, L->d + off, L->n[k]);
		off += L->n[k];
	}
	/* the rest in groups: a piece each, or a row of the last input */
	if (cubic(L->interp)) {
		group = 1L << (2 * L->D);
		ngroups = L->ncoef / group;
	} else {
		group = L->n[L->D - 1];
		ngroups = L->ncoef / group;
	}
	if (L->D == 1 && !cubic(L->interp)) {
		buf_puts(o, "\t\t/* table */\n");
		numbers(o, L->d + off, L->ncoef);
	} else
		for (g = 0; g < ngroups; g++) {
			Buf s = {0};
			if (cubic(L->interp))
				indices(&s, g, len, L->D);
			else
				indices(&s, g, len, L->D - 1);
			if (cubic(L->interp))
				buf_printf(o, "\t\t/* piece %s */\n", L->D == 1 ?
				           xprintf("%ld", g) : s.s);
			else
				buf_printf(o, "\t\t/* table%.*s, :) */\n",
				           (int)s.len - 1, s.s);
			free(s.s);
			numbers(o, L->d + off + g * group, group);
		}
	buf_puts(o, "\t};\n\treturn d;\n}\n");
}

const BlockOps bk_ops_LOOKUP1D = {
	.ports = lut_ports,
	.widths = bk_elementwise_widths,
	.realize = lut_realize,
	.emit_output = lut_output,
	.emit_minit = bk_zero_init,
	.emit_update = lut_update,
	.live = 1,
	.emit_data = lut_data,
	.header = "brt_lookup.h",
};

const BlockOps bk_ops_LOOKUP2D = {
	.ports = lut_ports,
	.widths = bk_elementwise_widths,
	.realize = lut_realize,
	.emit_output = lut_output,
	.emit_minit = bk_zero_init,
	.emit_update = lut_update,
	.live = 1,
	.emit_data = lut_data,
	.header = "brt_lookup.h",
};

const BlockOps bk_ops_LOOKUPND = {
	.ports = lut_ports,
	.widths = bk_elementwise_widths,
	.realize = lut_realize,
	.emit_output = lut_output,
	.emit_minit = bk_zero_init,
	.emit_update = lut_update,
	.live = 1,
	.emit_data = lut_data,
	.header = "brt_lookup.h",
};

/* ---- Prelookup, InterpolationUsingPrelookup, DirectLookupTable ---------------- */

/* The tables of these kinds: one constant array per block, n[k] per
 * dimension, read by <m>_<block>_table(). */
typedef struct {
	int D;
	int n[MAXD];
	int extrap;           /* Prelookup */
	int column;           /* DirectLookupTable: output=column */
	double *d;
	long nd;
} Tab;

static const char *const pre_extraps[] = {"clip", "linear", NULL};

static int
pre_ports(Block *b)
{
	Tab *T = xalloc(sizeof *T);
	if ((T->extrap = bk_word(b, "extrap", pre_extraps)) < 0)
		return 0;
	T->D = 1;
	b->data = T;
	b->nin = 1;
	b->nout = 2;
	return 1;
}

static int
pre_widths(Block *b, int force)
{
	int w = bk_maxin(b, force);
	if (!w)
		return 0;
	b->out_width[0] = b->out_width[1] = w;
	return 1;
}

static int
pre_realize(Block *b)
{
	Tab *T = b->data;
	const Value *v = bk_pval(b, "bp");
	Lut L = {0};
	double *bp[MAXD] = {0};
	int *bpline[MAXD] = {0};

	bk_allft(b);
	if (!value_is_vector(v) || value_len(v) == 0) {
		diag_error(b->loc, "parameter 'bp' of Prelookup '%s' must be a "
		           "vector of breakpoints, not %dx%d", b->path, v->rows,
		           v->cols);
		return 0;
	}
	if (!constant(b, "bp", &bp[0]))
		return 0;
	L.D = 1;
	L.n[0] = T->n[0] = value_len(v);
	L.interp = LI_LINEAR;
	if (!check(b, &L, bp, bp[0], bpline, NULL))
		return 0;
	T->d = bp[0];
	T->nd = T->n[0];
	return 1;
}

static const char *
own_fn(const Emit *e, const Block *b)
{
	return xprintf("%s_%s_table", e->m->name, b->cname);
}

static void
pre_output(Emit *e, const Block *b, int port, int i)
{
	const Tab *T = b->data;
	if (port == 0)
		buf_printf(e->b, "brt_lut_prek(%s, %s(), %d)", emit_in(e, b, 0, i),
		           own_fn(e, b), T->n[0]);
	else
		buf_printf(e->b, "brt_lut_pref(%s, %s(), %d, %s)",
		           emit_in(e, b, 0, i), own_fn(e, b), T->n[0],
		           T->extrap == LX_CLIP ? "BRT_LUT_CLIP" :
		           "BRT_LUT_EXTRAPOLATE");
}

/* The accessor of a Tab, after a comment saying what it holds; rows of
 * the last dimension's length when there are several. */
static void
tab_data(Emit *e, const Block *b)
{
	const Tab *T = b->data;
	Buf c = {0};
	long g, group = T->D == 1 ? T->nd : T->n[T->D - 1];
	int k;

	buf_printf(&c, "%s '%s': ", bk_typename(b), b->path);
	if (b->kind == BK_PRELOOKUP)
		buf_printf(&c, "%d breakpoints, %s beyond the ends.", T->n[0],
		           T->extrap == LX_CLIP ? "clipped" : "extrapolated");
	else {
		for (k = 0; k < T->D; k++)
			buf_printf(&c, "%s%d", k ? " x " : "", T->n[k]);
		buf_printf(&c, " values%s.", T->D > 1 ? ", row-major" : "");
	}
	comment(e->b, c.s);
	free(c.s);
	buf_printf(e->b, "static inline BLOCKC_HOSTDEV const double *\n%s(void)\n"
	           "{\n\tstatic const double d[%ld] = {\n", own_fn(e, b), T->nd);
	if (T->D == 1)
		numbers(e->b, T->d, T->nd);
	else
		for (g = 0; g < T->nd / group; g++) {
			Buf s = {0};
			indices(&s, g, T->n, T->D - 1);
			buf_printf(e->b, "\t\t/* table%.*s, :) */\n", (int)s.len - 1,
			           s.s);
			free(s.s);
			numbers(e->b, T->d + g * group, group);
		}
	buf_puts(e->b, "\t};\n\treturn d;\n}\n");
}

static int
ipre_ports(Block *b)
{
	Tab *T = xalloc(sizeof *T);
	if (!bk_intparam(b, "dims", 1, &T->D))
		return 0;
	if (T->D > MAXD) {
		diag_error(b->loc, "InterpolationUsingPrelookup '%s' has dims %d; "
		           "it takes at most %d", b->path, T->D, MAXD);
		return 0;
	}
	b->data = T;
	b->nin = 2 * T->D;
	b->nout = 1;
	return 1;
}

/* The table of T->D dimensions from 'table' (and 'size'): D = 1 a
 * vector, D = 2 a matrix, its rows along the first index; 'size' gives
 * the lengths [n1 ... nD] of a row-major table of any shape, and must
 * for D >= 3.  Each length at least `least`.  Returns 0 after
 * reporting. */
static int
tab_table(Block *b, Tab *T, int least)
{
	const Value *t = bk_pval(b, "table");
	const Value *z = b->kind == BK_INTERPOLATIONUSINGPRELOOKUP ?
	                 bk_pval(b, "size") : NULL;
	long need = 1, i;
	int k;

	if (value_len(t) == 0) {
		diag_error(b->loc, "%s '%s' has no 'table'", bk_typename(b),
		           b->path);
		return 0;
	}
	if (z && value_len(z) != 0) {
		if (!value_is_vector(z) || value_len(z) != T->D) {
			diag_error(b->loc, "parameter 'size' of %s '%s' must be a "
			           "vector of %d lengths, one per dimension",
			           bk_typename(b), b->path, T->D);
			return 0;
		}
		for (k = 0; k < T->D; k++) {
			double v = z->e[k]->val;
			if (tunable_in(z->e[k]) || !(v >= 1 && v <= 1e6) ||
			    v != (int)v) {
				diag_error(b->loc, "parameter 'size' of %s '%s' must "
				           "hold constant positive integers", bk_typename(b),
				           b->path);
				return 0;
			}
			T->n[k] = (int)v;
		}
	} else if (T->D == 1) {
		if (!value_is_vector(t)) {
			diag_error(b->loc, "parameter 'table' of %s '%s' must be a "
			           "vector, not %dx%d", bk_typename(b), b->path,
			           t->rows, t->cols);
			return 0;
		}
		T->n[0] = value_len(t);
	} else if (T->D == 2) {
		T->n[0] = t->rows;
		T->n[1] = t->cols;
	} else {
		diag_error(b->loc, "%s '%s' has dims %d: give the table's lengths "
		           "in 'size'", bk_typename(b), b->path, T->D);
		return 0;
	}
	for (k = 0; k < T->D; k++) {
		need *= T->n[k];
		if (T->n[k] < least) {
			diag_error(b->loc, "%s '%s' has %d value%s along dimension %d, "
			           "but needs at least %d", bk_typename(b), b->path,
			           T->n[k], T->n[k] == 1 ? "" : "s", k + 1, least);
			return 0;
		}
	}
	if (value_len(t) != need) {
		diag_error(b->loc, "wrong size: parameter 'table' of %s '%s' has "
		           "%d elements, but 'size' needs %ld", bk_typename(b),
		           b->path, value_len(t), need);
		return 0;
	}
	if (!constant(b, "table", &T->d))
		return 0;
	T->nd = need;
	for (i = 0; i < need; i++)
		if (!isfinite(T->d[i])) {
			diag_error(b->loc, "element %ld of the table of %s '%s' is not "
			           "finite", i + 1, bk_typename(b), b->path);
			return 0;
		}
	return 1;
}

static int
ipre_realize(Block *b)
{
	if (!bk_elementwise_realize(b))
		return 0;
	return tab_table(b, b->data, 2);
}

static void
ipre_output(Emit *e, const Block *b, int port, int i)
{
	const Tab *T = b->data;
	int k;

	(void)port;
	buf_printf(e->b, "brt_lut_ipre%d(", T->D);
	for (k = 0; k < 2 * T->D; k++)
		buf_printf(e->b, "%s, ", emit_in(e, b, k, i));
	buf_printf(e->b, "%s()", own_fn(e, b));
	for (k = 0; k < T->D; k++)
		buf_printf(e->b, ", %d", T->n[k]);
	buf_putc(e->b, ')');
}

static int
dlt_ports(Block *b)
{
	static const char *const outs[] = {"element", "column", NULL};
	Tab *T = xalloc(sizeof *T);
	int o;

	if (!bk_intparam(b, "dims", 1, &T->D) ||
	    (o = bk_word(b, "output", outs)) < 0)
		return 0;
	if (T->D > 2) {
		diag_error(b->loc, "DirectLookupTable '%s' has dims %d; it takes 1 "
		           "or 2", b->path, T->D);
		return 0;
	}
	if (o == 1 && T->D != 2) {
		diag_error(b->loc, "DirectLookupTable '%s' has output=column, "
		           "which takes a table with dims 2, not %d", b->path, T->D);
		return 0;
	}
	T->column = o == 1;
	b->data = T;
	b->nin = o == 1 ? 1 : T->D;
	b->nout = 1;
	return 1;
}

static int
dlt_widths(Block *b, int force)
{
	const Tab *T = b->data;
	const Value *t = bk_pval(b, "table");
	if (!T->column)
		return bk_elementwise_widths(b, force);
	if (t->rows < 1) {
		diag_error(b->loc, "DirectLookupTable '%s' has no 'table'", b->path);
		return -1;
	}
	b->out_width[0] = t->rows;
	return 1;
}

static int
dlt_realize(Block *b)
{
	Tab *T = b->data;
	bk_allft(b);
	if (T->column && b->in[0].width != 1) {
		diag_error(b->loc, "input 1 of DirectLookupTable '%s' (the column) "
		           "has width %d, but output=column takes one index",
		           b->path, b->in[0].width);
		return 0;
	}
	if (!T->column && !bk_inputs_fit(b, b->out_width[0]))
		return 0;
	return tab_table(b, T, 1);
}

static void
dlt_output(Emit *e, const Block *b, int port, int i)
{
	const Tab *T = b->data;
	(void)port;
	if (T->column)
		buf_printf(e->b, "brt_lut_direct2(%d.0, %s, %s(), %d, %d)", i,
		           emit_in(e, b, 0, 0), own_fn(e, b), T->n[0], T->n[1]);
	else if (T->D == 1)
		buf_printf(e->b, "brt_lut_direct1(%s, %s(), %d)", emit_in(e, b, 0, i),
		           own_fn(e, b), T->n[0]);
	else
		buf_printf(e->b, "brt_lut_direct2(%s, %s, %s(), %d, %d)",
		           emit_in(e, b, 0, i), emit_in(e, b, 1, i), own_fn(e, b),
		           T->n[0], T->n[1]);
}

/* ---- LookupDynamic ------------------------------------------------------------ */

enum { LD_U, LD_BP, LD_TABLE };

static int
ldyn_ports(Block *b)
{
	if (bk_word(b, "extrap", pre_extraps) < 0)
		return 0;
	b->nin = 3;
	b->nout = 1;
	return 1;
}

static int
ldyn_widths(Block *b, int force)
{
	int w = b->in[LD_U].width;
	if (!w && !force)
		return 0;
	b->out_width[0] = w ? w : 1;
	return 1;
}

static int
ldyn_realize(Block *b)
{
	int n = b->in[LD_BP].width;
	bk_allft(b);
	if (n < 2 || b->in[LD_TABLE].width != n) {
		diag_error(b->loc, "LookupDynamic '%s' takes breakpoints (input 2) "
		           "and values (input 3) of one width, at least 2, not %d "
		           "and %d", b->path, n, b->in[LD_TABLE].width);
		return 0;
	}
	if (b->in[LD_U].width != b->out_width[0])
		ICE("LookupDynamic '%s': width %d of %d", b->path,
		    b->in[LD_U].width, b->out_width[0]);
	return 1;
}

/* The pieces from the first on: the first whose upper breakpoint is
 * above u, so bp(i) <= u < bp(i+1) inside (whatever the breakpoints'
 * order), the end pieces beyond: a NaN u falls to the last. */
static void
ldyn_output(Emit *e, const Block *b, int port, int i)
{
	int n = b->in[LD_BP].width, k;
	int clip = bk_theword(b, "extrap", pre_extraps) == LX_CLIP;
	const char *u = emit_in(e, b, LD_U, i);

	(void)port;
	buf_putc(e->b, '(');
	if (clip)
		buf_printf(e->b, "%s != %s ? %s : %s <= %s ? %s : ", u, u, u, u,
		           emit_in(e, b, LD_BP, 0), emit_in(e, b, LD_TABLE, 0));
	for (k = 0; k < n - 1; k++) {
		if (k < n - 2 || clip)
			buf_printf(e->b, "%s < %s ? ", u, emit_in(e, b, LD_BP, k + 1));
		buf_printf(e->b, "brt_lut_seg(%s, %s, %s, %s, %s)", u,
		           emit_in(e, b, LD_BP, k), emit_in(e, b, LD_BP, k + 1),
		           emit_in(e, b, LD_TABLE, k), emit_in(e, b, LD_TABLE, k + 1));
		if (k < n - 2 || clip)
			buf_puts(e->b, " : ");
	}
	if (clip)
		buf_puts(e->b, emit_in(e, b, LD_TABLE, n - 1));
	buf_putc(e->b, ')');
}

const BlockOps bk_ops_PRELOOKUP = {
	.ports = pre_ports,
	.widths = pre_widths,
	.realize = pre_realize,
	.emit_output = pre_output,
	.emit_data = tab_data,
	.header = "brt_lookup.h",
};

const BlockOps bk_ops_INTERPOLATIONUSINGPRELOOKUP = {
	.ports = ipre_ports,
	.widths = bk_elementwise_widths,
	.realize = ipre_realize,
	.emit_output = ipre_output,
	.emit_data = tab_data,
	.header = "brt_lookup.h",
};

const BlockOps bk_ops_DIRECTLOOKUPTABLE = {
	.ports = dlt_ports,
	.widths = dlt_widths,
	.realize = dlt_realize,
	.emit_output = dlt_output,
	.emit_data = tab_data,
	.header = "brt_lookup.h",
};

const BlockOps bk_ops_LOOKUPDYNAMIC = {
	.ports = ldyn_ports,
	.widths = ldyn_widths,
	.realize = ldyn_realize,
	.emit_output = ldyn_output,
	.header = "brt_lookup.h",
};
