/*
 * test_env.c - the frame, earth and atmosphere runtime
 * (runtime/brt_env.h) at its edges, where the golden traces have only
 * a few rows:
 *
 * - ECEF to geodetic exactly on the axis (p = 0: the poles, above and
 *   below the ellipsoid) and in the equatorial plane: latitude exactly
 *   +-pi/2 or 0, the height |z| - b or p - a to 2e-9 m; 1e-9 m off the
 *   axis: no NaN;
 * - the sphere (f = 0): latitude exactly atan2(z, p), h = |r| - a;
 * - round trips over the whole earth from 10 km below to 1000 km above
 *   the surface: geodetic -> ECEF -> geodetic to 1e-15 rad and 1e-8 m,
 *   and ECEF -> geodetic -> ECEF to 1e-8 m (it prints the largest
 *   errors: 3.3e-16 rad and 4e-9 m, a few units in the last place of
 *   the radius);
 * - the atmosphere: continuous at every layer base (T and p 1e-9 m
 *   below and above within 1e-12 relative), the sea-level values;
 * - gravitation: J2 on the equator is mu/a^2 (1 + 3/2 J2) radially,
 *   and at the pole mu/b^2 (1 - 3 J2 (a/b)^2);
 * - air data: still air gives V, alpha, beta 0, not NaN; a velocity
 *   along y gives beta = pi/2 exactly.
 *
 * Prints one line per failure and "N checks, M failed"; exits 1 on any.
 */
#include <math.h>
#include <stdio.h>

#include "brt_env.h"

static long checks, failed;

static void
expect(int ok, const char *what, double got, double want)
{
	checks++;
	if (!ok) {
		failed++;
		if (failed <= 40)
			printf("FAIL %s: %.17g, expected %.17g\n", what, got, want);
	}
}

static void
near(const char *what, double got, double want, double tol)
{
	expect(fabs(got - want) <= tol, what, got, want);
}

static const double A = 6378137.0, F = 1 / 298.257223563;

static void
axis_and_equator(void)
{
	const double b = A * (1 - F);
	const double hs[] = {0, 1000, -3000, 5e5, 3.6e7};
	const double pi = 3.14159265358979323846;
	int i, s;

	for (i = 0; i < 5; i++)
		for (s = -1; s <= 1; s += 2) {
			brt_V3 g = brt_ecef_to_geodetic(A, F, brt_v3(0, 0, s * (b + hs[i])));
			expect(g.v[0] == s * pi / 2, "pole latitude", g.v[0], s * pi / 2);
			expect(g.v[1] == 0, "pole longitude", g.v[1], 0);
			near("pole height", g.v[2], hs[i], 2e-9 * (1 + hs[i] / A));
			g = brt_ecef_to_geodetic(A, F, brt_v3(1e-9, 0, s * (b + hs[i])));
			expect(!isnan(g.v[0] + g.v[1] + g.v[2]), "1e-9 m off the axis",
			       g.v[0], s * pi / 2);
			g = brt_ecef_to_geodetic(A, F, brt_v3(s * (A + hs[i]), 0, 0));
			expect(g.v[0] == 0, "equator latitude", g.v[0], 0);
			expect(g.v[1] == (s > 0 ? 0 : pi), "equator longitude", g.v[1],
			       s > 0 ? 0 : pi);
			near("equator height", g.v[2], hs[i], 1e-9 * (1 + hs[i] / A));
			g = brt_ecef_to_geodetic(A, F, brt_v3(0, s * (A + hs[i]), 0));
			expect(g.v[1] == s * pi / 2, "equator longitude", g.v[1],
			       s * pi / 2);
		}
}

static unsigned long long rng = 88172645463325252ULL;

static double
uniform(double lo, double hi)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return lo + (hi - lo) * ((double)(rng >> 11) / 9007199254740992.0);
}

static void
sphere(void)
{
	int i;
	for (i = 0; i < 10000; i++) {
		brt_V3 r = brt_v3(uniform(-2e7, 2e7), uniform(-2e7, 2e7),
		                  uniform(-2e7, 2e7));
		brt_V3 g = brt_ecef_to_geodetic(6371000, 0, r);
		double p = sqrt(r.v[0] * r.v[0] + r.v[1] * r.v[1]);
		if (brt_v3_norm(r) < 1e6)
			continue;
		expect(g.v[0] == atan2(r.v[2], p), "sphere latitude", g.v[0],
		       atan2(r.v[2], p));
		expect(g.v[1] == atan2(r.v[1], r.v[0]), "sphere longitude", g.v[1],
		       atan2(r.v[1], r.v[0]));
		near("sphere height", g.v[2], brt_v3_norm(r) - 6371000, 1e-8);
	}
}

