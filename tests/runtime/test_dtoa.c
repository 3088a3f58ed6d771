/*
 * test_dtoa.c - brt_dtoa (runtime/dtoa.c) against a slow reference that
 * shares none of its code: glibc's exact printf and correctly rounded
 * strtod.
 *
 * For each double v tested, with s = brt_dtoa(v) of n significant digits:
 *  - strtod(s) is v, bit for bit (round trip);
 *  - no decimal of n - 1 digits reads back as v (shortest): it is enough
 *    to try the two (n-1)-digit decimals either side of v, the nearest
 *    one from %.*e and its neighbours one unit of its last digit away;
 *  - when the nearest n-digit decimal (%.*e) reads back as v, s has its
 *    digits (of the shortest, the closest to v);
 *  - the layout is %.17g's with those digits: what %.{n}g prints, except
 *    that a whole number below 1e17 is written out in full;
 *  - brt_dtoa's return value is strlen(s).
 * Over edge cases (every power of 2 and of 10 and their neighbours,
 * every binary exponent with the smallest and largest significands,
 * subnormals, integers, DBL_MAX/MIN), short decimals, uniform values and
 * random bit patterns (a fixed splitmix64 stream, so that every
 * run tests the same doubles); then exact expected strings, -0, inf, nan.
 * Exit 0, or 1 after printing the first failures.
 */
#include <float.h>
#include <inttypes.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "brt.h"

static long nfail, ntested;

static void
fail(double v, const char *s, const char *why)
{
	if (nfail++ < 20)
		printf("FAIL %.17g (%a): '%s': %s\n", v, v, s, why);
}

/* The significant digits of a decimal from %.*e ("d.ddde+XX") as an
 * integer *m and exponent *e (value *m 10^*e); returns the digit count. */
static int
parse_e(const char *t, uint64_t *m, int *e)
{
	int n = 0;

	if (*t == '-')
		t++;
	*m = 0;
	for (; *t && *t != 'e'; t++)
		if (*t != '.') {
			*m = *m * 10 + (uint64_t)(*t - '0');
			n++;
		}
	*e = atoi(t + 1) - (n - 1);
	return n;
}

/* 1 if the decimal m 10^e (with v's sign) reads back as v. */
static int
reads_back(double v, uint64_t m, int e)
{
	char t[64];

	snprintf(t, sizeof t, "%s%" PRIu64 "e%d", signbit(v) ? "-" : "", m, e);
	return strtod(t, NULL) == v;
}

/* 1 if some decimal of p significant digits reads back as v. */
static int
p_digits_read_back(double v, int p)
{
	char t[64];
	uint64_t m, top = 1;
	int e, i;

	for (i = 1; i < p; i++)
		top *= 10;
	snprintf(t, sizeof t, "%.*e", p - 1, v);
	parse_e(t, &m, &e);
	if (reads_back(v, m, e) || reads_back(v, m + 1, e)
	 || (m > top && reads_back(v, m - 1, e)))
		return 1;
	/* the nearest carried to 10^p: the one below has one more 9 */
	return m == top && reads_back(v, top * 10 - 1, e - 1);
}

static void
check(double v)
{
	char s[BRT_DTOA_SIZE + 8], want[64], t[64];
	uint64_t m, dm = 0;
	int len, n, x, e, de = 0;

	ntested++;
	memset(s, 'X', sizeof s);
	len = brt_dtoa(s, v);
	if (len < 0 || len >= BRT_DTOA_SIZE || s[len] != '\0'
	 || (int)strlen(s) != len) {
		fail(v, "", "bad length or no NUL");
		return;
	}
	if (strtod(s, NULL) != v || signbit(strtod(s, NULL)) != signbit(v)) {
		fail(v, s, "does not read back");
		return;
	}
	if (v == 0)
		return;    /* "0", "-0": the exact cases */
	/* its significant digits: from the first non-zero one to the last
	 * (the zeros of a whole number like 1200 are not) */
	{
		int first = -1, last = -1, pos = 0;
		const char *c;
		for (c = s; *c && *c != 'e'; c++) {
			if (*c < '0' || *c > '9')
				continue;
			if (*c != '0') {
				if (first < 0)
					first = pos;
				last = pos;
			}
			pos++;
		}
		n = last - first + 1;
	}
	if (n > 17) {
		fail(v, s, "more than 17 digits");
		return;
	}
	if (n > 1 && p_digits_read_back(v, n - 1)) {
		fail(v, s, "not the shortest");
		return;
	}
	snprintf(t, sizeof t, "%.*e", n - 1, v);
	parse_e(t, &m, &e);
	if (!reads_back(v, m, e))
		return;    /* a shorter one than the nearest: checked above */
	/* trailing zeros of the nearest are not digits of s */
	dm = m;
	de = e;
	while (dm % 10 == 0) {
		dm /= 10;
		de++;
	}
	x = de + (int)(n - 1);
	{
		uint64_t q = dm;
		int nd = 0;
		while (q) {
			nd++;
			q /= 10;
		}
		if (nd != n) {
			fail(v, s, "digits differ from the nearest decimal's");
			return;
		}
	}
	if (x >= n && x < 17) {
		uint64_t w = dm;
		for (e = 0; e < de; e++)
			w *= 10;
		snprintf(want, sizeof want, "%s%" PRIu64, signbit(v) ? "-" : "", w);
	} else
		snprintf(want, sizeof want, "%.*g", n, v);
	if (strcmp(s, want) != 0) {
		char why[128];
		snprintf(why, sizeof why, "expected '%s'", want);
		fail(v, s, why);
	}
}

