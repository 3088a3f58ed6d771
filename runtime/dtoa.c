/*
 * dtoa.c - brt_dtoa(), a double as the shortest decimal that reads back
 * to it: the numbers of every trace, outputs and parameter CSV.
 *
 * The digits are Schubfach's (Raffaello Giulietti, "The Schubfach way to
 * render doubles", 2020; the algorithm of Java 19's Double.toString),
 * written here from the paper's description.  A finite v = c 2^q lies in
 * the interval R of the reals that round to it (half-way to each
 * neighbour; closed when c is even, since strtod rounds ties to even).
 * With k = floor(log10 of R's width), R holds at least one multiple of
 * 10^k and at most one of 10^(k+1): so the shortest decimal in R is the
 * multiple of 10^(k+1) in R if there is one (with its trailing zeros
 * dropped), else the multiple of 10^k in R closest to v.  The bounds of
 * R, scaled by 10^-k, are computed in one 64 x 128-bit product each,
 * with a 128-bit 10^-k rounded up (dtoa_table.inc, from dtoa_table.py)
 * and the product rounded to odd: an integer when exact, an odd number
 * when not, which is all the comparisons need; the paper proves that the
 * rounding error never decides one.  Of two equally close, the even
 * digit string.  No big integers, no allocation, no global state.
 *
 * Debian has no C library for this (double-conversion and Ryu's
 * reference code are C++ or unpackaged; printf's %.17g is exact but
 * neither shortest nor fast), hence our own.
 *
 * The layout is %.17g's with the shortest digits instead of 17: written
 * without an exponent when the decimal exponent X of the first digit is
 * in -4 <= X < 17 (0.0001, 0.01, 12.5, 10000000000000000), else as
 * d.ddde+XX, at least two exponent digits (1e-05, 1.7976931348623157e+308,
 * 5e-324); never a trailing '.' or trailing zeros after one; "-0" for
 * negative zero; "inf", "-inf", "nan" and "-nan" (the NaN's sign bit), as
 * glibc's printf writes them.  So a value that %.17g already wrote in
 * its shortest form (0.01, 0.5, 3) is written the same.
 */
#include <stdint.h>
#include <string.h>

#include "brt.h"

#include "dtoa_table.inc"

/* floor(a / 2^s) for signed a: C leaves >> of negatives to the compiler. */
static int
floor_shift(int32_t a, int s)
{
	return a >= 0 ? (int)(a >> s)
	              : -(int)((-(int64_t)a + ((int64_t)1 << s) - 1) >> s);
}

/* floor(q log10 2), floor(q log10 2 + log10 3/4) and floor(e log2 10), for
 * q in [-1074, 971] and e in [-292, 324] (dtoa_table.py checks them). */
static int flog10_pow2(int q) { return floor_shift(q * 78913, 18); }
static int flog10_34pow2(int q) { return floor_shift(q * 1262611 - 524031, 22); }
static int flog2_pow10(int e) { return floor_shift(e * 1741647, 19); }

/* The high 64 bits of a * b, and the low in *lo. */
static uint64_t
mul64(uint64_t a, uint64_t b, uint64_t *lo)
{
#if defined(__SIZEOF_INT128__) && !defined(BRT_DTOA_PORTABLE)
	__extension__ typedef unsigned __int128 u128;
	u128 p = (u128)a * b;

	*lo = (uint64_t)p;
	return (uint64_t)(p >> 64);
#else
	uint64_t a0 = a & 0xffffffffu, a1 = a >> 32;
	uint64_t b0 = b & 0xffffffffu, b1 = b >> 32;
	uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
	uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);

	*lo = (mid << 32) | (p00 & 0xffffffffu);
	return p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
#endif
}

/* floor(g cp / 2^128) rounded to odd: the floor itself when g cp / 2^128
 * is an integer, else the floor with its lowest bit set.  g = g[0] 2^64 +
 * g[1] is the power of ten rounded up, so the product is a little above
 * the true one (by less than 2^-64 here): a fraction 0 shows as a low
 * word of 0 (a true fraction is never that small: the paper's bound), so
 * any low word above 1 means inexact. */
static uint64_t
round_to_odd(const uint64_t g[2], uint64_t cp)
{
	uint64_t xlo, x = mul64(g[1], cp, &xlo), ylo, y = mul64(g[0], cp, &ylo);

	(void)xlo;
	ylo += x;
	y += ylo < x;
	return y | (ylo > 1);
}

/* The shortest decimal d 10^k in the rounding interval of c 2^q (c > 0),
 * closest to it among the shortest, ties to even d: sets *k, returns d
 * (1 to 17 digits, no trailing zeros). */
