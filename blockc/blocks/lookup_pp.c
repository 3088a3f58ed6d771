/*
 * lookup_pp.c - the piecewise-polynomial form (ppform) of the cubic
 * interpolants that spline lookup tables evaluate: breaks x[0..n-1] and,
 * per piece i, the four coefficients of (x - x[i])^3, ^2, ^1, ^0.
 *
 * Each method first finds the slope s[i] of the interpolant at every
 * breakpoint; the piece between two breakpoints is then the cubic
 * Hermite interpolant of the values and slopes at its ends (de Boor, A
 * Practical Guide to Splines, rev. ed. 2001, ch. IV, "piecewise cubic
 * Hermite interpolation", eq. (IV.5)).
 *
 * - spline (not-a-knot) and natural: the slopes solve the tridiagonal
 *   system of C2 continuity at the interior breakpoints (de Boor ch. IV,
 *   eq. (IV.10)) with, at each end, either the not-a-knot condition
 *   (the third derivative is continuous at x[1] and x[n-2], so the first
 *   two and the last two pieces are one cubic each; de Boor's CUBSPL)
 *   or a zero second derivative.  The rows are written exactly as SciPy's
 *   CubicSpline writes them (scipy/interpolate/_cubic.py), so the
 *   results agree to rounding, and the system is solved by Gaussian
 *   elimination without pivoting (the Thomas algorithm), which de Boor's
 *   CUBSPL does too: after the first not-a-knot row every pivot is a sum
 *   of interval lengths, positive.  With three breakpoints the two
 *   not-a-knot conditions coincide and the interpolant is the parabola
 *   through the points, as in MATLAB's spline and SciPy.
 * - akima: H. Akima, "A new method of interpolation and smooth curve
 *   fitting based on local procedures", J. ACM 17(4), 1970, with the end
 *   slopes extrapolated and the degenerate-weight threshold as SciPy's
 *   Akima1DInterpolator has them.
 * - makima: the same with Akima's weights |m(i+1) - m(i)| modified to
 *   |m(i+1) - m(i)| + |m(i+1) + m(i)|/2 (C. Moler, "Makima piecewise
 *   cubic interpolation", 2019; MATLAB's makima, SciPy's
 *   Akima1DInterpolator(method='makima') from 1.13), so that equal
 *   secants (a straight or flat stretch) keep their slope.
 * - pchip: F. N. Fritsch and R. E. Carlson, "Monotone piecewise cubic
 *   interpolation", SIAM J. Numer. Anal. 17(2), 1980, in the form of
 *   Fritsch and Butland (1984) that SciPy's PchipInterpolator computes:
 *   0 where the secants change sign or one is 0, else their weighted
 *   harmonic mean; the ends by the one-sided three-point formula,
 *   limited to keep the shape.
 * - clamped: the spline with zero first derivative at both ends
 *   (CubicSpline(bc_type='clamped')).
 * - periodic: first and second derivatives equal at both ends, for
 *   y[0] == y[n-1] (CubicSpline(bc_type='periodic')): the C2 rows at
 *   x[0] .. x[n-2], x[0] standing for x[n-1] too, a cyclic tridiagonal
 *   system, solved by the Sherman-Morrison correction of the Thomas
 *   algorithm (Press et al., Numerical Recipes, 3rd ed. 2007, 2.7.2).
 *
 * Tensor products (bicubic and beyond) apply the 1-D map along each
 * input in turn: its coefficients are linear in the values, so filling
 * the other inputs' coefficients axis by axis gives the tensor-product
 * spline (de Boor ch. XVII).  Akima's map is not linear (nor are
 * makima's and pchip's), so the blocks take them in one dimension only.
 *
 * No C spline library is among the project's dependencies (libxml2 and,
 * for the runtime, SUNDIALS), hence this file.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "lookup.h"

/* Solves the tridiagonal system lo[i] s[i-1] + di[i] s[i] + up[i] s[i+1]
 * = r[i], 0 <= i < n, into r (di and r are overwritten). */
