#!/usr/bin/python3
"""The golden trace of fromws.xml (FromWorkspace), with NumPy: np.interp
for the linear pieces (it holds the end values, extrap=hold), the held
values by searchsorted (the last time <= t, so the later of two equal
times: the value after a jump), the linear extrapolation along the end
pieces, and the integral of vec's first element exact by the trapezoid
rule on the grid (the function is linear between grid times); the
FromFile blocks' outputs are vec's and lin's, whose tables their files
hold.
Run: /usr/bin/python3 fromws_reference.py (writes fromws.csv)."""
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, ".."))
from refcsv import write_trace  # noqa: E402

t = np.arange(33) / 8.0
g = 2.0


def after_jumps(x, xp, fp):
    """Linear through (xp, fp), a repeated time taking its later value."""
    k = np.searchsorted(xp, x, side="right") - 1
    out = np.interp(x, xp, fp)
    for i, (ki, xi) in enumerate(zip(k, x)):
        if 0 <= ki < len(xp) - 1 and xp[ki + 1] > xp[ki]:
            out[i] = np.interp(xi, xp[ki:ki + 2], fp[ki:ki + 2])
        elif ki >= 0:
            out[i] = fp[ki]
    return out


tj = np.array([0, 1, 1, 2, 4.0])
vj = np.array([0, 2, 5, 3, 3.0])
lin = after_jumps(t, tj, vj)
k = np.searchsorted(tj, t, side="right") - 1
hold = np.where((t < tj[0]) | (t > tj[-1]), 0.0, vj[np.maximum(k, 0)])

tv = np.array([0.5, 1.5, 3.0])
vv = np.array([[1, 10], [g, 20], [0, -5.0]])
vec = np.empty((len(t), 2))
for j in range(2):
    y = np.interp(t, tv, vv[:, j])
    lo, hi = t < tv[0], t > tv[-1]
    y[lo] = vv[0, j] + (vv[1, j] - vv[0, j]) / (tv[1] - tv[0]) * (t[lo] - tv[0])
    y[hi] = vv[1, j] + (vv[2, j] - vv[1, j]) / (tv[2] - tv[1]) * (t[hi] - tv[1])
    vec[:, j] = y
one = np.zeros((len(t), 2))
one[t == 1.0] = [7, 8]
integral = np.concatenate([[0], np.cumsum((vec[1:, 0] + vec[:-1, 0]) / 2 * np.diff(t))])

write_trace(os.path.join(here, "fromws.csv"), t,
            [("lin_out", lin), ("hold_out", hold), ("vec_out", vec),
             ("one_out", one), ("int_out", integral), ("ffvec_out", vec),
             ("ffjump_out", lin)])
