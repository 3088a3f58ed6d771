/*
 * util.c - what the other files of the runtime share: messages in GCC
 * form, number parsing, allocation, and a check of the model descriptor.
 *
 * Messages are prefixed with the model's name, not argv[0], so that the
 * pieces of the runtime that tests and benchmarks call without a command
 * line speak the same way as the program does.  brt_check_model() runs
 * before anything touches a struct: every later access goes through a
 * brt_Field offset, and a descriptor that disagrees with its structs
 * would otherwise corrupt memory instead of failing.
 *
 * The signal flag is the runtime's one global: a handler may do nothing
 * but set a volatile sig_atomic_t (no I/O, no stdio), and the loops read
 * it once per major time, so an interrupted run still closes its trace
 * after a whole row.  The handlers are installed without SA_RESTART, so
 * a call that blocks (a write to a stalled pipe, the open of a FIFO)
 * returns EINTR at the signal instead of going on waiting.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "brt.h"

static void
report(const char *where, long line, const char *kind, const char *fmt,
       va_list ap)
{
	if (line > 0)
		fprintf(stderr, "%s:%ld: %s: ", where, line, kind);
	else
		fprintf(stderr, "%s: %s: ", where, kind);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
}

void
brt_error(const brt_Model *m, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(m->name, 0, "error", fmt, ap);
	va_end(ap);
}

void
brt_warning(const brt_Model *m, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(m->name, 0, "warning", fmt, ap);
	va_end(ap);
}

void
brt_note(const brt_Model *m, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(m->name, 0, "note", fmt, ap);
	va_end(ap);
}

void
brt_error_at(const char *file, long line, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(file, line, "error", fmt, ap);
	va_end(ap);
}

void
brt_warning_at(const char *file, long line, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(file, line, "warning", fmt, ap);
	va_end(ap);
}

static volatile sig_atomic_t caught;

static void
on_signal(int sig)
{
	caught = sig;
}

void
brt_signals_install(void)
{
	static const int sigs[] = { SIGINT, SIGTERM };
	struct sigaction sa, old;
	size_t i;

	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = SIG_IGN;
	sigaction(SIGPIPE, &sa, NULL);
	/* no SA_RESTART: a write to a stalled pipe, the open of a FIFO
	 * nobody writes, a read from a slow one return EINTR, so that the
	 * signal stops the run at once (each such call handles EINTR);
	 * SA_RESETHAND: a second signal takes its default action and kills */
	sa.sa_handler = on_signal;
	sa.sa_flags = SA_RESETHAND;
	for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
		if (sigaction(sigs[i], NULL, &old) == 0
		 && old.sa_handler != SIG_IGN)
			sigaction(sigs[i], &sa, NULL);
}

int
brt_signal_caught(void)
{
	return caught;
}

int
brt_number(const char *s, double *v)
{
	char *end;

	if (*s == '\0' || *s == ' ' || *s == '\t')
		return 0;
	errno = 0;
	*v = strtod(s, &end);
	/* ERANGE on underflow still gives the nearest double; on overflow
	 * the number was not meant as infinity. */
	if (*end != '\0' || (errno == ERANGE && isinf(*v)))
		return 0;
	return 1;
}

const char *
brt_fmtnum(char *buf, size_t n, double v)
{
	int prec = 1;

	/* at least the integer digits, so that 20 reads 20, not 2e+01 */
	if (fabs(v) >= 1 && fabs(v) < 1e16)
		prec = (int)floor(log10(fabs(v))) + 1;
	for (; prec < 17; prec++) {
		snprintf(buf, n, "%.*g", prec, v);
		if (strtod(buf, NULL) == v)
			return buf;
	}
	snprintf(buf, n, "%.17g", v);
	return buf;
}

void *
brt_alloc(const brt_Model *m, size_t n)
{
	void *p = calloc(1, n ? n : 1);

	if (!p)
		brt_error(m, "out of memory (%zu bytes)", n);
	return p;
}

/* Returns 1 if the n fields of f lie inside a struct of `size` bytes
 * (their rate fields too, when `rates`); otherwise reports and returns 0. */
static int
fields_fit(const brt_Model *m, const char *what, const brt_Field *f, int n,
           size_t size, int rates)
{
	int i, ok = 1;

	if (n > 0 && !f) {
		brt_error(m, "internal error: model descriptor: %d %s fields "
		          "but no table", n, what);
		return 0;
	}
	for (i = 0; i < n; i++) {
		size_t bytes = (size_t)f[i].width * sizeof(double);
		if (!f[i].name || f[i].width < 1 || f[i].offset + bytes > size
		 || (rates && (f[i].rate_offset == 0
		               || f[i].rate_offset + bytes > size))) {
			brt_error(m, "internal error: model descriptor: %s field "
			          "%d ('%s') lies outside its struct", what, i,
			          f[i].name ? f[i].name : "?");
			ok = 0;
		}
	}
	return ok;
}

