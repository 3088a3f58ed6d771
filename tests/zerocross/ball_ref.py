#!/usr/bin/python3
"""ball_ref.py - the exact trace of ball.xml, and its impact times.

A ball falls from h = 10 m at rest under g = 9.81 m/s^2 and rebounds
with e = 0.8 of its impact speed.  The first impact is at
t_1 = sqrt(2 h / g) with speed v_1 = g t_1; the ball then flies for
2 e^k v_1 / g before impact k + 1, so t_(k+1) = t_k + 2 e^k v_1 / g.
Between impacts h and v are the exact parabola from the last impact
(t_k, 0, e^k v_1).  Writes ball.csv (time, height, velocity on the
model's grid of 0.01 s to 10 s, %.17g) and prints the impact times.

Run with Debian's python3 (numpy): /usr/bin/python3 ball_ref.py
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "blocks"))
from refcsv import write_trace  # noqa: E402

g, e, h0, stop = 9.81, 0.8, 10.0, 10.0
t1 = np.sqrt(2 * h0 / g)
v1 = g * t1
impacts = [t1]
while impacts[-1] < stop:
    k = len(impacts) - 1
    impacts.append(impacts[-1] + 2 * e ** (k + 1) * v1 / g)


def state(t):
    if t < t1:
        return h0 - g * t * t / 2, -g * t
    k = max(i for i, ti in enumerate(impacts) if ti <= t)
    s, v0 = t - impacts[k], e ** (k + 1) * v1
    return v0 * s - g * s * s / 2, v0 - g * s


t = np.arange(1001) * 0.01
hv = np.array([state(tk) for tk in t])
here = os.path.dirname(os.path.abspath(__file__))
write_trace(os.path.join(here, "ball.csv"), t,
            [("height", hv[:, 0]), ("velocity", hv[:, 1])])
for ti in impacts:
    if ti < stop:
        print("%.17g" % ti)
