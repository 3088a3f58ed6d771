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

static inline BLOCKC_HOSTDEV brt_Q4
brt_q4(double q0, double q1, double q2, double q3)
{
	brt_Q4 r;
	r.q[0] = q0;
	r.q[1] = q1;
	r.q[2] = q2;
	r.q[3] = q3;
	return r;
}

/* A matrix from its 9 elements, row-major. */
static inline BLOCKC_HOSTDEV brt_M3
brt_m3(double a, double b, double c, double d, double e, double f,
       double g, double h, double i)
{
	brt_M3 r;
	r.m[0] = a;
	r.m[1] = b;
	r.m[2] = c;
	r.m[3] = d;
	r.m[4] = e;
	r.m[5] = f;
	r.m[6] = g;
	r.m[7] = h;
	r.m[8] = i;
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

/* The products are written out: GCC -O2 keeps a loop over 3 x 3 in
 * memory, and then cannot fold a constant matrix through it. */

/* a b */
static inline BLOCKC_HOSTDEV brt_M3
brt_m3_mm(brt_M3 a, brt_M3 b)
{
	brt_M3 r;
	r.m[0] = a.m[0] * b.m[0] + a.m[1] * b.m[3] + a.m[2] * b.m[6];
	r.m[1] = a.m[0] * b.m[1] + a.m[1] * b.m[4] + a.m[2] * b.m[7];
	r.m[2] = a.m[0] * b.m[2] + a.m[1] * b.m[5] + a.m[2] * b.m[8];
	r.m[3] = a.m[3] * b.m[0] + a.m[4] * b.m[3] + a.m[5] * b.m[6];
	r.m[4] = a.m[3] * b.m[1] + a.m[4] * b.m[4] + a.m[5] * b.m[7];
	r.m[5] = a.m[3] * b.m[2] + a.m[4] * b.m[5] + a.m[5] * b.m[8];
	r.m[6] = a.m[6] * b.m[0] + a.m[7] * b.m[3] + a.m[8] * b.m[6];
	r.m[7] = a.m[6] * b.m[1] + a.m[7] * b.m[4] + a.m[8] * b.m[7];
	r.m[8] = a.m[6] * b.m[2] + a.m[7] * b.m[5] + a.m[8] * b.m[8];
	return r;
}

/* a^T b */
static inline BLOCKC_HOSTDEV brt_M3
brt_m3_tmm(brt_M3 a, brt_M3 b)
{
	brt_M3 r;
	r.m[0] = a.m[0] * b.m[0] + a.m[3] * b.m[3] + a.m[6] * b.m[6];
	r.m[1] = a.m[0] * b.m[1] + a.m[3] * b.m[4] + a.m[6] * b.m[7];
	r.m[2] = a.m[0] * b.m[2] + a.m[3] * b.m[5] + a.m[6] * b.m[8];
	r.m[3] = a.m[1] * b.m[0] + a.m[4] * b.m[3] + a.m[7] * b.m[6];
	r.m[4] = a.m[1] * b.m[1] + a.m[4] * b.m[4] + a.m[7] * b.m[7];
	r.m[5] = a.m[1] * b.m[2] + a.m[4] * b.m[5] + a.m[7] * b.m[8];
	r.m[6] = a.m[2] * b.m[0] + a.m[5] * b.m[3] + a.m[8] * b.m[6];
	r.m[7] = a.m[2] * b.m[1] + a.m[5] * b.m[4] + a.m[8] * b.m[7];
	r.m[8] = a.m[2] * b.m[2] + a.m[5] * b.m[5] + a.m[8] * b.m[8];
	return r;
}

static inline BLOCKC_HOSTDEV brt_M3
brt_m3_transpose(brt_M3 a)
{
	return brt_m3(a.m[0], a.m[3], a.m[6], a.m[1], a.m[4], a.m[7], a.m[2], a.m[5],
	              a.m[8]);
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
	r.m[0] *= k;
	r.m[1] *= k;
	r.m[2] *= k;
	r.m[3] *= k;
	r.m[4] *= k;
	r.m[5] *= k;
	r.m[6] *= k;
	r.m[7] *= k;
	r.m[8] *= k;
	return r;
}

/* ---- rotations ----------------------------------------------------------
 * A quaternion q = [q0 q1 q2 q3] stands for the rotation from a reference
 * frame r to a frame b; its DCM C_br (v_b = C_br v_r) is below.  q need
 * not be a unit: the DCM is divided by |q|^2, so it is a rotation for any
 * nonzero q.  Euler angles are 3-2-1: yaw psi about z, then pitch theta
 * about the new y, then roll phi about the new x, so that
 * C_br = R1(phi) R2(theta) R3(psi), with Rk(a) the frame rotation about
 * axis k.
 */
static inline BLOCKC_HOSTDEV brt_M3
brt_quat_dcm(brt_Q4 q)
{
	const double a = q.q[0], b = q.q[1], c = q.q[2], d = q.q[3];
	const double k = 1.0 / (a * a + b * b + c * c + d * d);
	brt_M3 m;
	m.m[0] = k * (a * a + b * b - c * c - d * d);
	m.m[1] = k * 2.0 * (b * c + a * d);
	m.m[2] = k * 2.0 * (b * d - a * c);
	m.m[3] = k * 2.0 * (b * c - a * d);
	m.m[4] = k * (a * a - b * b + c * c - d * d);
	m.m[5] = k * 2.0 * (c * d + a * b);
	m.m[6] = k * 2.0 * (b * d + a * c);
	m.m[7] = k * 2.0 * (c * d - a * b);
	m.m[8] = k * (a * a - b * b - c * c + d * d);
	return m;
}

/* [phi theta psi] of C_br; theta = -asin(C[0][2]), the argument clamped to
 * [-1, 1] so rounding cannot make a NaN at +-90 degrees. */
static inline BLOCKC_HOSTDEV brt_V3
brt_dcm_euler(brt_M3 c)
{
	double s = -c.m[2];
	s = s > 1.0 ? 1.0 : s < -1.0 ? -1.0 : s;
	return brt_v3(atan2(c.m[5], c.m[8]), asin(s), atan2(c.m[1], c.m[0]));
}

static inline BLOCKC_HOSTDEV brt_M3
brt_euler_dcm(brt_V3 e)
{
	const double sf = sin(e.v[0]), cf = cos(e.v[0]);
	const double st = sin(e.v[1]), ct = cos(e.v[1]);
	const double sp = sin(e.v[2]), cp = cos(e.v[2]);
	brt_M3 m;
	m.m[0] = ct * cp;
	m.m[1] = ct * sp;
	m.m[2] = -st;
	m.m[3] = sf * st * cp - cf * sp;
	m.m[4] = sf * st * sp + cf * cp;
	m.m[5] = sf * ct;
	m.m[6] = cf * st * cp + sf * sp;
	m.m[7] = cf * st * sp - sf * cp;
	m.m[8] = cf * ct;
	return m;
}

/* The unit quaternion of [phi theta psi], the one with q0 >= 0. */
static inline BLOCKC_HOSTDEV brt_Q4
brt_euler_quat(brt_V3 e)
{
	const double sf = sin(0.5 * e.v[0]), cf = cos(0.5 * e.v[0]);
	const double st = sin(0.5 * e.v[1]), ct = cos(0.5 * e.v[1]);
	const double sp = sin(0.5 * e.v[2]), cp = cos(0.5 * e.v[2]);
	brt_Q4 q;
	q.q[0] = cf * ct * cp + sf * st * sp;
	q.q[1] = sf * ct * cp - cf * st * sp;
	q.q[2] = cf * st * cp + sf * ct * sp;
	q.q[3] = cf * ct * sp - sf * st * cp;
	if (q.q[0] < 0.0) {
		q.q[0] = -q.q[0];
		q.q[1] = -q.q[1];
		q.q[2] = -q.q[2];
		q.q[3] = -q.q[3];
	}
	return q;
}

/* The frame rotation about z by angle a: C = R3(a). */
static inline BLOCKC_HOSTDEV brt_M3
brt_rot3(double a)
{
	const double s = sin(a), c = cos(a);
	brt_M3 m;
	m.m[0] = c;
	m.m[1] = s;
	m.m[2] = 0.0;
	m.m[3] = -s;
	m.m[4] = c;
	m.m[5] = 0.0;
	m.m[6] = 0.0;
	m.m[7] = 0.0;
	m.m[8] = 1.0;
	return m;
}

/* C_en, ECEF from local north-east-down at geodetic latitude lat and
 * longitude lon (the NED axes at a point: north along the meridian, down
 * along the ellipsoid normal). */
static inline BLOCKC_HOSTDEV brt_M3
brt_ned_to_ecef(double lat, double lon)
{
	const double sl = sin(lat), cl = cos(lat);
	const double so = sin(lon), co = cos(lon);
	brt_M3 m;
	m.m[0] = -sl * co;
	m.m[1] = -so;
	m.m[2] = -cl * co;
	m.m[3] = -sl * so;
	m.m[4] = co;
	m.m[5] = -cl * so;
	m.m[6] = cl;
	m.m[7] = 0.0;
	m.m[8] = -sl;
	return m;
}

#endif