int
brt_check_model(const brt_Model *m)
{
	static const brt_Model anon = { .name = "model" };
	int i, nx = 0, ok = 1;

	if (!m->name) {
		brt_error(&anon, "internal error: model descriptor has no name");
		return BRT_EINTERNAL;
	}
	if (!m->default_params || !m->derive_params || !m->init
	 || !m->outputs || !m->derivatives || !m->step) {
		brt_error(m, "internal error: model descriptor lacks a function");
		ok = 0;
	}
	if ((int)m->method < 0 || m->method > BRT_NMETHODS) {
		brt_error(m, "internal error: model descriptor: method %d",
		          (int)m->method);
		ok = 0;
	}
	if (m->sizeof_inputs < sizeof(double)) {
		brt_error(m, "internal error: model descriptor: the inputs "
		          "struct has no t0");
		ok = 0;
	}
	ok &= fields_fit(m, "input", m->input_fields, m->ninputs,
	                 m->sizeof_inputs, 1);
	ok &= fields_fit(m, "output", m->output_fields, m->noutputs,
	                 m->sizeof_outputs, 0);
	ok &= fields_fit(m, "state", m->state_fields, m->nstates,
	                 m->sizeof_states, 0);
	ok &= fields_fit(m, "tunable", m->tunable_fields, m->ntunable,
	                 m->sizeof_params, 0);
	ok &= fields_fit(m, "derived", m->derived_fields, m->nderived,
	                 m->sizeof_params, 0);
	ok &= fields_fit(m, "stop", m->stop_fields, m->nstops,
	                 m->sizeof_outputs, 0);
	ok &= fields_fit(m, "display", m->display_fields, m->ndisplays,
	                 m->sizeof_outputs, 0);
	if (m->ntofiles > 0 && !m->tofiles) {
		brt_error(m, "internal error: model descriptor: %d ToFile blocks "
		          "but no table", m->ntofiles);
		ok = 0;
	}
	for (i = 0; i < m->ntofiles && m->tofiles; i++) {
		ok &= fields_fit(m, "ToFile", &m->tofiles[i].field, 1,
		                 m->sizeof_outputs, 0);
		if (!m->tofiles[i].file || m->tofiles[i].decimation < 1) {
			brt_error(m, "internal error: model descriptor: ToFile %d has "
			          "no file or a decimation below 1", i);
			ok = 0;
		}
	}
	for (i = 0; i < m->nstates && m->state_fields; i++)
		nx += m->state_fields[i].width;
	if (ok && nx != m->nx) {
		brt_error(m, "internal error: model descriptor: the state "
		          "fields hold %d scalars, nx is %d", nx, m->nx);
		ok = 0;
	}
	if (!ok)
		brt_note(m, "the generated model and its descriptor disagree; "
		         "please report this as a bug in blockc");
	return ok ? BRT_OK : BRT_EINTERNAL;
}

/* Removes blanks and line ends from both ends of s, in place. */
char *
brt_csv_trim(char *s)
{
	char *e;

	while (*s == ' ' || *s == '\t')
		s++;
	e = s + strlen(s);
	while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r'
	                 || e[-1] == '\n'))
		e--;
	*e = '\0';
	return s;
}

/* Cuts line at its commas into trimmed fields, storing the first cap in
 * f; returns how many fields there are. */
int
brt_csv_split(char *line, char **f, int cap)
{
	char *c;
	int n = 0;

	for (;;) {
		c = strchr(line, ',');
		if (c)
			*c = '\0';
		if (n < cap)
			f[n] = brt_csv_trim(line);
		n++;
		if (!c)
			return n;
		line = c + 1;
	}
}

/* Element e of field f of the Params struct p. */
static double
param_el(const void *p, const brt_Field *f, int e)
{
	return ((const double *)(const void *)((const char *)p + f->offset))[e];
}

