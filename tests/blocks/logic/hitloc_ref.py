#!/usr/bin/python3
"""hitloc_ref.py - the golden trace of hitloc.xml (HitCrossing locate=yes).

u = g sin(4 t + 0.1), g = 1, sampled on the grid t_k = k h, h = 0.01.
A crossing of offset o is found at step k when u(t_(k-1)) < o <= u(t_k)
(rising) or u(t_(k-1)) > o >= u(t_k) (falling); output 1 is 1 there,
output 2 the time where the line through the two samples meets o,
t_(k-1) + (o - u(t_(k-1)))/(u(t_k) - u(t_(k-1))) h, held until the next
crossing (0 before the first).  Checks each located time against the
exact crossing of the sine (within h^2 max|u''| / (8 min|u'|) there,
asserted below: the location is bounded by the step) and writes
hitloc.csv (time, zero_hit, zero_time, level_hit, level_time, %.17g).

Run with Debian's python3 (numpy): /usr/bin/python3 hitloc_ref.py
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                ".."))
from refcsv import write_trace  # noqa: E402

h, n = 0.01, 300
t = np.arange(n + 1) * h
u = np.sin(4 * t + 0.1)


def located(o, rising, falling):
    hits, times, last = [0.0], [0.0], 0.0
    for k in range(1, n + 1):
        p, v = u[k - 1], u[k]
        hit = (rising and p < o <= v) or (falling and p > o >= v)
        if hit:
            last = t[k - 1] + (o - p) / (v - p) * (t[k] - t[k - 1])
            # the exact crossing in (t_(k-1), t_k]: 4 t + 0.1 = asin(o) + 2 pi j
            # or pi - asin(o) + 2 pi j
            a = math.asin(o)
            roots = [(r + 2 * math.pi * j - 0.1) / 4 for j in range(-1, 4)
                     for r in (a, math.pi - a)]
            exact = [r for r in roots if t[k - 1] - 1e-12 <= r <= t[k] + 1e-12]
            assert len(exact) == 1, (k, exact)
            slope = abs(4 * math.cos(4 * exact[0] + 0.1))
            bound = h * h * 16 / (8 * slope) + 1e-15
            assert abs(last - exact[0]) <= bound, (k, last, exact, bound)
        hits.append(1.0 if hit else 0.0)
        times.append(last)
    return np.array(hits), np.array(times)


zh, zt = located(0.0, True, True)
lh, lt = located(0.3, True, False)
assert zh.sum() == 3 and lh.sum() == 2, (zh.sum(), lh.sum())
here = os.path.dirname(os.path.abspath(__file__))
write_trace(os.path.join(here, "hitloc.csv"), t,
            [("zero_hit", zh), ("zero_time", zt), ("level_hit", lh),
             ("level_time", lt)])
