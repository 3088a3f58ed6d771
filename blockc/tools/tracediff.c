/*
 * tracediff.c - compares a trace with a golden trace: blockc diff-trace,
 * and blockc test after its run.
 *
 * Both files are CSV as runtime/trace.c writes them: a header whose
 * first column is "time", then one row per time, strictly increasing.
 * Lines whose first non-blank character is '#' (provenance, comments)
 * and blank lines are skipped wherever they are; fields are trimmed of
 * blanks.  Columns are matched by name.
 *
 * The two files are read as streams, side by side in time order, so
 * memory holds only the golden rows within reach of the current trace
 * time, however long the traces (10^7 rows is fine).  At each trace time
 * t the golden trace is interpolated linearly; with a time shift S the
 * reference is the golden trace over [t-S, t+S], whose linear
 * interpolant takes every value between its minimum and maximum there:
 * the interval [lo, hi] of the interpolated ends and the samples inside.
 * The inside samples' minimum and maximum are kept in monotone queues
 * (the sliding-window minimum), so a point costs O(1) whatever S is.  A
 * value y passes when |y - g| <= atol + rtol*|g| for g the golden value
 * nearest to y in [lo, hi] (g(t) itself when S is 0).  That is the lead
 * and lag criterion of Simulink Test's baseline comparison and the tube
 * of the FMI cross-check's compare tool: [lo, hi] widened by the
 * tolerance at each end.  With the tube the trace is also interpolated at
 * the golden's own sample times in between its rows, so that the trace's
 * curve, not only its samples, stays inside.
 *
 * NaN equals NaN and nothing else; an infinity equals only the same
 * infinity; interpolating next to a NaN gives NaN.  Trace times outside
 * the golden's range (more than S and 1e-9 relative away) have nothing
 * to be compared with and fail, and so does a trace that starts late or
 * stops early: a run that died halfway must not pass.
 *
 * The plot needs the failing columns before drawing them, so --plot
 * reads both files a second time, keeping per column a few hundred
 * buckets of minimum and maximum: an SVG of fixed size for any length.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "commands.h"

/* The tolerance when TraceDiffOptions gives none. */
#define DEFAULT_ATOL 1e-9
#define DEFAULT_RTOL 1e-9

enum { NBUCKET = 600, MAXPANELS = 100 };

/* Two times closer than this are the same time: traces written at
 * different steps reach "the same" end as 10 and 10.000000000000002. */
static double
teps(double t)
{
	return 1e-9 * fmax(1, fabs(t));
}

static void
bad(const char *path, long line, const char *fmt, ...)
{
	va_list ap;

	if (line > 0)
		fprintf(stderr, "%s:%ld: error: ", path, line);
	else
		fprintf(stderr, "%s: error: ", path);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
}

/* v in the shortest spelling that reads back to it, into s[32]. */
static const char *
num(char *s, double v)
{
	Buf b = {0};

	buf_num(&b, v);
	snprintf(s, 32, "%s", b.s);
	free(b.s);
	return s;
}

/* ---- reading a trace, row by row ---------------------------------------- */

typedef struct {
	const char *path;
	FILE *f;
	char *line;
	size_t cap;
	long lineno;
	int n;              /* fields in a row: time and the columns */
	char **name;        /* [n]: the header */
	char **fld;         /* [n]: the fields of the line just split */
	long header;        /* the header's line */
	double *row;        /* [n]: the row just read */
	long rowline;       /* its line */
	long nrows;
	double tfirst, tlast;
	int eof;
} Reader;

static int
oom(const char *path)
{
	bad(path, 0, "out of memory");
	return -1;
}

/* Reads the next line that is neither blank nor a comment into r->line,
 * its end of line cut off.  Returns 1, 0 at the end of the file, or -1
 * after reporting an error. */
static int
nextline(Reader *r)
{
	ssize_t n;
	char *s;

	for (;;) {
		errno = 0;
		n = getline(&r->line, &r->cap, r->f);
		if (n < 0) {
			if (ferror(r->f) || errno) {
				bad(r->path, 0, "cannot read: %s",
				    strerror(errno ? errno : EIO));
				return -1;
			}
			return 0;
		}
		r->lineno++;
		if (r->lineno == 1 && strncmp(r->line, "\xEF\xBB\xBF", 3) == 0)
			memmove(r->line, r->line + 3, (size_t)(n -= 3) + 1);
		if (memchr(r->line, 0, (size_t)n)) {
			bad(r->path, r->lineno, "a NUL byte: not a text file");
			return -1;
		}
		while (n && (r->line[n - 1] == '\n' || r->line[n - 1] == '\r'))
			r->line[--n] = 0;
		s = r->line + strspn(r->line, " \t");
		if (*s && *s != '#')
			return 1;
	}
}

/* Splits s at its commas, in place, into fields trimmed of blanks;
 * stores the first max of them in f and returns how many there are. */
static int
fields(char *s, char **f, int max)
{
	int k = 0, last;
	char *e, *next;

	for (;;) {
		e = s + strcspn(s, ",");
		last = !*e;
		next = e + 1;
		*e = 0;
		s += strspn(s, " \t");
		while (e > s && (e[-1] == ' ' || e[-1] == '\t'))
			*--e = 0;
		if (k < max)
			f[k] = s;
		k++;
		if (last)
			return k;
		s = next;
	}
}

static void
reader_close(Reader *r)
{
	int i;

	if (r->f)
		fclose(r->f);
	for (i = 0; r->name && i < r->n; i++)
		free(r->name[i]);
	free(r->name);
	free(r->fld);
	free(r->row);
	free(r->line);
	memset(r, 0, sizeof *r);
}

/* Reads the header up to and including its line. */
static int
header(Reader *r)
{
	int rc = nextline(r);

	if (rc == 0)
		bad(r->path, r->lineno ? r->lineno : 1, r->lineno ?
		    "no header line: only comments and blank lines" :
		    "empty file: no header line");
	r->header = r->lineno;
	return rc > 0;
}

