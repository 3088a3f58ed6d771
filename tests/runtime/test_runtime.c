/*
 * test_runtime.c - unit tests of the runtime (brt), on the hand-written
 * oscillator of osc.c.
 *
 * The references are independent of the code under test: the grid is
 * checked against times worked out by hand, the solvers against the
 * closed-form solution of the damped oscillator under piecewise linear
 * forcing (exact() below), the trace against its own file read back, and
 * the diagnostics against their exact text and line numbers.
 */
#define _POSIX_C_SOURCE 200809L
#include <check.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifdef BRT_HAVE_MATIO
#include <matio.h>
#endif

#include "brt.h"
#include "osc.h"

#ifndef TEST_DIR
#define TEST_DIR "."
#endif

/* ---- helpers ------------------------------------------------------------ */

/* The rows of a run, as a brt_RowFn collects them. */
typedef struct {
	long n, cap;
	double *t;
	osc_States *x;
	osc_Outputs *y;
} Rows;

static int
collect(void *ctx, double t, const void *x, const void *y)
{
	Rows *r = ctx;

	if (r->n == r->cap) {
		r->cap = r->cap ? 2 * r->cap : 1024;
		r->t = realloc(r->t, (size_t)r->cap * sizeof *r->t);
		r->x = realloc(r->x, (size_t)r->cap * sizeof *r->x);
		r->y = realloc(r->y, (size_t)r->cap * sizeof *r->y);
		ck_assert(r->t && r->x && r->y);
	}
	r->t[r->n] = t;
	r->x[r->n] = *(const osc_States *)x;
	r->y[r->n] = *(const osc_Outputs *)y;
	r->n++;
	return BRT_OK;
}

static void
rows_free(Rows *r)
{
	free(r->t);
	free(r->x);
	free(r->y);
	memset(r, 0, sizeof *r);
}

/* Runs osc as brt_main would, with command-line arguments args (NULL
 * ended, no argv[0]), collecting rows into r and the parameters into p. */
static int
run_args(Rows *r, osc_Params *p, brt_Stats *st, const char *const *args)
{
	char *argv[64];
	brt_Options o;
	brt_Input in, *inp = NULL;
	int argc = 0, rc;

	argv[argc++] = "osc";
	while (*args)
		argv[argc++] = (char *)*args++;
	memset(r, 0, sizeof *r);
	osc_default_params(p);
	brt_options_default(&o, &osc_model);
	if ((rc = brt_parse_args(&o, &osc_model, p, argc, argv)) != BRT_OK)
		return rc;
	if (o.input) {
		rc = brt_input_read(&in, &osc_model, o.input, o.interp);
		if (rc != BRT_OK)
			return rc;
		inp = &in;
	}
	rc = brt_simulate(&osc_model, &o, p, inp, collect, r, st);
	if (inp)
		brt_input_free(inp);
	return rc;
}

#define RUN(r, p, st, ...) run_args(r, p, st, (const char *[]){ __VA_ARGS__, NULL })

/* Writes text to file `name` in the test directory (the current one, see
 * main()) and returns name. */
static const char *
write_file(const char *name, const char *text)
{
	FILE *f = fopen(name, "w");

	ck_assert_msg(f != NULL, "cannot create %s", name);
	fputs(text, f);
	ck_assert_int_eq(fclose(f), 0);
	return name;
}

/* Redirects file descriptor fd (1 or 2) into a temporary file until
 * cap_end(), which returns what was written (static buffer per slot). */
typedef struct {
	int fd, saved, tmp;
	char buf[65536];
} Cap;

static void
cap_begin(Cap *c, int fd)
{
	char path[] = "/tmp/brt_capXXXXXX";

	fflush(stdout);
	fflush(stderr);
	c->fd = fd;
	c->tmp = mkstemp(path);
	ck_assert(c->tmp >= 0);
	unlink(path);
	c->saved = dup(fd);
	dup2(c->tmp, fd);
}

static const char *
cap_end(Cap *c)
{
	ssize_t n;

	fflush(stdout);
	fflush(stderr);
	dup2(c->saved, c->fd);
	close(c->saved);
	lseek(c->tmp, 0, SEEK_SET);
	n = read(c->tmp, c->buf, sizeof c->buf - 1);
	c->buf[n > 0 ? n : 0] = '\0';
	close(c->tmp);
	return c->buf;
}

/* ---- the exact solution ------------------------------------------------- */

/* From time t on, the force is f0 + f1*t (u plus the kick). */
typedef struct {
	double t, f0, f1;
} Seg;

/* Advances the oscillator's state (x, v, area) from ts to te under force
 * f0 + f1*t: particular solution (f0 + f1 t)/w^2 - 2 zeta f1/w^3 plus
 * the underdamped homogeneous solution; the area integrates both, using
 * w^2 y = -(y'' + 2 zeta w y') for the homogeneous part. */
static void
propagate(const osc_Params *p, double f0, double f1, double ts, double te,
          double *x, double *v, double *area)
{
	double w = p->w, s = p->zeta * p->w, wd = w * sqrt(1 - p->zeta * p->zeta);
	double tau = te - ts, xps = (f0 + f1 * ts) / (w * w)
	             - 2 * p->zeta * f1 / (w * w * w);
	double xpe = xps + f1 * tau / (w * w), vp = f1 / (w * w);
	double y0 = *x - xps, yd0 = *v - vp, e = exp(-s * tau);
	double c = cos(wd * tau), sn = sin(wd * tau);
	double y = e * (y0 * c + (yd0 + s * y0) / wd * sn);
	double yd = e * (yd0 * c - (w * w * y0 + s * yd0) / wd * sn);
	double iy = -((yd - yd0) + 2 * s * (y - y0)) / (w * w);
	double ixp = (f0 * tau + f1 * (te * te - ts * ts) / 2) / (w * w)
	             - 2 * p->zeta * f1 * tau / (w * w * w);

	*x = xpe + y;
	*v = vp + yd;
	*area += ixp + iy;
}

/* The exact state at t under the n force segments seg (seg[0].t = 0). */
static void
exact(const osc_Params *p, const Seg *seg, int n, double t, double st[3])
{
	double x = p->x0[0], v = p->x0[1], a = 0, te;
	int i;

	for (i = 0; i < n && seg[i].t < t; i++) {
		te = i + 1 < n && seg[i + 1].t < t ? seg[i + 1].t : t;
		propagate(p, seg[i].f0, seg[i].f1, seg[i].t, te, &x, &v, &a);
	}
	st[0] = x;
	st[1] = v;
	st[2] = a;
}

/* The largest error of the rows' states against exact(). */
static double
max_error(const Rows *r, const osc_Params *p, const Seg *seg, int n)
{
	double e = 0, ref[3];
	long i;

	for (i = 0; i < r->n; i++) {
		exact(p, seg, n, r->t[i], ref);
		e = fmax(e, fabs(r->x[i].plant[0] - ref[0]));
		e = fmax(e, fabs(r->x[i].plant[1] - ref[1]));
		e = fmax(e, fabs(r->x[i].area - ref[2]));
	}
	return e;
}

/* The default model: at rest until the kick of 2 at t = 1. */
static const Seg kicked[] = { { 0, 0, 0 }, { 1, 2, 0 } };
static const Seg free_[] = { { 0, 0, 0 } };

/* ---- the grid ----------------------------------------------------------- */

START_TEST(grid_whole_steps)
{
	brt_Grid g;
	long long k;

	ck_assert_int_eq(brt_grid_init(&g, 0.1, 1), 0);
	ck_assert_int_eq(g.n, 10);
	for (k = 0; k < 10; k++)
		ck_assert(brt_grid_time(&g, k) == (double)k * 0.1);
	ck_assert(brt_grid_time(&g, 10) == 1.0);
	ck_assert(brt_grid_step(&g, 3) == 0.1);
}
END_TEST

