/*
 * hand_fused.c - variant (a) of rk4_kvasnica: the RK4 step of the
 * Kvasnica longitudinal model written by hand for speed.
 *
 * The four TFs share their shape (order 4, controllable canonical form),
 * so the states are stored transposed, x[j][tf], and the whole step is
 * written for the TF in one lane (RK4_LANE) inside a loop over the four
 * lanes: unit-stride, branch-free, which the vectoriser turns into
 * two-wide SSE2 code at -O2 (four-wide with AVX2).  The derivative of a
 * companion-form TF is a shift plus one dot product,
 *
 *     dx[j] = x[j+1]  (j < 3),   dx[3] = u - q0 x0 - q1 x1 - q2 x2 - q3 x3,
 *
 * so each stage brings one new value per TF; the four stages are written
 * out with the inputs held constant, no calls and no copies.
 * hand_aos_rk4_step is the same arithmetic in the generated layout
 * x[tf][j]; rk4_kvasnica reports both.
 */
#include "bench_variants.h"

const double kv_den[5] = {1.0, 1.1338, 62.7975, 28.6585, 4.09291};
const double kv_num[KV_NTF][4] = {
	{5 * 1.0, 5 * 1.12, 5 * 62.782, 5 * 25.32},
	{-0.11 * 0 - 0.42 * 0, -0.11 * 0 - 0.42 * 0,
	 -0.11 * 9.81 - 0.42 * 9.81, -0.11 * 620.973 - 0.42 * -10.006},
	{5 * 0.0, 5 * -0.002, 5 * -0.252, 5 * -0.1},
	{0.11 * 1 - 0.42 * 0, 0.11 * 0.886 - 0.42 * 1,
	 0.11 * 0.0124 - 0.42 * 0.414, 0.11 * -2.453 - 0.42 * 0.025},
};

void
hand_setup(HandCoef *c, HandStates *x)
{
	int j, i;

	for (j = 0; j < KV_ORD; j++)
		for (i = 0; i < KV_NTF; i++) {
			c->q[j][i] = kv_den[KV_ORD - j] / kv_den[0];
			x->x[j][i] = 0.0;
		}
	for (i = 0; i < KV_NTF; i++)
		c->u[i] = 1.0;
}

double
hand_state(const HandStates *x, int tf, int j)
{
	return x->x[j][tf];
}

/* The whole step for the TF in lane i.  A companion-form TF's
 * derivative is a shift, so each stage brings one new value, the last
 * row (a3, b3, c3, d3 below); the others are the stage's states. */
#define RK4_LANE(X, i) do { \
	const double q0 = c->q[0][i], q1 = c->q[1][i], q2 = c->q[2][i], q3 = c->q[3][i]; \
	const double u = c->u[i]; \
	const double x0 = X(0, i), x1 = X(1, i), x2 = X(2, i), x3 = X(3, i); \
	double a3, b0, b1, b2, b3, c0, c1, c2, c3, d0, d1, d2, d3, s0, s1, s2, s3; \
	/* k1 = (x1, x2, x3, a3) */ \
	a3 = u - q0 * x0 - q1 * x1 - q2 * x2 - q3 * x3; \
	s0 = x0 + h2 * x1; s1 = x1 + h2 * x2; s2 = x2 + h2 * x3; s3 = x3 + h2 * a3; \
	b0 = s1; b1 = s2; b2 = s3; \
	b3 = u - q0 * s0 - q1 * s1 - q2 * s2 - q3 * s3; \
	s0 = x0 + h2 * b0; s1 = x1 + h2 * b1; s2 = x2 + h2 * b2; s3 = x3 + h2 * b3; \
	c0 = s1; c1 = s2; c2 = s3; \
	c3 = u - q0 * s0 - q1 * s1 - q2 * s2 - q3 * s3; \
	s0 = x0 + h * c0; s1 = x1 + h * c1; s2 = x2 + h * c2; s3 = x3 + h * c3; \
	d0 = s1; d1 = s2; d2 = s3; \
	d3 = u - q0 * s0 - q1 * s1 - q2 * s2 - q3 * s3; \
	X(0, i) = x0 + h6 * (x1 + 2.0 * (b0 + c0) + d0); \
	X(1, i) = x1 + h6 * (x2 + 2.0 * (b1 + c1) + d1); \
	X(2, i) = x2 + h6 * (x3 + 2.0 * (b2 + c2) + d2); \
	X(3, i) = x3 + h6 * (a3 + 2.0 * (b3 + c3) + d3); \
} while (0)

/* One loop over the lanes: the vectoriser turns it into two iterations
 * of two-wide code (SSE2) or one of four-wide code (AVX2). */
void
hand_rk4_step(double h, HandStates *restrict xp, const HandCoef *restrict c)
{
	const double h2 = 0.5 * h, h6 = h / 6.0;
	int i;

#define SOA(j, i) xp->x[j][i]
	for (i = 0; i < KV_NTF; i++)
		RK4_LANE(SOA, i);
#undef SOA
}

/* The same step in the generated layout x[tf][j], TF after TF. */
void
hand_aos_rk4_step(double h, double x[KV_NTF][KV_ORD], const HandCoef *restrict c)
{
	const double h2 = 0.5 * h, h6 = h / 6.0;
	int i;

#define AOS(j, i) x[i][j]
	for (i = 0; i < KV_NTF; i++)
		RK4_LANE(AOS, i);
#undef AOS
}