/* Opens path and reads its header.  Returns 1, or 0 after reporting an
 * error (r is then to be closed all the same). */
static int
reader_open(Reader *r, const char *path)
{
	Map seen = {0};
	char *c;
	int i, j, k;

	memset(r, 0, sizeof *r);
	r->path = path;
	if (!(r->f = fopen(path, "r"))) {
		bad(path, 0, "cannot open: %s", strerror(errno));
		return 0;
	}
	if (!header(r))
		return 0;
	for (k = 1, c = r->line; *c; c++)
		k += *c == ',';
	r->name = calloc((size_t)k, sizeof *r->name);
	r->fld = calloc((size_t)k, sizeof *r->fld);
	r->row = calloc((size_t)k, sizeof *r->row);
	if (!r->name || !r->fld || !r->row)
		return oom(path), 0;
	r->n = k;
	fields(r->line, r->fld, k);
	for (i = 0; i < k; i++)
		if (!(r->name[i] = strdup(r->fld[i])))
			return oom(path), 0;
	if (strcmp(r->name[0], "time") != 0) {
		bad(path, r->header, "the first column is '%.60s', not 'time'",
		    r->name[0]);
		return 0;
	}
	for (i = 1; i < k; i++) {
		if (!r->name[i][0]) {
			bad(path, r->header, "column %d has no name", i + 1);
			return 0;
		}
		if ((j = map_get(&seen, r->name[i], strlen(r->name[i]))) >= 0) {
			bad(path, r->header, "column '%s' appears twice (columns %d "
			    "and %d)", r->name[i], j + 1, i + 1);
			return 0;
		}
		map_put(&seen, r->name[i], i);
	}
	return 1;
}

/* Reads the next row into r->row.  Returns 1, 0 at the end of the file
 * (r->eof), or -1 after reporting an error. */
static int
reader_next(Reader *r)
{
	int rc, k, i;
	char *end, prev[32];
	double t;

	if ((rc = nextline(r)) <= 0) {
		r->eof = rc == 0;
		return rc;
	}
	if ((k = fields(r->line, r->fld, r->n)) != r->n) {
		bad(r->path, r->lineno, "%d field%s, but the header (line %ld) has "
		    "%d", k, k == 1 ? "" : "s", r->header, r->n);
		return -1;
	}
	for (i = 0; i < k; i++) {
		if (!r->fld[i][0]) {
			bad(r->path, r->lineno, "column '%s' is empty", r->name[i]);
			return -1;
		}
		r->row[i] = strtod(r->fld[i], &end);
		if (*end) {
			bad(r->path, r->lineno, "column '%s': '%.60s' is not a number",
			    r->name[i], r->fld[i]);
			return -1;
		}
	}
	t = r->row[0];
	if (!isfinite(t)) {
		bad(r->path, r->lineno, "time '%s' is not a finite number",
		    r->fld[0]);
		return -1;
	}
	if (r->nrows && !(t > r->tlast)) {
		bad(r->path, r->lineno, "time %s is not after %s (line %ld): times "
		    "must increase strictly", r->fld[0], num(prev, r->tlast),
		    r->rowline);
		return -1;
	}
	if (!r->nrows)
		r->tfirst = t;
	r->tlast = t;
	r->rowline = r->lineno;
	r->nrows++;
	return 1;
}

/* Goes back to the first row, for a second pass. */
static int
reader_rewind(Reader *r)
{
	if (fseek(r->f, 0, SEEK_SET) != 0) {
		bad(r->path, 0, "cannot be read a second time for the plot: %s",
		    strerror(errno));
		return 0;
	}
	clearerr(r->f);
	r->lineno = r->nrows = 0;
	r->eof = 0;
	return header(r);
}

/* ---- the golden rows within reach, and sliding-window queues ---------- */

/* Rows first .. end-1 (numbered from the file's first row) of width w,
 * kept in v from row base on; rows before first are dropped. */
typedef struct {
	double *v;
	long base, first, end, cap;
	int w;
} Rows;

#define ROW(rs, i) ((rs)->v + (size_t)((i) - (rs)->base) * (size_t)(rs)->w)
#define TIME(rs, i) (ROW(rs, i)[0])

static int
rows_push(Rows *rs, const double *row)
{
	size_t w = (size_t)rs->w;

	if (rs->end - rs->base == rs->cap) {
		/* Move down only when that frees half: amortized O(1) a row. */
		if (rs->cap && rs->first - rs->base >= rs->cap / 2) {
			memmove(rs->v, ROW(rs, rs->first),
			        (size_t)(rs->end - rs->first) * w * sizeof *rs->v);
			rs->base = rs->first;
		} else {
			long cap = rs->cap ? 2 * rs->cap : 64;
			double *v = realloc(rs->v, (size_t)cap * w * sizeof *v);
			if (!v)
				return 0;
			rs->v = v;
			rs->cap = cap;
		}
	}
	memcpy(ROW(rs, rs->end), row, w * sizeof *row);
	rs->end++;
	return 1;
}

/* A double-ended queue of row numbers (a ring, cap a power of 2). */
typedef struct {
	long *s;
	size_t head, n, cap;
} Deq;

#define FRONT(d) ((d)->s[(d)->head])
#define BACK(d) ((d)->s[((d)->head + (d)->n - 1) & ((d)->cap - 1)])

static int
deq_push(Deq *d, long x)
{
	size_t i;

	if (d->n == d->cap) {
		size_t cap = d->cap ? 2 * d->cap : 16;
		long *s = malloc(cap * sizeof *s);
		if (!s)
			return 0;
		for (i = 0; i < d->n; i++)
			s[i] = d->s[(d->head + i) & (d->cap - 1)];
		free(d->s);
		d->s = s;
		d->head = 0;
		d->cap = cap;
	}
	d->s[(d->head + d->n++) & (d->cap - 1)] = x;
	return 1;
}

