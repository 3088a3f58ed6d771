#!/usr/bin/python3
"""foh_ref.py - the golden trace of foh.xml (FirstOrderHold).

With u = g sin(3 t) (g = 1) on the grid t_k = k h, h = 0.01: a block of
period P samples at the first grid time from each n P on, that is at
steps k = ceil(n P / h) (integers: P = 0.1 is every 10th step, P =
0.025 the steps ceil(2.5 n)), and between samples gives
y(t) = u(t_n) + (u(t_n) - u(t_(n-1)))/P (t - t_n), with slope 0 after
the first sample; at a sample time y = u(t_n).  The integral of foh's
output is the exact integral of that piecewise-linear function (rk4
integrates a linear function of t exactly).  Writes foh.csv (time, y,
y_odd, y_vec[1..2], y_area, %.17g).

Run with Debian's python3 (numpy): /usr/bin/python3 foh_ref.py
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                ".."))
from refcsv import write_trace  # noqa: E402

h, n_steps = 0.01, 200
t = np.arange(n_steps + 1) * h


def u(tk):
    return np.sin(3 * tk)


def foh(signal, period, every):
    """The block's output at each grid step, and the (a, s, t_n) in force
    over the step that follows it; every(k): whether step k samples."""
    out, pieces = [], []
    a = s = tn = None
    for k in range(n_steps + 1):
        tk = t[k]
        if every(k):
            s = 0.0 if a is None else (signal(tk) - a) / period
            a, tn = signal(tk), tk
            out.append(a)
        else:
            out.append(a + s * (tk - tn))
        pieces.append((a, s, tn))
    return np.array(out), pieces


def every10(k):
    return k % 10 == 0


odd_steps = {math.ceil(n * 2.5) for n in range(0, 200)}


def odd(k):
    return k in odd_steps


y, pieces = foh(u, 0.1, every10)
y_odd, _ = foh(u, 0.025, odd)
y_v1, _ = foh(u, 0.1, every10)
y_v2, _ = foh(lambda tk: tk, 0.1, every10)
area = [0.0]
for k in range(n_steps):
    a, s, tn = pieces[k]
    t0, t1 = t[k], t[k + 1]
    # the integral of a + s (tau - tn) over [t0, t1]
    area.append(area[-1] + a * h + s * ((t1 - tn) ** 2 - (t0 - tn) ** 2) / 2)
here = os.path.dirname(os.path.abspath(__file__))
write_trace(os.path.join(here, "foh.csv"), t,
            [("y", y), ("y_odd", y_odd),
             ("y_vec", np.array([y_v1, y_v2]).T), ("y_area", np.array(area))])
