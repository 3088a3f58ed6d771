/*
 * test_sixdof.c - the 6DoF blocks against closed forms and conservation
 * laws (the NASA check cases are tests/nasa's):
 *
 *   torque_free  H = C_be^T I w and T = w.I w/2 conserved over 1000 s;
 *                |q| kept at 1
 *   const_force  x0 + v0 t + a t^2/2 for both blocks, x0 and v0 of the
 *                SixDofEcef computed here from latitude, longitude, height
 *                and NED velocity; the acceleration outputs; a SixDofEcef
 *                on a turning earth gives back its initial conditions
 *   spin         q = [cos(t/2) 0 sin(t/2) 0] through pitch 90 deg; the
 *                inertial angular momentum of a body whose inertia grows
 *   rocket       mass leaving at a constant rate: Tsiolkovsky's velocity
 *                and distance; a SixDofBody frozen by its enabled
 *                subsystem holds its states
 *
 * Each test prints the figure it measures (ctest -V shows them).
 */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "const_force.h"
#include "rocket.h"
#include "spin.h"
#include "torque_free.h"

/* v = C^T u for a row-major 3x3 C */
static void
tmul(const double *c, const double *u, double *v)
{
	int i;
	for (i = 0; i < 3; i++)
		v[i] = c[i] * u[0] + c[3 + i] * u[1] + c[6 + i] * u[2];
}

static void
mul(const double *c, const double *u, double *v)
{
	int i;
	for (i = 0; i < 3; i++)
		v[i] = c[3 * i] * u[0] + c[3 * i + 1] * u[1] + c[3 * i + 2] * u[2];
}