static void
deq_pop_front(Deq *d)
{
	d->head = (d->head + 1) & (d->cap - 1);
	d->n--;
}

/* ---- the comparison ---------------------------------------------------- */

/* A plot bucket: the values of one series in one slice of time. */
typedef struct {
	double first, last, min, max;
	long n, imin, imax;
} Bucket;

typedef struct {
	Bucket tr[NBUCKET], gd[NBUCKET], df[NBUCKET];
	double tol[NBUCKET];      /* smallest finite tolerance, NAN: none */
	long npts[NBUCKET], nbad[NBUCKET];   /* points compared, failing */
} Panel;

typedef struct {
	const char *name;       /* the golden's header */
	int g, t;               /* its field in golden and trace rows; t -1:
	                         * not in the trace */
	double atol, rtol;
	Deq lo, hi, nan;        /* the window's inside samples: increasing
	                         * values, decreasing values, NaNs */
	long npoints, nfail;
	double maxerr, maxerr_t, maxerr_tol;
	Panel *panel;           /* drawn (second pass) */
} Col;

typedef struct {
	double shift;
	int tube;
	Reader tr, gd;
	Rows win;               /* golden rows from the one at or before t-S */
	long nin;               /* the next golden row to enter the window */
	long ib;                /* the last golden row at or before t+S */
	long ng;                /* the next golden time to check (tube) */
	double g0;              /* the golden's first time */
	Col *col;
	int ncol;
	double *prev, *yi;      /* [tr.n]: the trace row before this one, and
	                         * one interpolated at a golden time */
	int plotting;           /* the second pass, filling the panels */
	double t0, t1;          /* the plot's time axis */
	long nbefore, nafter;   /* trace rows before, after the golden */
	int late, early;        /* trace starts late, ends early */
	int diverged;           /* first divergence found (in first) */
	Buf first;
} Cmp;

static int
bucket(const Cmp *c, double t)
{
	double f = c->t1 > c->t0 ? (t - c->t0) / (c->t1 - c->t0) : 0;
	int i = (int)(f * NBUCKET);
	return i < 0 ? 0 : i >= NBUCKET ? NBUCKET - 1 : i;
}

static void
bucket_add(Bucket *b, double v)
{
	if (!isfinite(v))
		return;
	if (!b->n) {
		b->first = b->min = b->max = v;
		b->imin = b->imax = 0;
	}
	if (v < b->min)
		b->min = v, b->imin = b->n;
	if (v > b->max)
		b->max = v, b->imax = b->n;
	b->last = v;
	b->n++;
}

/* The linear interpolant through (t0, v0) and (t1, v1) at t, exact at
 * the ends; next to a NaN it is NaN, next to an infinity that infinity. */
static double
lerp(double t0, double v0, double t1, double v1, double t)
{
	double w;

	if (t == t0 || v0 == v1)
		return v0;
	if (t == t1)
		return v1;
	w = (t - t0) / (t1 - t0);
	if (isfinite(v0) && isfinite(v1) && isfinite(v1 - v0))
		return v0 + (v1 - v0) * w;
	return (1 - w) * v0 + w * v1;
}

/* The golden field g at time x, from row k, the last at or before x. */
static double
golden_at(const Rows *w, long k, double x, int g)
{
	if (TIME(w, k) == x || k + 1 >= w->end)
		return ROW(w, k)[g];
	return lerp(TIME(w, k), ROW(w, k)[g], TIME(w, k + 1), ROW(w, k + 1)[g],
	            x);
}

static void
diverge(Cmp *c, double t, const char *fmt, ...)
{
	char s[32];
	va_list ap;

	if (c->diverged || c->plotting)
		return;
	c->diverged = 1;
	buf_printf(&c->first, "first divergence: t = %s", num(s, t));
	va_start(ap, fmt);
	buf_vprintf(&c->first, fmt, ap);
	va_end(ap);
	buf_putc(&c->first, '\n');
}

/* The plot's hooks: a golden row read, a trace row read. */
static void
golden_row(Cmp *c)
{
	int i, b;

	if (!c->plotting)
		return;
	b = bucket(c, c->gd.row[0]);
	for (i = 0; i < c->ncol; i++)
		if (c->col[i].panel)
			bucket_add(&c->col[i].panel->gd[b], c->gd.row[c->col[i].g]);
}

static void
trace_row(Cmp *c)
{
	int i, b;

	if (!c->plotting)
		return;
	b = bucket(c, c->tr.row[0]);
	for (i = 0; i < c->ncol; i++)
		if (c->col[i].panel)
			bucket_add(&c->col[i].panel->tr[b], c->tr.row[c->col[i].t]);
}

/* Reads golden rows into the window until one is at or after x, or the
 * file ends.  Returns 0, or -1 after an error. */
static int
fill(Cmp *c, double x)
{
	int rc;

	while (!c->gd.eof && TIME(&c->win, c->win.end - 1) < x) {
		if ((rc = reader_next(&c->gd)) < 0)
			return -1;
		if (rc == 0)
			break;
		golden_row(c);
		if (!rows_push(&c->win, c->gd.row))
			return oom(c->gd.path);
	}
	return 0;
}

/* Row k enters the window's inside: the monotone queues drop from their
 * backs every row it dominates, so their fronts are the extremes. */
static int
enter(Cmp *c, long k)
{
	Rows *w = &c->win;
	int i;

	for (i = 0; i < c->ncol; i++) {
		Col *col = &c->col[i];
		double v = ROW(w, k)[col->g];
		if (col->t < 0)
			continue;
		if (isnan(v)) {
			if (!deq_push(&col->nan, k))
				return 0;
			continue;
		}
		while (col->lo.n && ROW(w, BACK(&col->lo))[col->g] >= v)
			col->lo.n--;
		while (col->hi.n && ROW(w, BACK(&col->hi))[col->g] <= v)
			col->hi.n--;
		if (!deq_push(&col->lo, k) || !deq_push(&col->hi, k))
			return 0;
	}
	return 1;
}