START_TEST(grid_rounding)
{
	brt_Grid g;

	/* 0.3/0.1 is 2.9999999999999996: still three steps, ending on 0.3 */
	ck_assert_int_eq(brt_grid_init(&g, 0.1, 0.3), 0);
	ck_assert_int_eq(g.n, 3);
	ck_assert(brt_grid_time(&g, 3) == 0.3);
	ck_assert(brt_grid_time(&g, 2) == 0.2);
	/* 1e-13 over the last whole step is below 1e-12*stop: no extra step */
	ck_assert_int_eq(brt_grid_init(&g, 0.1, 1 + 1e-13), 0);
	ck_assert_int_eq(g.n, 10);
	ck_assert(brt_grid_time(&g, 10) == 1 + 1e-13);
}
END_TEST

START_TEST(grid_short_last_step)
{
	brt_Grid g;

	ck_assert_int_eq(brt_grid_init(&g, 0.3, 1), 0);
	ck_assert_int_eq(g.n, 4);
	ck_assert(brt_grid_time(&g, 3) == 3 * 0.3);
	ck_assert(brt_grid_time(&g, 4) == 1.0);
	ck_assert(brt_grid_step(&g, 2) == 0.3);
	ck_assert(brt_grid_step(&g, 3) == 1.0 - 3 * 0.3);
	/* 1e-10 over is more than 1e-12*stop: one tiny step */
	ck_assert_int_eq(brt_grid_init(&g, 0.1, 1 + 1e-10), 0);
	ck_assert_int_eq(g.n, 11);
	/* stop shorter than one step */
	ck_assert_int_eq(brt_grid_init(&g, 0.1, 0.05), 0);
	ck_assert_int_eq(g.n, 1);
	ck_assert(brt_grid_step(&g, 0) == 0.05);
	/* stop 0: only t = 0 */
	ck_assert_int_eq(brt_grid_init(&g, 0.1, 0), 0);
	ck_assert_int_eq(g.n, 0);
	ck_assert(brt_grid_time(&g, 0) == 0);
}
END_TEST

START_TEST(grid_bad)
{
	brt_Grid g;

	ck_assert_int_eq(brt_grid_init(&g, 0, 1), -1);
	ck_assert_int_eq(brt_grid_init(&g, -0.1, 1), -1);
	ck_assert_int_eq(brt_grid_init(&g, 0.1, -1), -1);
	ck_assert_int_eq(brt_grid_init(&g, NAN, 1), -1);
	ck_assert_int_eq(brt_grid_init(&g, 1e-20, 1e5), -1);
}
END_TEST

START_TEST(grid_rows)
{
	brt_Grid g;
	long long k, n = 0;

	brt_grid_init(&g, 0.01, 1);
	for (k = 0; k <= g.n; k++)
		n += brt_grid_row(&g, k, 7);
	/* 0, 7, ..., 98, and the last (100) */
	ck_assert_int_eq(n, 16);
	ck_assert(brt_grid_row(&g, 100, 7));
	ck_assert(!brt_grid_row(&g, 99, 7));
}
END_TEST

START_TEST(simulate_times)
{
	Rows r;
	osc_Params p;
	brt_Stats st;
	long i;

	ck_assert_int_eq(RUN(&r, &p, &st, "--stop", "1", "--step", "0.3"), 0);
	ck_assert_int_eq(r.n, 5);
	ck_assert_int_eq(st.steps, 4);
	for (i = 0; i < 4; i++)
		ck_assert(r.t[i] == (double)i * 0.3);
	ck_assert(r.t[4] == 1.0);
	rows_free(&r);

	/* a long run: k*h, never a sum that drifts */
	ck_assert_int_eq(RUN(&r, &p, &st, "--stop", "100", "--step", "0.01",
	                     "--solver", "euler"), 0);
	ck_assert_int_eq(r.n, 10001);
	for (i = 0; i < r.n - 1; i++)
		ck_assert(r.t[i] == (double)i * 0.01);
	ck_assert(r.t[r.n - 1] == 100.0);
	rows_free(&r);

	ck_assert_int_eq(RUN(&r, &p, &st, "--stop", "0"), 0);
	ck_assert_int_eq(r.n, 1);
	ck_assert(r.t[0] == 0 && r.y[0].pos == 1);
	rows_free(&r);
}
END_TEST

START_TEST(simulate_decimate)
{
	Rows r;
	osc_Params p;
	brt_Stats st;
	long i;

	ck_assert_int_eq(RUN(&r, &p, &st, "--stop", "1", "--step", "0.01",
	                     "--decimate", "7"), 0);
	ck_assert_int_eq(r.n, 16);
	ck_assert_int_eq(st.steps, 100);
	for (i = 0; i < 15; i++)
		ck_assert(r.t[i] == (double)(7 * i) * 0.01);
	ck_assert(r.t[15] == 1.0);
	rows_free(&r);

	/* decimation that divides the steps: no duplicate last row */
	ck_assert_int_eq(RUN(&r, &p, &st, "--stop", "1", "--step", "0.01",
	                     "--decimate", "10"), 0);
	ck_assert_int_eq(r.n, 11);
	rows_free(&r);
}
END_TEST

/* ---- accuracy ----------------------------------------------------------- */

START_TEST(rk4_order)
{
	Rows r;
	osc_Params p;
	double e1, e2, e3;

	ck_assert_int_eq(RUN(&r, &p, NULL, "--param", "kick=0", "--step",
	                     "0.04"), 0);
	e1 = max_error(&r, &p, free_, 1);
	rows_free(&r);
	ck_assert_int_eq(RUN(&r, &p, NULL, "--param", "kick=0", "--step",
	                     "0.02"), 0);
	e2 = max_error(&r, &p, free_, 1);
	rows_free(&r);
	ck_assert_int_eq(RUN(&r, &p, NULL, "--param", "kick=0", "--step",
	                     "0.001"), 0);
	e3 = max_error(&r, &p, free_, 1);
	rows_free(&r);
	ck_assert_msg(e1 / e2 > 14 && e1 / e2 < 18, "rk4 ratio %g", e1 / e2);
	ck_assert_msg(e3 < 1e-11, "rk4 error at h = 0.001: %g", e3);
}
END_TEST

/* Each method, by each of its names, converges at its order. */
START_TEST(method_orders)
{
	static const struct {
		const char *name;
		const char *h1, *h2;
		double ratio;
	} m[] = {
		{ "ode1", "0.002", "0.001", 2 }, { "euler", "0.002", "0.001", 2 },
		{ "ode2", "0.01", "0.005", 4 }, { "heun", "0.01", "0.005", 4 },
		{ "ode3", "0.02", "0.01", 8 }, { "bs3", "0.02", "0.01", 8 },
		{ "bogacki-shampine", "0.02", "0.01", 8 },
		{ "ode4", "0.04", "0.02", 16 }, { "rk4", "0.04", "0.02", 16 },
		{ "ode5", "0.1", "0.05", 32 }, { "dp5", "0.1", "0.05", 32 },
		{ "dormand-prince", "0.1", "0.05", 32 },
	};
	Rows r;
	osc_Params p;
	double e1, e2;
	size_t i;

	for (i = 0; i < sizeof m / sizeof m[0]; i++) {
		ck_assert_int_eq(RUN(&r, &p, NULL, "--param", "kick=0", "--solver",
		                     m[i].name, "--step", m[i].h1), 0);
		e1 = max_error(&r, &p, free_, 1);
		rows_free(&r);
		ck_assert_int_eq(RUN(&r, &p, NULL, "--param", "kick=0", "--solver",
		                     m[i].name, "--step", m[i].h2), 0);
		e2 = max_error(&r, &p, free_, 1);
		rows_free(&r);
		ck_assert_msg(e1 / e2 > 0.8 * m[i].ratio && e1 / e2 < 1.25 * m[i].ratio,
		              "%s: error ratio %g, expected %g", m[i].name, e1 / e2,
		              m[i].ratio);
	}
}
END_TEST

