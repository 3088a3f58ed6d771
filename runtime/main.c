/*
 * main.c - brt_main(), the program every model executable runs:
 *
 *   check the descriptor -> parse the command line -> read the inputs
 *   -> open the trace -> simulate -> close the trace -> summary
 *
 * Standard output carries the trace and nothing else (when --out is not
 * given), so `./model > run.csv` and pipes work; the summary, the
 * realtime statistics and every message go to stderr.  The exit status
 * says who is to blame: 1 for a failure at run time (a file, the
 * solver, --check-finite, --stop-on-overrun), 2 for a bad command line,
 * 3 for a descriptor that blockc got wrong, 128 + the signal for a run
 * that SIGINT (130) or SIGTERM (143) stopped.  A failed or stopped run
 * may leave a partial trace behind, ending with a whole row, but never
 * exits 0 with one.
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "brt.h"

void
brt_summary(FILE *f, const brt_Model *m, const brt_Options *o,
            const brt_Stats *st, const char *dest, const char *extra)
{
	char a[32], b[32], c[32], d[32];

	if (o->method == BRT_CVODE)
		fprintf(f, "%s: cvode, rtol %s, atol %s, %lld steps of %s "
		        "to t = %s (internal steps %ld, right-hand sides %ld, "
		        "restarts %ld, zero crossings %ld); %lld rows to %s%s\n",
		        m->name,
		        brt_fmtnum(a, sizeof a, o->rtol),
		        brt_fmtnum(b, sizeof b, o->atol), st->steps,
		        brt_fmtnum(c, sizeof c, o->step), brt_fmtnum(d, sizeof d,
		        o->stop), st->cv_steps, st->cv_rhs, st->cv_reinits,
		        st->cv_roots, st->rows, dest, extra);
	else
		fprintf(f, "%s: %s, %lld steps of %s to t = %s; %lld rows "
		        "to %s%s\n", m->name, brt_method_name(o->method),
		        st->steps, brt_fmtnum(a, sizeof a, o->step),
		        brt_fmtnum(b, sizeof b, o->stop), st->rows, dest, extra);
	if (o->realtime)
		brt_pacer_report(f, m, &st->pace);
}

int
brt_main(const brt_Model *m, int argc, char **argv)
{
	brt_Options o;
	brt_Input input, *in = NULL;
	brt_Trace tr;
	brt_ToFiles tf;
	brt_Stats st;
	void *p;
	int rc, rc2;

	if ((rc = brt_check_model(m)) != BRT_OK)
		return rc;
	brt_signals_install();
	if (!(p = brt_alloc(m, m->sizeof_params)))
		return BRT_EFAIL;
	m->default_params(p);
	brt_options_default(&o, m);
	if ((rc = brt_parse_args(&o, m, p, argc, argv)) != BRT_OK)
		goto out;
	if (o.help) {
		brt_usage(stdout, m, &o, p);
		if (fflush(stdout) == EOF || ferror(stdout)) {
			brt_error(m, "cannot write the help: %s", strerror(errno));
			rc = BRT_EFAIL;
		}
		goto out;
	}
	if (o.input) {
		if ((rc = brt_input_read(&input, m, o.input, o.interp)) != BRT_OK)
			goto out;
		in = &input;
	}
	/* the ToFile blocks' files first: a bad path fails before the run */
	if ((rc = brt_tofiles_open(&tf, m, &o)) != BRT_OK)
		goto out;
	o.tofiles = m->ntofiles ? &tf : NULL;
	rc = brt_trace_open(&tr, m, &o);
	if (rc == BRT_OK)
		rc = brt_simulate(m, &o, p, in, brt_trace_row, &tr, &st);
	rc2 = brt_trace_close(&tr);
	if (rc == BRT_OK)
		rc = rc2;
	rc2 = brt_tofiles_close(&tf);
	if (rc == BRT_OK)
		rc = rc2;
	if (rc == BRT_OK && !o.quiet)
		brt_summary(stderr, m, &o, &st, tr.path, "");
out:
	if (in)
		brt_input_free(in);
	free(p);
	return rc;
}