static void
leave(Deq *d, const Rows *w, double a)
{
	while (d->n && TIME(w, FRONT(d)) <= a)
		deq_pop_front(d);
}

static void
fold(double v, double *lo, double *hi, int *hasnan)
{
	if (isnan(v))
		*hasnan = 1;
	else if (isnan(*lo))
		*lo = *hi = v;
	else {
		if (v < *lo)
			*lo = v;
		if (v > *hi)
			*hi = v;
	}
}

/* Judges y against the golden values [lo, hi] (lo NAN: none; hasnan: a
 * NaN among them): sets the nearest golden value *g, the error and the
 * tolerance there, and returns whether y passes. */
static int
judge(const Col *col, double y, double lo, double hi, int hasnan,
      double *g, double *err, double *tol)
{
	int ok;

	if (isnan(y) || isnan(lo)) {
		ok = isnan(y) && hasnan;
		*g = ok ? NAN : lo;
		*err = ok ? 0 : NAN;
		*tol = col->atol;
		return ok;
	}
	*g = y < lo ? lo : y > hi ? hi : y;
	*tol = isfinite(*g) ? col->atol + col->rtol * fabs(*g) : col->atol;
	if (isinf(y) || isinf(*g)) {
		ok = y == *g;
		*err = ok ? 0 : INFINITY;
	} else {
		*err = fabs(y - *g);
		ok = *err <= *tol;
	}
	return ok;
}

static void
record(Cmp *c, Col *col, double t, double y, double g, double err,
       double tol, int ok, int interp)
{
	char s[4][32];

	if (c->plotting) {
		int b = bucket(c, t);
		Panel *p = col->panel;
		if (!p)
			return;
		if (isfinite(y) && isfinite(g))
			bucket_add(&p->df[b], y - g);
		if (isfinite(tol) && !(p->tol[b] <= tol))
			p->tol[b] = tol;
		p->npts[b]++;
		p->nbad[b] += !ok;
		return;
	}
	if (!col->npoints++ || (!isnan(col->maxerr) &&
	                        (isnan(err) || err > col->maxerr))) {
		col->maxerr = err;
		col->maxerr_t = t;
		col->maxerr_tol = tol;
	}
	if (ok)
		return;
	col->nfail++;
	if (!isfinite(y) || !isfinite(g))
		diverge(c, t, ", column %s: trace %s%s, golden %s, not equal (a NaN "
		        "or an infinity equals only itself)", col->name,
		        num(s[0], y), interp ? " (interpolated)" : "",
		        num(s[1], g));
	else
		diverge(c, t, ", column %s: trace %s%s, golden %s%s, |difference| "
		        "%s > tolerance %s", col->name, num(s[0], y),
		        interp ? " (interpolated)" : "", num(s[1], g),
		        c->shift > 0 ? " (the nearest within the shift)" : "",
		        num(s[2], err), num(s[3], tol));
}

static void
outside(Cmp *c, double t, int after)
{
	char s[32];

	if (c->plotting)
		return;
	if (after) {
		c->nafter++;
		diverge(c, t, ": no golden value, the golden trace ends at t = %s",
		        num(s, c->gd.tlast));
	} else {
		c->nbefore++;
		diverge(c, t, ": no golden value, the golden trace starts at t = %s",
		        num(s, c->g0));
	}
}

/* Compares the trace at time t, its fields y (interp: interpolated at a
 * golden sample time), with the golden trace over [t-S, t+S].  Returns 0,
 * or -1 after an error. */
static int
point(Cmp *c, double t, const double *y, int interp)
{
	Rows *w = &c->win;
	double a = t - c->shift, b = t + c->shift, end;
	int i;

	if (b < c->g0 - teps(c->g0)) {
		outside(c, t, 0);
		return 0;
	}
	if (fill(c, b) < 0)
		return -1;
	end = c->gd.eof ? c->gd.tlast : INFINITY;
	if (a > end + teps(end)) {
		outside(c, t, 1);
		return 0;
	}
	a = fmin(fmax(a, c->g0), end);
	b = fmin(fmax(b, c->g0), end);
	for (i = 0; i < c->ncol; i++) {
		leave(&c->col[i].lo, w, a);
		leave(&c->col[i].hi, w, a);
		leave(&c->col[i].nan, w, a);
	}
	for (; c->nin < w->end && TIME(w, c->nin) < b; c->nin++)
		if (TIME(w, c->nin) > a && !enter(c, c->nin))
			return oom(c->gd.path);
	while (w->first + 1 < w->end && TIME(w, w->first + 1) <= a)
		w->first++;
	if (c->ib < w->first)
		c->ib = w->first;
	while (c->ib + 1 < w->end && TIME(w, c->ib + 1) <= b)
		c->ib++;
	for (i = 0; i < c->ncol; i++) {
		Col *col = &c->col[i];
		double lo = NAN, hi = NAN, g, err, tol;
		int hasnan = col->nan.n > 0, ok;
		if (col->t < 0)
			continue;
		fold(golden_at(w, w->first, a, col->g), &lo, &hi, &hasnan);
		if (b > a)
			fold(golden_at(w, c->ib, b, col->g), &lo, &hi, &hasnan);
		if (col->lo.n) {
			fold(ROW(w, FRONT(&col->lo))[col->g], &lo, &hi, &hasnan);
			fold(ROW(w, FRONT(&col->hi))[col->g], &lo, &hi, &hasnan);
		}
		ok = judge(col, y[col->t], lo, hi, hasnan, &g, &err, &tol);
		record(c, col, t, y[col->t], g, err, tol, ok, interp);
	}
	return 0;
}

/* The tube: the trace interpolated at the golden's times between its
 * row before and this one. */