static void
check_pm(double v)
{
	check(v);
	check(-v);
}

static void
check_near(double v)
{
	check_pm(v);
	check_pm(nextafter(v, 0));
	check_pm(nextafter(v, INFINITY));
}

static uint64_t
splitmix64(uint64_t *s)
{
	uint64_t z = (*s += 0x9e3779b97f4a7c15u);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

static double
from_bits(uint64_t b)
{
	double v;

	memcpy(&v, &b, sizeof v);
	return v;
}

static void
exact(double v, const char *want)
{
	char s[BRT_DTOA_SIZE];
	int len = brt_dtoa(s, v);

	ntested++;
	if (strcmp(s, want) != 0 || len != (int)strlen(want)) {
		char why[96];
		snprintf(why, sizeof why, "expected '%s'", want);
		fail(v, s, why);
	}
}

int
main(int argc, char **argv)
{
	long nrandom = argc > 1 ? atol(argv[1]) : 500000, i;
	uint64_t seed = 20180619, b;
	char t[64];
	int e;

	/* exact layouts, as %.17g writes them where it is shortest */
	exact(0.0, "0");
	exact(-0.0, "-0");
	exact(INFINITY, "inf");
	exact(-INFINITY, "-inf");
	exact(NAN, "nan");
	exact(copysign(NAN, -1.0), "-nan");
	exact(1.0, "1");
	exact(-2.5, "-2.5");
	exact(100.0, "100");
	exact(0.1, "0.1");
	exact(0.3, "0.3");
	exact(0.1 + 0.2, "0.30000000000000004");
	exact(2.0 / 3.0, "0.6666666666666666");
	exact(1e-4, "0.0001");
	exact(1.2345e-4, "0.00012345");
	exact(1e-5, "1e-05");
	exact(-1.5e-7, "-1.5e-07");
	exact(1e16, "10000000000000000");
	exact(1.2e16, "12000000000000000");
	exact(1e17, "1e+17");
	exact(123456789012345680.0, "1.2345678901234568e+17");
	exact(9007199254740993.0, "9007199254740992");
	exact(9223372036854775808.0, "9.223372036854776e+18");
	exact(1e22, "1e+22");
	exact(1e23, "1e+23");
	exact(1e100, "1e+100");
	exact(DBL_MAX, "1.7976931348623157e+308");
	exact(DBL_MIN, "2.2250738585072014e-308");
	exact(nextafter(DBL_MIN, 0), "2.225073858507201e-308");
	exact(from_bits(1), "5e-324");
	exact(from_bits(2), "1e-323");
	exact(5e-310, "5e-310");
	exact(0.01 * 3, "0.03");
	exact(299792458.0, "299792458");

	/* every power of 2 and of 10, and their neighbours */
	for (e = -1074; e <= 1023; e++)
		check_near(ldexp(1.0, e));
	for (e = -323; e <= 308; e++) {
		snprintf(t, sizeof t, "1e%d", e);
		check_near(strtod(t, NULL));
	}
	/* every binary exponent: the smallest and largest significands */
	for (b = 1; b < 2047; b++) {
		check_pm(from_bits(b << 52));
		check_pm(from_bits(b << 52 | 1));
		check_pm(from_bits(b << 52 | 2));
		check_pm(from_bits((b << 52) | 0xfffffffffffffu));
	}
	check_near(DBL_MAX);
	check_near(DBL_MIN);
	for (b = 1; b < 20000; b++) {
		check(from_bits(b));                          /* subnormals */
		check(from_bits(0xfffffffffffffu - b + 1));
		check_pm((double)b);                          /* integers */
		check_pm(9007199254740992.0 - (double)b);
		check_pm(ldexp((double)b, 60));
	}
	/* short decimals, as a model's parameters and times often are */
	for (i = 0; i < nrandom / 4; i++) {
		uint64_t r = splitmix64(&seed);
		int nd = 1 + (int)(r % 15), ex = (int)((r >> 8) % 40) - 20;
		uint64_t m = splitmix64(&seed) % 1000000000000000u;
		snprintf(t, sizeof t, "%" PRIu64 "e%d", m % (uint64_t)pow(10, nd), ex);
		check(strtod(t, NULL));
	}
	/* uniform values of a trace's size, and whole random bit patterns */
	for (i = 0; i < nrandom / 4; i++)
		check_pm((double)(splitmix64(&seed) >> 11) * 0x1p-53 * 1000.0);
	for (i = 0; i < nrandom; i++) {
		double v = from_bits(splitmix64(&seed));
		if (isfinite(v))
			check(v);
	}
	if (nfail) {
		printf("%ld of %ld doubles failed\n", nfail, ntested);
		return 1;
	}
	printf("%ld doubles: shortest, round trip, layout\n", ntested);
	return 0;
}
