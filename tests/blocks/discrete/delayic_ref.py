#!/usr/bin/python3
"""delayic_ref.py - the golden trace of delayic.xml (Delay with an
external initial condition).

At the hits n of 0.05 s (every 5th step of 0.01 s): d3 gives
y(n) = g (= 0.75) for n < 3, then src(t_(n-3)), src = sin(3 t); dr gives
x0(t_0) for n < 2, then src(t_(n-2)), until the reset input, a step from
0 to 1 at 0.42 s, rises (at the hit t = 0.45, against its value at the
previous hit): then y = x0(0.45) at that hit and the next, and
src(t_(n-2)) again from two hits after, x0 = 1 + sin(5 t + 0.3).  Both
hold between hits.  Writes delayic.csv (time, y3, yr, %.17g).

Run with Debian's python3 (numpy): /usr/bin/python3 delayic_ref.py
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                ".."))
from refcsv import write_trace  # noqa: E402

t = np.arange(101) * 0.01
g = 0.75


def src(tt):
    return np.sin(3 * tt)


def x0(tt):
    return 1 + np.sin(5 * tt + 0.3)


hits = list(range(0, 101, 5))
y3 = {}
yr = {}
reset_hit = 9          # t = 0.45, the first hit with the step at 1
for n, k in enumerate(hits):
    tk = t[k]
    y3[k] = g if n < 3 else src(t[hits[n - 3]])
    if n < reset_hit:
        yr[k] = x0(t[0]) if n < 2 else src(t[hits[n - 2]])
    else:
        yr[k] = x0(t[hits[reset_hit]]) if n < reset_hit + 2 \
            else src(t[hits[n - 2]])
col3, colr = [], []
for k in range(101):
    last = max(h for h in hits if h <= k)
    col3.append(y3[last])
    colr.append(yr[last])
here = os.path.dirname(os.path.abspath(__file__))
write_trace(os.path.join(here, "delayic.csv"), t,
            [("y3", np.array(col3)), ("yr", np.array(colr))])
