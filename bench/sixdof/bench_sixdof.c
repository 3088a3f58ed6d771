/*
 * bench_sixdof.c - times one RK4 step of NASA check case 6 (a sphere
 * with drag falling through the US 1976 atmosphere, rotating WGS-84
 * earth, J2 gravitation: diagrams/nasa/atmos_06.xml) as blockc
 * generates it, atmos_06_step(BRT_RK4, ...), against the same equations
 * written by hand (hand_ecef.c), side by side in one process.
 *
 *   bench_sixdof [--rounds R] [--sims S] [--steps N] [--one VARIANT]
 *
 * One sample of a variant is S simulations of N steps of h = 0.01 s
 * from the initial state (N = 3000 is the check case's 30 s; the sphere
 * stays in the troposphere), and the clock brackets only the loop of
 * step calls.  A round takes one sample of each variant, in an order
 * that alternates from round to round; the report gives each variant's
 * best round, the ratio of the best rounds and the median of the
 * per-round ratios.  Before timing, one simulation of each is run and
 * the final states compared, relative to the size of each state vector
 * (position, velocity, quaternion, rates); the program exits with
 * status 1 when they differ by more than 1e-9.
 *
 * --one runs VARIANT alone, untimed (R*S simulations), for perf or
 * callgrind: the step loop of variant v is the function run_v.
 */
#define _POSIX_C_SOURCE 199309L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "atmos_06.h"
#include "hand_ecef.h"

#define H 0.01
#define MAXROUNDS 100

static atmos_06_Params gen_p;
static atmos_06_States gen_x;
static atmos_06_Inputs gen_u;
static double hand_x[HAND_NX];

static void
reset_generated(void)
{
	atmos_06_default_params(&gen_p);
	atmos_06_init(&gen_x, &gen_p);
	gen_u.t0 = 0.0;
}

static void
run_generated(long n)
{
	long k;

	for (k = 0; k < n; k++)
		atmos_06_step(BRT_RK4, (double)k * H, H, &gen_x, &gen_u, &gen_p);
}

static const double *
state_generated(void)
{
	return gen_x.eom;
}

static void
reset_hand(void)
{
	hand_ecef_init(hand_x);
}

static void
run_hand(long n)
{
	long k;

	for (k = 0; k < n; k++)
		hand_ecef_rk4_step(H, hand_x);
}

static const double *
state_hand(void)
{
	return hand_x;
}

typedef struct {
	const char *name;
	const char *what;
	void (*reset)(void);
	void (*run)(long n);
	const double *(*state)(void);
} Variant;

