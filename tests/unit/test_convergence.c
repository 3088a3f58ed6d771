/*
 * test_convergence.c - measures the order of convergence of each
 * generated fixed-step method and checks it against theory (1 to 5).
 *
 * Three generated models with exact solutions: the logistic equation
 * (nonlinear, so every order condition matters), a sine-forced
 * oscillator (time-varying input, so sources must be evaluated at the
 * stage times), and two such oscillators that blockc steps in one lane
 * loop beside a third on the ordinary path.  For each method the global error (the largest error at
 * any step on [0, 4]) is measured at h, h/2 and h/4; the observed order log2(e(h)/e(h/2)) must be within 0.25
 * of the method's order on the finer pair.  The step sizes keep errors far
 * above rounding (1e-13) for every method.
 */
#include <check.h>
#include <math.h>
#include <stdio.h>

#include "forced_oscillator.h"
#include "lane_oscillators.h"
#include "logistic.h"

static const int orders[BRT_NMETHODS] = {1, 2, 3, 4, 5};
static const char *const names[BRT_NMETHODS] = {"euler", "heun", "bs3",
                                                "rk4", "dp5"};

static double
logistic_error(brt_Method m, int n)
{
	logistic_Params p;
	logistic_States x;
	logistic_Inputs u = {0};
	logistic_Outputs y;
	double T = 4, h = T / n, e = 0;
	int k;

	logistic_default_params(&p);
	logistic_init(&x, &p);
	for (k = 1; k <= n; k++) {
		double t = k * h;
		u.t0 = (k - 1) * h;
		logistic_step(m, u.t0, h, &x, &u, &p);
		u.t0 = t;
		logistic_outputs(t, &x, &u, &p, &y);
		e = fmax(e, fabs(y.y - 1 / (1 + 9 * exp(-t))));
	}
	return e;
}

static double
oscillator_error(brt_Method m, int n)
{
	forced_oscillator_Params p;
	forced_oscillator_States x;
	forced_oscillator_Inputs u = {0};
	forced_oscillator_Outputs y;
	double T = 4, h = T / n, e = 0;
	int k;

	forced_oscillator_default_params(&p);
	forced_oscillator_init(&x, &p);
	for (k = 1; k <= n; k++) {
		double t = k * h;
		u.t0 = (k - 1) * h;
		forced_oscillator_step(m, u.t0, h, &x, &u, &p);
		u.t0 = t;
		forced_oscillator_outputs(t, &x, &u, &p, &y);
		e = fmax(e, fabs(y.x - (2 * sin(t) - sin(2 * t)) / 3));
	}
	return e;
}

/* Two oscillators that blockc steps in one lane loop, beside a third
 * on the ordinary path (tests/traces/lane_oscillators.xml); the error is
 * the largest of the three. */
static double
lanes_error(brt_Method m, int n)
{
	lane_oscillators_Params p;
	lane_oscillators_States x;
	lane_oscillators_Inputs u = {0};
	lane_oscillators_Outputs y;
	double T = 4, h = T / n, e = 0;
	int k;

	lane_oscillators_default_params(&p);
	lane_oscillators_init(&x, &p);
	for (k = 1; k <= n; k++) {
		double t = k * h;
		u.t0 = (k - 1) * h;
		lane_oscillators_step(m, u.t0, h, &x, &u, &p);
		u.t0 = t;
		lane_oscillators_outputs(t, &x, &u, &p, &y);
		e = fmax(e, fabs(y.x1 - (sin(sqrt(2.0) * t) / sqrt(2.0) -
		                         sin(2 * t) / 2)));
		e = fmax(e, fabs(y.x3 - (sin(2 * t) / 5 - 2 * sin(3 * t) / 15)));
		e = fmax(e, fabs(y.v - (2 * sin(t) - sin(2 * t)) / 3));
	}
	return e;
}

/* Coarsest step count per method: fine enough to be in the asymptotic
 * range, coarse enough that dp5's error stays far above rounding. */
static const int coarse[BRT_NMETHODS] = {400, 100, 40, 20, 10};

static void
check_order(const char *model, double (*err)(brt_Method, int), int m)
{
	int n = coarse[m];
	double e1 = err((brt_Method)m, n), e2 = err((brt_Method)m, 2 * n),
	       e3 = err((brt_Method)m, 4 * n);
	double p1 = log2(e1 / e2), p2 = log2(e2 / e3);

	printf("%-18s %-6s errors %.3e %.3e %.3e  observed order %.3f %.3f\n",
	       model, names[m], e1, e2, e3, p1, p2);
	ck_assert_msg(e3 > 1e-13, "%s %s: error %.3e too close to rounding",
	              model, names[m], e3);
	ck_assert_msg(fabs(p2 - orders[m]) < 0.25,
	              "%s %s: observed order %.3f, expected %d", model, names[m],
	              p2, orders[m]);
}

START_TEST(logistic_orders)
{
	check_order("logistic", logistic_error, _i);
}
END_TEST

START_TEST(oscillator_orders)
{
	check_order("forced_oscillator", oscillator_error, _i);
}
END_TEST

START_TEST(lanes_orders)
{
	check_order("lane_oscillators", lanes_error, _i);
}
END_TEST

int
main(void)
{
	Suite *s = suite_create("convergence");
	TCase *tc = tcase_create("orders");
	SRunner *r;
	int failed;

	tcase_add_loop_test(tc, logistic_orders, 0, BRT_NMETHODS);
	tcase_add_loop_test(tc, oscillator_orders, 0, BRT_NMETHODS);
	tcase_add_loop_test(tc, lanes_orders, 0, BRT_NMETHODS);
	suite_add_tcase(s, tc);
	r = srunner_create(s);
	srunner_run_all(r, CK_NORMAL);
	failed = srunner_ntests_failed(r);
	srunner_free(r);
	return failed ? 1 : 0;
}
