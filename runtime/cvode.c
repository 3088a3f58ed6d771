/*
 * cvode.c - the reference run: the model's derivatives integrated by
 * SUNDIALS CVODE (BDF, Newton iteration with a dense direct solver and a
 * difference-quotient Jacobian) at tight tolerances, with rows written on
 * the same grid t_k as a fixed-step run, so the two traces line up.
 *
 * CVODE assumes a smooth right-hand side; a Step block or a held input
 * breaks that at known times.  So the run is cut into pieces at those
 * times (m->events() and the input rows) and at every major time: CVode
 * is called with its stop time set to the piece's end, so it never
 * integrates past it, and CVodeReInit restarts it after each
 * discontinuity (the state is continuous, only its derivative jumps).
 * The one non-obvious choice: within a piece that ends at a discontinuity
 * t_e, the right-hand side is evaluated at min(t, the double just below
 * t_e).  CVODE evaluates it at the piece's very end, where a Step block's
 * "t < time ? before : after" would already give the value after the
 * jump; the step landing on t_e would then integrate the wrong slope and
 * the error test would have to cut it down to make up for it.
 *
 * The inputs a right-hand side evaluation sees are their values at its
 * own time, with rate 0.  After each major time m->project() clamps the
 * states (limited integrators); if that changes them, CVODE restarts from
 * the clamped state.  Faults stop the run at a major time as in
 * simulate.c (--check-finite, SIGINT, SIGTERM).  Reference: Hindmarsh et al., "SUNDIALS: Suite of
 * nonlinear and differential/algebraic equation solvers", ACM TOMS 31(3),
 * 2005; the CVODE 6.4 user guide.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "brt.h"

typedef struct {
	const brt_Model *m;
	const void *p;
	brt_Input *in;
	void *x, *dx, *u;     /* scratch structs for the right-hand side */
	double next;          /* the next discontinuity, INFINITY if none */
	double left;          /* the largest double below next */
	long nrhs;
	char msg[512];        /* CVODE's last error message */
} Rhs;

typedef struct {
	Rhs r;
	const brt_Options *o;
	SUNContext sun;
	N_Vector y;
	SUNMatrix A;
	SUNLinearSolver ls;
	void *mem;            /* NULL when the model has no states */
	int live;             /* CVodeInit succeeded */
	double *tmp;          /* nx doubles, for projection */
	size_t mstart, mlen;  /* the memory past the step counter, in bytes */
	unsigned char *mem0;  /* its copy before an update */
	double t;             /* where the integration stands */
	double h;
	long steps;           /* CVODE steps before the last (re)init */
	long reinits;
	long roots;           /* zero crossings located */
} Cv;

static void
scatter(const brt_Model *m, const double *v, void *x)
{
	int i;

	for (i = 0; i < m->nstates; i++) {
		const brt_Field *f = &m->state_fields[i];
		memcpy(BRT_AT(x, f->offset), v, (size_t)f->width * sizeof *v);
		v += f->width;
	}
}

static void
gather(const brt_Model *m, const void *x, double *v)
{
	int i;

	for (i = 0; i < m->nstates; i++) {
		const brt_Field *f = &m->state_fields[i];
		memcpy(v, BRT_CAT(x, f->offset), (size_t)f->width * sizeof *v);
		v += f->width;
	}
}

static int
rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *data)
{
	Rhs *r = data;

	if (t >= r->next)
		t = r->left;
	scatter(r->m, N_VGetArrayPointer(y), r->x);
	brt_input_fill(r->in, r->m, t, 0, r->u);
	r->m->derivatives(t, r->x, r->u, r->p, r->dx);
	gather(r->m, r->dx, N_VGetArrayPointer(ydot));
	r->nrhs++;
	return 0;
}

/* The model's zero-crossing surfaces, for CVODE's root finding; the
 * time is moved off a known discontinuity as in rhs(). */
static int
zcfn(sunrealtype t, N_Vector y, sunrealtype *g, void *data)
{
	Rhs *r = data;

	if (t >= r->next)
		t = r->left;
	scatter(r->m, N_VGetArrayPointer(y), r->x);
	brt_input_fill(r->in, r->m, t, 0, r->u);
	r->m->zcross(t, r->x, r->u, r->p, g);
	return 0;
}

/* CVODE's messages: warnings are passed on, errors kept for the note
 * that follows our own error line. */
static void
errfn(int code, const char *module, const char *function, char *msg,
      void *data)
{
	Rhs *r = data;

	(void)module;
	if (code == CV_WARNING)
		brt_warning(r->m, "cvode: %s: %s", function, msg);
	else
		snprintf(r->msg, sizeof r->msg, "%s: %s", function, msg);
}

