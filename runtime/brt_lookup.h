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
 * Infinite inputs and far-apart breakpoints.  From finite tables no
 * lookup gives NaN for a number input: breakpoints as far apart as
 * -1e308 and 1e308 overflow a plain difference, so a fraction is then
 * taken from halves; an input at +-inf (or so far out that the plain
 * formula overflows) with linear extrapolation gives the limit of the
 * extrapolating polynomial, brt_lut_limit: +-inf by the sign of its
 * leading term, or the value where that term is 0 (a flat end stays
 * flat); with clipping, the end value.  Those paths run only when the
 * plain formula's result is not finite, so every other result is the
 * plain formula's bit for bit.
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
	BRT_LUT_EXTRAPOLATE, /* linearly: the end piece's tangent continues */
	BRT_LUT_CUBIC        /* brt_lut_pp1 only: the end pieces continue */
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

/* Whether v is finite (not +-inf, not NaN), without <math.h>'s macro,
 * which C, C++ and CUDA spell differently. */
#define BRT_LUT_FINITE(v) ((v) - (v) == 0.0)

/* The value at x of a multilinear polynomial over D <= BRT_LUT_MAXDIMS
 * inputs, written as sum_a c[a] prod_k (wv[k][a_k] + x[k] ws[k][a_k]):
 * a runs over M^D coefficients (M = 2: the corners of a linear piece,
 * M = 4: a cubic piece's ppform), a_k its digit for input k (base M,
 * row-major).  Expanded in the x[k], so that no product of a huge x[k]
 * and a weight 1 - x[k] cancels: for finite x the value of
 * y0 + f (y1 - y0) rather than (1 - f) y0 + f y1.  With some x[k] at
 * +-inf, the limit as they go there together: +-inf by the sign of the
 * highest-degree term in them whose coefficient is not 0, or the
 * remaining finite part if every such coefficient is 0. */
static inline BLOCKC_HOSTDEV double
brt_lut_limit(int D, int M, const double *c, const double (*wv)[4],
              const double (*ws)[4], const double *x)
{
	double P[1 << BRT_LUT_MAXDIMS] = {0.0}, big = 0.0;
	int bits = M == 2 ? 1 : 2, ncoef = 1 << (bits * D), inf = 0, lin = 0;
	int S, a, k, p;

	for (k = 0; k < D; k++) {
		if (x[k] != 0.0)
			lin |= 1 << k;
		if (!BRT_LUT_FINITE(x[k])) {
			inf |= 1 << k;
			/* +inf, taken from the input (no 1.0 / 0.0 in CUDA) */
			big = x[k] < 0.0 ? -x[k] : x[k];
		}
	}
	for (S = 0; S < 1 << D; S++) {
		double C = 0.0;
		if (S & ~lin)
			continue;
		for (a = 0; a < ncoef; a++) {
			double t = c[a];
			for (k = 0; k < D; k++) {
				int ak = (a >> (bits * (D - 1 - k))) & (M - 1);
				t *= (S >> k) & 1 ? ws[k][ak] : wv[k][ak];
			}
			C += t;
		}
		for (k = 0; k < D; k++)
			if (((S & ~inf) >> k) & 1)
				C *= x[k];
		P[S & inf] += C;
	}
	for (p = D; p > 0; p--) {
		double sum = 0.0;
		for (S = 0; S < 1 << D; S++) {
			int q = 0;
			double t = P[S];
			if (S & ~inf)
				continue;
			for (k = 0; k < D; k++)
				if ((S >> k) & 1) {
					q++;
					t = x[k] < 0 ? -t : t;
				}
			if (q == p)
				sum += t;
		}
		if (sum > 0.0)
			return big;
		if (sum < 0.0)
			return -big;
		if (sum != sum)
			return sum;
	}
	return P[0];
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
	double num, den;

	if (extrap == BRT_LUT_CLIP)
		u = brt_lut_clamp(u, bp[0], bp[n - 1]);
	num = u - bp[i];
	den = bp[i + 1] - bp[i];
	/* breakpoints (or a finite input) too far apart for a difference */
	if (!BRT_LUT_FINITE(den) || (!BRT_LUT_FINITE(num) && BRT_LUT_FINITE(u)))
		return (0.5 * u - 0.5 * bp[i]) / (0.5 * bp[i + 1] - 0.5 * bp[i]);
	return num / den;
}

