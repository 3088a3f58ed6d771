/*
 * test_convergence.c - measures the order of convergence of each
 * generated fixed-step method and checks it against theory (1 to 5).
 *
 * Three generated models with exact solutions: the logistic equation
 * (nonlinear, so every order condition matters), a sine-forced
 * oscillator (time-varying input, so sources must be evaluated at the
 * stage times), and two such oscillators that blockc steps in one lane
 * loop beside a third on the ordinary path.  For each method the global
 * error (the largest error at any step on [0, 4]) is measured at h, h/2
 * and h/4; the observed order log2(e(h)/e(h/2)) must be within 0.25 of
 * the method's order on the finer pair.  The step sizes keep errors far
 * above rounding (1e-13) for every method.
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "forced_oscillator.h"
#include "lane_oscillators.h"
#include "logistic.h"

static const int orders[BRT_NMETHODS] = {1, 2, 3, 4, 5};
static const char *const names[BRT_NMETHODS] = {"euler", "heun", "bs3",
                                                "rk4", "dp5"};

/* The exact solutions, one value per output element, at time t. */
static void
logistic_exact(double t, double *y)
{
	y[0] = 1 / (1 + 9 * exp(-t));
}

static void
oscillator_exact(double t, double *y)
{
	y[0] = (2 * sin(t) - sin(2 * t)) / 3;
}

static void
lanes_exact(double t, double *y)
{
	y[0] = sin(sqrt(2.0) * t) / sqrt(2.0) - sin(2 * t) / 2;   /* x1 */
	y[1] = sin(2 * t) / 5 - 2 * sin(3 * t) / 15;              /* x3 */
	y[2] = (2 * sin(t) - sin(2 * t)) / 3;                     /* v */
}

typedef struct {
	const brt_Model *model;
	void (*exact)(double t, double *y);
} Problem;

static const Problem problems[] = {
	{&logistic_model, logistic_exact},
	{&forced_oscillator_model, oscillator_exact},
	{&lane_oscillators_model, lanes_exact},
};

/* The largest error of any output at any of the n steps on [0, 4],
 * driving the model through its descriptor as the runtime does. */
static double
error(const Problem *pb, brt_Method method, int n)
{
	const brt_Model *m = pb->model;
	double p[64], x[64], u[64], y[64], want[8], T = 4, h = T / n, e = 0;
	int k, f, i;

	ck_assert(m->sizeof_params <= sizeof p && m->sizeof_states <= sizeof x &&
	          m->sizeof_inputs <= sizeof u && m->sizeof_outputs <= sizeof y);
	memset(u, 0, sizeof u);
	m->default_params(p);
	m->init(x, p);
	for (k = 1; k <= n; k++) {
		double t = k * h;
		u[0] = (k - 1) * h;   /* t0: the step's start */
		m->step(method, u[0], h, x, u, p);
		u[0] = t;
		m->outputs(t, x, u, p, y);
		pb->exact(t, want);
		for (f = i = 0; f < m->noutputs; f++) {
			const double *v = (const double *)((const char *)y +
			                                   m->output_fields[f].offset);
			int w;
			for (w = 0; w < m->output_fields[f].width; w++, i++)
				e = fmax(e, fabs(v[w] - want[i]));
		}
	}
	return e;
}

/* Coarsest step count per method: fine enough to be in the asymptotic
 * range, coarse enough that dp5's error stays far above rounding. */
static const int coarse[BRT_NMETHODS] = {400, 100, 40, 20, 10};

static void
check_order(const Problem *pb, int m)
{
	const char *model = pb->model->name;
	int n = coarse[m];
	double e1 = error(pb, (brt_Method)m, n), e2 = error(pb, (brt_Method)m, 2 * n),
	       e3 = error(pb, (brt_Method)m, 4 * n);
	double p1 = log2(e1 / e2), p2 = log2(e2 / e3);

	printf("%-18s %-6s errors %.3e %.3e %.3e  observed order %.3f %.3f\n",
	       model, names[m], e1, e2, e3, p1, p2);
	ck_assert_msg(e3 > 1e-13, "%s %s: error %.3e too close to rounding",
	              model, names[m], e3);
	ck_assert_msg(fabs(p2 - orders[m]) < 0.25,
	              "%s %s: observed order %.3f, expected %d", model, names[m],
	              p2, orders[m]);
}

/* _i runs over problems x methods */
START_TEST(orders_of)
{
	check_order(&problems[_i / BRT_NMETHODS], _i % BRT_NMETHODS);
}
END_TEST

int
main(void)
{
	Suite *s = suite_create("convergence");
	TCase *tc = tcase_create("orders");
	SRunner *r;
	int failed;

	tcase_add_loop_test(tc, orders_of, 0,
	                    (int)(sizeof problems / sizeof *problems) * BRT_NMETHODS);
	suite_add_tcase(s, tc);
	r = srunner_create(s);
	srunner_run_all(r, CK_NORMAL);
	failed = srunner_ntests_failed(r);
	srunner_free(r);
	return failed ? 1 : 0;
}
