/*
 * trace.c - the CSV trace of a run, and the row writer (brt_Out) that
 * every file of whole rows goes through: the single process's and the
 * MPI program's trace, a batch's outputs, traces and statistics.
 *
 *   time,pos,state[1],state[2]
 *   0,1,1,0
 *   0.01,0.9995500337483125,0.9995500337483125,-0.089946003...
 *
 * One column per output scalar, named like the input CSV's columns, and
 * every number the shortest decimal that reads back to the very double
 * the model computed, in %.17g's layout (brt_dtoa, dtoa.c: 0.1 where
 * %.17g wrote 0.10000000000000001; 0.01, 1e-05 and 1e+17 as it did),
 * written by brt_out_nums straight into the row buffer: with printf's
 * %.17g, formatting took nine tenths of a long run.  The decimal point
 * is '.' whatever the locale.
 *
 * The promise is that a file ends at a whole row, whatever stops the
 * run: a full disk, a closed pipe, SIGINT or SIGTERM, a second signal
 * (SA_RESETHAND: it kills), even SIGKILL.  So rows are built in a buffer
 * of our own (no stdio, which flushes wherever its buffer fills) and
 * handed to write(2) only in whole rows: to a regular file in chunks of
 * up to 64 KiB; to anything else (a pipe, a FIFO, a terminal) in chunks
 * of up to PIPE_BUF bytes, which POSIX makes atomic on a pipe, so that a
 * signal or a closed reader cuts between two chunks, never inside one
 * (a single row longer than PIPE_BUF is the exception, written in one
 * call).  A regular file that a write fails on part way (a full disk)
 * is truncated back to its last whole row.
 *
 * Every failure ends the run with an error naming the file ("cannot
 * write trace 'F': No space left on device", "writing the trace to
 * stdout: Broken pipe": the runtime ignores SIGPIPE so that the write
 * fails with EPIPE instead of killing the process unreported), and a
 * note of how many whole rows the file holds.  The first failure is
 * reported once; later calls only return the failure.  A write that a
 * caught signal interrupts (the handlers are installed without
 * SA_RESTART, util.c) returns BRT_ESIGNAL + the signal; closing after a
 * signal writes the rows still buffered only as far as the file takes
 * them without blocking.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "brt.h"

enum { FILE_CHUNK = 64 * 1024 };

/* Reports the write error err, once, and returns BRT_EFAIL. */
static int
out_fail(brt_Out *o, int err)
{
	if (o->failed)
		return BRT_EFAIL;
	if (!o->own)
		brt_error(o->m, "writing the %s to %s: %s", o->what,
		          o->fd == STDERR_FILENO ? "stderr" : "stdout",
		          strerror(err));
	else
		brt_error(o->m, "cannot write %s '%s': %s", o->what, o->path,
		          strerror(err));
	if (o->cut)
		brt_note(o->m, "the %s ends inside a row: it could not be cut "
		         "back to its last whole row", o->what);
	else
		brt_note(o->m, "%lld whole lines of the %s reached %s%s%s, "
		         "no part of a line after them", o->rows_out, o->what,
		         o->own ? "'" : "", o->own ? o->path
		         : o->fd == STDERR_FILENO ? "stderr" : "stdout",
		         o->own ? "'" : "");
	o->failed = 1;
	return BRT_EFAIL;
}

int
brt_out_open(brt_Out *o, const brt_Model *m, const char *what,
             const char *path)
{
	struct stat st;

	memset(o, 0, sizeof *o);
	o->m = m;
	o->what = what;
	o->fd = -1;
	if (!path || strcmp(path, "-") == 0) {
		o->fd = STDOUT_FILENO;
		o->path = "<stdout>";
	} else {
		o->path = path;
		do
			o->fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
		while (o->fd < 0 && errno == EINTR && !brt_signal_caught());
		if (o->fd < 0) {
			brt_error(m, "cannot create %s '%s': %s", what, path,
			          strerror(errno));
			return BRT_EFAIL;
		}
		o->own = 1;
	}
	o->regular = fstat(o->fd, &st) == 0 && S_ISREG(st.st_mode);
	return BRT_OK;
}

/* Makes room for n more bytes; returns 0 when out of memory. */
static int
room(brt_Out *o, size_t n)
{
	size_t cap = o->cap ? o->cap : 2 * FILE_CHUNK;
	char *b;

	if (o->len + n + 1 <= o->cap)
		return 1;
	while (cap < o->len + n + 1)
		cap *= 2;
	if (!(b = realloc(o->buf, cap)))
		return 0;
	o->buf = b;
	o->cap = cap;
	return 1;
}