/* brt_lut_limit of the D-linear piece with corner values c at fractions
 * f: the weights of a piece's two ends, 1 - f and f, are 1 + f (-1) and
 * 0 + f 1.  (Local arrays: CUDA device code sees no host constants.) */
static inline BLOCKC_HOSTDEV double
brt_lut_linlimit(int D, const double *c, const double *f)
{
	double wv[BRT_LUT_MAXDIMS][4], ws[BRT_LUT_MAXDIMS][4];
	int k;

	for (k = 0; k < D; k++) {
		wv[k][0] = 1.0;
		wv[k][1] = 0.0;
		ws[k][0] = -1.0;
		ws[k][1] = 1.0;
	}
	return brt_lut_limit(D, 2, c, (const double (*)[4])wv,
	                     (const double (*)[4])ws, f);
}

/* The linear piece i of the values y at fraction f: y = (1 - f) y[i] +
 * f y[i+1], exact at every breakpoint (f NaN only for a NaN input). */
static inline BLOCKC_HOSTDEV double
brt_lut_lin1at(const double *y, int i, double f)
{
	double v = (1.0 - f) * y[i] + f * y[i + 1];
	if (BRT_LUT_FINITE(v) || f != f)
		return v;
	return brt_lut_linlimit(1, y + i, &f);
}

/* 1-D: the piece around u. */
static inline BLOCKC_HOSTDEV double
brt_lut_lin1(double u, const double *d, int n, int extrap, int guess)
{
	int i = brt_lut_find(u, d, n, guess);
	return brt_lut_lin1at(d + n, i, brt_lut_frac(u, d, n, i, extrap));
}

/* The bilinear piece (i, j) of the n1 x n2 values y (row-major) at
 * fractions f and g. */
static inline BLOCKC_HOSTDEV double
brt_lut_lin2at(const double *y, int n2, int i, int j, double f, double g)
{
	const double *r0 = y + i * n2 + j, *r1 = r0 + n2;
	double v = (1.0 - f) * ((1.0 - g) * r0[0] + g * r0[1]) +
	           f * ((1.0 - g) * r1[0] + g * r1[1]);
	double c[4], x[2];
	if (BRT_LUT_FINITE(v) || f != f || g != g)
		return v;
	c[0] = r0[0];
	c[1] = r0[1];
	c[2] = r1[0];
	c[3] = r1[1];
	x[0] = f;
	x[1] = g;
	return brt_lut_linlimit(2, c, x);
}