START_TEST(method_names)
{
	ck_assert_int_eq(brt_method_parse("ode1"), BRT_EULER);
	ck_assert_int_eq(brt_method_parse("euler"), BRT_EULER);
	ck_assert_int_eq(brt_method_parse("ode2"), BRT_HEUN);
	ck_assert_int_eq(brt_method_parse("heun"), BRT_HEUN);
	ck_assert_int_eq(brt_method_parse("ode3"), BRT_BS3);
	ck_assert_int_eq(brt_method_parse("bs3"), BRT_BS3);
	ck_assert_int_eq(brt_method_parse("bogacki-shampine"), BRT_BS3);
	ck_assert_int_eq(brt_method_parse("ode4"), BRT_RK4);
	ck_assert_int_eq(brt_method_parse("rk4"), BRT_RK4);
	ck_assert_int_eq(brt_method_parse("ode5"), BRT_DP5);
	ck_assert_int_eq(brt_method_parse("dp5"), BRT_DP5);
	ck_assert_int_eq(brt_method_parse("dormand-prince"), BRT_DP5);
	ck_assert_int_eq(brt_method_parse("cvode"), BRT_CVODE);
	ck_assert_int_eq(brt_method_parse("RK4"), -1);
	ck_assert_int_eq(brt_method_parse("ode45"), -1);
	ck_assert_str_eq(brt_method_name(BRT_BS3), "bs3");
	ck_assert_str_eq(brt_method_name(BRT_CVODE), "cvode");
}
END_TEST

START_TEST(cvode_exact)
{
	Rows r;
	osc_Params p;
	brt_Stats st;
	double e;

	/* the kick at t = 1 lies on the grid */
	ck_assert_int_eq(RUN(&r, &p, &st, "--solver", "cvode", "--rtol", "1e-12",
	                     "--atol", "1e-12", "--step", "0.1"), 0);
	ck_assert_int_eq(r.n, 51);
	e = max_error(&r, &p, kicked, 2);
	ck_assert_msg(e < 3e-9, "cvode error %g", e);
	ck_assert_int_eq(st.steps, 50);
	ck_assert(st.cv_steps > 0 && st.cv_rhs > st.cv_steps);
	ck_assert_int_eq(st.cv_reinits, 1);
	rows_free(&r);
}
END_TEST

START_TEST(cvode_event_between_rows)
{
	Rows r;
	osc_Params p;
	double e;
	Seg seg[] = { { 0, 0, 0 }, { 1.2345, -3, 0 } };

	ck_assert_int_eq(RUN(&r, &p, NULL, "--solver", "cvode", "--rtol",
	                     "1e-12", "--atol", "1e-12", "--param", "tkick=1.2345",
	                     "--param", "kick=-3", "--step", "0.1", "--decimate",
	                     "3"), 0);
	ck_assert_int_eq(r.n, 18);
	e = max_error(&r, &p, seg, 2);
	ck_assert_msg(e < 3e-9, "cvode error %g", e);
	rows_free(&r);
}
END_TEST

START_TEST(cvode_default_tolerances)
{
	Rows r;
	osc_Params p;
	double e;

	ck_assert_int_eq(RUN(&r, &p, NULL, "--solver", "cvode"), 0);
	ck_assert_int_eq(r.n, 501);
	e = max_error(&r, &p, kicked, 2);
	ck_assert_msg(e < 1e-7, "cvode error %g", e);
	rows_free(&r);
}
END_TEST

START_TEST(cvode_failure)
{
	Rows r;
	osc_Params p;
	Cap c;
	const char *err;
	int rc;

	cap_begin(&c, 2);
	rc = RUN(&r, &p, NULL, "--solver", "cvode", "--param", "w=1e200");
	err = cap_end(&c);
	ck_assert_int_eq(rc, BRT_EFAIL);
	ck_assert_msg(strstr(err, "osc: error: cvode failed at t = ") != NULL
	              && strstr(err, ": CV_") != NULL, "stderr: %s", err);
	rows_free(&r);
}
END_TEST

/* The limited integrator stays at its cap, in both kinds of run. */
START_TEST(projection)
{
	const char *solver[] = { "rk4", "cvode" };
	Rows r;
	osc_Params p;
	brt_Stats st;
	long i, at;
	int s;

	for (s = 0; s < 2; s++) {
		at = 0;
		ck_assert_int_eq(RUN(&r, &p, &st, "--solver", solver[s], "--param",
		                     "cap=0.1"), 0);
		for (i = 0; i < r.n; i++) {
			ck_assert_msg(r.y[i].area <= 0.1, "%s: area %.17g at t = %g",
			              solver[s], r.y[i].area, r.t[i]);
			at += r.y[i].area == 0.1;
		}
		ck_assert(at > 0);
		if (s == 1)
			ck_assert(st.cv_reinits > 1);
		rows_free(&r);
	}
}
END_TEST

/* ---- --param ------------------------------------------------------------ */

START_TEST(param_changes_solution)
{
	Rows r1, r2;
	osc_Params p1, p2;
	double e;

	ck_assert_int_eq(RUN(&r1, &p1, NULL, "--step", "0.001"), 0);
	ck_assert_int_eq(RUN(&r2, &p2, NULL, "--step", "0.001", "--param", "w=2",
	                     "--param", "x0=[0.5, -1]", "--param", "zeta=0.3"),
	                 0);
	ck_assert(p2.w == 2 && p2.x0[0] == 0.5 && p2.x0[1] == -1);
	ck_assert(p2.a0 == 4 && p2.a1 == 2 * 0.3 * 2);   /* derived */
	ck_assert(fabs(r1.y[1000].pos - r2.y[1000].pos) > 0.1);
	e = max_error(&r2, &p2, kicked, 2);
	/* rk4 across the kick: O(h) there, as the Step is evaluated at the
	 * stage times */
	ck_assert_msg(e < 1e-3, "error %g", e);
	rows_free(&r1);
	rows_free(&r2);
}
END_TEST

START_TEST(param_values)
{
	osc_Params p;
	Cap c;
	const char *err;

	osc_default_params(&p);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "x0=[1 2]"), 0);
	ck_assert(p.x0[0] == 1 && p.x0[1] == 2);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "x0=[3,4]"), 0);
	ck_assert(p.x0[0] == 3 && p.x0[1] == 4);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "x0=[ 5 , 6 ]"), 0);
	ck_assert(p.x0[0] == 5 && p.x0[1] == 6);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "x0=[-1e-3\t+7]"), 0);
	ck_assert(p.x0[0] == -1e-3 && p.x0[1] == 7);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "w=[2.5]"), 0);
	ck_assert(p.w == 2.5);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "cap=inf"), 0);
	ck_assert(isinf(p.cap));

	cap_begin(&c, 2);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "x0=1"), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "x0=[1 2 3]"), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "w=[1 2]"), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "x0=[1,,2]"), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "x0=[1 2"), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "x0=[1-2]"), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "w=2x"), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "w=nan"), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "w="), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "=3"), BRT_EUSAGE);
	ck_assert_int_eq(brt_set_param(&osc_model, &p, "omega=3"), BRT_EUSAGE);
	err = cap_end(&c);
	ck_assert(p.x0[0] == -1e-3 && p.x0[1] == 7 && p.w == 2.5); /* untouched */
	ck_assert_str_eq(err,
		"osc: error: --param x0: expected 2 values, got 1\n"
		"osc: error: --param x0: expected 2 values, got 3\n"
		"osc: error: --param w: expected one number, got 2\n"
		"osc: error: --param x0: '[1,,2]' is neither a number nor a vector like [1 2 3]\n"
		"osc: error: --param x0: '[1 2' is neither a number nor a vector like [1 2 3]\n"
		"osc: error: --param x0: '[1-2]' is neither a number nor a vector like [1 2 3]\n"
		"osc: error: --param w: '2x' is neither a number nor a vector like [1 2 3]\n"
		"osc: error: --param w: 'nan' is neither a number nor a vector like [1 2 3]\n"
		"osc: error: --param w: '' is neither a number nor a vector like [1 2 3]\n"
		"osc: error: --param '=3': expected NAME=VALUE\n"
		"osc: error: --param: no tunable parameter 'omega'\n"
		"osc: note: the tunable parameters are: w, zeta, x0[2], tkick, kick, cap\n");
}
END_TEST

/* ---- options ------------------------------------------------------------ */

