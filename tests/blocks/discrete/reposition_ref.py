#!/usr/bin/python3
"""reposition_ref.py - the exact solution of reposition.xml.

moved: x' = 1; its ic port reads 'where' (5), taken at t = 0 and at the
rising reset at t = 1: x = 5 + t before, 5 + (t - 1) after.
wave: x' = cos t, x(0) = -1; the falling reset at t = 1.5 sets it back
to -1: x = -1 + sin t before, -1 + sin t - sin 1.5 from then.
At a reset time the output is already the new value.  Writes
reposition_ref.csv (%.17g).

Run with Debian's python3 (numpy): /usr/bin/python3 reposition_ref.py
"""
import numpy as np

h, n = 0.01, 300
with open("reposition_ref.csv", "w") as f:
    f.write("time,y[1],y[2]\n")
    for k in range(n + 1):
        t = k * h
        moved = 5.0 + t if k < 100 else 5.0 + (t - 1.0)
        wave = -1.0 + np.sin(t) if k < 150 else -1.0 + np.sin(t) - np.sin(1.5)
        f.write("%.17g,%.17g,%.17g\n" % (t, moved, wave))