/* 2-D: bilinear over the piece around (u1, u2). */
static inline BLOCKC_HOSTDEV double
brt_lut_lin2(double u1, double u2, const double *d, int n1, int n2,
             int extrap, int g1, int g2)
{
	const double *bp2 = d + n1;
	int i = brt_lut_find(u1, d, n1, g1), j = brt_lut_find(u2, bp2, n2, g2);
	return brt_lut_lin2at(bp2 + n2, n2, i, j,
	                      brt_lut_frac(u1, d, n1, i, extrap),
	                      brt_lut_frac(u2, bp2, n2, j, extrap));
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

/* The D-linear piece (i[0], ..., i[D-1]) of the n[0] x ... x n[D-1]
 * values y (row-major) at the fractions f[k]. */
static inline BLOCKC_HOSTDEV double
brt_lut_linnat(int D, const double *y, const int *n, const int *i,
               const double *f)
{
	int k, c, off = 0, stride[BRT_LUT_MAXDIMS];
	double v = 0.0;

	for (k = D - 1, c = 1; k >= 0; k--) {
		stride[k] = c;
		c *= n[k];
	}
	for (k = 0; k < D; k++)
		off += stride[k] * i[k];
	/* corner c: bit D-1-k set takes the upper breakpoint of input k */
	for (c = 0; c < 1 << D; c++) {
		double w = 1.0;
		int o = off;
		for (k = 0; k < D; k++) {
			int up = (c >> (D - 1 - k)) & 1;
			w *= up ? f[k] : 1.0 - f[k];
			o += up * stride[k];
		}
		v += w * y[o];
	}
	if (!BRT_LUT_FINITE(v)) {
		double corner[1 << BRT_LUT_MAXDIMS];
		for (k = 0; k < D; k++)
			if (f[k] != f[k])
				return v;
		for (c = 0; c < 1 << D; c++) {
			int o = off;
			for (k = 0; k < D; k++)
				o += ((c >> (D - 1 - k)) & 1) * stride[k];
			corner[c] = y[o];
		}
		return brt_lut_linlimit(D, corner, f);
	}
	return v;
}

/* Any D <= BRT_LUT_MAXDIMS, kind BRT_LUT_FLAT, _NEAREST or _LINEAR: the
 * inputs u[k], breakpoint counts n[k] and guesses g[k]. */
static inline BLOCKC_HOSTDEV double
brt_lut_gridn(int kind, int D, const double *u, const double *d,
              const int *n, int extrap, const int *g)
{
	const double *bp = d, *bpk[BRT_LUT_MAXDIMS];
	int i[BRT_LUT_MAXDIMS], k, c, off = 0, stride[BRT_LUT_MAXDIMS];
	double f[BRT_LUT_MAXDIMS];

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
	}
	return brt_lut_linnat(D, bp, n, i, f);
}

/* ---- cubic pieces (ppform) -------------------------------------------------- */

/* The limit of the cubic c[0] t^3 + ... + c[3] as t goes to t = +-inf:
 * +-inf by the sign of its leading term, c[3] if it is constant. */
static inline BLOCKC_HOSTDEV double
brt_lut_cubiclimit(const double *c, double t)
{
	double big = t < 0.0 ? -t : t;
	int a;
	for (a = 0; a < 3; a++)
		if (c[a] != 0.0) {
			int neg = (c[a] < 0.0) != (t < 0.0 && a != 1);
			return neg ? -big : big;
		}
	return c[3];
}

/* 1-D: Horner in the piece around u; linear extrapolation continues the
 * end piece's tangent, clipping its end value, cubic the end piece
 * itself (the polynomial of the first or last piece beyond its end). */