static int
parse(brt_Options *o, const char *const *args)
{
	char *argv[64];
	osc_Params p;
	int argc = 0;

	argv[argc++] = "osc";
	while (*args)
		argv[argc++] = (char *)*args++;
	osc_default_params(&p);
	brt_options_default(o, &osc_model);
	return brt_parse_args(o, &osc_model, &p, argc, argv);
}

#define PARSE(o, ...) parse(o, (const char *[]){ __VA_ARGS__, NULL })

START_TEST(fmtnum)
{
	char b[32];

	ck_assert_str_eq(brt_fmtnum(b, sizeof b, 20), "20");
	ck_assert_str_eq(brt_fmtnum(b, sizeof b, 100000), "100000");
	ck_assert_str_eq(brt_fmtnum(b, sizeof b, 0.1), "0.1");
	ck_assert_str_eq(brt_fmtnum(b, sizeof b, 2.5), "2.5");
	ck_assert_str_eq(brt_fmtnum(b, sizeof b, 1e-10), "1e-10");
	ck_assert_str_eq(brt_fmtnum(b, sizeof b, 1e20), "1e+20");
	ck_assert_str_eq(brt_fmtnum(b, sizeof b, 0), "0");
	ck_assert_str_eq(brt_fmtnum(b, sizeof b, -3), "-3");
	ck_assert_str_eq(brt_fmtnum(b, sizeof b, 3 * 0.3), "0.8999999999999999");
	ck_assert_str_eq(brt_fmtnum(b, sizeof b, INFINITY), "inf");
}
END_TEST

START_TEST(options)
{
	brt_Options o;

	ck_assert_int_eq(PARSE(&o, "--quiet"), 0);
	ck_assert_int_eq(o.method, BRT_RK4);
	ck_assert(o.step == 0.01 && o.stop == 5 && o.decimate == 1);
	ck_assert(o.rtol == 1e-10 && o.atol == 1e-12 && o.quiet && !o.realtime);
	ck_assert(o.out == NULL && o.input == NULL && o.interp == BRT_LINEAR);
	ck_assert_int_eq(PARSE(&o, "--stop=2", "--step", "0.5", "--solver=ode3",
	                       "--out", "x.csv", "--input=in.csv", "--interp",
	                       "hold", "--decimate", "4", "--rtol", "1e-6",
	                       "--atol=0"), 0);
	ck_assert(o.stop == 2 && o.step == 0.5 && o.method == BRT_BS3);
	ck_assert_str_eq(o.out, "x.csv");
	ck_assert_str_eq(o.input, "in.csv");
	ck_assert(o.interp == BRT_HOLD && o.decimate == 4 && o.rtol == 1e-6
	          && o.atol == 0);
	ck_assert_int_eq(PARSE(&o, "--stop", "0"), 0);
	ck_assert_int_eq(PARSE(&o, "--stop", "1", "--help", "--bogus"), 0);
	ck_assert(o.help);
}
END_TEST

START_TEST(options_bad)
{
	brt_Options o;
	Cap c;
	const char *err;

	cap_begin(&c, 2);
	ck_assert_int_eq(PARSE(&o, "--step", "0"), BRT_EUSAGE);
	ck_assert_int_eq(PARSE(&o, "--step", "-1", "--stop", "-1", "--stop",
	                       "1s", "--solver", "ode45", "--decimate", "0",
	                       "--decimate", "2.5", "--interp", "cubic",
	                       "--rtol", "0", "--atol", "-1", "--quiet=1",
	                       "--bogus", "stray", "--out"), BRT_EUSAGE);
	ck_assert_int_eq(PARSE(&o, "--realtime", "--solver", "cvode"),
	                 BRT_EUSAGE);
	ck_assert_int_eq(PARSE(&o, "--step", "1e-20", "--stop", "1e6"),
	                 BRT_EUSAGE);
	ck_assert_int_eq(PARSE(&o, "--bogus", "--help"), BRT_EUSAGE);
	err = cap_end(&c);
	ck_assert_str_eq(err,
		"osc: error: --step: must be > 0, not 0\n"
		"osc: error: --step: must be > 0, not -1\n"
		"osc: error: --stop: must be >= 0, not -1\n"
		"osc: error: --stop: '1s' is not a number\n"
		"osc: error: --solver: unknown solver 'ode45'; expected euler, heun, bs3, rk4, dp5 or cvode\n"
		"osc: error: --decimate: expected a whole number >= 1, not '0'\n"
		"osc: error: --decimate: expected a whole number >= 1, not '2.5'\n"
		"osc: error: --interp: expected linear or hold, not 'cubic'\n"
		"osc: error: --rtol: must be > 0, not 0\n"
		"osc: error: --atol: must be >= 0, not -1\n"
		"osc: error: --quiet takes no value\n"
		"osc: error: unknown option '--bogus'; try --help\n"
		"osc: error: unexpected argument 'stray'; try --help\n"
		"osc: error: --out: missing FILE\n"
		"osc: error: --realtime works with the fixed-step solvers, not with cvode\n"
		"osc: error: --stop 1e+06 with --step 1e-20 makes more than 1e15 steps\n"
		"osc: error: unknown option '--bogus'; try --help\n");
}
END_TEST

/* ---- trace -------------------------------------------------------------- */

START_TEST(trace_file)
{
	const char *path = "trace.csv";
	char line[4096];
	brt_Options o;
	brt_Trace tr;
	osc_Params p;
	Rows r;
	FILE *f;
	long n = 0;
	double v[7];
	int i;

	ck_assert_int_eq(PARSE(&o, "--stop", "1", "--decimate", "7", "--out",
	                       path), 0);
	osc_default_params(&p);
	ck_assert_int_eq(brt_trace_open(&tr, &osc_model, &o), 0);
	ck_assert_int_eq(brt_simulate(&osc_model, &o, &p, NULL, brt_trace_row,
	                              &tr, NULL), 0);
	ck_assert_int_eq(brt_trace_close(&tr), 0);
	ck_assert_int_eq(tr.rows, 16);
	memset(&r, 0, sizeof r);
	ck_assert_int_eq(brt_simulate(&osc_model, &o, &p, NULL, collect, &r,
	                              NULL), 0);

	f = fopen(path, "r");
	ck_assert(f != NULL);
	ck_assert(fgets(line, sizeof line, f) != NULL);
	ck_assert_str_eq(line, "time,pos,state[1],state[2],area,uin,din[1],din[2]\n");
	while (fgets(line, sizeof line, f)) {
		char *s = line, *end;
		double t = strtod(s, &end);
		ck_assert(n < r.n);
		/* brt_dtoa's numbers read back to the very same doubles */
		ck_assert(t == r.t[n]);
		for (i = 0; i < 7; i++) {
			ck_assert(*end == ',');
			v[i] = strtod(end + 1, &end);
		}
		ck_assert(*end == '\n');
		ck_assert(v[0] == r.y[n].pos && v[1] == r.y[n].state[0]
		          && v[2] == r.y[n].state[1] && v[3] == r.y[n].area
		          && v[4] == r.y[n].uin && v[5] == r.y[n].din[0]
		          && v[6] == r.y[n].din[1]);
		n++;
	}
	fclose(f);
	ck_assert_int_eq(n, 16);
	ck_assert(r.t[15] == 1.0);
	rows_free(&r);
}
END_TEST

#ifdef BRT_HAVE_MATIO
/* A MAT trace takes more rows than its grid said (its buffer grows):
 * --stop 0 makes room for 2, five are written, all five read back. */
