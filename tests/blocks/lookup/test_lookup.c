/*
 * test_lookup.c - the lookup runtime (runtime/brt_lookup.h) on its own.
 *
 * - brt_lut_find gives the piece a linear scan gives, for every guess
 *   (in range or not), on random strictly increasing breakpoints, at
 *   the breakpoints themselves, between them, beyond both ends and NaN;
 * - so every lookup function's result is the same bit for bit whatever
 *   the guesses: remembering the last interval cannot change an output;
 * - the edges: flat at a breakpoint takes that breakpoint's value,
 *   nearest takes the upper point on a tie, linear is exact at the
 *   breakpoints, clipping holds the end values, NaN stays NaN;
 * - the limits: finite tables never give NaN for a number input.  An
 *   input at +-inf with linear extrapolation gives +-inf by the sign of
 *   the end piece's slope (its value where that slope is 0), in 1, 2 and
 *   3 dimensions and through the cubic ppform; breakpoints -1e308 and
 *   1e308 interpolate (the difference overflows, halves do not).  Every
 *   expected value is exact, worked out by hand beside its check.
 *
 * Prints one line per failure and "N checks, M failed"; exits 1 on any.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "brt_lookup.h"

static long checks, failed;

static void
expect(int ok, const char *what, double u, int n, int g)
{
	checks++;
	if (!ok) {
		failed++;
		if (failed <= 20)
			printf("FAIL %s: u %.17g, n %d, guess %d\n", what, u, n, g);
	}
}

static unsigned long long rng = 88172645463325252ULL;

static double
uniform(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}

/* bp[0..n) strictly increasing, unevenly spaced. */
static void
breakpoints(double *bp, int n)
{
	int i;
	bp[0] = -1 + uniform();
	for (i = 1; i < n; i++)
		bp[i] = bp[i - 1] + 0.01 + uniform() * (i % 3 ? 1.0 : 0.1);
}

static int
scan(double u, const double *bp, int n)
{
	int i;
	if (!(u >= bp[0]))
		return 0;
	for (i = 0; i < n - 2; i++)
		if (u < bp[i + 1])
			return i;
	return n - 2;
}

/* A probe: a breakpoint, a point between two, or beyond an end. */
static double
probe(const double *bp, int n, int k)
{
	int i = (int)(uniform() * n);
	switch (k % 5) {
	case 0: return bp[i];
	case 1: return i + 1 < n ? 0.5 * (bp[i] + bp[i + 1]) : bp[i] + 0.3;
	case 2: return bp[0] - uniform();
	case 3: return bp[n - 1] + uniform();
	default: return bp[0] + uniform() * (bp[n - 1] - bp[0]);
	}
}

static int
same(double a, double b)
{
	return memcmp(&a, &b, sizeof a) == 0;
}

static void
search(void)
{
	double bp[40];
	int n, k, g;
	for (n = 2; n <= 40; n++) {
		breakpoints(bp, n);
		for (k = 0; k < 200; k++) {
			double u = k == 199 ? NAN : probe(bp, n, k);
			int want = scan(u, bp, n);
			for (g = -3; g <= n + 3; g++)
				expect(brt_lut_find(u, bp, n, g) == want, "find", u, n, g);
		}
	}
}

