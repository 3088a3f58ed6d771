#!/usr/bin/python3
"""reference.py - the golden trace of action.xml, action.csv.

The semantics of docs/blocks.md (If, SwitchCase, ActionPort, Merge),
step by step on t_n = n h, h = 1/64, n = 0..256, in NumPy:

- sel (If, inputs s = sin(2 t) and t): branch 1 while s > 0.5 and
  t < 3.5, else 2 while s < -0.5, else 3 while t >= 3.5 (its output
  drives nothing), else 4 (else), decided at each major step and kept
  for the step.
- gain (branch 1): y = k s, k = 2; integ (branch 2): an Integrator of s
  with held states, under rk4 x(n+1) = x(n) + h/6 (s(t_n) + 4 s(t_n +
  h/2) + s(t_n + h)) at the steps it runs, x(n+1) = x(n) at the others;
  quarter (branch 4): y = -0.25.  Their outputs held: a block computes
  its output at the steps its subsystem runs and at the first step it
  does not (where the last active step left a continuous block), and
  holds it after; 0 before the first.
- m1 (Merge): the output of the subsystem that runs, else its last
  value (ic 0).
- sw (SwitchCase on r = 2 t - 1): c = trunc(r), rounding toward zero;
  case 1 c == 0, case 2 c in {2, 3}, case 3 c in {1, 5}, no default.
- ten (case 1): y = 10; triple (case 2): y = 3 r, held; count (case 3):
  an Integrator of 1 from ic 0.5, states and outputs reset: it restarts
  from 0.5 at each step where it runs again, and its output is 0 while
  it does not run.
- m2 (Merge, ic -7): as m1.

Columns y[1]..y[7]: m1, gain, integ, quarter, m2, triple, count.

Run with Debian's python3 (numpy): /usr/bin/python3 reference.py
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from refcsv import write_trace  # noqa: E402

h, n, k = 1.0 / 64.0, 256, 2.0
t = np.arange(n + 1) * h
s = np.sin(2.0 * t)
r = -1.0 + 2.0 * t


def held(active, value, init=0.0):
    """A held output: value(n) at the steps run and the first after."""
    y = np.empty(len(active))
    last, was = init, False
    for i in range(len(active)):
        if active[i] or was:
            last = value[i]
        y[i] = last
        was = active[i]
    return y


def merge(actives, values, ic):
    """The value of the first subsystem that runs, else the last."""
    y = np.empty(len(actives[0]))
    last = ic
    for i in range(len(y)):
        for a, v in zip(actives, values):
            if a[i]:
                last = v[i]
                break
        y[i] = last
    return y


# If
b = np.where((s > 0.5) & (t < 3.5), 1,
             np.where(s < -0.5, 2, np.where(t >= 3.5, 3, 4)))
a_gain, a_integ, a_quarter = b == 1, b == 2, b == 4
y_gain = held(a_gain, k * s)
x = np.zeros(n + 1)
for i in range(n):
    f0, fm, f1 = np.sin(2.0 * t[i]), np.sin(2.0 * (t[i] + h / 2)), np.sin(2.0 * (t[i] + h))
    x[i + 1] = x[i] + (h / 6.0 * (f0 + 4.0 * fm + f1) if a_integ[i] else 0.0)
y_integ = held(a_integ, x)
y_quarter = held(a_quarter, np.full(n + 1, -0.25))
m1 = merge([a_gain, a_integ, a_quarter], [y_gain, y_integ, y_quarter], 0.0)

# SwitchCase
c = np.trunc(r)
a_ten = c == 0
a_triple = (c == 2) | (c == 3)
a_count = (c == 1) | (c == 5)
y_ten = held(a_ten, np.full(n + 1, 10.0))
y_triple = held(a_triple, 3.0 * r)
y_count = np.zeros(n + 1)
xc, was = 0.5, False
for i in range(n + 1):
    if a_count[i] and not was:
        xc = 0.5   # running again: states reset
    y_count[i] = xc if a_count[i] else 0.0
    if a_count[i]:
        xc = xc + h
    was = a_count[i]
m2 = merge([a_ten, a_triple, a_count], [y_ten, y_triple, y_count], -7.0)

write_trace(os.path.join(os.path.dirname(os.path.abspath(__file__)), "action.csv"), t,
            [("y", np.array([m1, y_gain, y_integ, y_quarter, m2, y_triple, y_count]))])