static int
tube_between(Cmp *c)
{
	Rows *w = &c->win;
	double tp = c->prev[0], t = c->tr.row[0], tau;
	int j;

	if (fill(c, t) < 0)
		return -1;
	if (c->ng < w->first)
		c->ng = w->first;
	for (; c->ng < w->end && (tau = TIME(w, c->ng)) < t; c->ng++) {
		if (tau <= tp)
			continue;
		c->yi[0] = tau;
		for (j = 1; j < c->tr.n; j++)
			c->yi[j] = lerp(tp, c->prev[j], t, c->tr.row[j], tau);
		if (point(c, tau, c->yi, 1) < 0)
			return -1;
	}
	return 0;
}

/* One pass over both files (rewound).  Returns 0, or -1 after an error. */
static int
run(Cmp *c)
{
	char s[2][32];
	int rc, i;
	double gend;

	for (i = 0; i < c->ncol; i++)
		c->col[i].lo.n = c->col[i].hi.n = c->col[i].nan.n = 0;
	c->win.base = c->win.first = c->win.end = 0;
	c->nin = c->ib = c->ng = 0;
	if ((rc = reader_next(&c->gd)) <= 0) {
		if (rc == 0)
			bad(c->gd.path, c->gd.header, "no rows after the header");
		return -1;
	}
	golden_row(c);
	if (!rows_push(&c->win, c->gd.row))
		return oom(c->gd.path);
	c->g0 = c->gd.tfirst;
	while ((rc = reader_next(&c->tr)) > 0) {
		double t = c->tr.row[0];
		if (c->tr.nrows == 1 && t > c->g0 + c->shift + teps(c->g0)) {
			c->late = 1;
			diverge(c, c->g0, ": the golden trace starts, the trace only at "
			        "t = %s", num(s[0], t));
		}
		trace_row(c);
		if (c->tube && c->tr.nrows > 1 && tube_between(c) < 0)
			return -1;
		if (point(c, t, c->tr.row, 0) < 0)
			return -1;
		memcpy(c->prev, c->tr.row, (size_t)c->tr.n * sizeof *c->prev);
	}
	if (rc < 0)
		return -1;
	/* The rest of the golden trace is read to check it and learn its end,
	 * but not kept. */
	while ((rc = reader_next(&c->gd)) > 0)
		golden_row(c);
	if (rc < 0)
		return -1;
	gend = c->gd.tlast;
	if (!c->tr.nrows) {
		c->early = 1;
		diverge(c, c->g0, ": the trace has no rows");
	} else if (c->tr.tlast < gend - c->shift - teps(gend)) {
		c->early = 1;
		diverge(c, c->tr.tlast, ": the trace ends, the golden trace goes on "
		        "to t = %s", num(s[0], gend));
	}
	return 0;
}

/* ---- columns and tolerances -------------------------------------------- */

/* The length of name's base: "x" of "x[3]", else all of it. */
static size_t
basename_len(const char *name)
{
	size_t n = strlen(name), b = strcspn(name, "[");
	return b > 0 && b < n && name[n - 1] == ']' ? b : n;
}

static int
names(const char *tolname, const char *col)
{
	size_t b = basename_len(col);
	return strcmp(tolname, col) == 0 ||
	       (strlen(tolname) == b && strncmp(tolname, col, b) == 0);
}

/* Sets col's tolerance: the last entry naming it, else the last naming
 * its base (x for x[3]), else the last default (name NULL). */
static void
tolerance(Col *col, const TraceDiffOptions *o)
{
	const ColumnTol *exact = NULL, *base = NULL, *dflt = NULL;
	int i;

	col->atol = DEFAULT_ATOL;
	col->rtol = DEFAULT_RTOL;
	for (i = 0; o && i < o->ncols; i++) {
		const ColumnTol *ct = &o->cols[i];
		if (!ct->name)
			dflt = ct;
		else if (strcmp(ct->name, col->name) == 0)
			exact = ct;
		else if (names(ct->name, col->name))
			base = ct;
	}
	if ((exact = exact ? exact : base ? base : dflt)) {
		col->atol = exact->atol;
		col->rtol = exact->rtol;
	}
}

/* Matches the golden's columns with the trace's.  Returns 1, or 0 after
 * reporting an error. */
static int
columns(Cmp *c, const TraceDiffOptions *o)
{
	Map tmap = {0};
	int i, j;

	c->ncol = c->gd.n - 1;
	if (!c->ncol) {
		bad(c->gd.path, c->gd.header, "no columns beside time: nothing to "
		    "compare");
		return 0;
	}
	if (!(c->col = calloc((size_t)c->ncol, sizeof *c->col)) ||
	    !(c->prev = calloc((size_t)c->tr.n, sizeof *c->prev)) ||
	    !(c->yi = calloc((size_t)c->tr.n, sizeof *c->yi)))
		return oom(c->gd.path), 0;
	for (j = 1; j < c->tr.n; j++)
		map_put(&tmap, c->tr.name[j], j);
	for (i = 0; i < c->ncol; i++) {
		Col *col = &c->col[i];
		col->name = c->gd.name[i + 1];
		col->g = i + 1;
		col->t = map_get(&tmap, col->name, strlen(col->name));
		tolerance(col, o);
	}
	for (j = 0; o && j < o->ncols; j++) {
		const char *n = o->cols[j].name;
		for (i = 0; n && i < c->ncol && !names(n, c->col[i].name); i++)
			;
		if (n && i == c->ncol) {
			bad(c->gd.path, c->gd.header, "a tolerance for column '%s', but "
			    "the golden trace has no column '%s' nor '%s[N]'", n, n, n);
			return 0;
		}
	}
	c->win.w = c->gd.n;
	return 1;
}

/* ---- the report -------------------------------------------------------- */

