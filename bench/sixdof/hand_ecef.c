/*
 * hand_ecef.c - NASA check case 6 (Atmos_06, the dropped sphere with
 * drag over the ellipsoidal earth) written by hand in plain C99: one
 * fused function for the 13 derivatives and a classic RK4 step, no
 * calls but libm's.  It is the reference that bench_sixdof.c divides
 * the generated step's time by.
 *
 * The equations are those of the diagram's blocks (brt_sixdof.h,
 * brt_env.h), written up again from their sources:
 *   - translation in ECI, m dv/dt = C_ib F_aero + m g, with g the J2
 *     gravitation at the ECI position;
 *   - the height above the WGS-84 ellipsoid by Heikkinen's closed form
 *     (Zhu 1994), only the height;
 *   - the US Standard Atmosphere 1976 (NOAA-S/T 76-1562), seven layers,
 *     only the density;
 *   - drag in body axes, F = -1/2 rho S C_D |v_a| v_a, v_a = C_bi (v -
 *     omega x r) the velocity relative to the (still) air;
 *   - dq/dt = q (x) [0 w]/2 + k (1 - |q|^2) q with k = 1/s, the DCM of
 *     q/|q|, and Euler's equations for the diagonal inertia, no moments.
 *
 * What a hand-writer leaves out because the model does not need it,
 * while the diagram's blocks compute it:
 *   - the earth angle.  The height depends on the distance from the
 *     axis p = sqrt(x^2 + y^2) and on z, and a turn about the axis
 *     keeps both, so the ECI position serves as well as the ECEF one
 *     (no sin/cos of omega t, no rotation, no time argument);
 *   - latitude, longitude and the NED frame: with no wind nothing needs
 *     them (the AirData block subtracts C_bn w_ned, with w_ned = 0);
 *   - gravitation's round trip through body axes (the diagram turns g
 *     into body axes to sum it with drag, the equations of motion turn
 *     the sum back);
 *   - temperature, pressure in English units, the speed of sound, the
 *     angles of attack and sideslip, Mach and dynamic pressure.
 * None of these is an approximation: the same formulas, fewer of them.
 */
#include <math.h>

#include "hand_ecef.h"

/* The check case (atmos_06.xml; WGS-84, NASA/TM-2015-218675). */
#define FT 0.3048                                /* m */
#define A_FT (6378137.0 / FT)                    /* semi-major axis, ft */
#define FLAT (1.0 / 298.257223563)
#define B_FT (A_FT * (1.0 - FLAT))               /* semi-minor axis */
#define E2 (FLAT * (2.0 - FLAT))                 /* first eccentricity^2 */
#define EP2 (E2 / ((1.0 - FLAT) * (1.0 - FLAT))) /* second eccentricity^2 */
#define OMEGA 7.292115e-5                        /* rad/s */
#define MU (3.986004418e14 / (FT * FT * FT))     /* ft^3/s^2 */
#define J2 1.08262982e-3
#define MASS 1.0                                 /* slug */
#define IXX 3.6                                  /* slug ft^2 */
#define IYY 3.6
#define IZZ 3.6
#define DRAG (-0.5 * 0.1963495 * 0.1)            /* -S C_D / 2, ft^2 */
#define QGAIN 1.0                                /* 1/s */

/* US 1976: g0 M0 / R*, the gas constant of air R* / M0, and the layers
 * from the surface to 84.852 km geopotential.  Each layer: base
 * geopotential height [m], base temperature [K], lapse rate [K/m], base
 * pressure [Pa] (the formulas chained up from 101 325 Pa) and the
 * exponent g0 M0 / (R* L) of the pressure ratio (isothermal layers:
 * -g0 M0 / (R* T_b), the factor of H - H_b in the exponential). */
#define R0_US76 6356766.0                          /* m */
#define GMR (9.80665 * 0.0289644 / 8.31432)        /* K/m */
#define RAIR (8.31432 / 0.0289644)                 /* J/(kg K) */
#define SLUG_FT3 (FT * FT * FT / 14.593902937206364) /* (slug/ft^3)/(kg/m^3) */

