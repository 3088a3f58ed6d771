/*
 * input.c - the input CSV of a run, and the input values a step sees.
 *
 *   time,u,d[1],d[2]
 *   0,0,1,2
 *   0.5,1,1,2
 *
 * The header names the model's root inputs the way a trace names its
 * outputs: a width-1 input by its name, element i of a wider one as
 * name[i].  Columns may come in any order; absent inputs read 0, but a
 * column that names no input is an error (a misspelt name would
 * otherwise leave its input at 0 unnoticed), as are a first column other
 * than 'time', a column without a name or named twice, and a file
 * without a header or rows.  Rows must have the header's field count,
 * finite numbers (no NaN, no Inf) and strictly increasing times; every
 * bad line is reported as "FILE:LINE: error: ..." (up to a limit) before
 * the read fails, so nothing is simulated.  A bad cell is named by its
 * line and column, never quoted: what a file holds stays out of logs.
 * The file is a regular one or a FIFO, within brt_csv_open's limits
 * (util.c): a byte-order mark skipped, NUL bytes refused.
 *
 * Between rows an input is either interpolated linearly or held; before
 * the first row it holds the first row's value and after the last row
 * the last's.  A fixed step sees each input as a value and a rate (see
 * brt_model.h): the value at the step's start and the slope of the
 * segment that holds it, so the stages inside the step follow the line
 * exactly as long as no row falls inside the step.  Values and times as
 * far apart as -1e308 and 1e308 overflow a plain difference; the value
 * is then computed as a*(1-f) + b*f, which cannot (and a slope beyond
 * the largest double is taken as that).  Lookups go forward
 * from the previous one (the loop's times only grow, CVODE's only step
 * back a little), so a step costs O(1) however long the file is.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "brt.h"

enum { MAXERR = 20 };

/* The flattened input index that column name s stands for ("u" for a
 * width-1 input, "d[2]" for element 2 of a wider one), or -1. */
static int
column_index(const brt_Model *m, const char *s)
{
	const char *br = strchr(s, '[');
	size_t len = br ? (size_t)(br - s) : strlen(s);
	char *end;
	long e = 0;
	int i, base = 0;

	if (br) {
		if (br[1] < '1' || br[1] > '9')
			return -1;
		e = strtol(br + 1, &end, 10);
		if (strcmp(end, "]") != 0)
			return -1;
	}
	for (i = 0; i < m->ninputs; base += m->input_fields[i].width, i++) {
		const brt_Field *f = &m->input_fields[i];
		if (strncmp(f->name, s, len) != 0 || f->name[len] != '\0')
			continue;
		if (!br && f->width == 1)
			return base;
		if (br && f->width > 1 && e <= f->width)
			return base + (int)e - 1;
		return -1;
	}
	return -1;
}

/* Reads the header in line (line number `lineno`) into col[1..ncols-1],
 * the input index of each column or -1.  Returns the number of errors. */
static int
header(const brt_Input *in, const brt_Model *m, char **fld, int ncols,
       int *col, long lineno)
{
	int c, d, nerr = 0;

	if (strcmp(fld[0], "time") != 0) {
		brt_error_at(in->path, lineno, "the first column is '%s', "
		             "expected 'time'", fld[0]);
		nerr++;
	}
	col[0] = -1;
	for (c = 1; c < ncols; c++) {
		col[c] = -1;
		if (*fld[c] == '\0') {
			brt_error_at(in->path, lineno, "column %d has no name",
			             c + 1);
			nerr++;
			continue;
		}
		col[c] = column_index(m, fld[c]);
		if (col[c] < 0) {
			brt_error_at(in->path, lineno, "column '%s' is no input "
			             "of %s (see --help)", fld[c], m->name);
			nerr++;
		}
		for (d = 1; d < c && col[c] >= 0; d++)
			if (col[d] == col[c]) {
				brt_error_at(in->path, lineno, "column '%s' appears "
				             "twice (columns %d and %d)", fld[c],
				             d + 1, c + 1);
				nerr++;
			}
	}
	return nerr;
}

