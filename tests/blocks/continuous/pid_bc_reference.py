#!/usr/bin/python3
"""pid_bc_reference.py - the golden trace of pid_bc.xml (PID with
back-calculation anti-windup and tracking).

From the PID's definition in docs/blocks.md: v = P e + xi + d,
d = N (D e - xf), xf' = d, y = min(max(v, lower), upper), and
xi' = I e + Kb (y - v) (back-calculation), or with clamping xi' = 0
while v is beyond a limit and I e drives it further; tracking adds
Kt (u2 - y) to I e (pid_trk's output stays within its limits of +-1,
so its clamp never acts).  Integrated with
scipy.integrate.solve_ivp, DOP853, rtol 1e-12, atol 1e-14, steps of at
most 1/256, read at the grid t_k = k/64 from its dense output.  Writes
pid_bc.csv beside this script.

Run with Debian's python3 (numpy, scipy): /usr/bin/python3 pid_bc_reference.py
"""
import os
import sys

import numpy as np
from scipy.integrate import solve_ivp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)
T = np.arange(6 * 64 + 1) / 64.0


def run(P, I, D, N, lower, upper, Kb=None, Kt=None, track=0.0, plant=False):
    """States [xi, xf] (and the plant's x); e = sin t, or 1 - x in the
    loop.  Kb: back-calculation; else clamping.  Kt: tracking."""
    def parts(t, s):
        e = 1.0 - s[2] if plant else np.sin(t)
        d = N * (D * e - s[1])
        v = P * e + s[0] + d
        return e, d, v, min(max(v, lower), upper)

    def f(t, s):
        e, d, v, y = parts(t, s)
        ie = I * e
        if Kt is not None:
            ie += Kt * (track - y)
        if Kb is not None:
            dxi = ie + Kb * (y - v)
        else:
            stop = (v > upper and ie > 0) or (v < lower and ie < 0)
            dxi = 0.0 if stop else ie
        ds = [dxi, d]
        if plant:
            ds.append(-s[2] + y)
        return ds

    s0 = [0.0, 0.0, 0.0] if plant else [0.0, 0.0]
    sol = solve_ivp(f, (0, T[-1]), s0, method="DOP853", rtol=1e-12,
                    atol=1e-14, max_step=1 / 256, dense_output=True)
    assert sol.success
    s = sol.sol(T)
    y = np.array([parts(t, s[:, k])[3] for k, t in enumerate(T)])
    return y, (s[2] if plant else None)


bc, _ = run(2, 1, 0.5, 20, -0.8, 0.8, Kb=3)
trk, _ = run(1, 2, 0, 100, -1, 1, Kt=5, track=0.3)
loop, x = run(1, 2, 0.1, 20, -1.5, 1.5, Kb=2, plant=True)
assert bc.max() == 0.8 and bc.min() == -0.8 and loop[0] == 1.5
refcsv.write_trace(os.path.join(HERE, "pid_bc.csv"), T,
                   [("pid_bc_out", bc), ("pid_trk_out", trk),
                    ("pid_bcloop_out", loop), ("plant_out", x)])