static double
norm3(const double *v)
{
	return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

START_TEST(torque_free_conserves)
{
	static const double I[9] = {0.0019, 0.0002, -0.0001, 0.0002, 0.0062,
	                            0.0003, -0.0001, 0.0003, 0.0072};
	torque_free_Params p;
	torque_free_States x;
	torque_free_Inputs u = {0};
	torque_free_Outputs y;
	double H0[3], T0 = 0, dH = 0, dT = 0, dq = 0, h = 0.01;
	long k, n = 100000;   /* 1000 s */
	int i;

	torque_free_default_params(&p);
	torque_free_init(&x, &p);
	for (k = 0; k <= n; k++) {
		double Iw[3], H[3], T, e;
		if (k) {
			u.t0 = (double)(k - 1) * h;
			torque_free_step(BRT_RK4, u.t0, h, &x, &u, &p);
		}
		u.t0 = (double)k * h;
		torque_free_outputs(u.t0, &x, &u, &p, &y);
		mul(I, y.w, Iw);
		tmul(y.dcm, Iw, H);
		T = 0.5 * (y.w[0] * Iw[0] + y.w[1] * Iw[1] + y.w[2] * Iw[2]);
		if (!k) {
			memcpy(H0, H, sizeof H);
			T0 = T;
		}
		for (i = 0; i < 3; i++)
			H[i] -= H0[i];
		e = norm3(H) / norm3(H0);
		dH = e > dH ? e : dH;
		e = fabs(T - T0) / T0;
		dT = e > dT ? e : dT;
		e = fabs(sqrt(y.q[0] * y.q[0] + y.q[1] * y.q[1] + y.q[2] * y.q[2] +
		              y.q[3] * y.q[3]) - 1);
		dq = e > dq ? e : dq;
	}
	printf("torque_free over 1000 s, rk4 h = 0.01: |H - H0|/|H0| <= %.3g, "
	       "|T - T0|/T0 <= %.3g, ||q| - 1| <= %.3g\n", dH, dT, dq);
	ck_assert_msg(dH < 1e-8, "angular momentum drift %g", dH);
	ck_assert_msg(dT < 1e-8, "kinetic energy drift %g", dT);
	ck_assert_msg(dq < 1e-9, "|q| drift %g", dq);
}
END_TEST

START_TEST(const_force_closed_form)
{
	static const double F[3] = {2, -1, 0.5}, m = 2;
	/* the SixDofEcef's start, from its parameters: a sphere of radius
	 * 6.4e6 that does not turn */
	const double a = 6.4e6, lat = 0.7, lon = -1.2, hgt = 1000;
	const double vned[3] = {30, -20, 5};
	const double sl = sin(lat), cl = cos(lat), so = sin(lon), co = cos(lon);
	const double r0[3] = {(a + hgt) * cl * co, (a + hgt) * cl * so,
	                      (a + hgt) * sl};
	const double v0[3] = {
		-sl * co * vned[0] - so * vned[1] - cl * co * vned[2],
		-sl * so * vned[0] + co * vned[1] - cl * so * vned[2],
		cl * vned[0] - sl * vned[2]};
	const double fx0[3] = {1, 2, 3};
	double fv0[3], fa[3], ra[3], ef = 0, er = 0, eab = 0;
	const_force_Params p;
	const_force_States x;
	const_force_Inputs u = {0};
	const_force_Outputs y;
	double h = 0.01;
	long k, n = 10000;
	int i;

	const_force_default_params(&p);
	const_force_init(&x, &p);
	u.t0 = 0;
	const_force_outputs(0, &x, &u, &p, &y);
	{
		const double vb[3] = {10, -5, 2};
		double fb[3];
		for (i = 0; i < 3; i++)
			fb[i] = F[i] / m;
		tmul(y.flat_dcm, vb, fv0);   /* velocity from body to earth axes */
		tmul(y.flat_dcm, fb, fa);
		tmul(y.round_dcm, fb, ra);
	}
	{
		static const double want[12] = {-0.9, 2.5, 12000, 100, -50, 20,
		                                -0.4, 0.6, -2.8, 0.05, -0.02, 0.1};
		const double *got[4] = {y.spun_lla, y.spun_vned, y.spun_euler,
		                        y.spun_wbe};
		double e = 0;
		for (i = 0; i < 12; i++) {
			double d = fabs(got[i / 3][i % 3] - want[i]) /
			           (1 + fabs(want[i]));
			e = d > e ? d : e;
		}
		printf("SixDofEcef's initial conditions on a turning earth, read "
		       "back: %.3g (relative)\n", e);
		ck_assert_msg(e < 1e-12, "initial conditions read back %g off", e);
	}
	{
		/* 'nav': rates relative to NED, so relative to the earth they are
		 * rates + C_bn w_en, w_en = [vE/(N + h), -vN/(M + h),
		 * -vE tan(lat)/(N + h)] (WGS-84, the block's defaults) */
		const double A = 6378137, f = 1 / 298.257223563, e2 = f * (2 - f);
		const double la = 0.63, hh = 3000, vn = 180, ve = -140;
		const double s2 = sin(la) * sin(la);
		const double Nr = A / sqrt(1 - e2 * s2) + hh;
		const double Mr = A * (1 - e2) / pow(1 - e2 * s2, 1.5) + hh;
		const double wen[3] = {ve / Nr, -vn / Mr, -ve * tan(la) / Nr};
		const double rates[3] = {0.01, 0.02, -0.03};
		double e = 0;
		for (i = 0; i < 3; i++) {
			double want = rates[i] + y.nav_cbn[3 * i] * wen[0] +
			              y.nav_cbn[3 * i + 1] * wen[1] +
			              y.nav_cbn[3 * i + 2] * wen[2];
			double d = fabs(y.nav_wbe[i] - want);
			e = d > e ? d : e;
		}
		printf("SixDofEcef's rates relative to NED (transport rate "
		       "%.3g rad/s): %.3g off\n", wen[0], e);
		ck_assert_msg(e < 1e-15, "rates relative to NED %g off", e);
	}
	for (k = 0; k <= n; k++) {
		double t = (double)k * h;
		if (k) {
			u.t0 = t - h;
			const_force_step(BRT_RK4, u.t0, h, &x, &u, &p);
		}
		u.t0 = t;
		const_force_outputs(t, &x, &u, &p, &y);
		for (i = 0; i < 3; i++) {
			double xf = fx0[i] + fv0[i] * t + 0.5 * fa[i] * t * t;
			double vf = fv0[i] + fa[i] * t;
			double xr = r0[i] + v0[i] * t + 0.5 * ra[i] * t * t;
			double vr = v0[i] + ra[i] * t;
			double e1 = fabs(y.flat_x[i] - xf) / (1 + fabs(xf)) +
			            fabs(y.flat_v[i] - vf) / (1 + fabs(vf));
			double e2 = fabs(y.round_x[i] - xr) / (1 + fabs(xr)) +
			            fabs(y.round_v[i] - vr) / (1 + fabs(vr));
			double e3 = fabs(y.flat_ab[i] - F[i] / m) +
			            fabs(y.round_ab[i] - F[i] / m);
			ef = e1 > ef ? e1 : ef;
			er = e2 > er ? e2 : er;
			eab = e3 > eab ? e3 : eab;
		}
	}
	printf("const_force over 100 s: SixDofBody %.3g, SixDofEcef %.3g "
	       "(relative), acceleration outputs %.3g\n", ef, er, eab);
	ck_assert_msg(ef < 1e-12, "SixDofBody off the closed form by %g", ef);
	ck_assert_msg(er < 1e-12, "SixDofEcef off the closed form by %g", er);
	ck_assert_msg(eab < 1e-15, "acceleration outputs off by %g", eab);
}
END_TEST

START_TEST(spin_closed_forms)
{
	spin_Params p;
	spin_States x;
	spin_Inputs u = {0};
	spin_Outputs y;
	double h = 0.01, eq = 0, eH = 0, H0[3], maxpitch = 0;
	long k, n = 2000;
	int i;

	spin_default_params(&p);
	spin_init(&x, &p);
	for (k = 0; k <= n; k++) {
		double t = (double)k * h, want[4], Iw[3], H[3], e;
		if (k) {
			u.t0 = t - h;
			spin_step(BRT_RK4, u.t0, h, &x, &u, &p);
		}
		u.t0 = t;
		spin_outputs(t, &x, &u, &p, &y);
		want[0] = cos(t / 2);
		want[1] = 0;
		want[2] = sin(t / 2);
		want[3] = 0;
		for (i = 0; i < 4; i++) {
			e = fabs(y.pitch_q[i] - want[i]);
			eq = e > eq ? e : eq;
		}
		if (fabs(y.pitch_euler[1]) > maxpitch)
			maxpitch = fabs(y.pitch_euler[1]);
		mul(y.grow_I, y.grow_w, Iw);
		tmul(y.grow_dcm, Iw, H);
		if (!k)
			memcpy(H0, H, sizeof H);
		for (i = 0; i < 3; i++)
			H[i] -= H0[i];
		e = norm3(H) / norm3(H0);
		eH = e > eH ? e : eH;
	}
	printf("spin over 20 s: q off cos/sin(t/2) by %.3g (pitch up to %.6f "
	       "rad); growing inertia: |H - H0|/|H0| <= %.3g\n", eq, maxpitch,
	       eH);
	ck_assert_msg(eq < 1e-9, "q off the closed form by %g", eq);
	ck_assert(maxpitch > 1.569);   /* the samples pass t = pi/2 */
	ck_assert_msg(eH < 1e-10, "angular momentum drift %g", eH);
}
END_TEST

START_TEST(rocket_closed_forms)
{
	const double m0 = 100, mdot = -0.5, vre = -2000;
	rocket_Params p;
	rocket_States x;
	rocket_Inputs u = {0};
	rocket_Outputs y;
	double h = 0.01, x0[3], ev = 0, ex = 0, ea = 0, ef = 0;
	long k, n = 10000;
	int i;

	rocket_default_params(&p);
	rocket_init(&x, &p);
	for (k = 0; k <= n; k++) {
		double t = (double)k * h, w = m0 + mdot * t, q = w / m0;
		double d = m0 / mdot * (q * log(q) - q + 1) * vre, dv[3] = {0}, dx[3];
		double tf = t < 5 ? t : 5;
		const double fx[3] = {2 * tf + tf * tf, tf, -tf * tf / 3};
		if (k) {
			u.t0 = t - h;
			rocket_step(BRT_RK4, u.t0, h, &x, &u, &p);
		}
		u.t0 = t;
		rocket_outputs(t, &x, &u, &p, &y);
		if (!k)
			memcpy(x0, y.rocket_x, sizeof x0);
		dv[0] = d;
		tmul(y.rocket_dcm, dv, dx);
		for (i = 0; i < 3; i++) {
			double e = fabs(y.rocket_x[i] - (x0[i] + dx[i])) / 6.4e6;
			ex = e > ex ? e : ex;
			e = fabs(y.rocket_ab[i] - (i ? 0 : mdot * vre / w));
			ea = e > ea ? e : ea;
			e = fabs(y.frozen_x[i] - fx[i]);
			ef = e > ef ? e : ef;
		}
		{
			double e = fabs(y.rocket_vb[0] - vre * log(q)) +
			           fabs(y.rocket_vb[1]) + fabs(y.rocket_vb[2]);
			ev = e > ev ? e : ev;
		}
		ck_assert_double_eq_tol(y.rocket_m, w, 1e-12);
	}
	printf("rocket over 100 s: velocity off Tsiolkovsky's by %.3g m/s, "
	       "position by %.3g of the radius, acceleration output by %.3g; "
	       "frozen body off by %.3g\n", ev, ex, ea, ef);
	ck_assert_msg(ev < 1e-9, "velocity off by %g", ev);
	ck_assert_msg(ex < 1e-14, "position off by %g", ex);
	ck_assert_msg(ea < 1e-12, "acceleration output off by %g", ea);
	ck_assert_msg(ef < 1e-12, "frozen body off by %g", ef);
}
END_TEST

int
main(void)
{
	Suite *s = suite_create("sixdof");
	TCase *tc = tcase_create("closed forms");
	SRunner *r;
	int nf;

	tcase_set_timeout(tc, 60);
	tcase_add_test(tc, torque_free_conserves);
	tcase_add_test(tc, const_force_closed_form);
	tcase_add_test(tc, spin_closed_forms);
	tcase_add_test(tc, rocket_closed_forms);
	suite_add_tcase(s, tc);
	r = srunner_create(s);
	srunner_set_fork_status(r, CK_NOFORK);
	srunner_run_all(r, CK_VERBOSE);
	nf = srunner_ntests_failed(r);
	srunner_free(r);
	return nf ? 1 : 0;
}
