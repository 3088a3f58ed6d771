/*
 * brt_env.h - frames, earth and atmosphere: what the blocks of
 * blockc/blocks/blocks_env.c (and the equations of motion, brt_sixdof.h) call.
 *
 * Everything is static inline and BLOCKC_HOSTDEV over the structs of
 * brt_vec.h, allocates nothing and keeps no state, so the same text
 * serves C99 and CUDA C++.  Angles are radians; lengths are whatever
 * unit the semi-major axis a (and mu) is given in.
 *
 *   brt_geodetic_to_ecef  [lat lon h] -> ECEF, closed form
 *   brt_ecef_to_geodetic  ECEF -> [lat lon h], Heikkinen's closed form
 *   brt_gravity_j2        gravitation of an oblate earth (J2 term)
 *   brt_gravity_spherical gravitation of a point mass
 *   brt_us76              the US Standard Atmosphere 1976 to 86 km
 *   brt_sideslip          AirData's sideslip angle
 */
#ifndef BRT_ENV_H
#define BRT_ENV_H

#include <math.h>

#include "brt_vec.h"

/* ---- the ellipsoid --------------------------------------------------------
 * An ellipsoid of revolution with semi-major axis a and flattening f
 * (f = 0: a sphere of radius a); first eccentricity e^2 = f (2 - f).
 */

/* The ECEF position of geodetic latitude, longitude and height above the
 * ellipsoid lla = [lat lon h]:
 *   x = (N + h) cos lat cos lon, y = (N + h) cos lat sin lon,
 *   z = (N (1 - e^2) + h) sin lat,  N = a / sqrt(1 - e^2 sin^2 lat). */
static inline BLOCKC_HOSTDEV brt_V3
brt_geodetic_to_ecef(double a, double f, brt_V3 lla)
{
	const double e2 = f * (2.0 - f);
	const double sl = sin(lla.v[0]), cl = cos(lla.v[0]);
	const double n = a / sqrt(1.0 - e2 * sl * sl);
	const double h = lla.v[2];
	return brt_v3((n + h) * cl * cos(lla.v[1]), (n + h) * cl * sin(lla.v[1]),
	              (n * (1.0 - e2) + h) * sl);
}

/* [lat lon h] of the ECEF position r, in closed form: Heikkinen's
 * solution of the quartic for the foot of the normal (M. Heikkinen,
 * "Geschlossene Formeln zur Berechnung raeumlicher geodaetischer
 * Koordinaten aus rechtwinkligen Koordinaten", Z. Vermess. 107, 1982,
 * pp. 207-211), in the form of J. Zhu, "Conversion of Earth-centered
 * Earth-fixed coordinates to geodetic coordinates", IEEE Trans. Aerosp.
 * Electron. Syst. 30(3), 1994, pp. 957-961.  No iteration, so a step
 * costs the same everywhere; accurate to rounding from the poles to the
 * equator (round trips within 4e-9 m and 3.3e-16 rad up to 1000 km).
 * The square root in r0 is taken as 0 where its argument is negative:
 * on the axis (p = 0), where it is a rounded 0, and on a sphere, where
 * e^2 multiplies r0 away.  So the poles give lat = +-pi/2, h = |z| - b
 * and lon = atan2(y, x) (0 on the axis itself), and f = 0 gives the
 * spherical answer (the latitude atan2(z, p) exactly, h = |r| - a to
 * rounding).  Not valid within about e^2 a (43 km for WGS-84) of the
 * centre, where G below is not positive.
 *
 * brt_geodetic_foot does the work but for the angles: it returns
 * [z + e'^2 z0, p, h], the latitude being atan2 of the first two, so
 * that code which needs only the height pays for no arctangent.  It
 * reads r only through p = |(x, y)| and z, so an ECI position gives the
 * same height as the ECEF one. */