/* Every function at random points: the guesses do not matter. */
static void
guesses(void)
{
	enum { N1 = 9, N2 = 6, N3 = 4 };
	double d[N1 + N2 + N3 + 64 * (N1 - 1) * (N2 - 1) * (N3 - 1)];
	int k, g, e, i;

	for (i = 0; i < (int)(sizeof d / sizeof d[0]); i++)
		d[i] = uniform() - 0.5;
	breakpoints(d, N1);
	breakpoints(d + N1, N2);
	breakpoints(d + N1 + N2, N3);
	for (k = 0; k < 2000; k++) {
		double u1 = probe(d, N1, k), u2 = probe(d + N1, N2, k / 5);
		double u3 = probe(d + N1 + N2, N3, k / 25);
		for (e = BRT_LUT_CLIP; e <= BRT_LUT_EXTRAPOLATE; e++) {
			double r[8];
			r[0] = brt_lut_lin1(u1, d, N1, e, 0);
			r[1] = brt_lut_pp1(u1, d, N1, e, 0);
			r[2] = brt_lut_lin2(u1, u2, d, N1, N2, e, 0, 0);
			r[3] = brt_lut_pp2(u1, u2, d, N1, N2, e, 0, 0);
			r[4] = brt_lut_grid3(BRT_LUT_LINEAR, u1, u2, u3, d, N1, N2, N3,
			                     e, 0, 0, 0);
			r[5] = brt_lut_pp3(u1, u2, u3, d, N1, N2, N3, e, 0, 0, 0);
			r[6] = brt_lut_grid2(BRT_LUT_NEAREST, u1, u2, d, N1, N2, e, 0, 0);
			r[7] = brt_lut_flat1(u1, d, N1, e, 0);
			for (g = -1; g <= N1; g++) {
				int g2 = (g * 7) % (N2 + 2) - 1, g3 = g % N3;
				expect(same(r[0], brt_lut_lin1(u1, d, N1, e, g)), "lin1", u1, N1, g);
				expect(same(r[1], brt_lut_pp1(u1, d, N1, e, g)), "pp1", u1, N1, g);
				expect(same(r[2], brt_lut_lin2(u1, u2, d, N1, N2, e, g, g2)),
				       "lin2", u1, N1, g);
				expect(same(r[3], brt_lut_pp2(u1, u2, d, N1, N2, e, g, g2)),
				       "pp2", u1, N1, g);
				expect(same(r[4], brt_lut_grid3(BRT_LUT_LINEAR, u1, u2, u3, d,
				       N1, N2, N3, e, g, g2, g3)), "lin3", u1, N1, g);
				expect(same(r[5], brt_lut_pp3(u1, u2, u3, d, N1, N2, N3, e,
				       g, g2, g3)), "pp3", u1, N1, g);
				expect(same(r[6], brt_lut_grid2(BRT_LUT_NEAREST, u1, u2, d,
				       N1, N2, e, g, g2)), "near2", u1, N1, g);
				expect(same(r[7], brt_lut_flat1(u1, d, N1, e, g)), "flat1",
				       u1, N1, g);
			}
		}
	}
}

static void
edges(void)
{
	/* bp 0 1 3 4, values 10 20 30 40 */
	const double d[] = {0, 1, 3, 4, 10, 20, 30, 40};
	/* a cubic ppform over the same breaks: y = 1 + x on every piece */
	const double p[] = {0, 1, 3, 4, 0, 0, 1, 1, 0, 0, 1, 2, 0, 0, 1, 4};
	int i;

	for (i = 0; i < 4; i++) {
		expect(brt_lut_flat1(d[i], d, 4, BRT_LUT_CLIP, 0) == d[4 + i],
		       "flat at a breakpoint", d[i], 4, 0);
		expect(brt_lut_lin1(d[i], d, 4, BRT_LUT_EXTRAPOLATE, 2) == d[4 + i],
		       "linear at a breakpoint", d[i], 4, 2);
	}
	expect(brt_lut_flat1(0.999, d, 4, BRT_LUT_CLIP, 0) == 10, "flat below", 0.999, 4, 0);
	expect(brt_lut_near1(2.0, d, 4, BRT_LUT_CLIP, 0) == 30, "nearest tie", 2, 4, 0);
	expect(brt_lut_near1(1.999, d, 4, BRT_LUT_CLIP, 0) == 20, "nearest", 1.999, 4, 0);
	expect(brt_lut_near1(-5, d, 4, BRT_LUT_CLIP, 0) == 10, "nearest below", -5, 4, 0);
	expect(brt_lut_near1(9, d, 4, BRT_LUT_CLIP, 0) == 40, "nearest above", 9, 4, 0);
	expect(brt_lut_lin1(-2, d, 4, BRT_LUT_CLIP, 0) == 10, "clip below", -2, 4, 0);
	expect(brt_lut_lin1(7, d, 4, BRT_LUT_CLIP, 0) == 40, "clip above", 7, 4, 0);
	expect(brt_lut_lin1(-2, d, 4, BRT_LUT_EXTRAPOLATE, 0) == -10, "extrapolate below",
	       -2, 4, 0);
	expect(brt_lut_lin1(6, d, 4, BRT_LUT_EXTRAPOLATE, 0) == 60, "extrapolate above",
	       6, 4, 0);
	expect(isnan(brt_lut_lin1(NAN, d, 4, BRT_LUT_CLIP, 0)), "linear NaN", NAN, 4, 0);
	expect(isnan(brt_lut_pp1(NAN, p, 4, BRT_LUT_CLIP, 0)), "spline NaN", NAN, 4, 0);
	expect(isnan(brt_lut_flat1(NAN, d, 4, BRT_LUT_CLIP, 0)), "flat NaN", NAN, 4, 0);
	expect(isnan(brt_lut_near1(NAN, d, 4, BRT_LUT_CLIP, 0)), "nearest NaN", NAN, 4, 0);
	expect(isnan(brt_lut_grid2(BRT_LUT_FLAT, 1, NAN, d, 2, 2, BRT_LUT_CLIP, 0, 0)),
	       "flat 2-D NaN", NAN, 2, 0);
	expect(brt_lut_pp1(-1, p, 4, BRT_LUT_EXTRAPOLATE, 0) == 0, "pp below", -1, 4, 0);
	expect(brt_lut_pp1(6, p, 4, BRT_LUT_EXTRAPOLATE, 0) == 7, "pp above", 6, 4, 0);
	expect(brt_lut_pp1(6, p, 4, BRT_LUT_CLIP, 0) == 5, "pp clipped", 6, 4, 0);
}