START_TEST(trace_mat_grows)
{
	brt_Options o;
	brt_Trace tr;
	osc_Outputs y;
	mat_t *mat;
	matvar_t *v;
	const double *d;
	int i;

	ck_assert_int_eq(PARSE(&o, "--stop", "0", "--format", "mat", "--out",
	                       "grow.mat", "--signals", "din,pos"), 0);
	ck_assert_int_eq(brt_trace_open(&tr, &osc_model, &o), 0);
	ck_assert(tr.cap < 5);
	memset(&y, 0, sizeof y);
	for (i = 0; i < 5; i++) {
		y.pos = i / 3.0;
		y.din[0] = -i;
		y.din[1] = i * 1e300;
		ck_assert_int_eq(brt_trace_row(&tr, i * 0.1, NULL, &y), 0);
	}
	ck_assert_int_eq(brt_trace_close(&tr), 0);
	ck_assert((mat = Mat_Open("grow.mat", MAT_ACC_RDONLY)) != NULL);
	ck_assert((v = Mat_VarRead(mat, "din")) != NULL);
	ck_assert(v->rank == 2 && v->dims[0] == 5 && v->dims[1] == 2);
	d = v->data;
	for (i = 0; i < 5; i++)
		ck_assert(d[i] == -i && d[5 + i] == i * 1e300);
	Mat_VarFree(v);
	ck_assert((v = Mat_VarRead(mat, "pos")) != NULL);
	ck_assert(v->dims[0] == 5 && v->dims[1] == 1);
	d = v->data;
	for (i = 0; i < 5; i++)
		ck_assert(d[i] == i / 3.0);
	Mat_VarFree(v);
	ck_assert((v = Mat_VarRead(mat, "time")) != NULL);
	d = v->data;
	ck_assert(v->dims[0] == 5 && d[4] == 4 * 0.1);
	Mat_VarFree(v);
	ck_assert(Mat_VarRead(mat, "state") == NULL);
	Mat_Close(mat);
}
END_TEST
#endif

START_TEST(trace_dev_full)
{
	char *argv[] = { "osc", "--out", "/dev/full", NULL };
	Cap c;
	const char *err;
	int rc;

	if (access("/dev/full", W_OK) != 0)
		return;
	cap_begin(&c, 2);
	rc = brt_main(&osc_model, 3, argv);
	err = cap_end(&c);
	ck_assert_int_eq(rc, 1);
	ck_assert_str_eq(err, "osc: error: cannot write trace '/dev/full': "
	                 "No space left on device\n"
	                 "osc: note: 0 whole lines of the trace reached "
	                 "'/dev/full', no part of a line after them\n");
}
END_TEST

START_TEST(trace_bad_path)
{
	char *argv[] = { "osc", "--out", "/nonexistent/dir/t.csv", NULL };
	Cap c;
	const char *err;
	int rc;

	cap_begin(&c, 2);
	rc = brt_main(&osc_model, 3, argv);
	err = cap_end(&c);
	ck_assert_int_eq(rc, 1);
	ck_assert_str_eq(err, "osc: error: cannot create trace "
	                 "'/nonexistent/dir/t.csv': No such file or directory\n");
}
END_TEST

/* ---- brt_main ----------------------------------------------------------- */

START_TEST(main_help)
{
	char *argv[] = { "osc", "--help", NULL };
	Cap out, err;
	const char *o, *e;
	int rc;

	cap_begin(&out, 1);
	cap_begin(&err, 2);
	rc = brt_main(&osc_model, 2, argv);
	e = cap_end(&err);
	o = cap_end(&out);
	ck_assert_int_eq(rc, 0);
	ck_assert_str_eq(e, "");
	ck_assert(strncmp(o, "usage: osc [options]\n", 21) == 0);
	ck_assert(strstr(o, "--solver NAME") && strstr(o, "(default: rk4)"));
	ck_assert(strstr(o, "--stop T") && strstr(o, "(default: 5)"));
	ck_assert(strstr(o, "(default: 0.01)") && strstr(o, "(default: 1e-10)"));
	ck_assert(strstr(o, "x0 = [1 0]") && strstr(o, "d[1]..d[2]"));
	ck_assert(strstr(o, "--realtime") && strstr(o, "--param NAME=VALUE"));
}
END_TEST

START_TEST(main_stdout_is_the_trace)
{
	char *argv[] = { "osc", "--stop", "0.1", NULL };
	Cap out, err;
	const char *o, *e, *s;
	int rc, lines = 0;

	cap_begin(&out, 1);
	cap_begin(&err, 2);
	rc = brt_main(&osc_model, 3, argv);
	e = cap_end(&err);
	o = cap_end(&out);
	ck_assert_int_eq(rc, 0);
	ck_assert(strncmp(o, "time,pos,", 9) == 0);
	for (s = o; *s; s++)
		lines += *s == '\n';
	ck_assert_int_eq(lines, 12);
	ck_assert_str_eq(e, "osc: rk4, 10 steps of 0.01 to t = 0.1; 11 rows to "
	                 "<stdout>\n");
}
END_TEST

START_TEST(main_quiet)
{
	char *argv[] = { "osc", "--stop", "0.1", "--quiet", "--out", "quiet.csv",
	                 NULL };
	Cap out, err;
	int rc;

	cap_begin(&out, 1);
	cap_begin(&err, 2);
	rc = brt_main(&osc_model, 6, argv);
	ck_assert_str_eq(cap_end(&err), "");
	ck_assert_str_eq(cap_end(&out), "");
	ck_assert_int_eq(rc, 0);
}
END_TEST

START_TEST(main_usage_error)
{
	char *argv[] = { "osc", "--step", "0", NULL };
	Cap err;
	int rc;

	cap_begin(&err, 2);
	rc = brt_main(&osc_model, 3, argv);
	ck_assert_str_eq(cap_end(&err), "osc: error: --step: must be > 0, not 0\n");
	ck_assert_int_eq(rc, 2);
}
END_TEST

START_TEST(bad_descriptor)
{
	brt_Model m = osc_model;
	Cap err;
	const char *e;

	m.nx = 2;
	cap_begin(&err, 2);
	ck_assert_int_eq(brt_check_model(&m), BRT_EINTERNAL);
	e = cap_end(&err);
	ck_assert(strstr(e, "osc: error: internal error: model descriptor: the "
	                 "state fields hold 3 scalars, nx is 2\n"));
	ck_assert_int_eq(brt_check_model(&osc_model), BRT_OK);
}
END_TEST

/* ---- input CSV ---------------------------------------------------------- */

/* Value of input column j (0: u, 1: d[1], 2: d[2]) as the model saw it. */
static double
seen(const Rows *r, long i, int j)
{
	return j == 0 ? r->y[i].uin : r->y[i].din[j - 1];
}

START_TEST(input_linear_and_hold)
{
	const char *path = write_file("in_lh.csv",
		"time,d[2],u\n"
		"0.5,5,0\n"
		"1.5,7,10\n");
	const char *p = path;
	Rows lin, hold;
	osc_Params pp;
	long i;

	ck_assert_int_eq(RUN(&lin, &pp, NULL, "--input", p, "--stop", "2.5",
	                     "--step", "0.25"), 0);
	ck_assert_int_eq(RUN(&hold, &pp, NULL, "--input", p, "--stop", "2.5",
	                     "--step", "0.25", "--interp", "hold"), 0);
	ck_assert_int_eq(lin.n, 11);
	for (i = 0; i < lin.n; i++)
		ck_assert(seen(&lin, i, 1) == 0 && seen(&hold, i, 1) == 0);
	/* before the first row: its values */
	ck_assert(seen(&lin, 0, 0) == 0 && seen(&lin, 0, 2) == 5);
	ck_assert(seen(&lin, 1, 0) == 0 && seen(&hold, 1, 2) == 5);
	/* on a row */
	ck_assert(seen(&lin, 2, 2) == 5 && seen(&hold, 2, 2) == 5);
	/* between rows: t = 1 is halfway */
	ck_assert(seen(&lin, 4, 0) == 5 && seen(&lin, 4, 2) == 6);
	ck_assert(seen(&hold, 4, 0) == 0 && seen(&hold, 4, 2) == 5);
	ck_assert(seen(&lin, 5, 0) == 7.5 && seen(&hold, 5, 0) == 0);
	/* on and after the last row: its values */
	for (i = 6; i < lin.n; i++) {
		ck_assert(seen(&lin, i, 0) == 10 && seen(&lin, i, 2) == 7);
		ck_assert(seen(&hold, i, 0) == 10 && seen(&hold, i, 2) == 7);
	}
	rows_free(&lin);
	rows_free(&hold);
}
END_TEST