static void
tridiag(int n, const double *lo, double *di, const double *up, double *r)
{
	int i;
	for (i = 1; i < n; i++) {
		double w = lo[i] / di[i - 1];
		di[i] -= w * up[i - 1];
		r[i] -= w * r[i - 1];
	}
	r[n - 1] /= di[n - 1];
	for (i = n - 2; i >= 0; i--)
		r[i] = (r[i] - up[i] * r[i + 1]) / di[i];
}

/* The periodic spline's slopes: the m = n-1 unknowns s[0..m-1] (s[n-1]
 * is s[0]) of the cyclic rows dx[i] s[i-1] + 2 (dx[i-1] + dx[i]) s[i] +
 * dx[i-1] s[i+1] = 3 (dx[i] sl[i-1] + dx[i-1] sl[i]), indices mod m. */
static void
periodic_slopes(int n, const double *dx, const double *sl, double *s)
{
	int m = n - 1, i;
	double *lo = xalloc((size_t)m * sizeof *lo);
	double *di = xalloc((size_t)m * sizeof *di);
	double *up = xalloc((size_t)m * sizeof *up);
	double *z = xalloc((size_t)m * sizeof *z);
	double *dz = xalloc((size_t)m * sizeof *dz);
	double alpha, beta, gamma, fact;

	for (i = 0; i < m; i++) {
		int p = (i + m - 1) % m;   /* the interval before breakpoint i */
		lo[i] = dx[i];
		di[i] = 2 * (dx[p] + dx[i]);
		up[i] = dx[p];
		s[i] = 3 * (dx[i] * sl[p] + dx[p] * sl[i]);
	}
	if (m == 2) {
		/* both neighbours are the other point: s0 = s1 */
		s[0] = s[1] = s[0] / (di[0] + lo[0] + up[0]);
		s[2] = s[0];
		return;
	}
	/* corners: row 0's s[m-1] (lo[0]), row m-1's s[0] (up[m-1]) */
	beta = lo[0];
	alpha = up[m - 1];
	gamma = -di[0];
	memcpy(dz, di, (size_t)m * sizeof *dz);
	dz[0] -= gamma;
	dz[m - 1] -= alpha * beta / gamma;
	for (i = 0; i < m; i++)
		z[i] = 0;
	z[0] = gamma;
	z[m - 1] = alpha;
	memcpy(di, dz, (size_t)m * sizeof *di);
	tridiag(m, lo, di, up, s);
	tridiag(m, lo, dz, up, z);
	fact = (s[0] + beta * s[m - 1] / gamma) /
	       (1 + z[0] + beta * z[m - 1] / gamma);
	for (i = 0; i < m; i++)
		s[i] -= fact * z[i];
	s[m] = s[0];
}

/* The slopes of the cubic spline through (x[i], y[i]); n >= 3. */
static void
spline_slopes(PpMethod m, const double *x, int n, const double *y,
              const double *dx, const double *sl, double *s)
{
	double *lo = xalloc((size_t)n * sizeof *lo);
	double *di = xalloc((size_t)n * sizeof *di);
	double *up = xalloc((size_t)n * sizeof *up);
	int i;

	if (n == 3 && m == PP_SPLINE) {
		/* the parabola: SciPy's rows s0 + s1 = 2 sl0, s1 + s2 = 2 sl1
		 * and the C2 row, solved in closed form */
		s[1] = (dx[0] * sl[1] + dx[1] * sl[0]) / (dx[0] + dx[1]);
		s[0] = 2 * sl[0] - s[1];
		s[2] = 2 * sl[1] - s[1];
		return;
	}
	for (i = 1; i < n - 1; i++) {
		lo[i] = dx[i];
		di[i] = 2 * (dx[i - 1] + dx[i]);
		up[i] = dx[i - 1];
		s[i] = 3 * (dx[i] * sl[i - 1] + dx[i - 1] * sl[i]);
	}
	if (m == PP_SPLINE) {
		double d = x[2] - x[0], e = x[n - 1] - x[n - 3];
		di[0] = dx[1];
		up[0] = d;
		s[0] = ((dx[0] + 2 * d) * dx[1] * sl[0] + dx[0] * dx[0] * sl[1]) / d;
		di[n - 1] = dx[n - 3];
		lo[n - 1] = e;
		s[n - 1] = (dx[n - 2] * dx[n - 2] * sl[n - 3] +
		            (2 * e + dx[n - 2]) * dx[n - 3] * sl[n - 2]) / e;
	} else if (m == PP_CLAMPED) {
		di[0] = 1;
		up[0] = 0;
		s[0] = 0;
		di[n - 1] = 1;
		lo[n - 1] = 0;
		s[n - 1] = 0;
	} else {
		di[0] = 2 * dx[0];
		up[0] = dx[0];
		s[0] = 3 * (y[1] - y[0]);
		di[n - 1] = 2 * dx[n - 2];
		lo[n - 1] = dx[n - 2];
		s[n - 1] = 3 * (y[n - 1] - y[n - 2]);
	}
	tridiag(n, lo, di, up, s);
}

