/*
 * hand_ecef.h - NASA check case 6 (diagrams/nasa/atmos_06.xml) written
 * by hand: a 1-slug sphere with drag falling through the US 1976
 * atmosphere on a rotating WGS-84 earth with J2 gravitation, English
 * units.  bench_sixdof.c times its RK4 step against the one blockc
 * generates.
 *
 * The 13 states are the SixDofEcef block's, in its order (brt_sixdof.h):
 * x[0..2] position and x[3..5] velocity in ECI, x[6..9] the quaternion
 * of the body from ECI, x[10..12] the body rates relative to ECI.
 */
#ifndef HAND_ECEF_H
#define HAND_ECEF_H

#define HAND_NX 13

/* The check case's start: latitude 0, longitude 0, 30 000 ft above the
 * ellipsoid, at rest relative to the earth, body axes along north, east
 * and down. */
void hand_ecef_init(double x[HAND_NX]);

/* dx = f(x).  The model does not depend on time: the ECI state needs
 * no earth angle (see hand_ecef.c). */
void hand_ecef_deriv(const double x[HAND_NX], double dx[HAND_NX]);

/* One classic RK4 step of h seconds. */
void hand_ecef_rk4_step(double h, double x[HAND_NX]);

/* Height above the ellipsoid [ft] of the state x. */
double hand_ecef_height(const double x[HAND_NX]);

#endif