/* A linear input reaches the stages of each step through its rate: rk4
 * stays fourth order under a ramp with kinks on the grid. */
START_TEST(input_rate_rk4)
{
	const char *path = write_file("in_ramp.csv",
		"time,u\n"
		"0,0\n"
		"2,4\n"
		"3,1\n");
	/* u = 2t, then 10 - 3t, then 1; no kick */
	Seg seg[] = { { 0, 0, 2 }, { 2, 10, -3 }, { 3, 1, 0 } };
	const char *p = path;
	Rows r;
	osc_Params pp;
	double e1, e2;

	ck_assert_int_eq(RUN(&r, &pp, NULL, "--input", p, "--param", "kick=0",
	                     "--step", "0.02"), 0);
	e1 = max_error(&r, &pp, seg, 3);
	rows_free(&r);
	ck_assert_int_eq(RUN(&r, &pp, NULL, "--input", p, "--param", "kick=0",
	                     "--step", "0.01"), 0);
	e2 = max_error(&r, &pp, seg, 3);
	rows_free(&r);
	ck_assert_msg(e2 < 1e-7, "rk4 error with a ramp input: %g", e2);
	ck_assert_msg(e1 / e2 > 14 && e1 / e2 < 18, "ratio %g", e1 / e2);
}
END_TEST

START_TEST(input_hold_rk4)
{
	const char *path = write_file("in_steps.csv",
		"time,u\n"
		"0,0\n"
		"0.5,1\n"
		"1.5,-1\n"
		"3,0\n");
	Seg seg[] = { { 0, 0, 0 }, { 0.5, 1, 0 }, { 1.5, -1, 0 }, { 3, 0, 0 } };
	const char *p = path;
	Rows r;
	osc_Params pp;
	double e;

	ck_assert_int_eq(RUN(&r, &pp, NULL, "--input", p, "--interp", "hold",
	                     "--param", "kick=0", "--step", "0.01"), 0);
	e = max_error(&r, &pp, seg, 4);
	ck_assert_msg(e < 1e-7, "rk4 error with a held input: %g", e);
	rows_free(&r);
}
END_TEST

/* cvode restarts at the input rows; held inputs jump there. */
START_TEST(input_cvode)
{
	const char *path = write_file("in_cv.csv",
		"time,u\n"
		"0,0\n"
		"0.55,1\n"
		"1.5,-1\n"
		"3.05,0\n");
	/* the held input plus the kick of 2 at t = 1 */
	Seg hs[] = { { 0, 0, 0 }, { 0.55, 1, 0 }, { 1, 3, 0 }, { 1.5, 1, 0 },
	             { 3.05, 2, 0 } };
	/* linear: u = t/0.55 on [0, .55], then 1 - 2(t-.55)/.95, then
	 * -1 + (t-1.5)/1.55, then 0; kick at 1 */
	Seg ls[] = { { 0, 0, 1 / 0.55 }, { 0.55, 1 + 2 * 0.55 / 0.95, -2 / 0.95 },
	             { 1, 3 + 2 * 0.55 / 0.95, -2 / 0.95 },
	             { 1.5, 1 - 1.5 / 1.55, 1 / 1.55 }, { 3.05, 2, 0 } };
	const char *p = path;
	Rows r;
	osc_Params pp;
	brt_Stats st;
	double e;

	ck_assert_int_eq(RUN(&r, &pp, &st, "--input", p, "--interp", "hold",
	                     "--solver", "cvode", "--rtol", "1e-12", "--atol",
	                     "1e-12", "--step", "0.1"), 0);
	e = max_error(&r, &pp, hs, 5);
	ck_assert_msg(e < 3e-9, "cvode error, held input: %g", e);
	ck_assert_int_eq(st.cv_reinits, 4);
	rows_free(&r);
	ck_assert_int_eq(RUN(&r, &pp, &st, "--input", p, "--solver", "cvode",
	                     "--rtol", "1e-12", "--atol", "1e-12", "--step",
	                     "0.1"), 0);
	e = max_error(&r, &pp, ls, 5);
	ck_assert_msg(e < 3e-9, "cvode error, linear input: %g", e);
	rows_free(&r);
}
END_TEST

/* Reads text as an input file and returns what was said on stderr. */
static const char *
read_input(const char *text, int *rc)
{
	static Cap c;
	brt_Input in;
	const char *path = write_file("in_bad.csv", text);

	cap_begin(&c, 2);
	*rc = brt_input_read(&in, &osc_model, path, BRT_LINEAR);
	if (*rc == BRT_OK)
		brt_input_free(&in);
	return cap_end(&c);
}

START_TEST(input_errors)
{
	int rc;

	ck_assert_str_eq((read_input("time,u\n0,1\n0.5,abc\n", &rc)),
	                 "in_bad.csv:3: error: column 2 ('u') is not a number\n");
	ck_assert_int_eq(rc, BRT_EFAIL);
	ck_assert_str_eq((read_input("time,u\n0,1\n1,2\n0.5,3\n", &rc)),
	                 "in_bad.csv:4: error: time 0.5 is not after the previous "
	                 "row's 1 (line 3)\n");
	ck_assert_int_eq(rc, BRT_EFAIL);
	ck_assert_str_eq((read_input("time,u\n0,1\n\n0.1,2\n0.1,3\n", &rc)),
	                 "in_bad.csv:5: error: time 0.1 is not after the previous "
	                 "row's 0.1 (line 4)\n");
	ck_assert_str_eq((read_input("time,u,d[1]\n0,1,2\n1,2\n2,1,2,3\n", &rc)),
	                 "in_bad.csv:3: error: 2 fields, expected 3 as in the header\n"
	                 "in_bad.csv:4: error: 4 fields, expected 3 as in the header\n");
	ck_assert_int_eq(rc, BRT_EFAIL);
	ck_assert_str_eq((read_input("t,u\n0,1\n", &rc)),
	                 "in_bad.csv:1: error: the first column is 't', expected "
	                 "'time'\n");
	ck_assert_str_eq((read_input("time,u,d[2],u\n", &rc)),
	                 "in_bad.csv:1: error: column 'u' appears twice (columns 2 "
	                 "and 4)\n");
	ck_assert_str_eq((read_input("time,,u\n0,1,2\n", &rc)),
	                 "in_bad.csv:1: error: column 2 has no name\n");
	ck_assert_str_eq((read_input("", &rc)),
	                 "in_bad.csv:1: error: empty file; expected a header "
	                 "'time,<input columns>'\n");
	ck_assert_int_eq(rc, BRT_EFAIL);
	ck_assert_str_eq((read_input("\n \n", &rc)),
	                 "in_bad.csv:2: error: empty file; expected a header "
	                 "'time,<input columns>'\n");
	ck_assert_int_eq(rc, BRT_EFAIL);
	ck_assert_str_eq((read_input("time,u\n", &rc)),
	                 "in_bad.csv:1: error: no data rows after the header\n");
	ck_assert_str_eq((read_input("time,u\nnan,1\n", &rc)),
	                 "in_bad.csv:2: error: column 1 (time) is not finite\n");
	ck_assert_str_eq((read_input("time,u\n0,1\n1,-inf\n2,NaN\n", &rc)),
	                 "in_bad.csv:3: error: column 2 ('u') is not finite\n"
	                 "in_bad.csv:4: error: column 2 ('u') is not finite\n");
	ck_assert_int_eq(rc, BRT_EFAIL);
	/* a misspelt column would leave its input at 0 unnoticed */
	ck_assert_str_eq((read_input("time,u,zz\n0,1,9\n", &rc)),
	                 "in_bad.csv:1: error: column 'zz' is no input of osc "
	                 "(see --help)\n");
	ck_assert_int_eq(rc, BRT_EFAIL);
	/* d[3] is past d's width, u[1] is not how a scalar is named */
	ck_assert_str_eq((read_input("time,d[3],u[1],d\n0,1,2,3\n", &rc)),
	                 "in_bad.csv:1: error: column 'd[3]' is no input of osc "
	                 "(see --help)\n"
	                 "in_bad.csv:1: error: column 'u[1]' is no input of osc "
	                 "(see --help)\n"
	                 "in_bad.csv:1: error: column 'd' is no input of osc "
	                 "(see --help)\n");
	ck_assert_str_eq((read_input("time,u\n0,\n", &rc)),
	                 "in_bad.csv:2: error: column 2 ('u') is not a number\n");
}
END_TEST

