/*
 * printf_row.c - the trace row writer as it was before brt_dtoa: every
 * number through brt_out_printf's "%.17g" (vsnprintf).  bench/trace/run.sh
 * links it in place of trace.c's brt_trace_row (which it renames when it
 * compiles trace.c) to time the old writer beside the new one in one run.
 */
#include <stdio.h>

#include "brt.h"

int
brt_trace_row(void *ctx, double t, const void *x, const void *y)
{
	brt_Trace *tr = ctx;
	int i, e, rc;

	(void)x;
	tr->out.m = tr->m;
	rc = brt_out_printf(&tr->out, "%.17g", t);
	for (i = 0; rc == BRT_OK && i < tr->m->noutputs; i++) {
		const brt_Field *o = &tr->m->output_fields[i];
		const double *v = BRT_CAT(y, o->offset);
		for (e = 0; rc == BRT_OK && e < o->width; e++)
			rc = brt_out_printf(&tr->out, ",%.17g", v[e]);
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