static const struct Layer {
	double hb, tb, lapse, pb, ex;
} layer[7] = {
	{0.0, 288.15, -0.0065, 101325.0, GMR / -0.0065},
	{11000.0, 216.65, 0.0, 22632.063973462926, -GMR / 216.65},
	{20000.0, 216.65, 0.001, 5474.888669677778, GMR / 0.001},
	{32000.0, 228.65, 0.0028, 868.0186847552288, GMR / 0.0028},
	{47000.0, 270.65, 0.0, 110.90630555496605, -GMR / 270.65},
	{51000.0, 270.65, -0.0028, 66.93887311868737, GMR / -0.0028},
	{71000.0, 214.65, -0.002, 3.9564204280407327, GMR / -0.002},
};

/* Air density [slug/ft^3] at geometric height h [ft]; below the surface
 * the first layer goes on, above 84.852 km the last. */
static double
density(double h)
{
	const double z = FT * h;
	const double H = R0_US76 * z / (R0_US76 + z);   /* geopotential */
	const struct Layer *l = layer;
	double T, p;

	while (l < layer + 6 && H >= l[1].hb)
		l++;
	if (l->lapse == 0.0) {
		T = l->tb;
		p = l->pb * exp(l->ex * (H - l->hb));
	} else {
		T = l->tb + l->lapse * (H - l->hb);
		p = l->pb * pow(l->tb / T, l->ex);
	}
	return SLUG_FT3 * p / (RAIR * T);
}

/* Height above the ellipsoid of a point at distance p from the axis and
 * z from the equatorial plane: Heikkinen (Z. Vermess. 107, 1982) in the
 * form of Zhu (IEEE Trans. AES 30(3), 1994).  The clamp keeps a rounded
 * negative under the root, on the axis, from making a NaN. */
static double
ellipsoid_height(double p2, double z)
{
	const double p = sqrt(p2), z2 = z * z;
	const double F = 54.0 * B_FT * B_FT * z2;
	const double G = p2 + (1.0 - E2) * z2 - E2 * E2 * A_FT * A_FT;
	const double c = E2 * E2 * F * p2 / (G * G * G);
	const double s = cbrt(1.0 + c + sqrt(c * c + 2.0 * c));
	const double k = s + 1.0 / s + 1.0;
	const double P = F / (3.0 * k * k * G * G);
	const double Q = sqrt(1.0 + 2.0 * E2 * E2 * P);
	const double r0s = 0.5 * A_FT * A_FT * (1.0 + 1.0 / Q) -
	                   P * (1.0 - E2) * z2 / (Q * (1.0 + Q)) - 0.5 * P * p2;
	const double r0 = -P * E2 * p / (1.0 + Q) + sqrt(r0s > 0.0 ? r0s : 0.0);
	const double d = p - E2 * r0;
	const double U = sqrt(d * d + z2);
	const double V = sqrt(d * d + (1.0 - E2) * z2);
	return U * (1.0 - B_FT * B_FT / (A_FT * V));
}

