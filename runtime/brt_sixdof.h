/*
 * brt_sixdof.h - the rigid-body equations of motion that the SixDofBody
 * and SixDofEcef blocks call (docs/blocks.md, "Equations of motion").
 *
 * Both blocks keep 13 states: a position, an inertial velocity, the
 * attitude quaternion q and the body rates w relative to inertial space
 * (body axes).  The derivative functions return them in that order:
 *
 *   SixDofBody  x[0..2]  position in the earth frame (north-east-down;
 *                        the flat earth is inertial)
 *               x[3..5]  velocity, earth frame
 *   SixDofEcef  x[0..2]  position in ECI
 *               x[3..5]  inertial velocity, ECI axes
 *   both        x[6..9]  q, body from the inertial (or earth) frame
 *               x[10..12] w, body rates relative to inertial, body axes
 *
 * Translation is Newton's law in the inertial frame, m dv/dt = C_ib F
 * (+ dm/dt V_re for mass that leaves or joins with velocity V_re relative
 * to the body): with the inertial velocity as state it needs no Coriolis
 * or transport terms, which instead appear in the outputs that express
 * the motion relative to the rotating earth.  Rotation is Euler's
 * equation with a time-varying inertia, I dw/dt = M - w x (I w) - dI/dt w.
 * The attitude obeys dq/dt = q (x) [0, w] / 2, a Hamilton product.
 *
 * Keeping |q| = 1: the derivative carries the term k (1 - |q|^2) q, which
 * vanishes on the unit sphere, so it leaves every exact solution alone;
 * off it, it pulls |q| back at rate 2k (k = qgain, 1/s).  The DCM is also
 * computed as the rotation of q/|q| (brt_quat_dcm divides by |q|^2), so
 * no drift of |q| ever shows as a non-orthogonal DCM or a scaled vector.
 */
#ifndef BRT_SIXDOF_H
#define BRT_SIXDOF_H

#include "brt_env.h"
#include "brt_vec.h"

typedef struct { double x[13]; } brt_X13;

/* The state pieces. */
static inline BLOCKC_HOSTDEV brt_V3
brt_x13_v3(brt_X13 s, int at)
{
	return brt_v3(s.x[at], s.x[at + 1], s.x[at + 2]);
}

static inline BLOCKC_HOSTDEV brt_Q4
brt_x13_q(brt_X13 s)
{
	brt_Q4 q;
	q.q[0] = s.x[6];
	q.q[1] = s.x[7];
	q.q[2] = s.x[8];
	q.q[3] = s.x[9];
	return q;
}

/* dq/dt = q (x) [0, w] / 2 + k (1 - |q|^2) q */
static inline BLOCKC_HOSTDEV void
brt_sixdof_qdot(double *dq, brt_Q4 q, brt_V3 w, double k)
{
	const double *a = q.q;
	const double c = k * (1.0 - (a[0] * a[0] + a[1] * a[1] + a[2] * a[2] +
	                             a[3] * a[3]));
	dq[0] = -0.5 * (a[1] * w.v[0] + a[2] * w.v[1] + a[3] * w.v[2]) + c * a[0];
	dq[1] = 0.5 * (a[0] * w.v[0] + a[2] * w.v[2] - a[3] * w.v[1]) + c * a[1];
	dq[2] = 0.5 * (a[0] * w.v[1] + a[3] * w.v[0] - a[1] * w.v[2]) + c * a[2];
	dq[3] = 0.5 * (a[0] * w.v[2] + a[1] * w.v[1] - a[2] * w.v[0]) + c * a[3];
}

/* dw/dt = I^-1 (M - w x (I w) - dI/dt w), with Iinv = I^-1 given. */
static inline BLOCKC_HOSTDEV brt_V3
brt_sixdof_wdot(brt_V3 w, brt_V3 M, brt_M3 I, brt_M3 Iinv, brt_M3 Idot)
{
	brt_V3 t = brt_v3_sub(M, brt_v3_cross(w, brt_m3_mul(I, w)));
	return brt_m3_mul(Iinv, brt_v3_sub(t, brt_m3_mul(Idot, w)));
}