/* Appends the report to b; returns 1 if the trace fails, else 0. */
static int
report(const Cmp *c, int quiet, const char *plotnote, Buf *b)
{
	char s[4][32];
	int i, w = 6, nbad = 0, nmiss = 0, time_bad;
	const char *sep = "";

	for (i = 0; i < c->ncol; i++) {
		int n = (int)strlen(c->col[i].name);
		w = n > w ? n : w;
		nbad += c->col[i].t >= 0 && c->col[i].nfail > 0;
		nmiss += c->col[i].t < 0;
	}
	time_bad = c->nbefore || c->nafter || c->late || c->early;
	if (!quiet) {
		buf_printf(b, "trace  %s: %ld rows", c->tr.path, c->tr.nrows);
		if (c->tr.nrows)
			buf_printf(b, ", t = %s .. %s", num(s[0], c->tr.tfirst),
			           num(s[1], c->tr.tlast));
		buf_printf(b, "\ngolden %s: %ld rows, t = %s .. %s\n", c->gd.path,
		           c->gd.nrows, num(s[0], c->gd.tfirst),
		           num(s[1], c->gd.tlast));
		buf_puts(b, "a value passes when |trace - golden| <= atol + "
		         "rtol*|golden|, ");
		if (c->shift > 0)
			buf_printf(b, "golden the nearest value over [t - %s, t + %s]",
			           num(s[0], c->shift), num(s[1], c->shift));
		else
			buf_puts(b, "golden interpolated at the trace's times");
		if (c->tube)
			buf_puts(b, "; tube: the trace interpolated at the golden's "
			         "times too");
		buf_printf(b, "\n%-*s  %-12s  %-12s  tolerance\n", w, "column",
		           "max |error|", "at t");
	}
	for (i = 0; i < c->ncol; i++) {
		const Col *col = &c->col[i];
		if (col->t < 0)
			buf_printf(b, "%-*s  %-40s  FAIL\n", w, col->name,
			           "missing from the trace");
		else if (!col->npoints) {
			if (!quiet)
				buf_printf(b, "%-*s  %-40s  -\n", w, col->name,
				           "no points compared");
		} else if (!quiet || col->nfail) {
			snprintf(s[0], sizeof s[0], "%.6g", col->maxerr);
			snprintf(s[1], sizeof s[1], "%.6g", col->maxerr_t);
			snprintf(s[2], sizeof s[2], "%.6g", col->maxerr_tol);
			buf_printf(b, "%-*s  %-12s  %-12s  %-12s  ", w, col->name, s[0],
			           s[1], s[2]);
			if (col->nfail)
				buf_printf(b, "FAIL (%ld of %ld points)\n", col->nfail,
				           col->npoints);
			else
				buf_puts(b, "pass\n");
		}
	}
	for (i = 1; !quiet && i < c->tr.n; i++) {
		int j;
		for (j = 0; j < c->ncol && c->col[j].t != i; j++)
			;
		if (j == c->ncol)
			buf_printf(b, "note: trace column '%s' is not in the golden "
			           "trace, not compared\n", c->tr.name[i]);
	}
	if (c->nbefore)
		buf_printf(b, "time: %ld trace row%s before the golden trace starts "
		           "(t = %s): FAIL\n", c->nbefore, c->nbefore == 1 ? "" : "s",
		           num(s[0], c->g0));
	if (c->nafter)
		buf_printf(b, "time: %ld trace row%s after the golden trace ends "
		           "(t = %s): FAIL\n", c->nafter, c->nafter == 1 ? "" : "s",
		           num(s[0], c->gd.tlast));
	if (c->late)
		buf_printf(b, "time: the trace starts at t = %s, the golden trace at "
		           "t = %s: FAIL\n", num(s[0], c->tr.tfirst),
		           num(s[1], c->g0));
	if (c->early && !c->tr.nrows)
		buf_puts(b, "time: the trace has no rows: FAIL\n");
	else if (c->early)
		buf_printf(b, "time: the trace ends at t = %s, the golden trace at "
		           "t = %s: FAIL\n", num(s[0], c->tr.tlast),
		           num(s[1], c->gd.tlast));
	if (c->first.len)
		buf_puts(b, c->first.s);
	if (plotnote)
		buf_printf(b, "%s\n", plotnote);
	if (!nbad && !nmiss && !time_bad) {
		buf_printf(b, "pass: %d column%s within tolerance\n", c->ncol,
		           c->ncol == 1 ? "" : "s");
		return 0;
	}
	buf_puts(b, "FAIL: ");
	if (nbad) {
		buf_printf(b, "%d of %d columns out of tolerance", nbad, c->ncol);
		sep = ", ";
	}
	if (nmiss) {
		buf_printf(b, "%s%d missing from the trace", sep, nmiss);
		sep = ", ";
	}
	if (time_bad)
		buf_printf(b, "%sthe time ranges differ", sep);
	buf_putc(b, '\n');
	return 1;
}

/* ---- the plot ---------------------------------------------------------- */

/* Layout, in pixels: the panels' left edge and width, a panel's value
 * plot and difference plot heights and its total height. */
enum { WIDTH = 800, LEFT = 72, PLOTW = 712, VALH = 150, DIFFH = 90,
       TOP = 40, PANELH = 320 };

static void
xml_escape(Buf *b, const char *s)
{
	for (; *s; s++)
		switch (*s) {
		case '&': buf_puts(b, "&amp;"); break;
		case '<': buf_puts(b, "&lt;"); break;
		case '>': buf_puts(b, "&gt;"); break;
		case '"': buf_puts(b, "&quot;"); break;
		default:
			if ((unsigned char)*s >= ' ')
				buf_putc(b, *s);
		}
}

static double
bx(int i)
{
	return LEFT + (i + 0.5) * PLOTW / NBUCKET;
}

/* v's height in a box from top, h high, showing [lo, hi]; clamped. */
static double
by(double v, double lo, double hi, double top, double h)
{
	double y = top + (hi - v) / (hi - lo) * h;
	return y < top ? top : y > top + h ? top + h : y;
}