/* Makes room for one more row.  Returns 0 when out of memory. */
static int
grow(brt_Input *in, long *cap)
{
	double *t, *v;
	long n;

	if (in->nrows < *cap)
		return 1;
	n = *cap ? 2 * *cap : 256;
	t = realloc(in->time, (size_t)n * sizeof *t);
	if (t)
		in->time = t;
	v = realloc(in->value, (size_t)n * (size_t)(in->nu ? in->nu : 1)
	                       * sizeof *v);
	if (v)
		in->value = v;
	if (!t || !v)
		return 0;
	*cap = n;
	return 1;
}

int
brt_input_read(brt_Input *in, const brt_Model *m, const char *path,
               brt_Interp interp)
{
	char buf[32], *line = NULL, *s, *hdr = NULL, **hname = NULL, **fld = NULL;
	long prevline = 0, cap = 0, hdrline;
	int *col = NULL, ncols, nerr = 0, c, i, n, bad, rc;
	double t, v, prevt = 0, *row;
	brt_CsvFile f;

	memset(in, 0, sizeof *in);
	in->path = path;
	in->interp = interp;
	in->cur = -1;
	for (i = 0; i < m->ninputs; i++)
		in->nu += m->input_fields[i].width;
	if ((rc = brt_csv_open(&f, m, "input", path)) != BRT_OK)
		return rc;
	s = NULL;
	while (brt_csv_next(&f, &line)) {
		if (*(s = brt_csv_trim(line)) != '\0')
			break;
		s = NULL;
	}
	if (!s) {
		if (f.rc == BRT_OK)
			brt_error_at(path, f.lineno > 0 ? f.lineno : 1, "empty file; "
			             "expected a header 'time,<input columns>'");
		nerr++;
		goto out;
	}
	for (ncols = 1, i = 0; s[i]; i++)
		ncols += s[i] == ',';
	hdr = strdup(s);
	hname = malloc((size_t)ncols * sizeof *hname);
	fld = malloc((size_t)ncols * sizeof *fld);
	col = malloc((size_t)ncols * sizeof *col);
	if (!hdr || !hname || !fld || !col) {
		brt_error(m, "out of memory reading '%s'", path);
		nerr++;
		goto out;
	}
	hdrline = f.lineno;
	brt_csv_split(hdr, hname, ncols);
	if ((nerr = header(in, m, hname, ncols, col, f.lineno)) != 0)
		goto out;

	/* no cell's text is echoed in a message (a file may hold what
	 * should not reach a log): a bad cell is named by its line and
	 * column, the column by its header name */
	while (nerr < MAXERR && brt_csv_next(&f, &line)) {
		long lineno = f.lineno;
		if (*brt_csv_trim(line) == '\0')
			continue;
		n = brt_csv_split(line, fld, ncols);
		if (n != ncols) {
			brt_error_at(path, lineno, "%d fields, expected %d as in "
			             "the header", n, ncols);
			nerr++;
			continue;
		}
		if (in->nrows >= BRT_CSV_MAXROWS) {
			brt_error_at(path, lineno, "more than the limit of %ld rows",
			             BRT_CSV_MAXROWS);
			nerr++;
			break;
		}
		if (!grow(in, &cap)) {
			brt_error(m, "out of memory reading '%s'", path);
			nerr++;
			break;
		}
		bad = 0;
		if (!brt_number(fld[0], &t)) {
			brt_error_at(path, lineno, "column 1 (time) is not a "
			             "number");
			bad = 1;
		} else if (!isfinite(t)) {
			brt_error_at(path, lineno, "column 1 (time) is not finite");
			bad = 1;
		} else if (prevline > 0 && !(t > prevt)) {
			char b2[32];
			brt_error_at(path, lineno, "time %s is not after the "
			             "previous row's %s (line %ld)",
			             brt_fmtnum(b2, sizeof b2, t),
			             brt_fmtnum(buf, sizeof buf, prevt), prevline);
			bad = 1;
		} else {
			/* later rows are checked against this time even if a
			 * value of this row is bad */
			prevt = t;
			prevline = lineno;
		}
		row = in->value + (size_t)in->nrows * (size_t)in->nu;
		for (i = 0; i < in->nu; i++)
			row[i] = 0;
		for (c = 1; c < ncols; c++) {
			if (!brt_number(fld[c], &v)) {
				brt_error_at(path, lineno, "column %d ('%s') is not a "
				             "number", c + 1, hname[c]);
				bad = 1;
			} else if (!isfinite(v)) {
				brt_error_at(path, lineno, "column %d ('%s') is not "
				             "finite", c + 1, hname[c]);
				bad = 1;
			} else if (col[c] >= 0)
				row[col[c]] = v;
		}
		if (bad) {
			nerr++;
			continue;
		}
		in->time[in->nrows++] = t;
	}
	if (nerr >= MAXERR)
		brt_note(m, "too many errors in '%s'; stopped reading", path);
	else if (f.rc != BRT_OK)
		nerr++;
	else if (!nerr && in->nrows == 0) {
		brt_error_at(path, hdrline, "no data rows after the header");
		nerr++;
	}
out:
	rc = f.rc != BRT_OK ? f.rc : BRT_EFAIL;
	brt_csv_close(&f);
	free(hdr);
	free(hname);
	free(fld);
	free(col);
	if (nerr) {
		brt_input_free(in);
		return rc;
	}
	return BRT_OK;
}