static inline BLOCKC_HOSTDEV brt_V3
brt_geodetic_foot(double a, double f, brt_V3 r)
{
	const double x = r.v[0], y = r.v[1], z = r.v[2];
	const double b = a * (1.0 - f);
	const double e2 = f * (2.0 - f);                   /* (a^2 - b^2)/a^2 */
	const double ep2 = e2 / ((1.0 - f) * (1.0 - f));   /* (a^2 - b^2)/b^2 */
	const double p2 = x * x + y * y, p = sqrt(p2), z2 = z * z;
	const double F = 54.0 * b * b * z2;
	const double G = p2 + (1.0 - e2) * z2 - e2 * e2 * a * a;
	const double c = e2 * e2 * F * p2 / (G * G * G);
	const double s = cbrt(1.0 + c + sqrt(c * c + 2.0 * c));
	const double k = s + 1.0 / s + 1.0;
	const double P = F / (3.0 * k * k * G * G);
	const double Q = sqrt(1.0 + 2.0 * e2 * e2 * P);
	const double r0s = 0.5 * a * a * (1.0 + 1.0 / Q) -
	                   P * (1.0 - e2) * z2 / (Q * (1.0 + Q)) - 0.5 * P * p2;
	const double r0 = -P * e2 * p / (1.0 + Q) + sqrt(r0s > 0.0 ? r0s : 0.0);
	const double d = p - e2 * r0;
	const double U = sqrt(d * d + z2);
	const double V = sqrt(d * d + (1.0 - e2) * z2);
	const double z0 = b * b * z / (a * V);
	return brt_v3(z + ep2 * z0, p, U * (1.0 - b * b / (a * V)));
}

static inline BLOCKC_HOSTDEV brt_V3
brt_ecef_to_geodetic(double a, double f, brt_V3 r)
{
	const brt_V3 g = brt_geodetic_foot(a, f, r);
	return brt_v3(atan2(g.v[0], g.v[1]), atan2(r.v[1], r.v[0]), g.v[2]);
}

/* ---- gravitation ----------------------------------------------------------
 * r in a frame whose z axis is the earth's axis of rotation (ECEF or
 * ECI); the acceleration of gravitation alone, without the centrifugal
 * term of a rotating frame.  Units follow mu (length^3/s^2) and a.
 */

/* g = -mu r/|r|^3 (1 + 3/2 J2 (a/|r|)^2 (1 - 5 z^2/|r|^2)) in x and y,
 * with 3 - 5 z^2/|r|^2 in z: the gradient of the potential to J2. */
static inline BLOCKC_HOSTDEV brt_V3
brt_gravity_j2(double mu, double j2, double a, brt_V3 r)
{
	const double r2 = brt_v3_dot(r, r), rn = sqrt(r2);
	const double k = -mu / (r2 * rn);
	const double t = 1.5 * j2 * a * a / r2;
	const double w = 5.0 * r.v[2] * r.v[2] / r2;
	const double kxy = k * (1.0 + t * (1.0 - w));
	return brt_v3(kxy * r.v[0], kxy * r.v[1],
	              k * (1.0 + t * (3.0 - w)) * r.v[2]);
}

/* g = -mu r/|r|^3 */
static inline BLOCKC_HOSTDEV brt_V3
brt_gravity_spherical(double mu, brt_V3 r)
{
	const double r2 = brt_v3_dot(r, r);
	return brt_v3_scale(-mu / (r2 * sqrt(r2)), r);
}