static void
deriv(const double *restrict x, double *restrict dx)
{
	const double rx = x[0], ry = x[1], rz = x[2];
	const double vx = x[3], vy = x[4], vz = x[5];
	const double q0 = x[6], q1 = x[7], q2 = x[8], q3 = x[9];
	const double wx = x[10], wy = x[11], wz = x[12];

	/* gravitation to J2, ECI */
	const double p2 = rx * rx + ry * ry;
	const double r2 = p2 + rz * rz, rn = sqrt(r2);
	const double kg = -MU / (r2 * rn);
	const double j = 1.5 * J2 * A_FT * A_FT / r2, u = 5.0 * rz * rz / r2;
	const double gxy = kg * (1.0 + j * (1.0 - u));
	const double gz = kg * (1.0 + j * (3.0 - u));

	/* the density at the height, which ECI gives as well as ECEF */
	const double rho = density(ellipsoid_height(p2, rz));

	/* C_bi of q/|q| */
	const double kq = 1.0 / (q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3);
	const double c00 = kq * (q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3);
	const double c01 = 2.0 * kq * (q1 * q2 + q0 * q3);
	const double c02 = 2.0 * kq * (q1 * q3 - q0 * q2);
	const double c10 = 2.0 * kq * (q1 * q2 - q0 * q3);
	const double c11 = kq * (q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3);
	const double c12 = 2.0 * kq * (q2 * q3 + q0 * q1);
	const double c20 = 2.0 * kq * (q1 * q3 + q0 * q2);
	const double c21 = 2.0 * kq * (q2 * q3 - q0 * q1);
	const double c22 = kq * (q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3);

	/* the air's velocity relative to the body, body axes: C_bi (v - omega x r) */
	const double ax = vx + OMEGA * ry, ay = vy - OMEGA * rx, az = vz;
	const double ub = c00 * ax + c01 * ay + c02 * az;
	const double vb = c10 * ax + c11 * ay + c12 * az;
	const double wb = c20 * ax + c21 * ay + c22 * az;
	const double kd = DRAG * rho * sqrt(ub * ub + vb * vb + wb * wb) / MASS;
	const double fx = kd * ub, fy = kd * vb, fz = kd * wb;

	/* dq/dt = q (x) [0 w]/2 + k (1 - |q|^2) q */
	const double kn = QGAIN * (1.0 - (q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3));

	dx[0] = vx;
	dx[1] = vy;
	dx[2] = vz;
	dx[3] = gxy * rx + c00 * fx + c10 * fy + c20 * fz;
	dx[4] = gxy * ry + c01 * fx + c11 * fy + c21 * fz;
	dx[5] = gz * rz + c02 * fx + c12 * fy + c22 * fz;
	dx[6] = -0.5 * (q1 * wx + q2 * wy + q3 * wz) + kn * q0;
	dx[7] = 0.5 * (q0 * wx + q2 * wz - q3 * wy) + kn * q1;
	dx[8] = 0.5 * (q0 * wy + q3 * wx - q1 * wz) + kn * q2;
	dx[9] = 0.5 * (q0 * wz + q1 * wy - q2 * wx) + kn * q3;
	dx[10] = (IYY - IZZ) / IXX * wy * wz;
	dx[11] = (IZZ - IXX) / IYY * wz * wx;
	dx[12] = (IXX - IYY) / IZZ * wx * wy;
}

void
hand_ecef_init(double x[HAND_NX])
{
	const double r = A_FT + 30000.0;
	int i;

	for (i = 0; i < HAND_NX; i++)
		x[i] = 0.0;
	x[0] = r;              /* on the equator at longitude 0, ECEF = ECI at t = 0 */
	x[4] = OMEGA * r;      /* at rest on the turning earth */
	x[6] = sqrt(0.5);      /* body x north = ECI z, body z down = -ECI x: */
	x[8] = -sqrt(0.5);     /* a turn of -90 degrees about y */
}

void
hand_ecef_deriv(const double x[HAND_NX], double dx[HAND_NX])
{
	deriv(x, dx);
}

void
hand_ecef_rk4_step(double h, double x[HAND_NX])
{
	double k1[HAND_NX], k2[HAND_NX], k3[HAND_NX], k4[HAND_NX], xs[HAND_NX];
	int i;

	deriv(x, k1);
	for (i = 0; i < HAND_NX; i++)
		xs[i] = x[i] + 0.5 * h * k1[i];
	deriv(xs, k2);
	for (i = 0; i < HAND_NX; i++)
		xs[i] = x[i] + 0.5 * h * k2[i];
	deriv(xs, k3);
	for (i = 0; i < HAND_NX; i++)
		xs[i] = x[i] + h * k3[i];
	deriv(xs, k4);
	for (i = 0; i < HAND_NX; i++)
		x[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

double
hand_ecef_height(const double x[HAND_NX])
{
	return ellipsoid_height(x[0] * x[0] + x[1] * x[1], x[2]);
}
