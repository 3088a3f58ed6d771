/*
 * trace.c - the CSV trace of a run.
 *
 *   time,pos,state[1],state[2]
 *   0,1,1,0
 *   0.01,0.99955003374831257,0.99955003374831257,-0.089946003...
 *
 * One column per output scalar, named like the input CSV's columns, and
 * every number in %.17g so that it reads back to the very double the
 * model computed (the runtime never calls setlocale, so the decimal point
 * is '.').  Every write is checked: a full disk or a closed pipe ends the
 * run with an error naming the file ("cannot write trace 'F': No space
 * left on device", "writing the trace to stdout: Broken pipe": brt_main
 * ignores SIGPIPE so that the write fails with EPIPE instead of killing
 * the process unreported), never with a trace that silently stops early.
 * The first failure is reported once; later calls only return the
 * failure.
 */
#include <errno.h>
#include <string.h>

#include "brt.h"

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

/* Reports the write error in errno, once, and returns BRT_EFAIL. */
static int
failed(brt_Trace *tr)
{
	if (!tr->failed && !tr->own)
		brt_error(tr->m, "writing the trace to stdout: %s",
		          strerror(errno));
	else if (!tr->failed)
		brt_error(tr->m, "cannot write trace '%s': %s", tr->path,
		          strerror(errno));
	tr->failed = 1;
	return BRT_EFAIL;
}

int
brt_trace_open(brt_Trace *tr, const brt_Model *m, const char *path)
{
	memset(tr, 0, sizeof *tr);
	tr->m = m;
	if (!path || strcmp(path, "-") == 0) {
		tr->f = stdout;
		tr->path = "<stdout>";
	} else {
		tr->path = path;
		tr->f = fopen(path, "w");
		if (!tr->f) {
			brt_error(m, "cannot create trace '%s': %s", path,
			          strerror(errno));
			return BRT_EFAIL;
		}
		tr->own = 1;
	}
	if (brt_trace_header(tr->f, m) < 0)
		return failed(tr);
	return BRT_OK;
}

int
brt_trace_row(void *ctx, double t, const void *x, const void *y)
{
	brt_Trace *tr = ctx;
	FILE *f = tr->f;
	int i, e;

	(void)x;
	if (tr->failed)
		return BRT_EFAIL;
	if (fprintf(f, "%.17g", t) < 0)
		return failed(tr);
	for (i = 0; i < tr->m->noutputs; i++) {
		const brt_Field *o = &tr->m->output_fields[i];
		const double *v = BRT_CAT(y, o->offset);
		for (e = 0; e < o->width; e++)
			if (fprintf(f, ",%.17g", v[e]) < 0)
				return failed(tr);
	}
	if (fputc('\n', f) == EOF)
		return failed(tr);
	tr->rows++;
	return BRT_OK;
}

int
brt_trace_close(brt_Trace *tr)
{
	int rc = tr->failed ? BRT_EFAIL : BRT_OK;

	if (!tr->f)
		return rc;
	if (fflush(tr->f) == EOF || ferror(tr->f))
		rc = failed(tr);
	if (tr->own && fclose(tr->f) == EOF)
		rc = failed(tr);
	tr->f = NULL;
	return rc;
}