/* The largest round-trip errors, printed at the end. */
static double maxlat, maxh, maxr;

static void
round_trips(void)
{
	int i;
	for (i = 0; i < 100000; i++) {
		brt_V3 lla = brt_v3(uniform(-1.5707963267948966, 1.5707963267948966),
		                    uniform(-3.14159, 3.14159), uniform(-1e4, 1e6));
		brt_V3 r = brt_geodetic_to_ecef(A, F, lla);
		brt_V3 back = brt_ecef_to_geodetic(A, F, r);
		brt_V3 r2 = brt_geodetic_to_ecef(A, F, back);
		near("round trip latitude", back.v[0], lla.v[0], 1e-15);
		near("round trip longitude", back.v[1], lla.v[1], 1e-15);
		near("round trip height", back.v[2], lla.v[2], 1e-8);
		near("round trip position", brt_v3_norm(brt_v3_sub(r2, r)), 0, 1e-8);
		maxlat = fmax(maxlat, fabs(back.v[0] - lla.v[0]));
		maxh = fmax(maxh, fabs(back.v[2] - lla.v[2]));
		maxr = fmax(maxr, brt_v3_norm(brt_v3_sub(r2, r)));
	}
}

static void
atmosphere(void)
{
	const double hb[] = {11000, 20000, 32000, 47000, 51000, 71000};
	brt_Atmos s = brt_us76(0);
	int i;

	expect(s.T == 288.15, "sea-level T", s.T, 288.15);
	expect(s.p == 101325, "sea-level p", s.p, 101325);
	near("sea-level rho", s.rho, 1.2250, 5e-5);
	near("sea-level a", s.a, 340.294, 5e-4);
	for (i = 0; i < 6; i++) {
		/* geometric height of each base, and a nanometre either side */
		double z = BRT_US76_R0 * hb[i] / (BRT_US76_R0 - hb[i]);
		brt_Atmos lo = brt_us76(z - 1e-9), at = brt_us76(z),
		          hi = brt_us76(z + 1e-9);
		near("T continuous", lo.T / hi.T, 1, 1e-12);
		near("p continuous", lo.p / hi.p, 1, 1e-12);
		near("p continuous at the base", lo.p / at.p, 1, 1e-12);
	}
	s = brt_us76_english(0);
	near("sea-level T degR", s.T, 518.67, 1e-12);
	near("sea-level p lbf/ft^2", s.p, 2116.2166236739372, 1e-9);
}

static void
gravity(void)
{
	const double mu = 3.986004418e14, j2 = 1.08262982e-3;
	const double b = A * (1 - F);
	brt_V3 g = brt_gravity_j2(mu, j2, A, brt_v3(A, 0, 0));
	near("equator g", g.v[0], -mu / (A * A) * (1 + 1.5 * j2), 1e-14);
	expect(g.v[1] == 0 && g.v[2] == 0, "equator g radial", g.v[2], 0);
	g = brt_gravity_j2(mu, j2, A, brt_v3(0, 0, b));
	near("pole g", g.v[2], -mu / (b * b) * (1 - 3 * j2 * A * A / (b * b)),
	     1e-14);
	g = brt_gravity_spherical(mu, brt_v3(0, -2 * A, 0));
	near("point mass", g.v[1], mu / (4 * A * A), 1e-15);
}

/* AirData's angles at the edges: still air gives 0, not NaN (C99's
 * atan2(0, 0) and brt_sideslip's V = 0 case), a velocity along y a
 * sideslip of exactly pi/2, a tiny airspeed no NaN. */
static void
air_data(void)
{
	brt_V3 v = brt_v3(0, 0, 0);
	double V = brt_v3_norm(v);
	expect(V == 0 && atan2(v.v[2], v.v[0]) == 0 && brt_sideslip(v, V) == 0,
	       "still air", brt_sideslip(v, V), 0);
	v = brt_v3(0, 7, 0);
	expect(brt_sideslip(v, brt_v3_norm(v)) == 3.14159265358979323846 / 2,
	       "beta along y", brt_sideslip(v, brt_v3_norm(v)),
	       3.14159265358979323846 / 2);
	v = brt_v3(1e-300, 3e-300, 0);
	expect(!isnan(brt_sideslip(v, brt_v3_norm(v))), "tiny airspeed",
	       brt_sideslip(v, brt_v3_norm(v)), 0);
}

int
main(void)
{
	axis_and_equator();
	sphere();
	round_trips();
	atmosphere();
	gravity();
	air_data();
	printf("round trips: latitude %.2g rad, height %.2g m, position %.2g m "
	       "at most\n", maxlat, maxh, maxr);
	printf("%ld checks, %ld failed\n", checks, failed);
	return failed != 0;
}
