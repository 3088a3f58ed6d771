/*
 * rk4_kvasnica.c - times the RK4 step that blockc generates for
 * diagrams/kvasnica_longitudinal.xml against two hand-written steps of
 * the same model (bench_variants.h): (a) hand-fused, written for speed,
 * and (b) the structure of Simulink-Coder style generated code.
 *
 * The machines this runs on are shared and noisy, so the benchmark
 * measures ratios, never absolute times: every repetition times each
 * variant once, side by side, in an order rotated from one repetition to
 * the next, and the report gives the median over repetitions of the
 * per-repetition ratios to the hand-fused step (and the ratio of the
 * fastest repetitions).  One sample of a variant is `sims` simulations
 * of `steps` steps from the initial state; the clock runs only around
 * the loop of step calls.  Before timing, every variant's final state is
 * compared with the generated one's.
 *
 *   rk4_kvasnica [--reps R] [--sims S] [--steps N] [--one VARIANT] [--list]
 *
 * --one runs VARIANT alone, untimed (R*S simulations), for instruction
 * counts under valgrind: the step loop of variant v is the function
 * run_v, so `valgrind --tool=callgrind --toggle-collect=run_v` counts
 * exactly the steps (bench/run.sh does this when valgrind is installed).
 *
 */
#define _POSIX_C_SOURCE 199309L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "kvasnica_longitudinal.h"
#include "bench_variants.h"

#define H 0.01

/* Each variant's data, set up outside the timed loop. */
static kvasnica_longitudinal_Params gen_p;
static kvasnica_longitudinal_States gen_x;
static kvasnica_longitudinal_Inputs gen_u;
static HandCoef hand_c;
static HandStates hand_x;
static double aos_x[KV_NTF][KV_ORD];

static double
gen_state_of(const kvasnica_longitudinal_States *x, int tf, int j)
{
	/* blockc puts the four TFs in one lane group, x->lanes_V_throttle[state][lane],
	 * lanes in document order: V_throttle, V_elevator, alpha_throttle,
	 * alpha_elevator (the order of this benchmark's TFs) */
	return x->lanes_V_throttle[j][tf];
}

static void
reset_generated(void)
{
	kvasnica_longitudinal_default_params(&gen_p);
	kvasnica_longitudinal_init(&gen_x, &gen_p);
	gen_u.t0 = 0.0;
}

static void
run_generated(long n)
{
	long k;

	for (k = 0; k < n; k++)
		kvasnica_longitudinal_step(BRT_RK4, (double)k * H, H, &gen_x, &gen_u, &gen_p);
}

static double
state_generated(int tf, int j)
{
	return gen_state_of(&gen_x, tf, j);
}

static void
reset_hand(void)
{
	hand_setup(&hand_c, &hand_x);
}

static void
run_hand(long n)
{
	long k;

	for (k = 0; k < n; k++)
		hand_rk4_step(H, &hand_x, &hand_c);
}

static double
state_hand(int tf, int j)
{
	return hand_state(&hand_x, tf, j);
}

static void
reset_hand_aos(void)
{
	hand_setup(&hand_c, &hand_x);
	memset(aos_x, 0, sizeof aos_x);
}

static void
run_hand_aos(long n)
{
	long k;

	for (k = 0; k < n; k++)
		hand_aos_rk4_step(H, aos_x, &hand_c);
}

static double
state_hand_aos(int tf, int j)
{
	return aos_x[tf][j];
}

static void
reset_simulink(void)
{
	sl_initialize(H);
}

static void
run_simulink(long n)
{
	long k;

	for (k = 0; k < n; k++)
		sl_step();
}

static double
state_simulink(int tf, int j)
{
	return sl_state(tf, j);
}


typedef struct {
	const char *name;
	const char *what;
	void (*reset)(void);
	void (*run)(long n);
	double (*state)(int tf, int j);
} Variant;

/* The reference, generated, comes first; hand, the denominator of the
 * ratios, second. */
static const Variant variants[] = {
	{"generated", "blockc's kvasnica_longitudinal_step(BRT_RK4, ...)",
	    reset_generated, run_generated, state_generated},
	{"hand", "(a) hand-fused, TFs side by side (SoA)",
	    reset_hand, run_hand, state_hand},
	{"hand_aos", "(a') hand-fused, TF after TF (generated layout)",
	    reset_hand_aos, run_hand_aos, state_hand_aos},
	{"simulink", "(b) Simulink-Coder style, outputs+derivs per stage",
	    reset_simulink, run_simulink, state_simulink},
};
#define NVAR ((int)(sizeof variants / sizeof variants[0]))
#define MAXREPS 1000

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
	double s[MAXREPS];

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

/* Runs every variant once from the initial state and compares its final
 * state with the generated one's.  Returns the largest difference,
 * relative to the largest state of the generated run. */
