/*
 * bench_lookup.c - nanoseconds per lookup of runtime/brt_lookup.h, the
 * functions generated lookup blocks call, on tables of the seed's lift
 * table's shape: 54 breakpoints (1-D) and 54 x 7 (2-D), linear and
 * bicubic spline (its ppform from blockc's own lookup_pp.c).
 *
 *   bench_lookup [evaluations]        (default 4194304 per case)
 *
 * Inputs either move slowly (a step of 1/50 of a piece per call, back
 * and forth over the table, as a simulated angle of attack does) or
 * jump at random over the table.  Each is timed with the search started
 * at the piece the previous input fell in (the block's remembered
 * interval: mostly a hit when slow) and from nothing (guess 0: a full
 * bisection).  The guesses are computed before the clock starts, so the
 * loop times the lookup alone.  Best of 5 runs per case.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "brt_lookup.h"
#include "lookup.h"

enum { NA = 54, NF = 7 };

static double
now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static unsigned long long rng = 0x9e3779b97f4a7c15ULL;

static double
uniform(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}

typedef struct {
	const char *name;
	int dims, spline;
	const double *d;
} Case;

/* One timed pass; returns the sum so that nothing is optimised away. */
static double
pass(const Case *c, long n, const double *u1, const double *u2,
     const int *g1, const int *g2)
{
	double s = 0;
	long k;
	if (c->dims == 1 && !c->spline)
		for (k = 0; k < n; k++)
			s += brt_lut_lin1(u1[k], c->d, NA, BRT_LUT_CLIP, g1[k]);
	else if (c->dims == 1)
		for (k = 0; k < n; k++)
			s += brt_lut_pp1(u1[k], c->d, NA, BRT_LUT_CLIP, g1[k]);
	else if (!c->spline)
		for (k = 0; k < n; k++)
			s += brt_lut_lin2(u1[k], u2[k], c->d, NA, NF, BRT_LUT_CLIP,
			                  g1[k], g2[k]);
	else
		for (k = 0; k < n; k++)
			s += brt_lut_pp2(u1[k], u2[k], c->d, NA, NF, BRT_LUT_CLIP,
			                 g1[k], g2[k]);
	return s;
}

int
main(int argc, char **argv)
{
	long n = argc > 1 ? atol(argv[1]) : 4194304L, k;
	static const double flap[NF] = {0, 1, 5, 10, 20, 25, 30};
	double alpha[NA], z[NA * NF], *lin1, *lin2, *pp1, *pp2, sink = 0;
	const double *bp[2];
	double *u1[2], *u2[2];
	int *g1[2][2], *g2[2][2], i, j, mode, hint, r;
	int nn[2] = {NA, NF};
	Case cases[4];

	for (i = 0; i < NA; i++)
		alpha[i] = -10 + i + 0.3 * sin(i);      /* uneven, like data */
	for (i = 0; i < NA; i++)
		for (j = 0; j < NF; j++)
			z[i * NF + j] = sin(0.1 * alpha[i]) + 0.02 * flap[j];
	bp[0] = alpha;
	bp[1] = flap;
	lin1 = malloc((NA + NA) * sizeof *lin1);
	lin2 = malloc((NA + NF + NA * NF) * sizeof *lin2);
	pp1 = malloc((NA + 4 * (NA - 1)) * sizeof *pp1);
	pp2 = malloc((NA + NF + 16 * (NA - 1) * (NF - 1)) * sizeof *pp2);
	for (i = 0; i < NA; i++) {
		lin1[i] = lin2[i] = pp1[i] = pp2[i] = alpha[i];
		lin1[NA + i] = z[i * NF];
	}
	for (j = 0; j < NF; j++)
		lin2[NA + j] = pp2[NA + j] = flap[j];
	for (i = 0; i < NA * NF; i++)
		lin2[NA + NF + i] = z[i];
	{
		double *c1 = pp_tensor(PP_SPLINE, 1, nn, bp, lin1 + NA);
		double *c2 = pp_tensor(PP_SPLINE, 2, nn, bp, z);
		for (i = 0; i < 4 * (NA - 1); i++)
			pp1[NA + i] = c1[i];
		for (i = 0; i < 16 * (NA - 1) * (NF - 1); i++)
			pp2[NA + NF + i] = c2[i];
	}
	cases[0] = (Case){"linear", 1, 0, lin1};
	cases[1] = (Case){"spline", 1, 1, pp1};
	cases[2] = (Case){"linear", 2, 0, lin2};
	cases[3] = (Case){"spline", 2, 1, pp2};

	/* inputs: mode 0 slow, 1 random; guesses: [mode][hint] */
	for (mode = 0; mode < 2; mode++) {
		double a = alpha[0], da = 1.0 / 50, f = 0, df = 0.5 / 50;
		u1[mode] = malloc((size_t)n * sizeof *u1[mode]);
		u2[mode] = malloc((size_t)n * sizeof *u2[mode]);
		for (hint = 0; hint < 2; hint++) {
			g1[mode][hint] = calloc((size_t)n, sizeof *g1[mode][hint]);
			g2[mode][hint] = calloc((size_t)n, sizeof *g2[mode][hint]);
		}
		for (k = 0; k < n; k++) {
			if (mode == 0) {
				if (a + da > alpha[NA - 1] || a + da < alpha[0])
					da = -da;
				if (f + df > flap[NF - 1] || f + df < flap[0])
					df = -df;
				a += da;
				f += df;
				u1[mode][k] = a;
				u2[mode][k] = f;
			} else {
				u1[mode][k] = alpha[0] + uniform() * (alpha[NA - 1] - alpha[0]);
				u2[mode][k] = flap[0] + uniform() * (flap[NF - 1] - flap[0]);
			}
			if (k > 0) {
				g1[mode][1][k] = brt_lut_find(u1[mode][k - 1], alpha, NA, 0);
				g2[mode][1][k] = brt_lut_find(u2[mode][k - 1], flap, NF, 0);
			}
		}
	}

	printf("ns per lookup, %ld evaluations per case, best of 5\n\n", n);
	printf("%-8s %-4s %-10s %12s %12s\n", "method", "dims", "input",
	       "last piece", "bisection");
	for (i = 0; i < 4; i++)
		for (mode = 0; mode < 2; mode++) {
			double best[2];
			for (hint = 1; hint >= 0; hint--) {
				best[hint] = INFINITY;
				for (r = 0; r < 5; r++) {
					double t0 = now(), t;
					sink += pass(&cases[i], n, u1[mode], u2[mode],
					             g1[mode][hint], g2[mode][hint]);
					t = (now() - t0) / n * 1e9;
					if (t < best[hint])
						best[hint] = t;
				}
			}
			printf("%-8s %-4d %-10s %12.2f %12.2f\n", cases[i].name,
			       cases[i].dims, mode ? "random" : "slow", best[1], best[0]);
		}
	printf("\n(checksum %.6g)\n", sink);
	return 0;
}