/* Akima's slopes, as Akima1DInterpolator computes them: the secants
 * extended by two on each side, then at each breakpoint the average of
 * the neighbouring secants weighted by the differences beyond them,
 * or their plain mean where both weights (nearly) vanish. */
static void
akima_slopes(int n, const double *sl, double *s, int modified)
{
	double *m = xalloc((size_t)(n + 3) * sizeof *m);
	double *f12 = xalloc((size_t)n * sizeof *f12);
	double big = -INFINITY;
	int i;

	for (i = 0; i < n - 1; i++)
		m[i + 2] = sl[i];
	m[1] = 2 * m[2] - m[3];
	m[0] = 2 * m[1] - m[2];
	m[n + 1] = 2 * m[n] - m[n - 1];
	m[n + 2] = 2 * m[n + 1] - m[n];
	for (i = 0; i < n; i++) {
		double f1 = fabs(m[i + 3] - m[i + 2]), f2 = fabs(m[i + 1] - m[i]);
		if (modified) {
			f1 += 0.5 * fabs(m[i + 3] + m[i + 2]);
			f2 += 0.5 * fabs(m[i + 1] + m[i]);
		}
		f12[i] = f1 + f2;
		if (f12[i] > big)
			big = f12[i];
	}
	for (i = 0; i < n; i++) {
		double f1 = fabs(m[i + 3] - m[i + 2]), f2 = fabs(m[i + 1] - m[i]);
		if (modified) {
			f1 += 0.5 * fabs(m[i + 3] + m[i + 2]);
			f2 += 0.5 * fabs(m[i + 1] + m[i]);
		}
		if (f12[i] > 1e-9 * big)
			s[i] = (f1 * m[i + 1] + f2 * m[i + 2]) / f12[i];
		else
			s[i] = 0.5 * (m[i + 3] + m[i]);
	}
}

static double
sign(double v)
{
	return (v > 0) - (v < 0);
}

/* PCHIP's end slope from the end interval h0 (secant m0) and the next
 * (h1, m1): SciPy's _edge_case. */
static double
pchip_end(double h0, double h1, double m0, double m1)
{
	double d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
	if (sign(d) != sign(m0))
		return 0;
	if (sign(m0) != sign(m1) && fabs(d) > 3 * fabs(m0))
		return 3 * m0;
	return d;
}

/* The slopes of PchipInterpolator; n >= 3. */
static void
pchip_slopes(int n, const double *dx, const double *sl, double *s)
{
	int i;
	for (i = 1; i < n - 1; i++) {
		double w1 = 2 * dx[i] + dx[i - 1], w2 = dx[i] + 2 * dx[i - 1];
		if (sign(sl[i]) != sign(sl[i - 1]) || sl[i] == 0 || sl[i - 1] == 0)
			s[i] = 0;
		else
			s[i] = 1.0 / ((w1 / sl[i - 1] + w2 / sl[i]) / (w1 + w2));
	}
	s[0] = pchip_end(dx[0], dx[1], sl[0], sl[1]);
	s[n - 1] = pchip_end(dx[n - 2], dx[n - 3], sl[n - 2], sl[n - 3]);
}

