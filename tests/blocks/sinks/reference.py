#!/usr/bin/python3
"""The golden traces of stop.xml (StopSimulation) and tofile.xml (ToFile),
from their equations alone.  stop.xml:
x' = 1, x(0) = 0 is x = t; the grid is t_k = k/64; past = x >= threshold;
the run ends with the row of the first k where past is 1, or at the stop
time 1.5 if there is none.  Every value is a binary fraction, so the trace
is exact.  tofile.xml: x = t on t_k = k/8 to 1, its ToFile every step
(tofile_x.golden.csv), the ToFile of [x 0.1 1e-05] at k = 0, 3, 6 and
the last, 8 (tofile_v.golden.csv).  Run: /usr/bin/python3 reference.py
(writes the three CSVs); --time THRESHOLD prints stop.xml's stop time,
for stop.sh's batch check."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from refcsv import write_trace  # noqa: E402

H = 1.0 / 64
STOP = 1.5


def stop_step(threshold):
    """The step k whose row is the trace's last."""
    n = int(round(STOP / H))
    k = math.ceil(threshold / H)
    while k > 0 and (k - 1) * H >= threshold:
        k -= 1
    while k * H < threshold:
        k += 1
    return min(max(k, 0), n)


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--time":
        print(repr(stop_step(float(sys.argv[2])) * H))
        return
    threshold = 0.3
    t = np.arange(stop_step(threshold) + 1) * H
    here = os.path.dirname(os.path.abspath(__file__))
    write_trace(os.path.join(here, "stop.csv"),
                t, [("x_out", t), ("past_out", (t >= threshold) * 1.0)])
    t = np.arange(9) / 8.0
    write_trace(os.path.join(here, "tofile_x.golden.csv"), t, [("log_x", t)])
    t = t[[0, 3, 6, 8]]
    v = np.array([t, np.full(len(t), 0.1), np.full(len(t), 1e-5)])
    write_trace(os.path.join(here, "tofile_v.golden.csv"), t, [("log_v", v)])


main()
