/*
 * brt_lookup.h - the lookup-table functions that generated code calls
 * (the Lookup1D, Lookup2D and LookupND blocks of docs/blocks.md).
 *
 * Every function is static inline and BLOCKC_HOSTDEV, so one definition
 * serves C, C++ and CUDA device code.  None allocates or keeps state: a
 * block's table is a constant array that blockc writes into the generated
 * source (one static inline accessor per block, <m>_<block>_table()), and
 * the interval a lookup found last time is handed back in as `guess`.
 *
 * Layout of a table array d, for D dimensions with n1 ... nD breakpoints:
 *
 *   d[0 .. n1-1]           breakpoints of input 1, strictly increasing
 *   ...                    breakpoints of inputs 2 .. D
 *   then, for flat, nearest and linear: the n1*...*nD table values,
 *   row-major (the last input's index runs fastest);
 *   for the cubic methods (spline, natural, akima): the ppform, per
 *   piece (i1, ..., iD), row-major, the 4^D coefficients c[a1, ..., aD]
 *   (row-major again) of (u1 - bp1[i1])^(3-a1) ... (uD - bpD[iD])^(3-aD).
 *   Piece i of input k covers bpk[i] <= uk < bpk[i+1].
 *
 * Results never depend on `guess`: it is only where the search starts.
 * brt_lut_find is exactly the binary search's answer for every guess,
 * out-of-range ones included, so a remembered interval is an
 * optimisation that cannot change a bit of any output.
 */
#ifndef BRT_LOOKUP_H
#define BRT_LOOKUP_H

#include "brt_model.h"

/* Extrapolation beyond the first and last breakpoints. */
enum {
	BRT_LUT_CLIP,        /* the input is clamped to the breakpoint range */
	BRT_LUT_EXTRAPOLATE  /* linearly: the end piece's tangent continues */
};

/* The interpolation of brt_lut_gridn. */
enum { BRT_LUT_FLAT, BRT_LUT_NEAREST, BRT_LUT_LINEAR };

/* The most inputs a LookupND takes. */
#define BRT_LUT_MAXDIMS 4

/* Returns the piece i, 0 <= i <= n-2, with bp[i] <= u < bp[i+1]; 0 below
 * bp[0] (and for a NaN u), n-2 at and above bp[n-1].  n >= 2.  The search
 * tries guess, then bisects: without a branch per halving (the select
 * compiles to a conditional move), since at random inputs each
 * comparison would be a coin toss for the branch predictor. */
static inline BLOCKC_HOSTDEV int
brt_lut_find(double u, const double *bp, int n, int guess)
{
	int lo = 0, len = n - 1;

	if (guess >= 0 && guess <= n - 2 && u >= bp[guess] &&
	    (u < bp[guess + 1] || guess == n - 2))
		return guess;
	/* the piece is the last lo + k, k < len, with bp[lo + k] <= u */
	while (len > 1) {
		int half = len / 2;
		lo = u >= bp[lo + half] ? lo + half : lo;
		len -= half;
	}
	return lo;
}

/* u clamped to [lo, hi]; NaN stays NaN (fmin and fmax would drop it). */
static inline BLOCKC_HOSTDEV double
brt_lut_clamp(double u, double lo, double hi)
{
	return u < lo ? lo : u > hi ? hi : u;
}

/* ---- flat, nearest, linear ------------------------------------------------ */

/* The index a flat or nearest lookup of u takes along one input:
 * flat the breakpoint at or below u (the last one from bp[n-1] on),
 * nearest the closer of the two around u, the upper one on a tie. */
static inline BLOCKC_HOSTDEV int
brt_lut_flatidx(double u, const double *bp, int n, int guess)
{
	int i = brt_lut_find(u, bp, n, guess);
	return u >= bp[n - 1] ? n - 1 : i;
}

static inline BLOCKC_HOSTDEV int
brt_lut_nearidx(double u, const double *bp, int n, int guess)
{
	int i = brt_lut_find(u, bp, n, guess);
	u = brt_lut_clamp(u, bp[0], bp[n - 1]);
	return u - bp[i] < bp[i + 1] - u ? i : i + 1;
}

/* The fraction of u along piece i (clamped to [0, 1] when clipping). */
static inline BLOCKC_HOSTDEV double
brt_lut_frac(double u, const double *bp, int n, int i, int extrap)
{
	if (extrap == BRT_LUT_CLIP)
		u = brt_lut_clamp(u, bp[0], bp[n - 1]);
	return (u - bp[i]) / (bp[i + 1] - bp[i]);
}

/* 1-D: y = (1 - f) y[i] + f y[i+1], exact at every breakpoint. */
static inline BLOCKC_HOSTDEV double
brt_lut_lin1(double u, const double *d, int n, int extrap, int guess)
{
	const double *y = d + n;
	int i = brt_lut_find(u, d, n, guess);
	double f = brt_lut_frac(u, d, n, i, extrap);
	return (1.0 - f) * y[i] + f * y[i + 1];
}