START_TEST(input_all_errors_reported)
{
	int rc;
	const char *err = read_input("time,u\n0,1\nx,2\n1,2\n1,3\n2\n3,4\n"
	                             "4,y\n3.5,1\n", &rc);

	ck_assert_int_eq(rc, BRT_EFAIL);
	ck_assert(strstr(err, "in_bad.csv:3: error: column 1 (time) is not a number\n"));
	ck_assert(strstr(err, "in_bad.csv:5: error: time 1 is not after the "
	                 "previous row's 1 (line 4)\n"));
	ck_assert(strstr(err, "in_bad.csv:6: error: 1 fields, expected 2 as in "
	                 "the header\n"));
	/* a row with a bad value still has a good time to compare with */
	ck_assert(strstr(err, "in_bad.csv:8: error: column 2 ('u') is not a "
	                 "number\n"));
	ck_assert(strstr(err, "in_bad.csv:9: error: time 3.5 is not after the "
	                 "previous row's 4 (line 8)\n"));
}
END_TEST

START_TEST(input_accepted)
{
	brt_Input in;
	int rc;
	const char *err;

	/* CRLF, blanks around fields, a blank last line, an absent input */
	err = read_input("time , u ,d[1]\r\n0, 1 ,2\r\n 1.5,2,3\r\n\r\n", &rc);
	ck_assert_int_eq(rc, BRT_OK);
	ck_assert_str_eq(err, "");
	ck_assert_int_eq(brt_input_read(&in, &osc_model, write_file("in_ok.csv",
	                 "time,d[1]\n0,1\n"), BRT_HOLD), BRT_OK);
	ck_assert_int_eq(in.nrows, 1);
	ck_assert_int_eq(in.nu, 3);
	brt_input_free(&in);
}
END_TEST

START_TEST(input_missing_file)
{
	char *argv[] = { "osc", "--input", "/nonexistent.csv", NULL };
	Cap c;
	int rc;

	cap_begin(&c, 2);
	rc = brt_main(&osc_model, 3, argv);
	ck_assert_str_eq(cap_end(&c), "osc: error: cannot open input "
	                 "'/nonexistent.csv': No such file or directory\n");
	ck_assert_int_eq(rc, 1);
}
END_TEST

/* ---- realtime ----------------------------------------------------------- */

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

START_TEST(realtime)
{
	Rows r, rt;
	osc_Params p;
	brt_Stats st;
	double t0, wall;
	long i;

	ck_assert_int_eq(RUN(&r, &p, NULL, "--stop", "0.2", "--step", "0.02"), 0);
	t0 = now();
	ck_assert_int_eq(RUN(&rt, &p, &st, "--stop", "0.2", "--step", "0.02",
	                     "--realtime"), 0);
	wall = now() - t0;
	ck_assert_msg(wall >= 0.2 && wall < 2, "wall time %g", wall);
	ck_assert_int_eq(st.pace.steps, 10);
	ck_assert(st.pace.overruns <= st.pace.steps);
	ck_assert(st.pace.min >= 0 && st.pace.min <= st.pace.mean
	          && st.pace.mean <= st.pace.max);
	/* pacing changes nothing in the results */
	ck_assert_int_eq(r.n, rt.n);
	for (i = 0; i < r.n; i++)
		ck_assert(r.t[i] == rt.t[i] && r.y[i].pos == rt.y[i].pos);
	rows_free(&r);
	rows_free(&rt);
}
END_TEST

START_TEST(realtime_overrun)
{
	brt_Pacer pc;
	struct timespec ts = { 0, 30000000 };

	brt_pacer_start(&pc);
	brt_pacer_wait(&pc, 0.01);
	nanosleep(&ts, NULL);                 /* 30 ms of "work" */
	brt_pacer_wait(&pc, 0.02);            /* missed: no sleep */
	brt_pacer_wait(&pc, 0.03);            /* missed too */
	brt_pacer_wait(&pc, 0.2);             /* met again */
	ck_assert_int_eq(pc.steps, 4);
	ck_assert_int_eq(pc.overruns, 2);
	ck_assert(pc.max >= 0.01);
}
END_TEST

START_TEST(realtime_overrun_returned)
{
	brt_Pacer pc;
	struct timespec ts = { 0, 80000000 };

	brt_pacer_start(&pc);
	ck_assert_int_eq(brt_pacer_wait(&pc, 0.05), 0);
	nanosleep(&ts, NULL);                 /* 80 ms of "work" */
	ck_assert_int_eq(brt_pacer_wait(&pc, 0.06), 1);
	ck_assert(pc.last > 0);
}
END_TEST

/* ---- faults: --check-finite ---------------------------------------------- */

/* cap = -inf clamps the area integrator to -inf at the first step's end:
 * the run stops at t = 0.01 with only the row at 0 handed on, for the
 * fixed-step loop and for cvode alike. */
START_TEST(check_finite_stops)
{
	static const char *const solvers[] = { "rk4", "euler", "cvode" };
	Rows r;
	osc_Params p;
	brt_Stats st;
	Cap c;
	const char *err;
	int i, rc;

	for (i = 0; i < 3; i++) {
		cap_begin(&c, 2);
		rc = RUN(&r, &p, &st, "--check-finite", "--param", "cap=-inf",
		         "--solver", solvers[i], "--stop", "1");
		err = cap_end(&c);
		ck_assert_int_eq(rc, BRT_EFAIL);
		ck_assert_int_eq(r.n, 1);
		ck_assert(r.t[0] == 0 && isfinite(r.y[0].area));
		ck_assert_str_eq(err, "osc: error: state area is -inf at t = 0.01\n"
		                 "osc: note: --check-finite stopped the run; the "
		                 "trace ends with the row before t = 0.01\n");
		rows_free(&r);
	}
	/* without the option the -inf goes on into the rows */
	ck_assert_int_eq(RUN(&r, &p, &st, "--param", "cap=-inf", "--stop", "0.1"),
	                 BRT_OK);
	ck_assert_int_eq(r.n, 11);
	ck_assert(isinf(r.y[10].area));
	rows_free(&r);
	/* an infinite initial state: nothing is handed on */
	cap_begin(&c, 2);
	rc = RUN(&r, &p, &st, "--check-finite", "--param", "x0=[1 inf]");
	err = cap_end(&c);
	ck_assert_int_eq(rc, BRT_EFAIL);
	ck_assert_int_eq(r.n, 0);
	ck_assert(strstr(err, "osc: error: state plant[2] is inf at t = 0\n"));
	rows_free(&r);
	/* decimated rows are not the only ones checked */
	cap_begin(&c, 2);
	rc = RUN(&r, &p, &st, "--check-finite", "--param", "cap=-inf",
	         "--decimate", "50", "--stop", "1");
	cap_end(&c);
	ck_assert_int_eq(rc, BRT_EFAIL);
	ck_assert_int_eq(r.n, 1);
	rows_free(&r);
}
END_TEST

START_TEST(check_finite_names)
{
	osc_States x = { { 1, 0 }, 0 };
	osc_Outputs y = { 0 };
	Cap c;
	const char *err;

	ck_assert_int_eq(brt_check_finite(&osc_model, 2, &x, &y), BRT_OK);
	y.area = NAN;
	cap_begin(&c, 2);
	ck_assert_int_eq(brt_check_finite(&osc_model, 2.5, &x, &y), BRT_EFAIL);
	err = cap_end(&c);
	/* the output's block (its Outport) is named when it differs */
	ck_assert_str_eq(err, "osc: error: output area is NaN at t = 2.5\n"
	                 "osc: note: output area belongs to block 'area_out'\n"
	                 "osc: note: --check-finite stopped the run; the trace "
	                 "ends with the row before t = 2.5\n");
	y.area = 0;
	y.state[1] = -INFINITY;
	cap_begin(&c, 2);
	ck_assert_int_eq(brt_check_finite(&osc_model, 1, &x, &y), BRT_EFAIL);
	err = cap_end(&c);
	ck_assert(strstr(err, "osc: error: output state[2] is -inf at t = 1\n"));
}
END_TEST

