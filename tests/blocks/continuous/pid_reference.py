#!/usr/bin/python3
"""Reference traces of the golden tests of the PID block (pid.xml and
pid_ideal.xml).

    /usr/bin/python3 tests/blocks/continuous/pid_reference.py

writes pid.csv and pid_ideal.csv beside this script: the outputs of
pid.xml and pid_ideal.xml on their grid
t_k = k/64, 0 <= t <= 6, from the PID's definition in docs/blocks.md
(parallel form, v = P e + xi + d, d = N (D e - xf), xi' = I e unless
clamped, xf' = d, y = min(max(v, lower), upper); the ideal form's I and
D are P I and P D), computed here with
NumPy and SciPy (Debian 12's python3-numpy and python3-scipy), not from
anything blockc generates.  The CSV is checked in; rerun this script only
when the diagram or the definition changes, and say so in the commit.

- Without limits, for e = sin t, in closed form: xi = ic + I (1 - cos t),
  xf = D N/(N^2 + 1) (N sin t - cos t + exp(-N t)).
- With limits (the integral clamped while v is beyond a limit and I e
  drives it further), and in the loop around the plant 1/(s + 1) from
  r = 1: scipy.integrate.solve_ivp, DOP853, rtol 1e-12, atol 1e-14,
  steps of at most 1/256 so that each switch of the clamp is met
  closely, read at the grid times from its dense output.
"""
import os
import sys

import numpy as np
from scipy.integrate import solve_ivp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)
T = np.arange(6 * 64 + 1) / 64.0


def open_loop(P, I, D, N, ic=0.0):
    e = np.sin(T)
    xi = ic + I * (1 - np.cos(T))
    xf = D * N / (N * N + 1) * (N * np.sin(T) - np.cos(T) + np.exp(-N * T))
    return P * e + xi + N * (D * e - xf)


def clamped(P, I, D, N, lower, upper, plant=False):
    """States [xi, xf] (and the plant's x); e = sin t, or 1 - x in the
    loop."""
    def parts(t, s):
        e = 1.0 - s[2] if plant else np.sin(t)
        d = N * (D * e - s[1])
        v = P * e + s[0] + d
        return e, d, v

    def f(t, s):
        e, d, v = parts(t, s)
        ie = I * e
        stop = (v > upper and ie > 0) or (v < lower and ie < 0)
        ds = [0.0 if stop else ie, d]
        if plant:
            ds.append(-s[2] + min(max(v, lower), upper))
        return ds

    s0 = [0.0, 0.0, 0.0] if plant else [0.0, 0.0]
    sol = solve_ivp(f, (0, T[-1]), s0, method="DOP853", rtol=1e-12,
                    atol=1e-14, max_step=1 / 256, dense_output=True)
    assert sol.success
    s = sol.sol(T)
    y = []
    for k, t in enumerate(T):
        _, _, v = parts(t, s[:, k])
        y.append(min(max(v, lower), upper))
    return np.array(y), (s[2] if plant else None)


def cols():
    sat, _ = clamped(2, 1, 0.5, 20, -0.8, 0.8)
    tun, _ = clamped(2, 0.5, 0.25, 10, -np.inf, 1.0)
    loop, x = clamped(1, 2, 0.1, 20, -1.5, 1.5, plant=True)
    assert sat.max() == 0.8 and sat.min() == -0.8 and loop[0] == 1.5
    return [
        ("pid_default_out", open_loop(1, 1, 0, 100)),
        ("pid_full_out", open_loop(2, 1, 0.5, 20)),
        ("pid_sat_out", sat),
        ("pid_ic_out", open_loop(0, 3, 0, 100, ic=-1)),
        ("pid_tun_out", tun),
        ("pid_loop_out", loop),
        ("plant_out", x),
    ]


def ideal_cols():
    """pid_ideal.xml: the ideal form kp (1 + I/s + D N s/(s + N)) with
    kp = 2 is the parallel form with P = 2, 2 I and 2 D."""
    sat, _ = clamped(2, 2 * 0.5, 2 * 0.25, 20, -0.8, 0.8)
    return [
        ("pid_ideal_out", open_loop(2, 2 * 0.5, 2 * 0.25, 20)),
        ("pid_ideal_sat_out", sat),
        ("pid_ideal_p0_out", open_loop(0, 0, 0, 100)),
    ]


def write(name, columns):
    refcsv.write_trace(os.path.join(HERE, name + ".csv"), T, columns)


if __name__ == "__main__":
    write("pid", cols())
    write("pid_ideal", ideal_cols())