static inline BLOCKC_HOSTDEV double
brt_lut_pp1(double u, const double *d, int n, int extrap, int guess)
{
	int i = brt_lut_find(u, d, n, guess);
	const double *c = d + n + 4 * i;
	double t;

	if (extrap == BRT_LUT_CUBIC) {
		t = u - d[i];
		if (!BRT_LUT_FINITE(t) && u == u)
			return brt_lut_cubiclimit(c, t);
		return ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
	}

	/* a slope of 0 extrapolates flat, at +-inf too (not 0 * inf) */
	if (extrap == BRT_LUT_EXTRAPOLATE && u < d[0])
		return c[2] == 0.0 ? c[3] : c[3] + c[2] * (u - d[0]);
	if (extrap == BRT_LUT_EXTRAPOLATE && u > d[n - 1]) {
		double h = d[n - 1] - d[n - 2];
		double v = ((c[0] * h + c[1]) * h + c[2]) * h + c[3];
		double s = (3.0 * c[0] * h + 2.0 * c[1]) * h + c[2];
		return s == 0.0 ? v : v + s * (u - d[n - 1]);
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

/* brt_lut_cubicw's weights split for brt_lut_limit: w[a] = wv[a] +
 * x ws[a], x the distance beyond the end (0 inside). */
static inline BLOCKC_HOSTDEV void
brt_lut_cubicws(double u, const double *bp, int n, int extrap, int i,
                double *wv, double *ws, double *x)
{
	double t;

	*x = 0.0;
	ws[0] = ws[1] = ws[2] = ws[3] = 0.0;
	wv[3] = 1.0;
	if (u < bp[0] && extrap == BRT_LUT_EXTRAPOLATE) {
		wv[0] = wv[1] = wv[2] = 0.0;
		ws[2] = 1.0;
		*x = u - bp[0];
		return;
	}
	t = brt_lut_clamp(u, bp[0], bp[n - 1]) - bp[i];
	wv[0] = t * t * t;
	wv[1] = t * t;
	wv[2] = t;
	if (u > bp[n - 1] && extrap == BRT_LUT_EXTRAPOLATE) {
		ws[0] = 3.0 * t * t;
		ws[1] = 2.0 * t;
		ws[2] = 1.0;
		*x = u - bp[n - 1];
	}
}

/* The limit form of a cubic lookup whose plain sum was not finite: the
 * piece's coefficients c at the inputs u (pieces already found). */
static inline BLOCKC_HOSTDEV double
brt_lut_pplimit(int D, const double *u, const double *d, const int *n,
                int extrap, const int *piece, const double *c)
{
	double wv[BRT_LUT_MAXDIMS][4], ws[BRT_LUT_MAXDIMS][4];
	double x[BRT_LUT_MAXDIMS];
	const double *bp = d;
	int k;

	for (k = 0; k < D; k++) {
		brt_lut_cubicws(u[k], bp, n[k], extrap, piece[k], wv[k], ws[k],
		                &x[k]);
		bp += n[k];
	}
	return brt_lut_limit(D, 4, c, (const double (*)[4])wv,
	                     (const double (*)[4])ws, x);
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
	if (!BRT_LUT_FINITE(y) && u1 == u1 && u2 == u2) {
		const double u[2] = {u1, u2};
		const int n[2] = {n1, n2}, piece[2] = {i, j};
		return brt_lut_pplimit(2, u, d, n, extrap, piece, c);
	}
	return y;
}

/* Any D <= BRT_LUT_MAXDIMS: the tensor-product piece around u. */
static inline BLOCKC_HOSTDEV double
brt_lut_ppn(int D, const double *u, const double *d, const int *n,
            int extrap, const int *g)
{
	const double *bp = d;
	double w[BRT_LUT_MAXDIMS][4], y = 0.0;
	int k, a, off = 0, ncoef = 1 << (2 * D), piece[BRT_LUT_MAXDIMS];

	for (k = 0; k < D; k++) {
		piece[k] = brt_lut_cubicw(u[k], bp, n[k], extrap, g[k], w[k]);
		off = off * (n[k] - 1) + piece[k];
		bp += n[k];
	}
	bp += (long)off * ncoef;
	for (a = 0; a < ncoef; a++) {
		double p = bp[a];
		for (k = 0; k < D; k++)
			p *= w[k][(a >> (2 * (D - 1 - k))) & 3];
		y += p;
	}
	if (!BRT_LUT_FINITE(y)) {
		for (k = 0; k < D; k++)
			if (u[k] != u[k])
				return y;
		return brt_lut_pplimit(D, u, d, n, extrap, piece, bp);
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

/* ---- Prelookup, InterpolationUsingPrelookup --------------------------------- */

/* Prelookup: u's piece k (0 <= k <= n-2, as brt_lut_find, without a
 * guess) and its fraction f there (brt_lut_frac), so that the pair
 * read by brt_lut_ipre<D> gives LookupND's linear result bit for bit. */
static inline BLOCKC_HOSTDEV double
brt_lut_prek(double u, const double *bp, int n)
{
	return (double)brt_lut_find(u, bp, n, -1);
}

static inline BLOCKC_HOSTDEV double
brt_lut_pref(double u, const double *bp, int n, int extrap)
{
	return brt_lut_frac(u, bp, n, brt_lut_find(u, bp, n, -1), extrap);
}

/* The piece an index input k names along n breakpoints: truncated
 * toward zero and clipped to [0, n-2]; -1 for a NaN k. */
static inline BLOCKC_HOSTDEV int
brt_lut_kidx(double k, int n)
{
	if (k != k)
		return -1;
	return k <= 0.0 ? 0 : k >= n - 2 ? n - 2 : (int)k;
}

/* InterpolationUsingPrelookup: the D-linear piece of the table y (no
 * breakpoints: values only, row-major) at the (k, f) pairs; a NaN k
 * gives NaN.  f is used as given, so f beyond [0, 1] extrapolates. */
static inline BLOCKC_HOSTDEV double
brt_lut_ipre1(double k1, double f1, const double *y, int n1)
{
	int i = brt_lut_kidx(k1, n1);
	return i < 0 ? k1 : brt_lut_lin1at(y, i, f1);
}

static inline BLOCKC_HOSTDEV double
brt_lut_ipre2(double k1, double f1, double k2, double f2, const double *y,
              int n1, int n2)
{
	int i = brt_lut_kidx(k1, n1), j = brt_lut_kidx(k2, n2);
	if (i < 0 || j < 0)
		return i < 0 ? k1 : k2;
	return brt_lut_lin2at(y, n2, i, j, f1, f2);
}

static inline BLOCKC_HOSTDEV double
brt_lut_ipren(int D, const double *k, const double *f, const double *y,
              const int *n)
{
	int i[BRT_LUT_MAXDIMS], a;
	for (a = 0; a < D; a++)
		if ((i[a] = brt_lut_kidx(k[a], n[a])) < 0)
			return k[a];
	return brt_lut_linnat(D, y, n, i, f);
}

static inline BLOCKC_HOSTDEV double
brt_lut_ipre3(double k1, double f1, double k2, double f2, double k3,
              double f3, const double *y, int n1, int n2, int n3)
{
	const double k[3] = {k1, k2, k3}, f[3] = {f1, f2, f3};
	const int n[3] = {n1, n2, n3};
	return brt_lut_ipren(3, k, f, y, n);
}

static inline BLOCKC_HOSTDEV double
brt_lut_ipre4(double k1, double f1, double k2, double f2, double k3,
              double f3, double k4, double f4, const double *y, int n1,
              int n2, int n3, int n4)
{
	const double k[4] = {k1, k2, k3, k4}, f[4] = {f1, f2, f3, f4};
	const int n[4] = {n1, n2, n3, n4};
	return brt_lut_ipren(4, k, f, y, n);
}

/* ---- DirectLookupTable ------------------------------------------------------ */

/* The element an index input u names among n: truncated toward zero
 * and clipped to [0, n-1]; -1 for a NaN u. */
static inline BLOCKC_HOSTDEV int
brt_lut_didx(double u, int n)
{
	if (u != u)
		return -1;
	return u <= 0.0 ? 0 : u >= n - 1 ? n - 1 : (int)u;
}

/* y(i) of n values, y(i, j) of n1 x n2 (row-major); NaN for a NaN
 * index. */
static inline BLOCKC_HOSTDEV double
brt_lut_direct1(double u, const double *y, int n)
{
	int i = brt_lut_didx(u, n);
	return i < 0 ? u : y[i];
}

static inline BLOCKC_HOSTDEV double
brt_lut_direct2(double u1, double u2, const double *y, int n1, int n2)
{
	int i = brt_lut_didx(u1, n1), j = brt_lut_didx(u2, n2);
	if (i < 0 || j < 0)
		return i < 0 ? u1 : u2;
	return y[i * n2 + j];
}

/* ---- LookupDynamic ------------------------------------------------------------ */

/* The line through (b0, t0) and (b1, t1) at u, as brt_lut_lin1 computes
 * a piece (extrapolating: u need not lie between b0 and b1). */
static inline BLOCKC_HOSTDEV double
brt_lut_seg(double u, double b0, double b1, double t0, double t1)
{
	const double bp[2] = {b0, b1}, y[2] = {t0, t1};
	return brt_lut_lin1at(y, 0, brt_lut_frac(u, bp, 2, 0,
	                                         BRT_LUT_EXTRAPOLATE));
}

#endif