int
brt_out_printf(brt_Out *o, const char *fmt, ...)
{
	va_list ap;
	int n;

	if (o->failed)
		return BRT_EFAIL;
	if (!room(o, 64))
		return out_fail(o, ENOMEM);
	va_start(ap, fmt);
	n = vsnprintf(o->buf + o->len, o->cap - o->len, fmt, ap);
	va_end(ap);
	if (n < 0)
		return out_fail(o, errno ? errno : EINVAL);
	if ((size_t)n >= o->cap - o->len) {
		if (!room(o, (size_t)n))
			return out_fail(o, ENOMEM);
		va_start(ap, fmt);
		vsnprintf(o->buf + o->len, o->cap - o->len, fmt, ap);
		va_end(ap);
	}
	o->len += (size_t)n;
	return BRT_OK;
}

int
brt_out_nums(brt_Out *o, const double *v, int n, int comma)
{
	char *p;
	int i;

	if (o->failed)
		return BRT_EFAIL;
	if (n <= 0)
		return BRT_OK;
	if (!room(o, (size_t)n * BRT_DTOA_SIZE))
		return out_fail(o, ENOMEM);
	p = o->buf + o->len;
	for (i = 0; i < n; i++) {
		if (comma || i > 0)
			*p++ = ',';
		p += brt_dtoa(p, v[i]);
	}
	o->len = (size_t)(p - o->buf);
	return BRT_OK;
}

/* The bytes of the next write from buf[p] (whole rows, p < o->whole). */
static size_t
chunk(const brt_Out *o, size_t p)
{
	size_t lim = o->regular ? FILE_CHUNK : PIPE_BUF, n = o->whole - p, i;

	if (n <= lim)
		return n;
	for (i = lim; i > 0; i--)
		if (o->buf[p + i - 1] == '\n')
			return i;
	/* one row longer than the limit: the whole of it */
	return (size_t)((char *)memchr(o->buf + p, '\n', n) - (o->buf + p)) + 1;
}

/* Counts the rows in n bytes at s. */
static long long
rows_in(const char *s, size_t n)
{
	long long r = 0;
	const char *e = s + n;

	while ((s = memchr(s, '\n', (size_t)(e - s))) != NULL) {
		r++;
		s++;
	}
	return r;
}

/* Writes the whole rows buffered.  `gentle` (after a signal): only as far
 * as the file takes them without blocking.  Returns BRT_OK, BRT_EFAIL
 * after reporting, or BRT_ESIGNAL + s when a caught signal s interrupted
 * a write. */
static int
flush(brt_Out *o, int gentle)
{
	size_t p = 0, n;
	ssize_t w;
	int rc = BRT_OK, err;

	while (p < o->whole) {
		n = chunk(o, p);
		if (gentle && !o->regular) {
			struct pollfd pf;
			pf.fd = o->fd;
			pf.events = POLLOUT;
			if (poll(&pf, 1, 0) != 1 || !(pf.revents & POLLOUT)) {
				o->dropped += rows_in(o->buf + p, o->whole - p);
				p = o->whole;
				break;
			}
		}
		w = write(o->fd, o->buf + p, n);
		if (w < 0 && errno == EINTR && brt_signal_caught()) {
			rc = BRT_ESIGNAL + brt_signal_caught();
			break;
		}
		if (w < 0 && errno == EINTR)
			continue;
		if (w < 0) {
			err = errno;
			/* a regular file is cut back to its last whole row: by
			 * the part of a row just written, from where the file
			 * offset is now (stderr may share the file: 2>&1) */
			if (o->written != o->at_row) {
				off_t cur = o->regular ? lseek(o->fd, 0, SEEK_CUR) : -1;
				off_t to = cur - (off_t)(o->written - o->at_row);
				if (cur >= 0 && to >= 0 && ftruncate(o->fd, to) == 0
				 && lseek(o->fd, to, SEEK_SET) >= 0)
					o->written = o->at_row;
				else
					o->cut = 1;
			}
			rc = out_fail(o, err);
			break;
		}
		o->rows_out += rows_in(o->buf + p, (size_t)w);
		o->written += (long long)w;
		p += (size_t)w;
		if (p == 0 || o->buf[p - 1] == '\n')
			o->at_row = o->written;
		else {
			const char *nl = o->buf + p;
			while (nl > o->buf && nl[-1] != '\n')
				nl--;
			o->at_row = o->written - (long long)(o->buf + p - nl);
		}
	}
	/* what is left: rows not written (after a failure or a signal) are
	 * kept only while they may still go out */
	if (rc != BRT_OK && !(rc >= BRT_ESIGNAL)) {
		o->len = o->whole = 0;
		return rc;
	}
	memmove(o->buf, o->buf + p, o->len - p);
	o->len -= p;
	o->whole -= p;
	return rc;
}