/* ---- a model without states --------------------------------------------- */

/* y = k*u, no states, no projection, and 100 (meaningless) events: the
 * paths of the runtime that osc does not take. */
typedef struct {
	double t0, u, u_rate;
} gain_Inputs;

typedef struct {
	double y;
} gain_Outputs;

typedef struct {
	double k;
} gain_Params;

static void
gain_default(void *p)
{
	((gain_Params *)p)->k = 2;
}

static void
gain_derive(void *p)
{
	(void)p;
}

static void
gain_init(void *x, const void *p)
{
	(void)x;
	(void)p;
}

static void
gain_outputs(double t, const void *x, const void *u, const void *p, void *y)
{
	const gain_Inputs *in = u;

	(void)x;
	((gain_Outputs *)y)->y = ((const gain_Params *)p)->k
	                         * (in->u + (t - in->t0) * in->u_rate);
}

static void
gain_derivatives(double t, const void *x, const void *u, const void *p,
                 void *dx)
{
	(void)t, (void)x, (void)u, (void)p, (void)dx;
}

static void
gain_step(brt_Method m, double t, double h, void *x, const void *u,
          const void *p)
{
	(void)m, (void)t, (void)h, (void)x, (void)u, (void)p;
}

static int
gain_events(const void *p, double *times, int cap)
{
	int i;

	(void)p;
	for (i = 0; i < 100 && i < cap; i++)
		times[i] = 0.005 + 0.01 * i;
	return 100;
}

static const brt_Field gain_in[] = {
	{ "u", "u", offsetof(gain_Inputs, u), offsetof(gain_Inputs, u_rate), 1 },
};
static const brt_Field gain_out[] = {
	{ "y", "y", offsetof(gain_Outputs, y), 0, 1 },
};
static const brt_Field gain_tun[] = {
	{ "k", "", offsetof(gain_Params, k), 0, 1 },
};

static const brt_Model gain_model = {
	.name = "gain", .hash = "0", .method = BRT_EULER,
	.step_size = 0.25, .stop_time = 2,
	.sizeof_inputs = sizeof(gain_Inputs),
	.sizeof_outputs = sizeof(gain_Outputs),
	.sizeof_states = 0, .sizeof_params = sizeof(gain_Params),
	.ninputs = 1, .input_fields = gain_in,
	.noutputs = 1, .output_fields = gain_out,
	.nstates = 0, .state_fields = NULL, .nx = 0,
	.ntunable = 1, .tunable_fields = gain_tun,
	.default_params = gain_default, .derive_params = gain_derive,
	.init = gain_init, .outputs = gain_outputs,
	.derivatives = gain_derivatives, .step = gain_step,
	.project = NULL, .events = gain_events,
};

typedef struct {
	int n;
	double t[64], y[64];
} GainRows;

static int
gain_collect(void *ctx, double t, const void *x, const void *y)
{
	GainRows *r = ctx;

	(void)x;
	ck_assert(r->n < 64);
	r->t[r->n] = t;
	r->y[r->n++] = ((const gain_Outputs *)y)->y;
	return BRT_OK;
}

START_TEST(stateless_model)
{
	const int methods[] = { BRT_EULER, BRT_CVODE };
	brt_Options o;
	brt_Input in;
	gain_Params p;
	GainRows r;
	int i, k;

	ck_assert_int_eq(brt_check_model(&gain_model), BRT_OK);
	ck_assert_int_eq(brt_input_read(&in, &gain_model, write_file("in_g.csv",
	                 "time,u\n0,0\n1,1\n"), BRT_LINEAR), BRT_OK);
	for (i = 0; i < 2; i++) {
		gain_default(&p);
		brt_options_default(&o, &gain_model);
		o.method = methods[i];
		memset(&r, 0, sizeof r);
		ck_assert_int_eq(brt_simulate(&gain_model, &o, &p, &in,
		                              gain_collect, &r, NULL), BRT_OK);
		ck_assert_int_eq(r.n, 9);
		for (k = 0; k < 9; k++) {
			ck_assert(r.t[k] == 0.25 * k);
			ck_assert(r.y[k] == (k < 4 ? 0.5 * k : 2));
		}
	}
	brt_input_free(&in);
}
END_TEST

/* ---- the suite ---------------------------------------------------------- */

static Suite *
suite(void)
{
	Suite *s = suite_create("brt");
	TCase *tc;

	tc = tcase_create("grid");
	tcase_add_test(tc, grid_whole_steps);
	tcase_add_test(tc, grid_rounding);
	tcase_add_test(tc, grid_short_last_step);
	tcase_add_test(tc, grid_bad);
	tcase_add_test(tc, grid_rows);
	tcase_add_test(tc, simulate_times);
	tcase_add_test(tc, simulate_decimate);
	suite_add_tcase(s, tc);

	tc = tcase_create("accuracy");
	tcase_set_timeout(tc, 120);
	tcase_add_test(tc, rk4_order);
	tcase_add_test(tc, method_orders);
	tcase_add_test(tc, method_names);
	tcase_add_test(tc, cvode_exact);
	tcase_add_test(tc, cvode_event_between_rows);
	tcase_add_test(tc, cvode_default_tolerances);
	tcase_add_test(tc, cvode_failure);
	tcase_add_test(tc, projection);
	suite_add_tcase(s, tc);

	tc = tcase_create("args");
	tcase_add_test(tc, param_changes_solution);
	tcase_add_test(tc, param_values);
	tcase_add_test(tc, fmtnum);
	tcase_add_test(tc, options);
	tcase_add_test(tc, options_bad);
	suite_add_tcase(s, tc);

	tc = tcase_create("trace");
	tcase_add_test(tc, trace_file);
	tcase_add_test(tc, trace_dev_full);
#ifdef BRT_HAVE_MATIO
	tcase_add_test(tc, trace_mat_grows);
#endif
	tcase_add_test(tc, trace_bad_path);
	suite_add_tcase(s, tc);

	tc = tcase_create("main");
	tcase_add_test(tc, main_help);
	tcase_add_test(tc, main_stdout_is_the_trace);
	tcase_add_test(tc, main_quiet);
	tcase_add_test(tc, main_usage_error);
	tcase_add_test(tc, bad_descriptor);
	tcase_add_test(tc, stateless_model);
	suite_add_tcase(s, tc);

	tc = tcase_create("input");
	tcase_set_timeout(tc, 60);
	tcase_add_test(tc, input_linear_and_hold);
	tcase_add_test(tc, input_rate_rk4);
	tcase_add_test(tc, input_hold_rk4);
	tcase_add_test(tc, input_cvode);
	tcase_add_test(tc, input_errors);
	tcase_add_test(tc, input_all_errors_reported);
	tcase_add_test(tc, input_accepted);
	tcase_add_test(tc, input_missing_file);
	suite_add_tcase(s, tc);

	tc = tcase_create("realtime");
	tcase_add_test(tc, realtime);
	tcase_add_test(tc, realtime_overrun);
	tcase_add_test(tc, realtime_overrun_returned);
	suite_add_tcase(s, tc);

	tc = tcase_create("faults");
	tcase_set_timeout(tc, 60);
	tcase_add_test(tc, check_finite_stops);
	tcase_add_test(tc, check_finite_names);
	suite_add_tcase(s, tc);
	return s;
}

int
main(void)
{
	SRunner *sr;
	int nfail;

	/* files the tests write, and the paths in messages, are relative */
	if (chdir(TEST_DIR) != 0) {
		perror(TEST_DIR);
		return EXIT_FAILURE;
	}
	sr = srunner_create(suite());
	srunner_run_all(sr, CK_NORMAL);
	nfail = srunner_ntests_failed(sr);
	srunner_free(sr);
	return nfail ? EXIT_FAILURE : EXIT_SUCCESS;
}