void
brt_input_free(brt_Input *in)
{
	free(in->time);
	free(in->value);
	in->time = in->value = NULL;
	in->nrows = 0;
}

void
brt_input_fill(brt_Input *in, const brt_Model *m, double t, int rates,
               void *u)
{
	const double *v0 = NULL, *v1 = NULL;
	double dt = 0, span = 1, hdt = 0, hspan = 1, s, a, b, f1;
	int wide = 0;
	long r;
	int i, j, e;

	*BRT_AT(u, 0) = t;
	if (in && in->nrows > 0) {
		r = in->cur < in->nrows ? in->cur : in->nrows - 1;
		while (r + 1 < in->nrows && in->time[r + 1] <= t)
			r++;
		while (r >= 0 && in->time[r] > t)
			r--;
		in->cur = r;
		v0 = in->value + (size_t)(r < 0 ? 0 : r) * (size_t)in->nu;
		if (r >= 0 && r + 1 < in->nrows && in->interp == BRT_LINEAR) {
			v1 = v0 + in->nu;
			dt = t - in->time[r];
			span = in->time[r + 1] - in->time[r];
			/* times that far apart (-1e308 to 1e308) overflow the
			 * difference: halves cannot */
			wide = !isfinite(span) || !isfinite(dt);
			hdt = 0.5 * t - 0.5 * in->time[r];
			hspan = 0.5 * in->time[r + 1] - 0.5 * in->time[r];
		}
	}
	for (i = 0, j = 0; i < m->ninputs; i++) {
		const brt_Field *f = &m->input_fields[i];
		double *val = BRT_AT(u, f->offset);
		double *rate = BRT_AT(u, f->rate_offset);
		for (e = 0; e < f->width; e++, j++) {
			if (!v0) {
				val[e] = 0;
				rate[e] = 0;
			} else if (!v1) {
				val[e] = v0[j];
				rate[e] = 0;
			} else {
				a = v0[j];
				b = v1[j];
				if (!wide) {
					s = (b - a) / span;
					val[e] = a + dt * s;
				} else {
					s = (0.5 * b - 0.5 * a) / hspan;
					val[e] = NAN;
				}
				/* the slope of values far apart (-1e308 to 1e308)
				 * overflows: the value, a mean of two finite
				 * numbers, cannot; the slope is then the largest
				 * finite one */
				if (!isfinite(val[e])) {
					f1 = wide ? hdt / hspan : dt / span;
					val[e] = a * (1 - f1) + b * f1;
				}
				if (!isfinite(s))
					s = b > a ? DBL_MAX : -DBL_MAX;
				rate[e] = rates ? s : 0;
			}
		}
	}
}
