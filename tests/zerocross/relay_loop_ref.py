#!/usr/bin/python3
"""relay_loop_ref.py - the exact trace of relay_loop.xml.

The loop x' = y - x, x(0) = 0.5, with the relay y = +1 once -x >= 0.1
and -1 once -x <= -0.1 (off, -1, at the start), has the piecewise
solution x(t) = y + (x_s - y) exp(-(t - t_s)) from each switch (t_s,
x_s).  The first switch (on) is where -1 + 1.5 exp(-t) = -0.1:
t_1 = ln(1.5/0.9); every later one follows after
d = ln(1.1/0.9), the time x needs from -0.1 to 0.1 under y = +1 (and
back under -1).  Writes relay_loop.csv (time, xo, yo on the model's
grid of 0.01 s to 5 s, %.17g) and prints the switching times.

Run with Debian's python3 (numpy): /usr/bin/python3 relay_loop_ref.py
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "blocks"))
from refcsv import write_trace  # noqa: E402

t1 = np.log(1.5 / 0.9)
d = np.log(1.1 / 0.9)


def state(t):
    """x and y at time t (right after a switch that falls on t: y new)."""
    if t < t1:
        return -1.0 + 1.5 * np.exp(-t), -1.0
    k = int(np.floor((t - t1) / d))
    ts = t1 + k * d
    y = 1.0 if k % 2 == 0 else -1.0
    xs = -0.1 if k % 2 == 0 else 0.1
    return y + (xs - y) * np.exp(-(t - ts)), y


t = np.arange(501) * 0.01
xy = np.array([state(tk) for tk in t])
here = os.path.dirname(os.path.abspath(__file__))
write_trace(os.path.join(here, "relay_loop.csv"), t,
            [("xo", xy[:, 0]), ("yo", xy[:, 1])])
for k in range(int((5 - t1) / d) + 1):
    print("%.17g" % (t1 + k * d))