static uint64_t
shortest(uint64_t c, int q, int closer, int *kp)
{
	const int even = (c & 1) == 0;
	const uint64_t cb = c << 2, cbl = cb - 2 + (uint64_t)closer, cbr = cb + 2;
	const int k = closer ? flog10_34pow2(q) : flog10_pow2(q);
	const int h = q + flog2_pow10(-k) + 1;   /* 1..4 */
	const uint64_t *g = dtoa_g[-k - DTOA_E_MIN];
	const uint64_t vbl = round_to_odd(g, cbl << h);
	const uint64_t vb = round_to_odd(g, cb << h);
	const uint64_t vbr = round_to_odd(g, cbr << h);
	const uint64_t lower = vbl + !even, upper = vbr - !even;
	uint64_t s = vb >> 2, d;
	int e = k;

	/* in quarters of 10^k: R is [lower, upper] */
	if (s >= 10) {
		const uint64_t sp = s / 10;
		const int up_in = lower <= 40 * sp, wp_in = 40 * sp + 40 <= upper;
		if (up_in != wp_in) {
			d = sp + (uint64_t)wp_in;
			e = k + 1;
			goto trim;
		}
	}
	{
		const int u_in = lower <= 4 * s, w_in = 4 * s + 4 <= upper;
		if (u_in != w_in)
			d = s + (uint64_t)w_in;
		else
			d = s + (vb > 4 * s + 2 || (vb == 4 * s + 2 && (s & 1)));
	}
trim:
	while (d != 0 && d % 10 == 0) {
		d /= 10;
		e++;
	}
	*kp = e;
	return d;
}

static const char digits2[] =
	"00010203040506070809101112131415161718192021222324252627282930313233"
	"34353637383940414243444546474849505152535455565758596061626364656667"
	"6869707172737475767778798081828384858687888990919293949596979899";

/* Writes d's decimal digits at p (no NUL); returns how many. */
static int
put_digits(char *p, uint64_t d)
{
	char t[20];
	int n = 20, len;

	while (d >= 100) {
		const unsigned r = (unsigned)(d % 100);
		d /= 100;
		n -= 2;
		memcpy(t + n, digits2 + 2 * r, 2);
	}
	if (d >= 10) {
		n -= 2;
		memcpy(t + n, digits2 + 2 * d, 2);
	} else
		t[--n] = (char)('0' + d);
	len = 20 - n;
	memcpy(p, t + n, (size_t)len);
	return len;
}

int
brt_dtoa(char *buf, double v)
{
	uint64_t bits, f, c, d;
	int be, q, k, n, x, i, closer;
	char *p = buf;

	memcpy(&bits, &v, sizeof bits);
	f = bits & (((uint64_t)1 << 52) - 1);
	be = (int)(bits >> 52) & 0x7ff;
	if (bits >> 63)
		*p++ = '-';
	if (be == 0x7ff) {
		memcpy(p, f ? "nan" : "inf", 4);
		return (int)(p - buf) + 3;
	}
	if (be == 0 && f == 0) {
		memcpy(p, "0", 2);
		return (int)(p - buf) + 1;
	}
	if (be == 0) {
		c = f;
		q = -1074;
		closer = 0;
	} else {
		c = f | (uint64_t)1 << 52;
		q = be - 1075;
		closer = f == 0 && be > 1;
	}
	d = shortest(c, q, closer, &k);

	/* the digits at p + 1, leaving room for the first one before a '.' */
	n = put_digits(p + 1, d);
	x = k + n - 1;
	if (x < -4 || x >= 17) {
		/* d.ddde+XX */
		p[0] = p[1];
		i = 1;
		if (n > 1) {
			p[1] = '.';
			i = n + 1;
		}
		p[i++] = 'e';
		p[i++] = x < 0 ? '-' : '+';
		x = x < 0 ? -x : x;
		if (x >= 100) {
			p[i++] = (char)('0' + x / 100);
			x %= 100;
		}
		memcpy(p + i, digits2 + 2 * x, 2);
		i += 2;
	} else if (x < 0) {
		/* 0.000ddd */
		memmove(p + 1 - x, p + 1, (size_t)n);
		p[0] = '0';
		p[1] = '.';
		memset(p + 2, '0', (size_t)(-x - 1));
		i = n + 1 - x;
	} else if (n <= x + 1) {
		/* ddd000 */
		memmove(p, p + 1, (size_t)n);
		memset(p + n, '0', (size_t)(x + 1 - n));
		i = x + 1;
	} else {
		/* ddd.ddd: the digits after the point stay where they are */
		memmove(p, p + 1, (size_t)(x + 1));
		p[x + 1] = '.';
		i = n + 1;
	}
	p[i] = '\0';
	return (int)(p - buf) + i;
}