/* Reports that CVODE call `what` returned flag; returns BRT_EFAIL. */
static int
cvfail(Cv *c, const char *what, int flag, double target)
{
	char *name = CVodeGetReturnFlagName(flag), a[32], b[32];
	sunrealtype tcur = c->t;

	if (strcmp(what, "CVode") == 0) {
		CVodeGetCurrentTime(c->mem, &tcur);
		brt_error(c->r.m, "cvode failed at t = %s on the way to %s: %s",
		          brt_fmtnum(a, sizeof a, tcur),
		          brt_fmtnum(b, sizeof b, target), name ? name : "?");
	} else
		brt_error(c->r.m, "cvode: %s failed: %s", what, name ? name : "?");
	if (c->r.msg[0])
		brt_note(c->r.m, "cvode: %s", c->r.msg);
	free(name);
	return BRT_EFAIL;
}

/* How close two times must be to count as one. */
static double
tiny(const Cv *c, double t)
{
	return 1e-9 * c->h + 16 * DBL_EPSILON * fabs(t);
}

static int
cmpdouble(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/* Collects the times in (0, stop) where the right-hand side may jump:
 * m->events() and, with an input file, its rows; sorted, with times that
 * tiny() cannot tell apart merged.  Sets *evp to a malloc'd array and
 * returns its length, or -1 when out of memory (after reporting). */
static long
discontinuities(Cv *c, const brt_Grid *g, double **evp)
{
	const brt_Model *m = c->r.m;
	double small[64], *ev;
	long n = 0, nin = c->r.in ? c->r.in->nrows : 0, i, k;

	if (m->events)
		n = m->events(c->r.p, small, 64);
	if (n < 0)
		n = 0;
	ev = malloc((size_t)(n + nin + 1) * sizeof *ev);
	if (!ev) {
		brt_error(m, "out of memory");
		return -1;
	}
	if (n > 64)
		n = m->events(c->r.p, ev, (int)n);
	else
		memcpy(ev, small, (size_t)n * sizeof *ev);
	for (i = 0; i < nin; i++)
		ev[n + i] = c->r.in->time[i];
	n += nin;
	qsort(ev, (size_t)n, sizeof *ev, cmpdouble);
	for (i = k = 0; i < n; i++) {
		if (!(ev[i] > tiny(c, 0)) || !(ev[i] < g->stop - tiny(c, g->stop)))
			continue;
		if (k > 0 && ev[i] - ev[k - 1] <= tiny(c, ev[i]))
			continue;
		ev[k++] = ev[i];
	}
	*evp = ev;
	return k;
}

/* Restarts CVODE at c->t from the state in c->y. */
static int
reinit(Cv *c)
{
	long nst = 0;
	int flag;

	if (!c->mem)
		return BRT_OK;
	CVodeGetNumSteps(c->mem, &nst);
	c->steps += nst;
	c->reinits++;
	if ((flag = CVodeReInit(c->mem, c->t, c->y)) < 0)
		return cvfail(c, "CVodeReInit", flag, c->t);
	return BRT_OK;
}

static int project(Cv *c, int clamp);

/* At a zero crossing that CVODE located at c->t, between major times:
 * the memory of the blocks that switch there (m->zc_update: a Relay's
 * state, an Integrator's reset) and the limits, then a restart, since
 * the right-hand side changes there. */
static int
crossing(Cv *c)
{
	const brt_Model *m = c->r.m;
	int rc;

	c->roots++;
	if ((rc = project(c, 1)) != BRT_OK)
		return rc;
	if (m->zc_update) {
		double *y = N_VGetArrayPointer(c->y);
		brt_input_fill(c->r.in, m, c->t, 0, c->r.u);
		m->zc_update(c->t, c->r.x, c->r.u, c->r.p);
		gather(m, c->r.x, y);   /* a reset sets states */
	}
	return reinit(c);
}

/* Integrates from c->t to exactly target, whose right-hand side jumps at
 * `next` (INFINITY: nowhere ahead), stopping at every zero crossing on
 * the way.  Returns BRT_OK or BRT_EFAIL. */
static int
advance(Cv *c, double target, double next)
{
	sunrealtype tret;
	int flag, rc;

	if (!c->mem || target - c->t <= tiny(c, target))
		return BRT_OK;
	c->r.next = next;
	c->r.left = nextafter(next, -INFINITY);
	c->r.msg[0] = '\0';
	if ((flag = CVodeSetStopTime(c->mem, target)) < 0)
		return cvfail(c, "CVodeSetStopTime", flag, target);
	for (;;) {
		flag = CVode(c->mem, target, c->y, &tret, CV_NORMAL);
		if (flag < 0)
			return cvfail(c, "CVode", flag, target);
		if (flag != CV_ROOT_RETURN || target - tret <= tiny(c, target))
			break;
		/* a crossing on the way: the major time's update at target
		 * sees one that falls on it */
		c->t = tret;
		if ((rc = crossing(c)) != BRT_OK)
			return rc;
		if ((flag = CVodeSetStopTime(c->mem, target)) < 0)
			return cvfail(c, "CVodeSetStopTime", flag, target);
	}
	c->t = target;
	return BRT_OK;
}

/* Leaves the state at the current time in c->r.x, projected if `clamp`
 * is set; restarts CVODE if the projection moved it. */
static int
project(Cv *c, int clamp)
{
	const brt_Model *m = c->r.m;
	double *y = c->mem ? N_VGetArrayPointer(c->y) : c->tmp;
	int i, moved = 0;

	scatter(m, y, c->r.x);
	if (!clamp || !m->project)
		return BRT_OK;
	m->project(c->r.x, c->r.p);
	gather(m, c->r.x, c->tmp);
	for (i = 0; i < m->nx; i++)
		if (c->tmp[i] != y[i]) {
			y[i] = c->tmp[i];
			moved = 1;
		}
	return moved ? reinit(c) : BRT_OK;
}

/* Where the memory of a model with an update lies in its States struct:
 * after the continuous states and the step counter (tick_). */
static void
memory_span(const brt_Model *m, size_t *start, size_t *len)
{
	size_t s = 0;
	int i;

	for (i = 0; i < m->nstates; i++) {
		const brt_Field *f = &m->state_fields[i];
		size_t end = f->offset + (size_t)f->width * sizeof(double);
		if (end > s)
			s = end;
	}
	s += sizeof(double);
	*start = s;
	*len = m->sizeof_states > s ? m->sizeof_states - s : 0;
}

/* The model's major-step update at tk (its discrete blocks' hits, held
 * outputs): what a fixed-step step() does before integrating.  When the
 * update changed the memory, the right-hand side jumps, so CVODE
 * restarts. */
static int
update(Cv *c, double tk)
{
	unsigned char *x = (unsigned char *)c->r.x + c->mstart;

	memcpy(c->mem0, x, c->mlen);
	c->r.m->update(tk, c->r.x, c->r.u, c->r.p);
	return memcmp(c->mem0, x, c->mlen) != 0 ? reinit(c) : BRT_OK;
}

/* Creates the CVODE solver for the state in c->r.x at t = 0. */
static int
setup(Cv *c)
{
	const brt_Model *m = c->r.m;
	sunindextype nx = m->nx;
	int flag;

	if (SUNContext_Create(NULL, &c->sun) != 0) {
		c->sun = NULL;
		brt_error(m, "cvode: cannot create a SUNDIALS context");
		return BRT_EFAIL;
	}
	c->y = N_VNew_Serial(nx, c->sun);
	c->A = SUNDenseMatrix(nx, nx, c->sun);
	c->mem = CVodeCreate(CV_BDF, c->sun);
	c->ls = c->y && c->A ? SUNLinSol_Dense(c->y, c->A, c->sun) : NULL;
	if (!c->y || !c->A || !c->mem || !c->ls) {
		brt_error(m, "cvode: cannot allocate the solver for %d states",
		          m->nx);
		return BRT_EFAIL;
	}
	gather(m, c->r.x, N_VGetArrayPointer(c->y));
	if ((flag = CVodeSetErrHandlerFn(c->mem, errfn, &c->r)) < 0)
		return cvfail(c, "CVodeSetErrHandlerFn", flag, 0);
	if ((flag = CVodeInit(c->mem, rhs, 0.0, c->y)) < 0)
		return cvfail(c, "CVodeInit", flag, 0);
	c->live = 1;
	if ((flag = CVodeSetUserData(c->mem, &c->r)) < 0)
		return cvfail(c, "CVodeSetUserData", flag, 0);
	if ((flag = CVodeSStolerances(c->mem, c->o->rtol, c->o->atol)) < 0)
		return cvfail(c, "CVodeSStolerances", flag, 0);
	if ((flag = CVodeSetLinearSolver(c->mem, c->ls, c->A)) < 0)
		return cvfail(c, "CVodeSetLinearSolver", flag, 0);
	if ((flag = CVodeSetMaxNumSteps(c->mem, 1000000)) < 0)
		return cvfail(c, "CVodeSetMaxNumSteps", flag, 0);
	if (m->nzc > 0 && m->zcross &&
	    (flag = CVodeRootInit(c->mem, m->nzc, zcfn)) < 0)
		return cvfail(c, "CVodeRootInit", flag, 0);
	return BRT_OK;
}

int
brt_cvode(const brt_Model *m, const brt_Options *o, const void *p,
          brt_Input *in, brt_RowFn row, void *ctx, brt_Stats *st)
{
	brt_Stats dummy;
	brt_Grid g;
	Cv c;
	double *ev = NULL, tk;
	void *y = NULL;
	long nev = 0, e = 0, nst = 0;
	long long k;
	int rc = BRT_EFAIL, stop;

	if (!st)
		st = &dummy;
	memset(st, 0, sizeof *st);
	memset(&c, 0, sizeof c);
	if (o->realtime) {
		brt_error(m, "--realtime works with the fixed-step solvers only");
		return BRT_EUSAGE;
	}
	if (brt_grid_init(&g, o->step, o->stop) < 0 || o->decimate < 1) {
		brt_error(m, "bad grid: step %g, stop %g, decimate %lld", o->step,
		          o->stop, o->decimate);
		return BRT_EUSAGE;
	}
	c.r.m = m;
	c.r.p = p;
	c.r.in = in;
	c.r.next = INFINITY;
	c.o = o;
	c.h = g.h;
	c.r.x = brt_alloc(m, m->sizeof_states);
	c.r.dx = brt_alloc(m, m->sizeof_states);
	c.r.u = brt_alloc(m, m->sizeof_inputs);
	c.tmp = brt_alloc(m, (size_t)m->nx * sizeof *c.tmp);
	memory_span(m, &c.mstart, &c.mlen);
	c.mem0 = brt_alloc(m, c.mlen + 1);
	y = brt_alloc(m, m->sizeof_outputs);
	if (!c.r.x || !c.r.dx || !c.r.u || !c.tmp || !c.mem0 || !y)
		goto out;
	if ((nev = discontinuities(&c, &g, &ev)) < 0)
		goto out;
	m->init(c.r.x, p);
	gather(m, c.r.x, c.tmp);
	if (m->nx > 0 && (rc = setup(&c)) != BRT_OK)
		goto out;

	for (k = 0;; k++) {
		tk = brt_grid_time(&g, k);
		if (k > 0) {
			while (e < nev && ev[e] < tk - tiny(&c, tk)) {
				if ((rc = advance(&c, ev[e], ev[e])) != BRT_OK)
					goto out;
				e++;
				if ((rc = reinit(&c)) != BRT_OK)
					goto out;
			}
			if ((rc = advance(&c, tk, e < nev ? ev[e] : INFINITY))
			    != BRT_OK)
				goto out;
			if (e < nev && ev[e] <= tk + tiny(&c, tk)) {
				e++;
				if ((rc = reinit(&c)) != BRT_OK)
					goto out;
			}
			st->steps++;
		}
		/* like a fixed-step run: projected after each step, not at 0 */
		if ((rc = project(&c, k > 0)) != BRT_OK)
			goto out;
		brt_input_fill(in, m, tk, 0, c.r.u);
		m->outputs(tk, c.r.x, c.r.u, p, y);
		if (o->check_finite
		 && (rc = brt_check_finite(m, tk, c.r.x, y)) != BRT_OK)
			goto out;
		stop = m->nstops ? brt_stop_hit(m, y) : 0;
		if (brt_grid_row(&g, k, o->decimate) || stop) {
			if ((rc = row(ctx, tk, c.r.x, y)) != BRT_OK)
				goto out;
			st->rows++;
		}
		if (o->tofiles && (rc = brt_tofiles_row(o->tofiles, k,
		                   k == g.n || stop, tk, y)) != BRT_OK)
			goto out;
		if (stop) {
			brt_stop_note(m, stop, tk);
			break;
		}
		if (k == g.n)
			break;
		if ((rc = brt_step_done(m, tk)) != BRT_OK)
			goto out;
		if (m->update && (rc = update(&c, tk)) != BRT_OK)
			goto out;
	}
	rc = BRT_OK;
	if (m->ndisplays)
		brt_display(m, y);
out:
	if (c.live) {
		CVodeGetNumSteps(c.mem, &nst);
		st->cv_steps = c.steps + nst;
	}
	st->cv_rhs = c.r.nrhs;
	st->cv_reinits = c.reinits;
	st->cv_roots = c.roots;
	if (c.mem)
		CVodeFree(&c.mem);
	if (c.ls)
		SUNLinSolFree(c.ls);
	if (c.A)
		SUNMatDestroy(c.A);
	if (c.y)
		N_VDestroy(c.y);
	if (c.sun)
		SUNContext_Free(&c.sun);
	free(ev);
	free(c.r.x);
	free(c.r.dx);
	free(c.r.u);
	free(c.tmp);
	free(c.mem0);
	free(y);
	return rc;
}