const char *
brt_check_params(const brt_Model *m, const void *p, const void *dflt,
                 char *buf, size_t n)
{
	const char *why = m->check_params ? m->check_params(p) : NULL;
	int i, e;

	if (why)
		return why;
	/* as blockc refuses a parameter that is not finite (where the
	 * model's own default is) */
	for (i = 0; m->finite_params && i < m->ntunable; i++) {
		const brt_Field *f = &m->tunable_fields[i];
		for (e = 0; e < f->width; e++) {
			double v = param_el(p, f, e);
			if (!isfinite(v) && isfinite(param_el(dflt, f, e))) {
				if (!buf || !n)
					return "a parameter is not finite";
				snprintf(buf, n, "parameter '%s'%s is %s, not a finite "
				         "number", f->name, f->width > 1 ? " has an element "
				         "that" : "", isnan(v) ? "nan" : "infinite");
				return buf;
			}
		}
	}
	for (i = 0; i < m->nderived; i++) {
		const brt_Field *f = &m->derived_fields[i];
		for (e = 0; e < f->width; e++) {
			double v = param_el(p, f, e);
			if (!isfinite(v) && isfinite(param_el(dflt, f, e))) {
				char el[24] = "";
				if (!buf || !n)
					return "a coefficient derived from the parameters is "
					       "not finite";
				if (f->width > 1)
					snprintf(el, sizeof el, "[%d]", e);
				snprintf(buf, n, "block '%s': its coefficient %s%s, derived "
				         "from the parameters, is %s", f->block, f->name, el,
				         isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
				return buf;
			}
		}
	}
	return NULL;
}

/* ---- CSV files read at run time (input.c, batch.c) ---------------------- */

int
brt_csv_open(brt_CsvFile *c, const brt_Model *m, const char *what,
             const char *path)
{
	struct stat st;
	int fd;

	memset(c, 0, sizeof *c);
	c->m = m;
	c->what = what;
	c->path = path;
	/* a FIFO blocks here until its writer opens it; a signal cuts that
	 * short (no SA_RESTART) */
	while ((fd = open(path, O_RDONLY)) < 0 && errno == EINTR)
		if (brt_signal_caught()) {
			fprintf(stderr, "%s: interrupted while opening %s '%s'\n",
			        m->name, what, path);
			return BRT_ESIGNAL + brt_signal_caught();
		}
	if (fd < 0) {
		brt_error(m, "cannot open %s '%s': %s", what, path,
		          strerror(errno));
		return BRT_EFAIL;
	}
	if (fstat(fd, &st) != 0 || !(S_ISREG(st.st_mode)
	                             || S_ISFIFO(st.st_mode))) {
		brt_error(m, "cannot read %s '%s': not a regular file or a FIFO",
		          what, path);
		close(fd);
		return BRT_EFAIL;
	}
	if (!(c->f = fdopen(fd, "r"))) {
		brt_error(m, "cannot open %s '%s': %s", what, path,
		          strerror(errno));
		close(fd);
		return BRT_EFAIL;
	}
	return BRT_OK;
}

/* Appends byte ch to c's line; returns 0 when out of memory. */
static int
csv_put(brt_CsvFile *c, size_t n, int ch)
{
	if (n + 1 >= c->cap) {
		size_t cap = c->cap ? 2 * c->cap : 256;
		char *l = realloc(c->line, cap);
		if (!l)
			return 0;
		c->line = l;
		c->cap = cap;
	}
	c->line[n] = (char)ch;
	return 1;
}

int
brt_csv_next(brt_CsvFile *c, char **line)
{
	size_t n = 0;
	int ch;

	if (c->rc != BRT_OK || c->eof)
		return 0;
	for (;;) {
		ch = getc_unlocked(c->f);
		if (ch == EOF) {
			if (!ferror(c->f)) {
				c->eof = 1;
				if (n == 0)
					return 0;
				break;
			}
			if (errno == EINTR && !brt_signal_caught()) {
				clearerr(c->f);
				continue;
			}
			if (errno == EINTR) {
				fprintf(stderr, "%s: interrupted while reading %s '%s'\n",
				        c->m->name, c->what, c->path);
				c->rc = BRT_ESIGNAL + brt_signal_caught();
			} else {
				brt_error(c->m, "cannot read %s '%s': %s", c->what,
				          c->path, strerror(errno));
				c->rc = BRT_EFAIL;
			}
			return 0;
		}
		if (++c->bytes > BRT_CSV_MAXBYTES) {
			brt_error_at(c->path, c->lineno + 1, "the file is more than "
			             "the limit of %ld bytes", (long)BRT_CSV_MAXBYTES);
			c->rc = BRT_EFAIL;
			return 0;
		}
		if (ch == '\0') {
			brt_error_at(c->path, c->lineno + 1, "NUL byte in column "
			             "%zu: a CSV file is text", n + 1);
			c->rc = BRT_EFAIL;
			return 0;
		}
		if (ch == '\n')
			break;
		if (n >= BRT_CSV_MAXLINE) {
			brt_error_at(c->path, c->lineno + 1, "line longer than the "
			             "limit of %d bytes", BRT_CSV_MAXLINE);
			c->rc = BRT_EFAIL;
			return 0;
		}
		if (!csv_put(c, n++, ch)) {
			brt_error(c->m, "out of memory reading '%s'", c->path);
			c->rc = BRT_EFAIL;
			return 0;
		}
	}
	if (!csv_put(c, n, '\0')) {
		brt_error(c->m, "out of memory reading '%s'", c->path);
		c->rc = BRT_EFAIL;
		return 0;
	}
	c->lineno++;
	*line = c->line;
	/* a UTF-8 byte-order mark (a spreadsheet's "CSV UTF-8") */
	if (c->lineno == 1 && n >= 3 && memcmp(c->line, "\xEF\xBB\xBF", 3) == 0)
		*line += 3;
	return 1;
}

void
brt_csv_close(brt_CsvFile *c)
{
	if (c->f)
		fclose(c->f);
	free(c->line);
	c->f = NULL;
	c->line = NULL;
}

void *
brt_default_params(const brt_Model *m)
{
	void *d = brt_alloc(m, m->sizeof_params);
	if (d) {
		m->default_params(d);
		m->derive_params(d);
	}
	return d;
}
