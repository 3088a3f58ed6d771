#!/usr/bin/python3
"""Reference traces of the golden tests of blocks_math.c's blocks.

    /usr/bin/python3 tests/blocks/math/reference.py

writes math_ops.csv, math_compare.csv, math_route.csv and math_pulse.csv
beside this script: the outputs of the diagrams of the same names on
their grids, computed here with NumPy (Debian 12's
python3-numpy) from the block definitions in docs/blocks.md, not from
anything blockc generates.  The CSVs are checked in; rerun this script
only when a diagram or a definition changes, and say so in the commit.

PulseGenerator's edges (math_pulse) are decided here in exact rational
arithmetic on the grid k/100, not in doubles.  Elsewhere, times are the
runtime's grid t_k = k*h, h = 1/64 (exact in binary), and
every input is a short binary fraction of t, so that each value below is
one IEEE operation (or a short chain of them) on exact operands: NumPy
and C round each alike, and the traces agree to the bit.  Rounding's
'round' is MATLAB's (halves away from zero), written here without
np.round, which takes halves to even.
"""
import os
import sys
from fractions import Fraction as F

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


def round_away(v):
    """Halves away from zero; exact (|v| - floor|v| is exact)."""
    a = np.abs(v)
    f = np.floor(a)
    return np.copysign(f + (a - f >= 0.5), v)


def math_ops():
    t = grid(1 / 64, 4.0)
    k = 0.75
    x = ramp(t, 1.0, 0.0, -2.0)
    z = ramp(t, -0.75, 0.0, 1.0)
    c = np.full_like(t, 0.5)
    xz = np.array([x, z])
    zc = np.array([z, c])
    with np.errstate(divide="ignore"):
        recip_x = 1.0 / x                     # inf at x = 0
    cols = [
        ("bias_x_out", x + k),
        ("bias_widen_out", np.array([x + 1, x - 2])),
        ("bias_xz_out", np.array([x + 0.25, z - 0.5])),
        ("neg_x_out", -x),
        ("neg_xz_out", -xz),
        ("neg_m2_out", np.full_like(t, 2.0)),
        ("recip_z_out", 1.0 / z),             # z = 0 at t = 4/3, off the grid
        ("recip_zc_out", 1.0 / zc),
        ("recip2_x_out", 1.0 / recip_x),      # 1/inf = 0
        ("poly_x_out", np.polyval([2, -3, 0.5, 1], x)),
        ("poly_k_out", np.array([np.polyval([k, -1, 0.25], x),
                                 np.polyval([k, -1, 0.25], z)])),
        ("poly_one_out", np.full_like(t, 3.0)),
        ("poly_lin_out", np.polyval([0.5, 1], z)),
        ("dot_vec_out", x * z + z * c),
        ("dot_scalar_out", x * z),
        ("sum_xzc_out", (x + z) + c),
        ("sum_x_out", x),
        ("prod_xzc_out", (x * z) * c),
        ("prod_x_out", x),
        ("floor_x_out", np.floor(x)),
        ("ceil_x_out", np.ceil(x)),
        ("round_x_out", round_away(x)),
        ("fix_x_out", np.trunc(x)),
        ("round_xz_out", round_away(xz)),
        ("floor_default_out", np.floor(z)),
        ("d2r_x_out", x * (np.pi / 180)),
        ("r2d_xz_out", xz * (180 / np.pi)),
        ("int_z", t - 0.375 * t * t),         # rk4 is exact on a ramp
    ]
    return t, cols