/* eq(a, b): equal, infinities and NaN included */
static int
eq(double a, double b)
{
	return a == b || (a != a && b != b);
}

static void
limits(void)
{
	const double inf = 1.0 / 0.0;
	const int X = BRT_LUT_EXTRAPOLATE, C = BRT_LUT_CLIP;
	/* y = 10 u on [0, 1] */
	const double up[] = {0, 1, 0, 10};
	/* flat: 5 on [0, 1] */
	const double flat[] = {0, 1, 5, 5};
	/* y = 10 - 10 u */
	const double down[] = {0, 1, 10, 0};
	/* breakpoints -1e308 and 1e308, values 0 and 10: y(0) = 5 */
	const double wide[] = {-1e308, 1e308, 0, 10};
	/* y = 7 on [0, 1e-300]: u = 1e10 is 1e310 pieces out, flat */
	const double tiny[] = {0, 1e-300, 7, 7};
	/* 2-D on the unit square, bp1 then bp2 then y[i][j]:
	 * y = 2 u1 + u2, and y = u2 (flat in u1) */
	const double plane[] = {0, 1, 0, 1, 0, 1, 2, 3};
	const double ramp2[] = {0, 1, 0, 1, 0, 1, 0, 1};
	/* 3-D on the unit cube: y = u1 + u2 + u3 (corner c: its bits) */
	const double cube[] = {0, 1, 0, 1, 0, 1, 0, 1, 1, 2, 1, 2, 2, 3};
	const int n3[3] = {2, 2, 2}, g3[3] = {0, 0, 0};
	double u3[3] = {inf, 0.5, 0.5};
	/* a one-piece ppform on [0, 1]: the constant 3 */
	const double const3[] = {0, 1, 0, 0, 0, 3};
	/* one bicubic piece on the unit square: coefficient c[4 a1 + a2] of
	 * u1^(3-a1) u2^(3-a2); y = u1 u2 (c[10] = 1), and y = u2 (c[14]) */
	double uv[4 + 16] = {0, 1, 0, 1}, v2[4 + 16] = {0, 1, 0, 1};
	double pu[2];
	const int n2[2] = {2, 2}, g2[2] = {0, 0};

	uv[4 + 10] = 1;
	v2[4 + 14] = 1;
	expect(eq(brt_lut_lin1(inf, up, 2, X, 0), inf), "lin1 up +inf", inf, 2, 0);
	expect(eq(brt_lut_lin1(-inf, up, 2, X, 0), -inf), "lin1 up -inf", -inf, 2, 0);
	expect(eq(brt_lut_lin1(inf, down, 2, X, 0), -inf), "lin1 down +inf", inf, 2, 0);
	expect(eq(brt_lut_lin1(inf, flat, 2, X, 0), 5), "lin1 flat +inf", inf, 2, 0);
	expect(eq(brt_lut_lin1(-inf, flat, 2, X, 0), 5), "lin1 flat -inf", -inf, 2, 0);
	expect(eq(brt_lut_lin1(inf, up, 2, C, 0), 10), "lin1 clip +inf", inf, 2, 0);
	expect(eq(brt_lut_lin1(-inf, up, 2, C, 0), 0), "lin1 clip -inf", -inf, 2, 0);
	expect(eq(brt_lut_lin1(0, wide, 2, C, 0), 5), "lin1 +-1e308 at 0", 0, 2, 0);
	expect(eq(brt_lut_lin1(0, wide, 2, X, 0), 5), "lin1 +-1e308 at 0 (x)", 0, 2, 0);
	/* 5e307 is three quarters of the way: 7.5 */
	expect(eq(brt_lut_lin1(5e307, wide, 2, X, 0), 7.5), "lin1 +-1e308 at 5e307", 5e307, 2, 0);
	expect(eq(brt_lut_lin1(1e10, tiny, 2, X, 0), 7), "lin1 tiny piece", 1e10, 2, 0);
	expect(eq(brt_lut_lin1(NAN, up, 2, X, 0), NAN), "lin1 NaN", NAN, 2, 0);
	/* 2 u1 + u2 at (inf, 0.5): inf; (-inf, 0.5): -inf; along u1 = t,
	 * u2 = -t: 2t - t = t, so (inf, -inf) is inf */
	expect(eq(brt_lut_lin2(inf, 0.5, plane, 2, 2, X, 0, 0), inf), "lin2 (inf, .5)", inf, 2, 0);
	expect(eq(brt_lut_lin2(-inf, 0.5, plane, 2, 2, X, 0, 0), -inf), "lin2 (-inf, .5)", -inf, 2, 0);
	expect(eq(brt_lut_lin2(0.5, -inf, plane, 2, 2, X, 0, 0), -inf), "lin2 (.5, -inf)", -inf, 2, 0);
	expect(eq(brt_lut_lin2(inf, -inf, plane, 2, 2, X, 0, 0), inf), "lin2 (inf, -inf)", inf, 2, 0);
	expect(eq(brt_lut_lin2(inf, 0.5, ramp2, 2, 2, X, 0, 0), 0.5), "lin2 flat (inf, .5)", inf, 2, 0);
	expect(eq(brt_lut_lin2(inf, 0.5, plane, 2, 2, C, 0, 0), 2.5), "lin2 clip (inf, .5)", inf, 2, 0);
	expect(eq(brt_lut_grid2(BRT_LUT_LINEAR, inf, 0.5, plane, 2, 2, X, 0, 0), inf), "grid2 (inf, .5)", inf, 2, 0);
	expect(eq(brt_lut_gridn(BRT_LUT_LINEAR, 3, u3, cube, n3, X, g3), inf), "grid3 (inf, .5, .5)", inf, 2, 0);
	u3[0] = -inf;
	u3[2] = inf;
	/* -t + 0.5 + t: the terms in t cancel, the rest is 0.5 */
	expect(eq(brt_lut_gridn(BRT_LUT_LINEAR, 3, u3, cube, n3, X, g3), 0.5), "grid3 (-inf, .5, inf)", inf, 2, 0);
	expect(eq(brt_lut_pp1(-inf, const3, 2, X, 0), 3), "pp1 flat -inf", -inf, 2, 0);
	expect(eq(brt_lut_pp1(inf, const3, 2, X, 0), 3), "pp1 flat +inf", inf, 2, 0);
	/* u1 u2 at (inf, 0.5): 0.5 u1, inf; at (inf, -inf)... u2 clips
	 * linearly too: u1 u2 = -t^2, -inf */
	expect(eq(brt_lut_pp2(inf, 0.5, uv, 2, 2, X, 0, 0), inf), "pp2 u1u2 (inf, .5)", inf, 2, 0);
	expect(eq(brt_lut_pp2(inf, -inf, uv, 2, 2, X, 0, 0), -inf), "pp2 u1u2 (inf, -inf)", inf, 2, 0);
	expect(eq(brt_lut_pp2(inf, 0.5, v2, 2, 2, X, 0, 0), 0.5), "pp2 u2 (inf, .5)", inf, 2, 0);
	expect(eq(brt_lut_pp2(inf, 0.5, uv, 2, 2, C, 0, 0), 0.5), "pp2 clip (inf, .5)", inf, 2, 0);
	pu[0] = inf;
	pu[1] = 0.5;
	expect(eq(brt_lut_ppn(2, pu, uv, n2, X, g2), inf), "ppn u1u2 (inf, .5)", inf, 2, 0);
	expect(eq(brt_lut_ppn(2, pu, v2, n2, X, g2), 0.5), "ppn u2 (inf, .5)", inf, 2, 0);
	pu[1] = NAN;
	expect(eq(brt_lut_ppn(2, pu, v2, n2, X, g2), NAN), "ppn NaN", NAN, 2, 0);
}