/* 2-D: bilinear over the piece around (u1, u2). */
static inline BLOCKC_HOSTDEV double
brt_lut_lin2(double u1, double u2, const double *d, int n1, int n2,
             int extrap, int g1, int g2)
{
	const double *bp2 = d + n1, *y = bp2 + n2;
	int i = brt_lut_find(u1, d, n1, g1), j = brt_lut_find(u2, bp2, n2, g2);
	double f = brt_lut_frac(u1, d, n1, i, extrap);
	double g = brt_lut_frac(u2, bp2, n2, j, extrap);
	const double *r0 = y + i * n2 + j, *r1 = r0 + n2;
	return (1.0 - f) * ((1.0 - g) * r0[0] + g * r0[1]) +
	       f * ((1.0 - g) * r1[0] + g * r1[1]);
}

/* Flat and nearest ignore extrap: they always clip.  A NaN input gives
 * NaN, as it does through the other methods' arithmetic. */
static inline BLOCKC_HOSTDEV double
brt_lut_flat1(double u, const double *d, int n, int extrap, int guess)
{
	(void)extrap;
	return u != u ? u : d[n + brt_lut_flatidx(u, d, n, guess)];
}

static inline BLOCKC_HOSTDEV double
brt_lut_near1(double u, const double *d, int n, int extrap, int guess)
{
	(void)extrap;
	return u != u ? u : d[n + brt_lut_nearidx(u, d, n, guess)];
}

/* Any D <= BRT_LUT_MAXDIMS, kind BRT_LUT_FLAT, _NEAREST or _LINEAR: the
 * inputs u[k], breakpoint counts n[k] and guesses g[k]. */
static inline BLOCKC_HOSTDEV double
brt_lut_gridn(int kind, int D, const double *u, const double *d,
              const int *n, int extrap, const int *g)
{
	const double *bp = d, *bpk[BRT_LUT_MAXDIMS];
	int i[BRT_LUT_MAXDIMS], k, c, off = 0, stride[BRT_LUT_MAXDIMS];
	double f[BRT_LUT_MAXDIMS], y = 0.0;

	for (k = 0; k < D; k++) {
		bpk[k] = bp;
		bp += n[k];
	}
	for (k = D - 1, c = 1; k >= 0; k--) {
		stride[k] = c;
		c *= n[k];
	}
	if (kind != BRT_LUT_LINEAR) {
		for (k = 0; k < D; k++)
			if (u[k] != u[k])
				return u[k];
		for (k = 0; k < D; k++)
			off += stride[k] * (kind == BRT_LUT_FLAT
			    ? brt_lut_flatidx(u[k], bpk[k], n[k], g[k])
			    : brt_lut_nearidx(u[k], bpk[k], n[k], g[k]));
		return bp[off];
	}
	for (k = 0; k < D; k++) {
		i[k] = brt_lut_find(u[k], bpk[k], n[k], g[k]);
		f[k] = brt_lut_frac(u[k], bpk[k], n[k], i[k], extrap);
		off += stride[k] * i[k];
	}
	/* corner c: bit D-1-k set takes the upper breakpoint of input k */
	for (c = 0; c < 1 << D; c++) {
		double w = 1.0;
		int o = off;
		for (k = 0; k < D; k++) {
			int up = (c >> (D - 1 - k)) & 1;
			w *= up ? f[k] : 1.0 - f[k];
			o += up * stride[k];
		}
		y += w * bp[o];
	}
	return y;
}

/* ---- cubic pieces (ppform) -------------------------------------------------- */

/* 1-D: Horner in the piece around u; linear extrapolation continues the
 * end piece's tangent, clipping its end value. */
static inline BLOCKC_HOSTDEV double
brt_lut_pp1(double u, const double *d, int n, int extrap, int guess)
{
	int i = brt_lut_find(u, d, n, guess);
	const double *c = d + n + 4 * i;
	double t;

	if (extrap == BRT_LUT_EXTRAPOLATE && u < d[0])
		return c[3] + c[2] * (u - d[0]);
	if (extrap == BRT_LUT_EXTRAPOLATE && u > d[n - 1]) {
		double h = d[n - 1] - d[n - 2];
		double v = ((c[0] * h + c[1]) * h + c[2]) * h + c[3];
		double s = (3.0 * c[0] * h + 2.0 * c[1]) * h + c[2];
		return v + s * (u - d[n - 1]);
	}
	t = brt_lut_clamp(u, d[0], d[n - 1]) - d[i];
	return ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
}

/* The weights w[a] of a cubic piece's coefficients along one input, so
 * that the piece's value there is sum w[a] c[a]: the powers t^(3-a)
 * inside; beyond an end with linear extrapolation, the value plus the
 * slope times the distance (the same linear map applied to each of
 * the other inputs' polynomials: tensor-product extrapolation).
 * Returns the piece. */