/* Appends a path through the buckets' values in time order: in each
 * bucket its first value, its extremes in their order, its last. */
static void
series(Buf *b, const Bucket *s, double lo, double hi, double top, double h,
       const char *style)
{
	int i, k, any = 0;

	buf_puts(b, "<path d=\"");
	for (i = 0; i < NBUCKET; i++) {
		const Bucket *u = &s[i];
		double v[4];
		if (!u->n)
			continue;
		v[0] = u->first;
		v[1] = u->imin < u->imax ? u->min : u->max;
		v[2] = u->imin < u->imax ? u->max : u->min;
		v[3] = u->last;
		for (k = 0; k < 4; k++) {
			if (k && v[k] == v[k - 1])
				continue;
			buf_printf(b, "%s%.1f %.1f", any ? " L" : "M", bx(i),
			           by(v[k], lo, hi, top, h));
			any = 1;
		}
	}
	buf_printf(b, "\" fill=\"none\" %s/>\n", style);
}

static void
label(Buf *b, double x, double y, const char *anchor, double v)
{
	buf_printf(b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\">%.4g"
	           "</text>\n", x, y, anchor, v);
}

static void
panel(Buf *b, const Cmp *c, const Col *col, double y0)
{
	const Panel *p = col->panel;
	double lo = INFINITY, hi = -INFINITY, r = 0, tmax = 0, top, pad, x, wd;
	char s[3][32];
	int i, k;

	for (i = 0; i < NBUCKET; i++) {
		const Bucket *u[2];
		u[0] = &p->tr[i], u[1] = &p->gd[i];
		for (k = 0; k < 2; k++)
			if (u[k]->n) {
				lo = fmin(lo, u[k]->min);
				hi = fmax(hi, u[k]->max);
			}
		if (p->df[i].n)
			r = fmax(r, fmax(fabs(p->df[i].min), fabs(p->df[i].max)));
		if (!isnan(p->tol[i]))
			tmax = fmax(tmax, p->tol[i]);
	}
	if (lo > hi)
		lo = -1, hi = 1;
	pad = hi > lo ? 0.05 * (hi - lo) : fmax(fabs(hi) * 0.05, 1e-300);
	if (!(pad > 0) || !isfinite(pad))
		pad = 1;
	lo -= pad, hi += pad;
	r = r > 0 ? 1.1 * r : tmax > 0 && isfinite(tmax) ? 1.1 * tmax : 1;

	buf_printf(b, "<g>\n<text x=\"%d\" y=\"%.1f\" font-weight=\"bold\">",
	           LEFT, y0 + 16);
	xml_escape(b, col->name);
	snprintf(s[0], sizeof s[0], "%.6g", col->maxerr);
	snprintf(s[1], sizeof s[1], "%.6g", col->maxerr_t);
	snprintf(s[2], sizeof s[2], "%.6g", col->maxerr_tol);
	buf_printf(b, "</text>\n<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">"
	           "FAIL: %ld of %ld points; max |error| %s at t = %s "
	           "(tolerance %s)</text>\n", LEFT + PLOTW, y0 + 16, col->nfail,
	           col->npoints, s[0], s[1], s[2]);

	top = y0 + 24;
	buf_printf(b, "<rect x=\"%d\" y=\"%.1f\" width=\"%d\" height=\"%d\" "
	           "fill=\"none\" stroke=\"#bbb\"/>\n", LEFT, top, PLOTW, VALH);
	label(b, LEFT - 4, top + 10, "end", hi);
	label(b, LEFT - 4, top + VALH, "end", lo);
	series(b, p->gd, lo, hi, top, VALH,
	       "stroke=\"#888\" stroke-width=\"3\"");
	series(b, p->tr, lo, hi, top, VALH,
	       "stroke=\"#1f77b4\" stroke-width=\"1.2\"");

	top += VALH + 12;
	buf_printf(b, "<rect x=\"%d\" y=\"%.1f\" width=\"%d\" height=\"%d\" "
	           "fill=\"none\" stroke=\"#bbb\"/>\n", LEFT, top, PLOTW, DIFFH);
	label(b, LEFT - 4, top + 10, "end", r);
	label(b, LEFT - 4, top + DIFFH, "end", -r);
	buf_printf(b, "<text x=\"%d\" y=\"%.1f\" fill=\"#d62728\">trace - "
	           "golden</text>\n", LEFT + 4, top + 12);
	/* The tolerance band: along its upper edge, back along the lower. */
	buf_puts(b, "<path d=\"");
	for (i = 0, k = 0; i < NBUCKET; i++)
		if (!isnan(p->tol[i]))
			buf_printf(b, "%s%.1f %.1f", k++ ? " L" : "M", bx(i),
			           by(p->tol[i], -r, r, top, DIFFH));
	for (i = NBUCKET - 1; k && i >= 0; i--)
		if (!isnan(p->tol[i]))
			buf_printf(b, " L%.1f %.1f", bx(i),
			           by(-p->tol[i], -r, r, top, DIFFH));
	buf_printf(b, "%s\" fill=\"#2ca02c\" fill-opacity=\"0.25\" "
	           "stroke=\"none\"/>\n", k ? " Z" : "");
	buf_printf(b, "<path d=\"M%d %.1f H%d\" stroke=\"#bbb\" "
	           "stroke-dasharray=\"4 3\"/>\n", LEFT,
	           by(0, -r, r, top, DIFFH), LEFT + PLOTW);
	series(b, p->df, -r, r, top, DIFFH,
	       "stroke=\"#d62728\" stroke-width=\"1.2\"");
	/* Where points fail: a red mark under the plot, one per span of
	 * failing buckets and the empty ones between them. */
	for (i = 0; i < NBUCKET; i++) {
		int j = i, e;
		if (!p->nbad[i])
			continue;
		for (e = i + 1; e < NBUCKET && (p->nbad[e] || !p->npts[e]); e++)
			if (p->nbad[e])
				j = e;
		x = LEFT + (double)i * PLOTW / NBUCKET;
		wd = (double)(j + 1 - i) * PLOTW / NBUCKET;
		if (wd < 3)    /* a lone failing point still shows */
			x -= (3 - wd) / 2, wd = 3;
		buf_printf(b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
		           "height=\"4\" fill=\"#d62728\"/>\n", x, top + DIFFH + 2,
		           wd);
		i = j;
	}
	for (k = 0; k <= 4; k++)
		label(b, LEFT + k * PLOTW / 4.0, top + DIFFH + 18,
		      k == 0 ? "start" : k == 4 ? "end" : "middle",
		      c->t0 + k * (c->t1 - c->t0) / 4);
	buf_puts(b, "</g>\n");
}

