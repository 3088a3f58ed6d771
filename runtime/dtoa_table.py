#!/usr/bin/env python3
"""dtoa_table.py - writes dtoa_table.inc, the powers of ten of dtoa.c.

    python3 runtime/dtoa_table.py > runtime/dtoa_table.inc

For every e in [E_MIN, E_MAX] (the exponents that Schubfach needs over
the finite doubles), the 128-bit integer

    g(e) = floor(10^e * 2^-r) + 1,   r = floor(log2(10^e)) - 127,

so that 2^127 <= g(e) < 2^128 and g(e) * 2^r is 10^e rounded up (Giulietti,
"The Schubfach way to render doubles", 2020, section 10).  Exact integer
arithmetic, no floating point.  Also checks, over the ranges dtoa.c uses
them, the three integer formulas that dtoa.c takes for logarithms
(floor(q log10 2), floor(q log10 2 + log10 3/4), floor(e log2 10)) and
stops with an error if any were wrong.  tests/runtime/dtoa.sh runs it
and compares its output with the checked-in file.
"""
import math
import sys

E_MIN, E_MAX = -292, 324
Q_MIN, Q_MAX = -1074, 971          # the binary exponents of c * 2^q


def floor_log2_pow10(e):
    """floor(log2(10^e)), exactly."""
    if e >= 0:
        return (10 ** e).bit_length() - 1
    return -((10 ** -e).bit_length())  # 10^-e is no power of 2 for e < 0


def floor_log10_frac(num, den):
    """The largest k with 10^k <= num/den (num, den > 0), exactly: a
    floating-point estimate, then corrected in integers."""
    k = math.floor(math.log10(num) - math.log10(den))

    def le(k):  # 10^k <= num/den
        return 10 ** k * den <= num if k >= 0 else den <= num * 10 ** -k
    while not le(k):
        k -= 1
    while le(k + 1):
        k += 1
    return k


def pow2(q):
    """2^q as (num, den)."""
    return (1 << q, 1) if q >= 0 else (1, 1 << -q)


def check_formulas():
    for q in range(Q_MIN, Q_MAX + 1):
        n, d = pow2(q)
        if (q * 78913) >> 18 != floor_log10_frac(n, d):
            sys.exit("floor(q log10 2) formula wrong at q = %d" % q)
        if (q * 1262611 - 524031) >> 22 != floor_log10_frac(3 * n, 4 * d):
            sys.exit("floor(q log10 2 + log10 3/4) formula wrong at q = %d" % q)
    for e in range(E_MIN, E_MAX + 1):
        if (e * 1741647) >> 19 != floor_log2_pow10(e):
            sys.exit("floor(e log2 10) formula wrong at e = %d" % e)


def g(e):
    r = floor_log2_pow10(e) - 127
    if e >= 0:
        f = 10 ** e >> r if r >= 0 else 10 ** e << -r
    else:
        f = (1 << -r) // 10 ** -e
    v = f + 1
    assert 1 << 127 <= v < 1 << 128
    return v


def main():
    check_formulas()
    out = sys.stdout
    out.write("/* dtoa_table.inc - written by dtoa_table.py: do not edit.\n"
              " * g(e) = floor(10^e 2^-r) + 1, r = floor(log2 10^e) - 127, "
              "for e = %d..%d,\n * as {high 64 bits, low 64 bits}. */\n"
              % (E_MIN, E_MAX))
    out.write("#define DTOA_E_MIN (%d)\n#define DTOA_E_MAX %d\n" % (E_MIN, E_MAX))
    out.write("static const uint64_t dtoa_g[%d][2] = {\n" % (E_MAX - E_MIN + 1))
    for e in range(E_MIN, E_MAX + 1):
        v = g(e)
        out.write("\t{0x%016xu, 0x%016xu}, /* %d */\n"
                  % (v >> 64, v & ((1 << 64) - 1), e))
    out.write("};\n")


if __name__ == "__main__":
    main()
