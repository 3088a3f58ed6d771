/*
 * brt_vec.h - small fixed-size vectors and matrices for the frame,
 * environment and equations-of-motion blocks (brt_env.h, brt_sixdof.h).
 *
 * They are structs so that a function can return one and generated code
 * can hold it in a const local ("const brt_V3 eom_g = ..."): every
 * function here is static inline and BLOCKC_HOSTDEV, and once inlined the
 * structs live in registers.  Matrices are 3 x 3, row-major: m[3*i + j]
 * is row i, column j.  A direction cosine matrix C_ab maps components in
 * frame b to components in frame a: v_a = C_ab v_b.
 */
#ifndef BRT_VEC_H
#define BRT_VEC_H

#include <math.h>

#include "brt_model.h"

typedef struct { double v[3]; } brt_V3;
typedef struct { double m[9]; } brt_M3;
typedef struct { double q[4]; } brt_Q4;   /* q0 scalar, then q1 q2 q3 */

static inline BLOCKC_HOSTDEV brt_V3
brt_v3(double x, double y, double z)
{
	brt_V3 r;
	r.v[0] = x;
	r.v[1] = y;
	r.v[2] = z;
	return r;
}

static inline BLOCKC_HOSTDEV brt_V3
brt_v3_add(brt_V3 a, brt_V3 b)
{
	return brt_v3(a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2]);
}

static inline BLOCKC_HOSTDEV brt_V3
brt_v3_sub(brt_V3 a, brt_V3 b)
{
	return brt_v3(a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]);
}

static inline BLOCKC_HOSTDEV brt_V3
brt_v3_scale(double k, brt_V3 a)
{
	return brt_v3(k * a.v[0], k * a.v[1], k * a.v[2]);
}

static inline BLOCKC_HOSTDEV double
brt_v3_dot(brt_V3 a, brt_V3 b)
{
	return a.v[0] * b.v[0] + a.v[1] * b.v[1] + a.v[2] * b.v[2];
}

static inline BLOCKC_HOSTDEV double
brt_v3_norm(brt_V3 a)
{
	return sqrt(brt_v3_dot(a, a));
}

static inline BLOCKC_HOSTDEV brt_V3
brt_v3_cross(brt_V3 a, brt_V3 b)
{
	return brt_v3(a.v[1] * b.v[2] - a.v[2] * b.v[1],
	              a.v[2] * b.v[0] - a.v[0] * b.v[2],
	              a.v[0] * b.v[1] - a.v[1] * b.v[0]);
}

/* m v */
static inline BLOCKC_HOSTDEV brt_V3
brt_m3_mul(brt_M3 m, brt_V3 a)
{
	return brt_v3(m.m[0] * a.v[0] + m.m[1] * a.v[1] + m.m[2] * a.v[2],
	              m.m[3] * a.v[0] + m.m[4] * a.v[1] + m.m[5] * a.v[2],
	              m.m[6] * a.v[0] + m.m[7] * a.v[1] + m.m[8] * a.v[2]);
}

/* m^T v */
static inline BLOCKC_HOSTDEV brt_V3
brt_m3_tmul(brt_M3 m, brt_V3 a)
{
	return brt_v3(m.m[0] * a.v[0] + m.m[3] * a.v[1] + m.m[6] * a.v[2],
	              m.m[1] * a.v[0] + m.m[4] * a.v[1] + m.m[7] * a.v[2],
	              m.m[2] * a.v[0] + m.m[5] * a.v[1] + m.m[8] * a.v[2]);
}

/* a b */
static inline BLOCKC_HOSTDEV brt_M3
brt_m3_mm(brt_M3 a, brt_M3 b)
{
	brt_M3 r;
	int i, j;
	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++)
			r.m[3 * i + j] = a.m[3 * i] * b.m[j] +
			                 a.m[3 * i + 1] * b.m[3 + j] +
			                 a.m[3 * i + 2] * b.m[6 + j];
	return r;
}

/* a^T b */
static inline BLOCKC_HOSTDEV brt_M3
brt_m3_tmm(brt_M3 a, brt_M3 b)
{
	brt_M3 r;
	int i, j;
	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++)
			r.m[3 * i + j] = a.m[i] * b.m[j] + a.m[3 + i] * b.m[3 + j] +
			                 a.m[6 + i] * b.m[6 + j];
	return r;
}

static inline BLOCKC_HOSTDEV brt_M3
brt_m3_transpose(brt_M3 a)
{
	brt_M3 r;
	int i, j;
	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++)
			r.m[3 * i + j] = a.m[3 * j + i];
	return r;
}

/* The inverse by cofactors; a singular matrix gives infinities or NaN,
 * as a division by zero would. */
static inline BLOCKC_HOSTDEV brt_M3
brt_m3_inverse(brt_M3 a)
{
	const double *m = a.m;
	brt_M3 r;
	double det, k;
	r.m[0] = m[4] * m[8] - m[5] * m[7];
	r.m[1] = m[2] * m[7] - m[1] * m[8];
	r.m[2] = m[1] * m[5] - m[2] * m[4];
	r.m[3] = m[5] * m[6] - m[3] * m[8];
	r.m[4] = m[0] * m[8] - m[2] * m[6];
	r.m[5] = m[2] * m[3] - m[0] * m[5];
	r.m[6] = m[3] * m[7] - m[4] * m[6];
	r.m[7] = m[1] * m[6] - m[0] * m[7];
	r.m[8] = m[0] * m[4] - m[1] * m[3];
	det = m[0] * r.m[0] + m[1] * r.m[3] + m[2] * r.m[6];
	k = 1.0 / det;
	{
		int i;
		for (i = 0; i < 9; i++)
			r.m[i] *= k;
	}
	return r;
}

#endif