/* The index inputs of InterpolationUsingPrelookup and DirectLookupTable:
 * truncated toward zero, clipped, NaN passed on; the segment of
 * LookupDynamic on equal or decreasing breakpoints: no crash, inf or
 * NaN; Prelookup and InterpolationUsingPrelookup at +-inf and NaN. */
static void
indices(void)
{
	const double y[5] = {10, 11, 12, 13, 14}, y2[6] = {1, 2, 3, 4, 5, 6};
	const double bp[5] = {0, 1, 2, 3, 4};
	const double bpy[10] = {0, 1, 2, 3, 4, 10, 11, 12, 13, 14};
	const double big = 1e300 * 1e10;
	double v;

	expect(brt_lut_kidx(-0.5, 5) == 0, "kidx -0.5", -0.5, 5, -1);
	expect(brt_lut_kidx(2.9, 5) == 2, "kidx 2.9", 2.9, 5, -1);
	expect(brt_lut_kidx(3.0, 5) == 3, "kidx 3", 3.0, 5, -1);
	expect(brt_lut_kidx(1e300, 5) == 3, "kidx 1e300", 1e300, 5, -1);
	expect(brt_lut_kidx(-big, 5) == 0, "kidx -inf", -big, 5, -1);
	expect(brt_lut_kidx(NAN, 5) == -1, "kidx nan", NAN, 5, -1);
	expect(brt_lut_didx(4.99, 5) == 4, "didx 4.99", 4.99, 5, -1);
	expect(brt_lut_didx(big, 5) == 4, "didx inf", big, 5, -1);
	expect(brt_lut_didx(-3, 5) == 0, "didx -3", -3, 5, -1);
	expect(brt_lut_direct1(2.5, y, 5) == 12, "direct1", 2.5, 5, -1);
	expect(isnan(brt_lut_direct1(NAN, y, 5)), "direct1 nan", NAN, 5, -1);
	expect(brt_lut_direct2(1.2, 7, y2, 2, 3) == 6, "direct2", 1.2, 2, -1);
	expect(isnan(brt_lut_direct2(0, NAN, y2, 2, 3)), "direct2 nan", NAN, 2,
	       -1);
	expect(isnan(brt_lut_ipre1(NAN, 0.5, y, 5)), "ipre1 nan k", NAN, 5, -1);
	expect(isnan(brt_lut_ipre1(1, NAN, y, 5)), "ipre1 nan f", NAN, 5, -1);
	expect(brt_lut_ipre1(9, 1.5, y, 5) == 14.5, "ipre1 beyond", 9, 5, -1);
	/* Prelookup and the pair at infinity: the limit, as Lookup1D */
	v = brt_lut_ipre1(brt_lut_prek(big, bp, 5),
	                  brt_lut_pref(big, bp, 5, BRT_LUT_EXTRAPOLATE), y, 5);
	/* brt_lut_lin1 takes the breakpoints and the values in one array */
	expect(v == big && v == brt_lut_lin1(big, bpy, 5, BRT_LUT_EXTRAPOLATE,
	                                     -1), "ipre1 +inf", big, 5, -1);
	expect(brt_lut_pref(big, bp, 5, BRT_LUT_CLIP) == 1.0, "pref clip inf",
	       big, 5, -1);
	expect(brt_lut_prek(NAN, bp, 5) == 0.0 &&
	       isnan(brt_lut_pref(NAN, bp, 5, BRT_LUT_CLIP)), "pre nan", NAN, 5,
	       -1);
	/* LookupDynamic's segment on bad breakpoints: finite or not, no trap */
	v = brt_lut_seg(0.5, 1, 1, 2, 3);
	expect(!BRT_LUT_FINITE(v) || v == v, "seg equal", 0.5, 2, -1);
	v = brt_lut_seg(0.5, 2, 1, 2, 3);
	expect(v == 3.5, "seg decreasing", 0.5, 2, -1);
	expect(brt_lut_seg(1.5, 1, 2, 2, 4) == 3, "seg", 1.5, 2, -1);
}

int
main(void)
{
	search();
	guesses();
	edges();
	limits();
	indices();
	printf("%ld checks, %ld failed\n", checks, failed);
	return failed != 0;
}