static double
check(long n)
{
	double ref[KV_NTF][KV_ORD], scale = 0.0, worst = 0.0;
	int v, tf, j;

	variants[0].reset();
	variants[0].run(n);
	for (tf = 0; tf < KV_NTF; tf++)
		for (j = 0; j < KV_ORD; j++) {
			ref[tf][j] = variants[0].state(tf, j);
			if (fabs(ref[tf][j]) > scale)
				scale = fabs(ref[tf][j]);
		}
	{
		kvasnica_longitudinal_Outputs y;

		kvasnica_longitudinal_outputs((double)n * H, &gen_x, &gen_u, &gen_p, &y);
		printf("generated after %ld steps (t = %g s): dV = %.6f m/s, dalpha = %.6f rad\n",
		    n, (double)n * H, y.dV, y.dalpha);
	}
	printf("final state vs generated (max |difference| / max |x| = %.3g):\n", scale);
	for (v = 1; v < NVAR; v++) {
		double d = 0.0;

		variants[v].reset();
		variants[v].run(n);
		for (tf = 0; tf < KV_NTF; tf++)
			for (j = 0; j < KV_ORD; j++) {
				double e = fabs(variants[v].state(tf, j) - ref[tf][j]);

				if (e > d)
					d = e;
			}
		printf("  %-10s %.3g\n", variants[v].name, d / scale);
		if (d / scale > worst)
			worst = d / scale;
	}
	return worst;
}

static void
usage(void)
{
	fprintf(stderr, "usage: rk4_kvasnica [--reps R] [--sims S] [--steps N] [--one VARIANT] [--list]\n");
	exit(2);
}

int
main(int argc, char **argv)
{
	static double t[NVAR][MAXREPS], ratio[NVAR][MAXREPS];
	int reps = 15, sims = 20, i, r, v;
	long steps = 3000;
	const char *one = NULL;
	double worst;

	for (i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "--list")) {
			for (v = 0; v < NVAR; v++)
				printf("%s\n", variants[v].name);
			return 0;
		} else if (i + 1 >= argc)
			usage();
		else if (!strcmp(argv[i], "--reps"))
			reps = atoi(argv[++i]);
		else if (!strcmp(argv[i], "--sims"))
			sims = atoi(argv[++i]);
		else if (!strcmp(argv[i], "--steps"))
			steps = atol(argv[++i]);
		else if (!strcmp(argv[i], "--one"))
			one = argv[++i];
		else
			usage();
	}
	if (reps < 1 || reps > MAXREPS || sims < 1 || steps < 1)
		usage();

	if (one) {
		for (v = 0; v < NVAR; v++)
			if (!strcmp(variants[v].name, one))
				break;
		if (v == NVAR) {
			fprintf(stderr, "rk4_kvasnica: no variant '%s' (try --list)\n", one);
			return 2;
		}
		for (r = 0; r < reps * sims; r++) {
			variants[v].reset();
			variants[v].run(steps);
		}
		printf("%s: %d x %ld steps, final x0 of V_throttle %.17g\n",
		    one, reps * sims, steps, variants[v].state(0, 0));
		return 0;
	}

	worst = check(steps);

	for (v = 0; v < NVAR; v++)  /* warm-up */
		sample(&variants[v], sims, steps);
	for (r = 0; r < reps; r++) {
		for (i = 0; i < NVAR; i++) {
			/* rotate the order, and reverse it every other time */
			int k = (r / 2 + i) % NVAR;

			v = r % 2 ? NVAR - 1 - k : k;
			t[v][r] = sample(&variants[v], sims, steps);
		}
		for (v = 0; v < NVAR; v++)
			ratio[v][r] = t[v][r] / t[1][r];
	}

	printf("\n%d repetitions x %d simulations x %ld steps (h = %g)\n", reps, sims, steps, H);
	printf("%-10s %10s %10s %12s %12s  %s\n", "variant", "ns/step", "min", "ratio(med)", "ratio(min)", "");
	for (v = 0; v < NVAR; v++)
		printf("%-10s %10.1f %10.1f %12.3f %12.3f  %s\n", variants[v].name,
		    1e9 * median(t[v], reps), 1e9 * minimum(t[v], reps),
		    median(ratio[v], reps), minimum(t[v], reps) / minimum(t[1], reps),
		    variants[v].what);
	printf("ratio(med): median over repetitions of time/time(hand) in the same repetition\n");
	printf("target generated/hand <= 1.15: %s\n",
	    median(ratio[0], reps) <= 1.15 ? "met" : "NOT met");
	if (worst > 1e-12) {
		printf("FAIL: final states differ by %.3g (relative), more than 1e-12\n", worst);
		return 1;
	}
	return 0;
}