int
brt_out_endrow(brt_Out *o)
{
	if (o->failed)
		return BRT_EFAIL;
	if (!room(o, 1))
		return out_fail(o, ENOMEM);
	o->buf[o->len++] = '\n';
	o->whole = o->len;
	o->rows++;
	if (o->whole < (o->regular ? (size_t)FILE_CHUNK : (size_t)PIPE_BUF))
		return BRT_OK;
	return flush(o, 0);
}

int
brt_out_close(brt_Out *o)
{
	int rc = o->failed ? BRT_EFAIL : BRT_OK, rc2;

	if (o->fd < 0) {
		free(o->buf);
		o->buf = NULL;
		return rc;
	}
	if (!o->failed && o->whole > 0) {
		rc2 = flush(o, brt_signal_caught() != 0);
		/* interrupted: a second try, not waiting, writes the rows the
		 * reader takes and drops the others */
		if (rc2 >= BRT_ESIGNAL)
			rc2 = flush(o, 1);
		if (rc == BRT_OK && rc2 != BRT_OK)
			rc = rc2;
		if (o->whole > 0)
			o->dropped += rows_in(o->buf, o->whole);
	}
	if (o->dropped > 0 && !o->failed) {
		brt_note(o->m, "%lld rows of the %s were not written: its reader "
		         "took no more after the signal; it ends with a whole row",
		         o->dropped, o->what);
		/* a file short of rows is never a success */
		if (rc == BRT_OK)
			rc = BRT_ESIGNAL + brt_signal_caught();
	}
	if (o->own && close(o->fd) != 0 && rc == BRT_OK)
		rc = out_fail(o, errno);
	o->fd = -1;
	free(o->buf);
	o->buf = NULL;
	o->len = o->whole = o->cap = 0;
	return rc;
}

int
brt_trace_header(FILE *f, const brt_Model *m)
{
	int i, e;

	if (fputs("time", f) == EOF)
		return -1;
	for (i = 0; i < m->noutputs; i++) {
		const brt_Field *o = &m->output_fields[i];
		if (o->width == 1 && fprintf(f, ",%s", o->name) < 0)
			return -1;
		for (e = 1; o->width > 1 && e <= o->width; e++)
			if (fprintf(f, ",%s[%d]", o->name, e) < 0)
				return -1;
	}
	return fputc('\n', f) == EOF ? -1 : 0;
}

int
brt_signals_select(const brt_Model *m, const char *list, int *sel)
{
	const char *s = list, *e;
	int n = 0, i, j, bad = 0, unknown = 0;

	if (!list) {
		for (i = 0; i < m->noutputs; i++)
			sel[i] = i;
		return m->noutputs;
	}
	for (;; s = e + 1) {
		size_t len;
		e = strchr(s, ',');
		e = e ? e : s + strlen(s);
		len = (size_t)(e - s);
		for (i = 0; i < m->noutputs; i++)
			if (strncmp(m->output_fields[i].name, s, len) == 0
			 && m->output_fields[i].name[len] == '\0')
				break;
		for (j = 0; i < m->noutputs && j < n; j++)
			if (sel[j] == i)
				break;
		if (len == 0) {
			brt_error(m, "--signals '%s': an empty name", list);
			bad = 1;
		} else if (i == m->noutputs) {
			brt_error(m, "--signals: no output '%.*s'", (int)len, s);
			bad = unknown = 1;
		} else if (j < n) {
			brt_error(m, "--signals: '%.*s' is named twice", (int)len, s);
			bad = 1;
		} else if (n < m->noutputs)
			sel[n++] = i;
		if (*e == '\0')
			break;
	}
	if (unknown) {
		fprintf(stderr, "%s: note: the outputs are:", m->name);
		for (i = 0; i < m->noutputs; i++)
			fprintf(stderr, "%s %s", i ? "," : "", m->output_fields[i].name);
		fputc('\n', stderr);
	}
	return bad ? -1 : n;
}

#ifdef BRT_HAVE_MATIO
/* Room for the rows of o's run in tr->buf: its grid's row count, at most
 * 2^20 rows to begin with (more are made room for as they come). */
static int
mat_room(brt_Trace *tr, const brt_Options *o)
{
	brt_Grid g;
	long long n = 1 << 20;

	if (brt_grid_init(&g, o->step, o->stop) == 0 && o->decimate >= 1
	 && g.n / o->decimate + 2 < n)
		n = g.n / o->decimate + 2;
	tr->cap = n;
	tr->buf = malloc((size_t)n * (size_t)tr->ncols * sizeof *tr->buf);
	if (!tr->buf)
		brt_error(tr->m, "out of memory for the trace's rows");
	return tr->buf != NULL;
}
#endif

