#!/usr/bin/python3
"""Reference traces of the nonlinear and logic blocks' golden tests.

    /usr/bin/python3 tests/blocks/nonlinear/reference.py

writes nl_math.csv and nl_switch.csv beside this script: the outputs of
the diagrams nl_math.xml and nl_switch.xml on their time grids, computed
here with NumPy (Debian 12's python3-numpy, 1.24) from the block
definitions in docs/blocks.md, not from anything blockc generates.  The
CSVs are checked in; rerun this script only when a diagram or a
definition changes, and say so in the commit.

Times are the runtime's grid, t_k = k*h with h = 1/128 and 1/64 (exact in
binary).  The sources (Ramp, Sine, Constant) are written as the blocks
define them.  NumPy's exp, log, sin, ... may differ from glibc's in the
last bit, which the tests' tolerance (rtol 1e-12) allows; every
discontinuous block is fed only by exact arithmetic of the grid times
(nl_switch), so its comparisons come out the same here and in C.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)


def grid(h, stop):
    n = int(np.floor(stop / h + 1e-9))
    return np.arange(n + 1) * h


def write(name, t, cols):
    refcsv.write_trace(os.path.join(HERE, name + ".csv"), t, cols)


def ramp(t, slope, start, initial):
    return initial + np.where(t >= start, slope * (t - start), 0.0)


def sine(t, amplitude=1.0, frequency=1.0, phase=0.0, bias=0.0):
    return bias + amplitude * np.sin(frequency * t + phase)


def round_away(v):
    """MATLAB's round: halves away from zero (np.round takes them to
    even).  Exact: the fraction |v| - floor|v| is computed exactly."""
    a = np.abs(v)
    f = np.floor(a)
    return np.sign(v) * (f + (a - f >= 0.5))


def nl_math():
    t = grid(1 / 128, 4.0)
    k = 0.75
    x = ramp(t, 1.0, 0.0, -2.0)
    s = sine(t, 1.0, 3.0, 0.0, 1.5)
    sn = sine(t, 1.0, 3.0)
    h = 0.5 * x
    with np.errstate(invalid="ignore", divide="ignore"):
        sq = np.sqrt(x)                       # NaN for x < 0
        sign_sq = np.sign(sq)                 # NaN stays NaN
        cols = [
            ("abs_x", np.abs(x)),
            ("sign_x", np.sign(x)),
            ("sqrt_abs_x", np.sqrt(np.abs(x))),
            ("sqrt_ok", (sq == sq) * 1.0),
            ("sign_nan", (sign_sq != sign_sq) * 1.0),
            ("not_nan", (sq == 0) * 1.0),     # NaN is true, so NOT NaN is 0
            ("min_nan", np.fmin(sq, 1.0)),    # min skips the NaN
            ("exp_x", np.exp(x)),
            ("log_s", np.log(s)),
            ("log10_s", np.log10(s)),
            ("pow_sx", np.power(s, x)),
            ("square_x", x * x),
            ("recip_s", 1.0 / s),
            ("hypot_xs", np.hypot(x, s)),
            ("exp_log", np.exp(np.log(np.abs(x)))),   # log 0 = -inf, exp -inf = 0
            ("atan_recip", np.arctan(1.0 / x)),       # 1/0 = inf, atan inf = pi/2
            ("sin_x", np.sin(x)),
            ("cos_x", np.cos(x)),
            ("tan_x", np.tan(x)),
            ("asin_h", np.arcsin(h)),
            ("acos_h", np.arccos(h)),
            ("atan_x", np.arctan(x)),
            ("atan2_snx", np.arctan2(sn, x)),
            ("atan2_zero", np.arctan2(x, np.abs(x))),  # atan2(0, 0) = 0
            ("sinh_x", np.sinh(x)),
            ("cosh_x", np.cosh(x)),
            ("tanh_x", np.tanh(x)),
            ("asin_nan", (np.arcsin(x) != np.arcsin(x)) * 1.0),
            ("fcn_vec", k * x ** 2 - np.sin(s) + np.abs(h) / (1 + x * x)
                        + np.fmin(s, 2) + np.arctan2(x, k)),
            ("fcn_scalar", np.exp(-h) * np.cos(2 * np.pi * h) + 3),
            ("int_x", t * t / 2 - 2 * t),     # rk4 is exact on a ramp
        ]
    write("nl_math", t, cols)


def nl_switch():
    t = grid(1 / 64, 4.0)
    thr = 0.5
    x = ramp(t, 1.0, 0.0, -2.0)
    z = ramp(t, -0.75, 0.0, 1.0)
    c = np.full_like(t, 0.5)
    gnd = np.zeros_like(t)
    xzc = np.array([x, z, c])
    xz = np.array([x, z])

    def deadzone(u, start, end):
        return np.where(u > end, u - end, np.where(u >= start, 0.0, u - start))

    def quantize(u, q):
        return q * round_away(u / q)

    def switch(u1, u2, u3, test):
        return np.where(test(u2), u1, u3)

    q_half = quantize(x, 0.5)
    a = quantize(x, 1.0) != 0                 # logic inputs: true if nonzero
    b = quantize(z, 1.0) != 0
    gt = x > c
    ab = np.array([a, b])
    cols = [
        ("min_xz_out", np.fmin(x, z)),
        ("max_xzc_out", np.fmax(np.fmax(x, z), c)),
        ("min_of_out", np.min(xzc, axis=0)),
        ("max_of_out", np.max(xzc, axis=0)),
        ("max_vs_out", np.fmax(xzc, gnd)),
        ("dz_out", deadzone(x, -0.5, 1.0)),
        ("dz_point_out", deadzone(x, 0.25, 0.25)),
        ("dz_vec_out", deadzone(xz, np.array([[-1], [-0.5]]),
                                np.array([[0.5], [0]]))),
        ("q_half_out", q_half),
        ("q_03_out", quantize(z, 0.3)),
        ("q_vec_out", quantize(xz, np.array([[0.25], [1]]))),
        ("sw_ge_out", switch(z, x, gnd, lambda u: u >= 0)),
        ("sw_gt_out", switch(z, x, c, lambda u: u > thr)),
        ("sw_ne_out", switch(x, q_half, z, lambda u: u != 0)),
        ("sw_vec_out", switch(c, xz, gnd,
                              lambda u: u >= np.array([[0], [-0.5]]))),
        ("eq_out", x == c),
        ("ne_out", x != c),
        ("lt_out", x < c),
        ("le_out", x <= c),
        ("gt_out", gt),
        ("ge_out", x >= c),
        ("and_out", a & b),
        ("or_out", a | b),
        ("nand_out", ~(a & b)),
        ("nor_out", ~(a | b)),
        ("xor_out", a ^ b ^ gt),
        ("not_out", ~a),
        ("and_of_out", a & b),
        ("xor_of_out", a ^ b),
        ("or_vec_out", ab | gt),
        ("sel_out", xzc[[2, 0, 0, 1]]),
        ("int_z", t - 0.375 * t * t),
    ]
    write("nl_switch", t, cols)


if __name__ == "__main__":
    nl_math()
    nl_switch()