static inline BLOCKC_HOSTDEV int
brt_lut_cubicw(double u, const double *bp, int n, int extrap, int guess,
               double *w)
{
	int i = brt_lut_find(u, bp, n, guess);
	double t, dx = 0.0;

	if (u < bp[0] && extrap == BRT_LUT_EXTRAPOLATE) {
		w[0] = 0.0;
		w[1] = 0.0;
		w[2] = u - bp[0];
		w[3] = 1.0;
		return i;
	}
	if (u > bp[n - 1] && extrap == BRT_LUT_EXTRAPOLATE)
		dx = u - bp[n - 1];
	t = brt_lut_clamp(u, bp[0], bp[n - 1]) - bp[i];
	w[0] = (t + 3.0 * dx) * t * t;
	w[1] = (t + 2.0 * dx) * t;
	w[2] = t + dx;
	w[3] = 1.0;
	return i;
}

/* 2-D: the bicubic piece around (u1, u2). */
static inline BLOCKC_HOSTDEV double
brt_lut_pp2(double u1, double u2, const double *d, int n1, int n2,
            int extrap, int g1, int g2)
{
	const double *bp2 = d + n1;
	double w1[4], w2[4], y = 0.0;
	int i = brt_lut_cubicw(u1, d, n1, extrap, g1, w1);
	int j = brt_lut_cubicw(u2, bp2, n2, extrap, g2, w2);
	const double *c = bp2 + n2 + 16 * (i * (n2 - 1) + j);
	int a;

	for (a = 0; a < 4; a++)
		y += w1[a] * (w2[0] * c[4 * a] + w2[1] * c[4 * a + 1] +
		              w2[2] * c[4 * a + 2] + w2[3] * c[4 * a + 3]);
	return y;
}

/* Any D <= BRT_LUT_MAXDIMS: the tensor-product piece around u. */
static inline BLOCKC_HOSTDEV double
brt_lut_ppn(int D, const double *u, const double *d, const int *n,
            int extrap, const int *g)
{
	const double *bp = d;
	double w[BRT_LUT_MAXDIMS][4], y = 0.0;
	int k, a, off = 0, ncoef = 1 << (2 * D);

	for (k = 0; k < D; k++) {
		off = off * (n[k] - 1) + brt_lut_cubicw(u[k], bp, n[k], extrap,
		                                        g[k], w[k]);
		bp += n[k];
	}
	bp += (long)off * ncoef;
	for (a = 0; a < ncoef; a++) {
		double p = bp[a];
		for (k = 0; k < D; k++)
			p *= w[k][(a >> (2 * (D - 1 - k))) & 3];
		y += p;
	}
	return y;
}

/* ---- three and four inputs ------------------------------------------------ */

/* The fixed-arity forms generated code calls: brt_lut_grid<D>(kind, u1,
 * ..., uD, d, n1, ..., nD, extrap, g1, ..., gD) for flat, nearest and
 * linear (flat and nearest with two inputs too), brt_lut_pp<D>(...) for
 * the cubic methods. */
static inline BLOCKC_HOSTDEV double
brt_lut_grid2(int kind, double u1, double u2, const double *d, int n1,
              int n2, int extrap, int g1, int g2)
{
	const double u[2] = {u1, u2};
	const int n[2] = {n1, n2}, g[2] = {g1, g2};
	return brt_lut_gridn(kind, 2, u, d, n, extrap, g);
}

static inline BLOCKC_HOSTDEV double
brt_lut_grid3(int kind, double u1, double u2, double u3, const double *d,
              int n1, int n2, int n3, int extrap, int g1, int g2, int g3)
{
	const double u[3] = {u1, u2, u3};
	const int n[3] = {n1, n2, n3}, g[3] = {g1, g2, g3};
	return brt_lut_gridn(kind, 3, u, d, n, extrap, g);
}

static inline BLOCKC_HOSTDEV double
brt_lut_grid4(int kind, double u1, double u2, double u3, double u4,
              const double *d, int n1, int n2, int n3, int n4, int extrap,
              int g1, int g2, int g3, int g4)
{
	const double u[4] = {u1, u2, u3, u4};
	const int n[4] = {n1, n2, n3, n4}, g[4] = {g1, g2, g3, g4};
	return brt_lut_gridn(kind, 4, u, d, n, extrap, g);
}

static inline BLOCKC_HOSTDEV double
brt_lut_pp3(double u1, double u2, double u3, const double *d, int n1,
            int n2, int n3, int extrap, int g1, int g2, int g3)
{
	const double u[3] = {u1, u2, u3};
	const int n[3] = {n1, n2, n3}, g[3] = {g1, g2, g3};
	return brt_lut_ppn(3, u, d, n, extrap, g);
}

static inline BLOCKC_HOSTDEV double
brt_lut_pp4(double u1, double u2, double u3, double u4, const double *d,
            int n1, int n2, int n3, int n4, int extrap, int g1, int g2,
            int g3, int g4)
{
	const double u[4] = {u1, u2, u3, u4};
	const int n[4] = {n1, n2, n3, n4}, g[4] = {g1, g2, g3, g4};
	return brt_lut_ppn(4, u, d, n, extrap, g);
}

#endif