int
brt_trace_open(brt_Trace *tr, const brt_Model *m, const brt_Options *o)
{
	int i, e, rc;

	memset(tr, 0, sizeof *tr);
	tr->m = m;
	tr->format = o->format;
	tr->out.fd = -1;
	tr->path = o->out ? o->out : "<stdout>";
	if (!(tr->sel = brt_alloc(m, (size_t)m->noutputs * sizeof *tr->sel)))
		return BRT_EFAIL;
	if ((tr->nsel = brt_signals_select(m, o->signals, tr->sel)) < 0)
		return BRT_EUSAGE;
	tr->ncols = 1;
	for (i = 0; i < tr->nsel; i++)
		tr->ncols += m->output_fields[tr->sel[i]].width;
	if (o->format == BRT_MAT) {
#ifdef BRT_HAVE_MATIO
		if (!o->out || strcmp(o->out, "-") == 0) {
			brt_error(m, "--format mat writes a file: give --out FILE");
			return BRT_EUSAGE;
		}
		if (!mat_room(tr, o))
			return BRT_EFAIL;
		return (tr->mat = brt_mat_create(m, o->out)) ? BRT_OK : BRT_EFAIL;
#else
		brt_error(m, "--format mat: this runtime was built without libmatio");
		return BRT_EUSAGE;
#endif
	}
	if ((rc = brt_out_open(&tr->out, m, "trace", o->out)) != BRT_OK)
		return rc;
	tr->path = tr->out.path;
	rc = brt_out_printf(&tr->out, "time");
	for (i = 0; rc == BRT_OK && i < tr->nsel; i++) {
		const brt_Field *f = &m->output_fields[tr->sel[i]];
		if (f->width == 1)
			rc = brt_out_printf(&tr->out, ",%s", f->name);
		for (e = 1; rc == BRT_OK && f->width > 1 && e <= f->width; e++)
			rc = brt_out_printf(&tr->out, ",%s[%d]", f->name, e);
	}
	if (rc == BRT_OK)
		rc = brt_out_endrow(&tr->out);
	tr->out.rows = 0;
	return rc;
}

/* A MAT trace's row: into tr->buf, which grows (twice as big) only when
 * the run makes more rows than its grid said. */
static int
mat_row(brt_Trace *tr, double t, const void *y)
{
	double *r;
	int i;

	if (tr->rows == tr->cap) {
		size_t n = (size_t)tr->cap * 2 * (size_t)tr->ncols;
		if (!(r = realloc(tr->buf, n * sizeof *r))) {
			brt_error(tr->m, "out of memory for the trace's rows");
			return BRT_EFAIL;
		}
		tr->buf = r;
		tr->cap *= 2;
	}
	r = tr->buf + (size_t)tr->rows * (size_t)tr->ncols;
	*r++ = t;
	for (i = 0; i < tr->nsel; i++) {
		const brt_Field *f = &tr->m->output_fields[tr->sel[i]];
		memcpy(r, BRT_CAT(y, f->offset), (size_t)f->width * sizeof *r);
		r += f->width;
	}
	tr->rows++;
	return BRT_OK;
}

int
brt_trace_row(void *ctx, double t, const void *x, const void *y)
{
	brt_Trace *tr = ctx;
	int i, rc;

	(void)x;
	if (tr->format == BRT_MAT)
		return mat_row(tr, t, y);
	tr->out.m = tr->m;
	rc = brt_out_nums(&tr->out, &t, 1, 0);
	for (i = 0; rc == BRT_OK && i < tr->nsel; i++) {
		const brt_Field *o = &tr->m->output_fields[tr->sel[i]];
		rc = brt_out_nums(&tr->out, BRT_CAT(y, o->offset), o->width, 1);
	}
	if (rc == BRT_OK)
		rc = brt_out_endrow(&tr->out);
	if (rc == BRT_OK)
		tr->rows++;
	if (rc >= BRT_ESIGNAL)
		fprintf(stderr, "%s: interrupted while writing the trace: it ends "
		        "at its last whole row\n", tr->m->name);
	return rc;
}

int
brt_trace_close(brt_Trace *tr)
{
	int rc = BRT_OK;

	if (tr->format == BRT_MAT) {
#ifdef BRT_HAVE_MATIO
		if (tr->mat)
			rc = brt_mat_finish(tr->mat, tr->m, tr->path, tr->sel, tr->nsel,
			                    tr->buf, tr->rows, tr->ncols);
#endif
		tr->mat = NULL;
		free(tr->buf);
		tr->buf = NULL;
	} else {
		tr->out.m = tr->m;
		rc = brt_out_close(&tr->out);
	}
	free(tr->sel);
	tr->sel = NULL;
	return rc;
}