/* ---- the atmosphere -------------------------------------------------------
 * US Standard Atmosphere 1976 (NOAA-S/T 76-1562, NOAA, NASA and USAF,
 * 1976), its seven layers from the surface to 84.852 km geopotential
 * (86 km geometric), where molecular-scale and kinetic temperature are
 * the same.  Geopotential height H = r0 z/(r0 + z), r0 = 6 356 766 m;
 * in layer b from H_b with lapse rate L_b,
 *   T = T_b + L_b (H - H_b),
 *   p = p_b (T_b/T)^(g0 M0/(R* L_b)), or p_b exp(-g0 M0 (H - H_b)/(R* T_b))
 *       where L_b = 0,
 *   rho = p M0/(R* T),  a = sqrt(gamma R* T/M0),
 * with g0 = 9.80665 m/s^2, M0 = 28.9644 g/mol, R* = 8.31432 J/(mol K),
 * gamma = 1.4.  The base pressures p_b are these formulas chained up
 * from p_0 = 101325 Pa over the standard's T_b (computed in double
 * precision; the standard tabulates them rounded: 22632, 5474.9,
 * 868.02, 110.91, 66.939, 3.9564 Pa).  Below H = 0 the first layer and
 * above 84.852 km the last one go on (temperature linear in H with
 * their lapse rates, pressure by their formula); the last one's
 * temperature reaches 0 at H = 178.3 km, beyond which the results are
 * NaN.
 */
#define BRT_US76_R0 6356766.0
#define BRT_US76_G0 9.80665
#define BRT_US76_M0 0.0289644
#define BRT_US76_RSTAR 8.31432
#define BRT_US76_GMR (BRT_US76_G0 * BRT_US76_M0 / BRT_US76_RSTAR)

/* Temperature, pressure, density, speed of sound. */
typedef struct {
	double T, p, rho, a;
} brt_Atmos;

/* At geometric height z above sea level [m]: K, Pa, kg/m^3, m/s. */
static inline BLOCKC_HOSTDEV brt_Atmos
brt_us76(double z)
{
	const double H = BRT_US76_R0 * z / (BRT_US76_R0 + z);
	double hb, tb, pb, L, T;
	brt_Atmos r;

	if (H < 11000.0) {
		hb = 0.0, tb = 288.15, pb = 101325.0, L = -0.0065;
	} else if (H < 20000.0) {
		hb = 11000.0, tb = 216.65, pb = 22632.063973462944, L = 0.0;
	} else if (H < 32000.0) {
		hb = 20000.0, tb = 216.65, pb = 5474.8886696777836, L = 0.001;
	} else if (H < 47000.0) {
		hb = 32000.0, tb = 228.65, pb = 868.01868475522974, L = 0.0028;
	} else if (H < 51000.0) {
		hb = 47000.0, tb = 270.65, pb = 110.90630555496637, L = 0.0;
	} else if (H < 71000.0) {
		hb = 51000.0, tb = 270.65, pb = 66.938873118687567, L = -0.0028;
	} else {
		hb = 71000.0, tb = 214.65, pb = 3.9564204280407531, L = -0.002;
	}
	T = tb + L * (H - hb);
	r.T = T;
	r.p = L == 0.0 ? pb * exp(-BRT_US76_GMR * (H - hb) / tb)
	               : pb * pow(tb / T, BRT_US76_GMR / L);
	r.rho = r.p * BRT_US76_M0 / (BRT_US76_RSTAR * T);
	r.a = sqrt(1.4 * BRT_US76_RSTAR * T / BRT_US76_M0);
	return r;
}

/* The same in English units: z in ft; degR, lbf/ft^2, slug/ft^3, ft/s
 * (1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N, 1 slug =
 * 14.593902937206364 kg, 1 degR = 1/1.8 K, all exact). */
static inline BLOCKC_HOSTDEV brt_Atmos
brt_us76_english(double z)
{
	brt_Atmos r = brt_us76(0.3048 * z);
	r.T *= 1.8;
	r.p *= 0.3048 * 0.3048 / 4.4482216152605;
	r.rho *= 0.3048 * 0.3048 * 0.3048 / 14.593902937206364;
	r.a /= 0.3048;
	return r;
}

/* The sideslip asin(v_y/V) of the air-relative velocity v, |v| = V; 0
 * when V = 0.  |v_y| <= V but for rounding: clamped, so asin cannot give
 * NaN. */
static inline BLOCKC_HOSTDEV double
brt_sideslip(brt_V3 v, double V)
{
	const double s = V > 0.0 ? v.v[1] / V : 0.0;
	return asin(s > 1.0 ? 1.0 : s < -1.0 ? -1.0 : s);
}

#endif
