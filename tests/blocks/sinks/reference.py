#!/usr/bin/python3
"""The golden trace of stop.xml (StopSimulation), from its equations alone:
x' = 1, x(0) = 0 is x = t; the grid is t_k = k/64; past = x >= threshold;
the run ends with the row of the first k where past is 1, or at the stop
time 1.5 if there is none.  Every value is a binary fraction, so the trace
is exact.  Run: /usr/bin/python3 reference.py (writes stop.csv); also
stop_time(threshold), used by stop.sh's batch check through --time."""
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
    write_trace(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                             "stop.csv"),
                t, [("x_out", t), ("past_out", (t >= threshold) * 1.0)])


main()