def math_compare():
    t = grid(1 / 64, 4.0)
    thr = 0.5
    x = ramp(t, 1.0, 0.0, -2.0)
    z = ramp(t, -0.75, 0.0, 1.0)
    xz = np.array([x, z])
    with np.errstate(invalid="ignore"):
        sq = np.sqrt(x)                       # NaN for x < 0
        nan = np.isnan(sq)
        b = lambda v: np.asarray(v, dtype=float)

        def interval(u, lo, hi, lo_open=False, hi_open=False):
            a = (u > lo) if lo_open else (u >= lo)
            c = (u < hi) if hi_open else (u <= hi)
            return b(a & c)

        def wrap(u, th):
            return np.where(u > th, 0.0, u)

        wz_sq = wrap(sq, 1.0)
        cols = [
            ("cc_eq_out", b(x == thr)),
            ("cc_ne_out", b(x != thr)),
            ("cc_lt_out", b(x < thr)),
            ("cc_le_out", b(x <= thr)),
            ("cc_gt_out", b(x > thr)),
            ("cc_ge_out", b(x >= thr)),
            ("cc_vec_out", b(np.array([x >= 0, z >= -0.5]))),
            ("cc_widen_out", b(np.array([x < -1, x < 0, x < 1]))),
            ("cc_default_out", b(2 * x <= 3)),
            ("cc_nan_out", b(sq < 1)),        # NaN < 1 is false
            ("cz_eq_out", b(x == 0)),
            ("cz_ne_out", b(x != 0)),
            ("cz_lt_out", b(x < 0)),
            ("cz_le_out", b(x <= 0)),
            ("cz_gt_out", b(x > 0)),
            ("cz_ge_out", b(x >= 0)),
            ("cz_vec_out", b(xz > 0)),
            ("cz_nan_ne_out", b(sq != 0)),    # NaN ~= 0 is true
            ("cz_nan_ge_out", b(sq >= 0)),
            ("it_cc_out", interval(x, -0.5, 1)),
            ("it_oo_out", interval(x, -0.5, 1, True, True)),
            ("it_co_out", interval(x, -0.5, 1, False, True)),
            ("it_oc_out", interval(x, -0.5, 1, True, False)),
            ("it_vec_out", np.array([interval(x, -1, 0.5),
                                     interval(z, -0.5, 0)])),
            ("it_point_out", interval(x, 0.25, 0.25)),
            ("it_default_out", interval(x, -0.5, 0.5)),
            ("it_nan_out", interval(sq, -0.5, 0.5)),
            ("it_tun_out", interval(x, -thr, thr, False, True)),
            ("wz_out", wrap(x, 1)),
            ("wz_vec_out", np.array([wrap(x, 0), wrap(z, 0.5)])),
            ("wz_default_out", wrap(x, 255)),
            ("wz_tun_out", wrap(z, thr)),
            ("wz_nan_out", b(~np.isnan(wz_sq))),   # NaN passes WrapToZero
            ("int_z", t - 0.375 * t * t),
        ]
        assert nan.any()
    return t, cols


def multiport(ctl, *data):
    """MultiportSwitch: the control truncated toward zero, clamped to
    1 .. n, NaN taken as 1; data broadcast to the output's width."""
    n = len(data)
    k = np.where(np.isnan(ctl), 1, np.clip(np.trunc(np.nan_to_num(ctl)), 1, n))
    shape = np.broadcast(*data).shape
    out = np.zeros(shape)
    for j, d in enumerate(data):
        out = np.where(k == j + 1, np.broadcast_to(d, shape), out)
    return out


def math_route():
    t = grid(1 / 64, 4.0)
    k = 0.75
    ctl = ramp(t, 1.0, 0.0, -0.5)
    x = ramp(t, 1.0, 0.0, -2.0)
    z = ramp(t, -0.75, 0.0, 1.0)
    kc = np.full_like(t, k)
    xz = np.array([x, z])
    v = np.array([[10.0], [20.0]])
    with np.errstate(invalid="ignore"):
        sq2 = 2 * np.sqrt(x)                  # NaN for t < 2
    cols = [
        ("mps3_out", multiport(ctl, x, z, kc)),
        ("mps_vec_out", multiport(ctl, xz, v)),
        ("mps_one_out", z),
        ("mps_nan_out", multiport(sq2, x, z)),
        ("mps_widen_out", multiport(ctl, kc, xz, v)),
        ("int_z", t - 0.375 * t * t),
    ]
    return t, cols


def pulse(k, h, amplitude, period, width, delay):
    """PulseGenerator at the grid times t = k h, decided in exact
    rational arithmetic (h, period, width, delay given as Fractions): on
    while t >= delay and (t - delay) mod period < width/100 period."""
    out = []
    for j in k:
        t = j * h
        on = t >= delay and (t - delay) % period < width / 100 * period
        out.append(float(amplitude) if on else 0.0)
    return np.array(out)


def math_pulse():
    h = F(1, 100)
    k = np.arange(201)
    t = k * float(h)
    p1 = pulse(k, h, 2, F(3, 10), 40, F(1, 10))
    cols = [
        ("p1_out", p1),
        ("p_default_out", pulse(k, h, 1, F(2), 50, F(0))),
        ("p_full_out", pulse(k, h, 1, F(7, 10), 100, F(1, 2))),
        ("p_zero_out", pulse(k, h, 1, F(1, 10), 0, F(0))),
        ("p_tun_out", pulse(k, h, F(3, 2), F(1, 4), 25, F(1, 20))),
        # held over each step: x(t_k) = h (y_0 + ... + y_{k-1})
        ("int_p1_out", np.concatenate([[0.0], np.cumsum(p1[:-1])]) * 0.01),
    ]
    return t, cols


if __name__ == "__main__":
    for name, make in (("math_ops", math_ops), ("math_compare", math_compare),
                       ("math_route", math_route), ("math_pulse", math_pulse)):
        t, cols = make()
        write(name, t, cols)
