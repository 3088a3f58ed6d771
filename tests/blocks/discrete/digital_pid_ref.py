#!/usr/bin/python3
"""digital_pid_ref.py - the golden trace of diagrams/digital_pid.xml.

Computes the loop of the diagram independently of blockc: the plant
P(s) = 20/(s^2 + 2 s) in the state x = (x1, x1') with y = 20 x1, stepped
exactly over each 1 ms with its input held (the matrix exponential of the
augmented matrix [[A, B], [0, 0]], scipy.linalg.expm), and the controller
at every 20th millisecond from its difference equations:

    e(n) = r(n) - y(n)
    u(n) = clip(kp e(n) + I(n) + (kd/T) (e(n) - e(n-1)), -umax, umax)
    I(n+1) = I(n) + ki T e(n),  I(0) = 0,  e(-1) = 0

with the reference r = 0 before t = 0.1 s and 1 from then.  The command
is held between the controller's hits.  Writes digital_pid_ref.csv (time,
position, command at every millisecond, %.17g).

Run with Debian's python3 (numpy, scipy): /usr/bin/python3 digital_pid_ref.py
"""
import numpy as np
from scipy.linalg import expm

kp, ki, kd, T, umax = 0.8, 0.3, 0.06, 0.02, 1.5
h, stop, every = 0.001, 3.0, 20

A = np.array([[0.0, 1.0], [0.0, -2.0]])
B = np.array([0.0, 1.0])
M = np.zeros((3, 3))
M[:2, :2] = A * h
M[:2, 2] = B * h
E = expm(M)
Ad, Bd = E[:2, :2], E[:2, 2]

x = np.zeros(2)
integ, eprev, u = 0.0, 0.0, 0.0
rows = []
n = int(round(stop / h))
for k in range(n + 1):
    t = k * h
    y = 20.0 * x[0]
    if k % every == 0:
        r = 0.0 if t < 0.1 else 1.0
        e = r - y
        u = kp * e + integ + (kd / T) * (e - eprev)
        u = min(max(u, -umax), umax)
        integ = integ + ki * T * e
        eprev = e
    rows.append((t, y, u))
    x = Ad @ x + Bd * u

with open("digital_pid_ref.csv", "w") as f:
    f.write("time,position,command\n")
    for t, y, c in rows:
        f.write("%.17g,%.17g,%.17g\n" % (t, y, c))