void
pp_cubic1(PpMethod m, const double *x, int n, const double *y, int ys,
          double *c, int cs)
{
	double *yy = xalloc((size_t)n * sizeof *yy);
	double *dx = xalloc((size_t)n * sizeof *dx);
	double *sl = xalloc((size_t)n * sizeof *sl);
	double *s = xalloc((size_t)n * sizeof *s);
	int i;

	for (i = 0; i < n; i++)
		yy[i] = y[i * ys];
	for (i = 0; i < n - 1; i++) {
		dx[i] = x[i + 1] - x[i];
		sl[i] = (yy[i + 1] - yy[i]) / dx[i];
	}
	if (m == PP_AKIMA || m == PP_MAKIMA)
		akima_slopes(n, sl, s, m == PP_MAKIMA);
	else if (m == PP_PERIODIC)
		periodic_slopes(n, dx, sl, s);
	else if (m == PP_PCHIP)
		pchip_slopes(n, dx, sl, s);
	else
		spline_slopes(m, x, n, yy, dx, sl, s);
	/* Hermite: the cubic with values y0, y1 and slopes s0, s1 */
	for (i = 0; i < n - 1; i++) {
		double t = (s[i] + s[i + 1] - 2 * sl[i]) / dx[i];
		c[(4 * i) * cs] = t / dx[i];
		c[(4 * i + 1) * cs] = (sl[i] - s[i]) / dx[i] - t;
		c[(4 * i + 2) * cs] = s[i];
		c[(4 * i + 3) * cs] = yy[i];
	}
}

double *
pp_tensor(PpMethod m, int D, const int *n, const double *const *bp,
          const double *v)
{
	int len[8], k, j;
	long total = 1, ncell = 1, ncoef = 1, idx;
	double *a, *out;

	/* a: the array being transformed; along every input done so far its
	 * index is 4*piece + a, along the others the grid point */
	for (k = 0; k < D; k++) {
		len[k] = n[k];
		total *= n[k];
	}
	a = xalloc((size_t)total * sizeof *a);
	memcpy(a, v, (size_t)total * sizeof *a);
	for (k = 0; k < D; k++) {
		long inner = 1, outer = 1, o, q;
		int newlen = 4 * (n[k] - 1);
		double *b;
		for (j = k + 1; j < D; j++)
			inner *= len[j];
		for (j = 0; j < k; j++)
			outer *= len[j];
		b = xalloc((size_t)(outer * newlen * inner) * sizeof *b);
		for (o = 0; o < outer; o++)
			for (q = 0; q < inner; q++)
				pp_cubic1(m, bp[k], n[k], a + o * len[k] * inner + q,
				          (int)inner, b + o * newlen * inner + q, (int)inner);
		len[k] = newlen;
		a = b;
	}
	for (k = 0; k < D; k++) {
		ncell *= n[k] - 1;
		ncoef *= 4;
	}
	out = xalloc((size_t)(ncell * ncoef) * sizeof *out);
	for (idx = 0; idx < ncell * ncoef; idx++) {
		/* idx = cell * ncoef + coef, both row-major over the inputs */
		long cell = idx / ncoef, coef = idx % ncoef, src = 0;
		int piece[8] = {0}, deg[8] = {0};
		for (k = D - 1; k >= 0; k--) {
			piece[k] = (int)(cell % (n[k] - 1));
			cell /= n[k] - 1;
			deg[k] = (int)(coef % 4);
			coef /= 4;
		}
		for (k = 0; k < D; k++)
			src = src * len[k] + 4 * piece[k] + deg[k];
		out[idx] = a[src];
	}
	return out;
}
