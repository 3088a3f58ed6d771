/*
 * simulate.c - the output grid, and the fixed-step loop that walks it.
 *
 * The major times are t_k = k*h, each one a single multiplication: adding
 * h up would drift (0.1 added ten times is not 1), and a trace's time
 * column must not depend on how long the run has been going.  The step
 * count is floor(stop/h + 1e-9), so a stop time that is a whole number of
 * steps but does not divide exactly in binary (0.3/0.1 = 2.9999999999999996)
 * still gets its last step; if the whole steps end more than 1e-12*stop
 * short of stop, one shorter step lands on it.  The last major time is
 * stop itself, never k*h rounded past it.
 *
 * At each major time the loop sets the inputs (value at t, slope of the
 * input segment), computes the outputs, hands a row on when the
 * decimation says so, then advances the states by one step of the
 * model's own fixed-step method.  Everything the loop touches is
 * allocated before it starts.
 *
 * Faults end the loop at a major time, never inside a row: with
 * --check-finite a NaN or Inf in a state or an output stops it before
 * the row at that time is handed on; a caught SIGINT or SIGTERM stops it
 * after the row; with --stop-on-overrun so does a step that ends after
 * its wall-clock deadline.  The caller then closes the trace, which so
 * ends with a whole row.  A StopSimulation block whose input is nonzero
 * at a major time ends the run after that time's row, with status 0.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "brt.h"

int
brt_grid_init(brt_Grid *g, double h, double stop)
{
	double whole;

	if (!(h > 0) || !(stop >= 0) || !isfinite(h) || !isfinite(stop))
		return -1;
	whole = floor(stop / h + 1e-9);
	if (whole > 1e15)
		return -1;
	g->h = h;
	g->stop = stop;
	g->n = (long long)whole;
	if ((double)g->n * h < stop - 1e-12 * stop)
		g->n++;
	return 0;
}

double
brt_grid_time(const brt_Grid *g, long long k)
{
	return k >= g->n ? g->stop : (double)k * g->h;
}

double
brt_grid_step(const brt_Grid *g, long long k)
{
	return k + 1 < g->n ? g->h : g->stop - brt_grid_time(g, k);
}

int
brt_grid_row(const brt_Grid *g, long long k, long long decimate)
{
	return k == g->n || k % decimate == 0;
}

/* "NaN", "inf" or "-inf": how a message names a value that is not
 * finite. */
static const char *
nonfinite(double v)
{
	return isnan(v) ? "NaN" : v > 0 ? "inf" : "-inf";
}

/* If the n fields of f in struct s are finite, returns 1; otherwise
 * reports the first value that is not, as "<what> name[e]", and returns
 * 0. */
static int
fields_finite(const brt_Model *m, const char *what, const brt_Field *f,
              int n, const void *s, double t)
{
	char idx[32], tb[32];
	int i, e;

	for (i = 0; i < n; i++) {
		const double *v = BRT_CAT(s, f[i].offset);
		for (e = 0; e < f[i].width; e++) {
			if (isfinite(v[e]))
				continue;
			idx[0] = '\0';
			if (f[i].width > 1)
				snprintf(idx, sizeof idx, "[%d]", e + 1);
			brt_error(m, "%s %s%s is %s at t = %s", what, f[i].name,
			          idx, nonfinite(v[e]),
			          brt_fmtnum(tb, sizeof tb, t));
			if (f[i].block && *f[i].block
			 && strcmp(f[i].block, f[i].name) != 0)
				brt_note(m, "%s %s belongs to block '%s'", what,
				         f[i].name, f[i].block);
			if (t > 0)
				brt_note(m, "--check-finite stopped the run; the "
				         "trace ends with the row before t = %s", tb);
			else
				brt_note(m, "--check-finite stopped the run; the "
				         "trace has its header only");
			return 0;
		}
	}
	return 1;
}

int
brt_check_finite(const brt_Model *m, double t, const void *x, const void *y)
{
	if (!fields_finite(m, "state", m->state_fields, m->nstates, x, t)
	 || !fields_finite(m, "output", m->output_fields, m->noutputs, y, t))
		return BRT_EFAIL;
	return BRT_OK;
}

int
brt_step_done(const brt_Model *m, double t)
{
	char tb[32];
	int sig = brt_signal_caught();

	if (!sig)
		return BRT_OK;
	fprintf(stderr, "%s: interrupted at t = %s: the trace ends at the "
	        "last complete step\n", m->name, brt_fmtnum(tb, sizeof tb, t));
	return BRT_ESIGNAL + sig;
}