/* The same without an inertia rate. */
static inline BLOCKC_HOSTDEV brt_V3
brt_sixdof_wdot_fixed(brt_V3 w, brt_V3 M, brt_M3 I, brt_M3 Iinv)
{
	return brt_m3_mul(Iinv, brt_v3_sub(M, brt_v3_cross(w, brt_m3_mul(I, w))));
}

/* The derivative of state s from its acceleration a and angular
 * acceleration wd. */
static inline BLOCKC_HOSTDEV brt_X13
brt_sixdof_deriv(brt_X13 s, brt_V3 a, brt_V3 wd, double k)
{
	brt_X13 d;
	d.x[0] = s.x[3];
	d.x[1] = s.x[4];
	d.x[2] = s.x[5];
	d.x[3] = a.v[0];
	d.x[4] = a.v[1];
	d.x[5] = a.v[2];
	brt_sixdof_qdot(d.x + 6, brt_x13_q(s), brt_x13_v3(s, 10), k);
	d.x[10] = wd.v[0];
	d.x[11] = wd.v[1];
	d.x[12] = wd.v[2];
	return d;
}

/* SixDofBody: fixed mass m and inertia I (Iinv its inverse). */
static inline BLOCKC_HOSTDEV brt_X13
brt_sixdof_body_deriv(brt_X13 s, brt_V3 F, brt_V3 M, double m, brt_M3 I,
                      brt_M3 Iinv, double k)
{
	const brt_V3 a = brt_m3_tmul(brt_quat_dcm(brt_x13_q(s)),
	                             brt_v3_scale(1.0 / m, F));
	return brt_sixdof_deriv(s, a, brt_sixdof_wdot_fixed(brt_x13_v3(s, 10), M,
	                                                    I, Iinv), k);
}

/* SixDofEcef: mass m and its rate mdot, inertia I and its rate Idot, the
 * velocity vre (body axes, relative to the body) of the mass that
 * leaves or joins. */
static inline BLOCKC_HOSTDEV brt_X13
brt_sixdof_ecef_deriv(brt_X13 s, brt_V3 F, brt_V3 M, double m, double mdot,
                      brt_M3 I, brt_M3 Idot, brt_V3 vre, double k)
{
	const brt_V3 f = brt_v3_add(F, brt_v3_scale(mdot, vre));
	const brt_V3 a = brt_m3_tmul(brt_quat_dcm(brt_x13_q(s)),
	                             brt_v3_scale(1.0 / m, f));
	return brt_sixdof_deriv(s, a, brt_sixdof_wdot(brt_x13_v3(s, 10), M, I,
	                                              brt_m3_inverse(I), Idot),
	                        k);
}

/* ---- SixDofEcef's outputs -------------------------------------------------
 * The earth turns about the ECI z axis at omega: at time t the ECEF axes
 * are the ECI axes turned by gst = gst0 + omega t (gst0 the Greenwich
 * angle at t = 0), C_ei = R3(gst). */

/* Velocity relative to the earth, ECI axes: v - omega x r. */
static inline BLOCKC_HOSTDEV brt_V3
brt_sixdof_vrel(double omega, brt_V3 r, brt_V3 v)
{
	return brt_v3(v.v[0] + omega * r.v[1], v.v[1] - omega * r.v[0], v.v[2]);
}

/* Body rates relative to the earth: w - C_bi [0 0 omega]. */
static inline BLOCKC_HOSTDEV brt_V3
brt_sixdof_wrel(double omega, brt_M3 Cbi, brt_V3 w)
{
	return brt_v3(w.v[0] - Cbi.m[2] * omega, w.v[1] - Cbi.m[5] * omega,
	              w.v[2] - Cbi.m[8] * omega);
}

/* C_bn = C_bi C_ie C_en: body from local north-east-down. */
static inline BLOCKC_HOSTDEV brt_M3
brt_sixdof_cbn(brt_M3 Cbi, brt_M3 Cei, brt_M3 Cen)
{
	return brt_m3_mm(Cbi, brt_m3_tmm(Cei, Cen));
}

#endif