static const Variant variants[] = {
	{"generated", "blockc's atmos_06_step(BRT_RK4, ...)",
	    reset_generated, run_generated, state_generated},
	{"hand", "hand_ecef_rk4_step, hand_ecef.c",
	    reset_hand, run_hand, state_hand},
};
#define NVAR ((int)(sizeof variants / sizeof variants[0]))

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int
cmp_double(const void *a, const void *b)
{
	const double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

static double
median(const double *v, int n)
{
	double s[MAXROUNDS];

	memcpy(s, v, (size_t)n * sizeof *v);
	qsort(s, (size_t)n, sizeof *s, cmp_double);
	return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

static double
minimum(const double *v, int n)
{
	double m = v[0];
	int i;

	for (i = 1; i < n; i++)
		if (v[i] < m)
			m = v[i];
	return m;
}

/* Seconds per step of one sample: sims simulations of n steps each. */
static double
sample(const Variant *v, int sims, long n)
{
	double total = 0.0;
	int s;

	for (s = 0; s < sims; s++) {
		double t0;

		v->reset();
		t0 = now();
		v->run(n);
		total += now() - t0;
	}
	return total / ((double)sims * (double)n);
}

/* The largest difference between a and b over the elements [at, at+n),
 * relative to the norm of a's (absolute where that is 0). */
static double
group_diff(const double *a, const double *b, int at, int n)
{
	double d = 0.0, s = 0.0;
	int i;

	for (i = at; i < at + n; i++) {
		if (fabs(a[i] - b[i]) > d)
			d = fabs(a[i] - b[i]);
		s += a[i] * a[i];
	}
	return s > 0.0 ? d / sqrt(s) : d;
}

/* One simulation of n steps of each variant from its own initial state;
 * prints the differences and returns the largest. */
static double
check(long n)
{
	static const struct { const char *name; int at, n; } group[] = {
		{"r_i", 0, 3}, {"v_i", 3, 3}, {"q", 6, 4}, {"w", 10, 3},
	};
	double g[HAND_NX], d0 = 0.0, worst = 0.0;
	atmos_06_Outputs y;
	int i;

	variants[0].reset();
	variants[1].reset();
	for (i = 0; i < HAND_NX; i++)
		if (fabs(state_generated()[i] - state_hand()[i]) > d0)
			d0 = fabs(state_generated()[i] - state_hand()[i]);
	printf("initial states: max |generated - hand| = %.3g\n", d0);
	variants[0].run(n);
	memcpy(g, state_generated(), sizeof g);
	variants[1].run(n);
	atmos_06_outputs((double)n * H, &gen_x, &gen_u, &gen_p, &y);
	printf("after %ld steps (t = %g s): height generated %.9f ft, hand %.9f ft\n",
	    n, (double)n * H, y.altitudeMsl_ft, hand_ecef_height(state_hand()));
	printf("final state, max |generated - hand| / |generated|, per vector:");
	for (i = 0; i < 4; i++) {
		double d = group_diff(g, state_hand(), group[i].at, group[i].n);

		printf(" %s %.3g", group[i].name, d);
		if (d > worst)
			worst = d;
	}
	printf("\n");
	return worst;
}

static void
usage(void)
{
	fprintf(stderr, "usage: bench_sixdof [--rounds R] [--sims S] [--steps N] [--one VARIANT]\n");
	exit(2);
}

int
main(int argc, char **argv)
{
	static double t[NVAR][MAXROUNDS], ratio[MAXROUNDS];
	int rounds = 5, sims = 160, i, r, v;
	long steps = 3000;
	const char *one = NULL;
	double worst;

	for (i = 1; i < argc; i++) {
		if (i + 1 >= argc)
			usage();
		else if (!strcmp(argv[i], "--rounds"))
			rounds = atoi(argv[++i]);
		else if (!strcmp(argv[i], "--sims"))
			sims = atoi(argv[++i]);
		else if (!strcmp(argv[i], "--steps"))
			steps = atol(argv[++i]);
		else if (!strcmp(argv[i], "--one"))
			one = argv[++i];
		else
			usage();
	}
	if (rounds < 1 || rounds > MAXROUNDS || sims < 1 || steps < 1)
		usage();

	if (one) {
		for (v = 0; v < NVAR; v++)
			if (!strcmp(variants[v].name, one))
				break;
		if (v == NVAR) {
			fprintf(stderr, "bench_sixdof: no variant '%s' (generated, hand)\n", one);
			return 2;
		}
		for (r = 0; r < rounds * sims; r++) {
			variants[v].reset();
			variants[v].run(steps);
		}
		printf("%s: %d x %ld steps, final x[0] %.17g\n", one, rounds * sims,
		    steps, variants[v].state()[0]);
		return 0;
	}

	worst = check(steps);

	for (v = 0; v < NVAR; v++)  /* warm-up */
		sample(&variants[v], 1, steps);
	for (r = 0; r < rounds; r++) {
		for (i = 0; i < NVAR; i++) {
			v = r % 2 ? NVAR - 1 - i : i;
			t[v][r] = sample(&variants[v], sims, steps);
		}
		ratio[r] = t[0][r] / t[1][r];
	}

	printf("\n%d rounds x %d simulations x %ld steps (h = %g)\n", rounds, sims, steps, H);
	printf("%-10s %10s %10s  %s\n", "variant", "ns/step", "median", "");
	for (v = 0; v < NVAR; v++)
		printf("%-10s %10.1f %10.1f  %s\n", variants[v].name,
		    1e9 * minimum(t[v], rounds), 1e9 * median(t[v], rounds),
		    variants[v].what);
	printf("generated/hand: %.3f (best rounds), %.3f (median of per-round ratios)\n",
	    minimum(t[0], rounds) / minimum(t[1], rounds), median(ratio, rounds));
	printf("target generated/hand <= 1.15: %s\n",
	    minimum(t[0], rounds) / minimum(t[1], rounds) <= 1.15 ? "met" : "NOT met");
	if (worst > 1e-9) {
		printf("FAIL: final states differ by %.3g (relative), more than 1e-9\n", worst);
		return 1;
	}
	return 0;
}