int
brt_stop_hit(const brt_Model *m, const void *y)
{
	int i, e;

	for (i = 0; i < m->nstops; i++) {
		const double *v = BRT_CAT(y, m->stop_fields[i].offset);
		for (e = 0; e < m->stop_fields[i].width; e++)
			if (v[e] != 0 || isnan(v[e]))
				return i + 1;
	}
	return 0;
}

void
brt_stop_note(const brt_Model *m, int which, double t)
{
	char tb[32];

	fprintf(stderr, "%s: stopped by StopSimulation '%s' at t = %s\n",
	        m->name, m->stop_fields[which - 1].block,
	        brt_fmtnum(tb, sizeof tb, t));
}

void
brt_display(const brt_Model *m, const void *y)
{
	char b[BRT_DTOA_SIZE];
	int i, e;

	for (i = 0; i < m->ndisplays; i++) {
		const double *v = BRT_CAT(y, m->display_fields[i].offset);
		fprintf(stderr, "%s =", m->display_fields[i].name);
		for (e = 0; e < m->display_fields[i].width; e++) {
			brt_dtoa(b, v[e]);
			fprintf(stderr, " %s", b);
		}
		fputc('\n', stderr);
	}
}

/* Reports the overrun of step k + 1, from t_k to t_{k+1}, under
 * --stop-on-overrun; returns BRT_EFAIL. */
static int
overrun(const brt_Model *m, const brt_Grid *g, long long k,
        const brt_Pacer *pc)
{
	char a[32], b[32];

	brt_error(m, "realtime overrun: step %lld (t = %s to %s) ended %.1f us "
	          "after its deadline (--stop-on-overrun)", k + 1,
	          brt_fmtnum(a, sizeof a, brt_grid_time(g, k)),
	          brt_fmtnum(b, sizeof b, brt_grid_time(g, k + 1)),
	          pc->last * 1e6);
	return BRT_EFAIL;
}

int
brt_simulate(const brt_Model *m, const brt_Options *o, const void *p,
             brt_Input *in, brt_RowFn row, void *ctx, brt_Stats *st)
{
	brt_Stats dummy;
	brt_Grid g;
	void *x, *u, *y;
	long long k;
	double t;
	int rc = BRT_OK;

	if (!st)
		st = &dummy;
	memset(st, 0, sizeof *st);
	if (o->method == BRT_CVODE)
		return brt_cvode(m, o, p, in, row, ctx, st);
	if (o->method < 0 || o->method >= BRT_NMETHODS) {
		brt_error(m, "internal error: no fixed-step method %d", o->method);
		return BRT_EINTERNAL;
	}
	if (brt_grid_init(&g, o->step, o->stop) < 0 || o->decimate < 1) {
		brt_error(m, "bad grid: step %g, stop %g, decimate %lld", o->step,
		          o->stop, o->decimate);
		return BRT_EUSAGE;
	}
	x = brt_alloc(m, m->sizeof_states);
	u = brt_alloc(m, m->sizeof_inputs);
	y = brt_alloc(m, m->sizeof_outputs);
	if (!x || !u || !y) {
		rc = BRT_EFAIL;
		goto out;
	}
	m->init(x, p);
	if (o->realtime)
		brt_pacer_start(&st->pace);
	for (k = 0;; k++) {
		int write = brt_grid_row(&g, k, o->decimate), stop = 0;
		t = brt_grid_time(&g, k);
		brt_input_fill(in, m, t, 1, u);
		/* the outputs only where something reads them: a row of the
		 * trace, the check of finite values, a StopSimulation, a
		 * ToFile (a step never does) */
		if (write || o->check_finite || m->nstops || o->tofiles)
			m->outputs(t, x, u, p, y);
		if (o->check_finite
		 && (rc = brt_check_finite(m, t, x, y)) != BRT_OK)
			break;
		if (m->nstops && (stop = brt_stop_hit(m, y)) != 0)
			write = 1;
		if (write) {
			if ((rc = row(ctx, t, x, y)) != BRT_OK)
				break;
			st->rows++;
		}
		if (o->tofiles && (rc = brt_tofiles_row(o->tofiles, k,
		                   k == g.n || stop, t, y)) != BRT_OK)
			break;
		if (stop) {
			brt_stop_note(m, stop, t);
			break;
		}
		if (k == g.n || (rc = brt_step_done(m, t)) != BRT_OK)
			break;
		m->step((brt_Method)o->method, t, brt_grid_step(&g, k), x, u, p);
		st->steps++;
		if (o->realtime
		 && brt_pacer_wait(&st->pace, brt_grid_time(&g, k + 1))
		 && o->stop_on_overrun) {
			rc = overrun(m, &g, k, &st->pace);
			break;
		}
	}
	if (rc == BRT_OK && m->ndisplays)
		brt_display(m, y);
out:
	free(x);
	free(u);
	free(y);
	return rc;
}
