/*
 * hand_soa.c - the baseline of the CPU batch benchmark: the RK4 step of
 * the Kvasnica longitudinal model over many instances, written by hand
 * in structure-of-arrays form, as one would to make it fast.
 *
 * Instance k's state j of transfer function f is x[(f*4 + j)*n + k]; its
 * companion-form coefficients q[j*n + k] (shared by the four TFs, which
 * share the denominator) and numerators c[(f*4 + j)*n + k].  The inputs
 * are the two unit Steps at t = 0, so u = 1 throughout.  A chunk of
 * instances advances one step at a time in a loop over instances that
 * the compiler vectorises (omp simd), so the chunk's states stay in L1.
 */
#include <stddef.h>

#include "hand_soa.h"

#define CHUNK 256

void
hand_soa_run(const HandSoa *m, long long steps, double h)
{
	const size_t n = m->n;
	size_t k0;

	for (k0 = 0; k0 < n; k0 += CHUNK) {
		const size_t k1 = k0 + CHUNK < n ? k0 + CHUNK : n;
		long long s;
		for (s = 0; s < steps; s++) {
			int f;
			for (f = 0; f < 4; f++) {
				double *x0 = m->x + (size_t)(f * 4 + 0) * n;
				double *x1 = m->x + (size_t)(f * 4 + 1) * n;
				double *x2 = m->x + (size_t)(f * 4 + 2) * n;
				double *x3 = m->x + (size_t)(f * 4 + 3) * n;
				const double *q0 = m->q + 0 * n, *q1 = m->q + 1 * n;
				const double *q2 = m->q + 2 * n, *q3 = m->q + 3 * n;
				size_t k;
#pragma omp simd
				for (k = k0; k < k1; k++) {
					const double a = q0[k], b = q1[k], c = q2[k], d = q3[k];
					const double y0 = x0[k], y1 = x1[k], y2 = x2[k], y3 = x3[k];
					/* k1 = (y1, y2, y3, e1) */
					const double e1 = 1.0 - a * y0 - b * y1 - c * y2 - d * y3;
					const double s0 = y0 + 0.5 * h * y1, s1 = y1 + 0.5 * h * y2;
					const double s2 = y2 + 0.5 * h * y3, s3 = y3 + 0.5 * h * e1;
					const double e2 = 1.0 - a * s0 - b * s1 - c * s2 - d * s3;
					const double t0 = y0 + 0.5 * h * s1, t1 = y1 + 0.5 * h * s2;
					const double t2 = y2 + 0.5 * h * s3, t3 = y3 + 0.5 * h * e2;
					const double e3 = 1.0 - a * t0 - b * t1 - c * t2 - d * t3;
					const double u0 = y0 + h * t1, u1 = y1 + h * t2;
					const double u2 = y2 + h * t3, u3 = y3 + h * e3;
					const double e4 = 1.0 - a * u0 - b * u1 - c * u2 - d * u3;
					x0[k] = y0 + h / 6.0 * (y1 + 2.0 * s1 + 2.0 * t1 + u1);
					x1[k] = y1 + h / 6.0 * (y2 + 2.0 * s2 + 2.0 * t2 + u2);
					x2[k] = y2 + h / 6.0 * (y3 + 2.0 * s3 + 2.0 * t3 + u3);
					x3[k] = y3 + h / 6.0 * (e1 + 2.0 * e2 + 2.0 * e3 + e4);
				}
			}
		}
	}
}

double
hand_soa_output(const HandSoa *m, int f, size_t k)
{
	double y = 0;
	int j;
	for (j = 0; j < 4; j++)
		y += m->c[(size_t)(f * 4 + j) * m->n + k] *
		     m->x[(size_t)(f * 4 + j) * m->n + k];
	return y;
}
