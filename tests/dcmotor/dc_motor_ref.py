#!/usr/bin/python3
"""dc_motor_ref.py - the golden trace of diagrams/dc_motor.xml.

Computes the speed loop of the diagram independently of blockc, from
its equations:

  the motor, state s = (i, w, th), input (V, TL) held over each 0.1 ms
  step h:  L i' = V - R i - K w,  J w' = K i - b w - TL,  th' = w,
  stepped exactly: s(t + h) = E s(t) + F (V, TL) with [E F] the top of
  expm(h [[A, B], [0, 0]]) (scipy.linalg.expm);

  the encoder at every controller hit n (every 10th step, T = 1 ms):
  the angle delayed by 0.5 ms (5 steps; 0 before it exists), quantized
  to q = 2 pi/4096 as q * round(u/q) with halves away from zero, and
  w_est(n) = (thq(n) - thq(n-1))/T with thq(-1) = 0;

  the PID (parallel, forward Euler, clamping): e = r - w_est,
  d = N (D e - xf), v = P e + xi + d, V = clip(v, -24, 24), then
  xf += T d and xi += T I e unless v is beyond a limit and I e pushes
  it further; V held until the next hit;

  the reference r = 100 from t = 0.02 and 160 from t = 0.5, the load
  TL = 0.02 N m on [0.1 + 0.1 j, 0.15 + 0.1 j), both read at the start
  of each step and counted in whole steps (the times are exact); the run ends after the first step time
  where w > 150 (that row is the last).

Writes dc_motor_ref.csv (time, w, w_est, i, V at every step, %.17g)
and prints where the run stopped.

Run with Debian's python3 (numpy, scipy): /usr/bin/python3 dc_motor_ref.py
"""
import math
import os
import sys

import numpy as np
from scipy.linalg import expm

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "blocks"))
from refcsv import write_trace  # noqa: E402

R, L, K, J, b = 1.0, 0.5e-3, 0.05, 1e-4, 1e-5
h, T, lag = 1e-4, 1e-3, 5
P, I, D, N, vmax = 0.05, 2.0, 1e-4, 200.0, 24.0
q = 2 * math.pi / 4096

A = np.array([[-R / L, -K / L, 0.0],
              [K / J, -b / J, 0.0],
              [0.0, 1.0, 0.0]])
B = np.array([[1 / L, 0.0],
              [0.0, -1 / J],
              [0.0, 0.0]])
M = np.zeros((5, 5))
M[:3, :3] = A
M[:3, 3:] = B
Phi = expm(h * M)
E, F = Phi[:3, :3], Phi[:3, 3:]


def quantize(u):
    x = u / q
    return q * math.copysign(math.floor(abs(x) + 0.5), x)


def load(k):
    """The load at step k, in whole steps (t = k h exactly)."""
    return 0.02 if k >= 1000 and (k - 1000) % 1000 < 500 else 0.0


s = np.zeros(3)
angles = []
xi = xf = 0.0
thq_prev = 0.0
V = w_est = 0.0
rows = []
k = 0
while True:
    t = k * h
    angles.append(s[2])
    if k % 10 == 0:
        delayed = angles[k - lag] if k >= lag else 0.0
        thq = quantize(delayed)
        w_est = (thq - thq_prev) / T
        thq_prev = thq
        r = (100.0 if k >= 200 else 0.0) + (60.0 if k >= 5000 else 0.0)
        e = r - w_est
        d = N * (D * e - xf)
        v = P * e + xi + d
        V = min(max(v, -vmax), vmax)
        xf += T * d
        if not ((v > vmax and I * e > 0) or (v < -vmax and I * e < 0)):
            xi += T * I * e
    rows.append((t, s[1], w_est, s[0], V))
    if s[1] > 150.0 or k == 10000:
        break
    s = E @ s + F @ np.array([V, load(k)])
    k += 1

rows = np.array(rows)
here = os.path.dirname(os.path.abspath(__file__))
write_trace(os.path.join(here, "dc_motor_ref.csv"), rows[:, 0],
            [("w", rows[:, 1]), ("w_est", rows[:, 2]), ("i", rows[:, 3]),
             ("V", rows[:, 4])])
print("stopped at t = %.17g after %d steps" % (rows[-1, 0], k))