static void
plot(Buf *b, const Cmp *c, int npanels, int nfailing)
{
	int i, k = 0;
	double h = TOP + npanels * PANELH + (nfailing > npanels ? 20 : 0);

	buf_printf(b, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
	           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" "
	           "height=\"%.0f\" viewBox=\"0 0 %d %.0f\" "
	           "font-family=\"sans-serif\" font-size=\"11\">\n"
	           "<rect width=\"%d\" height=\"%.0f\" fill=\"white\"/>\n"
	           "<text x=\"%d\" y=\"16\" font-size=\"13\">", WIDTH, h, WIDTH,
	           h, WIDTH, h, LEFT);
	xml_escape(b, c->tr.path);
	buf_puts(b, " against ");
	xml_escape(b, c->gd.path);
	buf_printf(b, "</text>\n<text x=\"%d\" y=\"32\"><tspan fill=\"#1f77b4\">"
	           "trace</tspan>, <tspan fill=\"#888\">golden</tspan>; below: "
	           "<tspan fill=\"#d62728\">trace - golden%s</tspan> in the "
	           "<tspan fill=\"#2ca02c\">tolerance band</tspan>, failing "
	           "points marked red</text>\n", LEFT,
	           c->shift > 0 ? " (nearest within the shift)" : "");
	for (i = 0; i < c->ncol; i++)
		if (c->col[i].panel)
			panel(b, c, &c->col[i], TOP + (k++) * PANELH);
	if (nfailing > npanels)
		buf_printf(b, "<text x=\"%d\" y=\"%.0f\">and %d more failing columns, "
		           "not drawn</text>\n", LEFT, h - 6, nfailing - npanels);
	buf_puts(b, "</svg>\n");
}

/* Draws the failing columns into file, in a second pass over both
 * files.  Returns the report's line about it; sets *bad when the plot
 * could not be made (the error is reported). */
static char *
draw(Cmp *c, const char *file, int *bad)
{
	Buf svg = {0};
	Reader gd, tr;
	int i, j, nfailing = 0, npanels = 0, ok;

	for (i = 0; i < c->ncol; i++)
		nfailing += c->col[i].t >= 0 && c->col[i].nfail > 0;
	if (!nfailing)
		return xprintf("plot: no column fails, %s not written", file);
	c->plotting = 1;
	c->t0 = fmin(c->tr.tfirst, c->gd.tfirst);
	c->t1 = fmax(c->tr.tlast, c->gd.tlast);
	for (i = 0; i < c->ncol && npanels < MAXPANELS; i++) {
		if (c->col[i].t < 0 || !c->col[i].nfail)
			continue;
		if (!(c->col[i].panel = calloc(1, sizeof *c->col[i].panel))) {
			oom(file);
			*bad = 1;
			return xprintf("plot: %s not written", file);
		}
		for (j = 0; j < NBUCKET; j++)
			c->col[i].panel->tol[j] = NAN;
		npanels++;
	}
	/* The report is the first pass's: keep what the second changes. */
	gd = c->gd, tr = c->tr;
	ok = reader_rewind(&c->gd) && reader_rewind(&c->tr) && run(c) == 0;
	c->gd.nrows = gd.nrows, c->gd.tfirst = gd.tfirst, c->gd.tlast = gd.tlast;
	c->tr.nrows = tr.nrows, c->tr.tfirst = tr.tfirst, c->tr.tlast = tr.tlast;
	if (ok) {
		plot(&svg, c, npanels, nfailing);
		ok = write_files_atomic(1, &file, &svg);
	}
	free(svg.s);
	if (!ok) {
		*bad = 1;
		return xprintf("plot: %s not written", file);
	}
	return xprintf("plot: %s, %d failing column%s", file, npanels,
	               npanels == 1 ? "" : "s");
}

/* ---- the whole --------------------------------------------------------- */

int
tracediff_files(const char *path, const char *golden,
                const TraceDiffOptions *o, FILE *out)
{
	Cmp c;
	Buf rep = {0};
	char *plotnote = NULL;
	int rc = 2, i, plotbad = 0;

	memset(&c, 0, sizeof c);
	c.shift = o && o->shift > 0 ? o->shift : 0;
	c.tube = o && o->tube;
	/* Both opened before either is judged: both files' errors at once. */
	i = reader_open(&c.tr, path);
	if (!reader_open(&c.gd, golden) || !i || !columns(&c, o) || run(&c) < 0)
		goto done;
	if (o && o->plot)
		plotnote = draw(&c, o->plot, &plotbad);
	rc = report(&c, o && o->quiet, plotnote, &rep);
	fputs(rep.s, out);
	if (out == stdout)
		stdout_flush();
	else
		fflush(out);
	if (plotbad)
		rc = 2;
done:
	for (i = 0; c.col && i < c.ncol; i++) {
		free(c.col[i].lo.s);
		free(c.col[i].hi.s);
		free(c.col[i].nan.s);
		free(c.col[i].panel);
	}
	free(c.col);
	free(c.prev);
	free(c.yi);
	free(c.win.v);
	free(c.first.s);
	free(rep.s);
	reader_close(&c.tr);
	reader_close(&c.gd);
	return rc;
}
