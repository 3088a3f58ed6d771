#!/usr/bin/python3
"""action_nested_reference.py - the golden trace of action_nested.xml,
action_nested.csv.

The semantics of docs/blocks.md (If, SwitchCase, ActionPort, Merge,
UnitDelay in an enabled subsystem), step by step on t_n = n h,
h = 1/8, n = 0..32, in NumPy:

- sel (If on t, else="no"): branch 1 while t < 1 or t >= 3, else 2
  while t - 2 >= 0 and t != 2.5, else none.
- a (branch 1): a UnitDelay at 0.25 s of t, which at its hits while a
  runs gives its memory and stores t, and holds otherwise; a SwitchCase
  on trunc(t): case 1 for 0, case 2 for 3, the default else, choosing
  the constants [1 2], [3 4], [5 6], merged (mi) into a's output z, held
  while a does not run.
- b (branch 2): [t, -g t], g = 1, held while b does not run.
- m (Merge, ic [-1 -2]): z while a runs, b's output while b runs, else
  its last value.

Columns y[1]..y[5]: m (2), a's delay, z (2).

Run with Debian's python3 (numpy): /usr/bin/python3 action_nested_reference.py
"""
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, ".."))
from refcsv import write_trace  # noqa: E402

h, n, g = 0.125, 32, 1.0
t = np.arange(n + 1) * h
m = np.array([-1.0, -2.0])
z = np.zeros(2)
b_out = np.zeros(2)
d_mem, d_out = 0.0, 0.0
b_was = False
rows_m, rows_d, rows_z = [], [], []
for i in range(n + 1):
    ti = t[i]
    run_a = ti < 1 or ti >= 3
    run_b = not run_a and ti - 2 >= 0 and ti != 2.5
    hit = i % 2 == 0   # 0.25 s = 2 steps
    if run_a:
        c = np.trunc(ti)
        z = np.array([1.0, 2.0]) if c == 0 else np.array([3.0, 4.0]) if c == 3 else np.array([5.0, 6.0])
        if hit:
            d_out = d_mem
            d_mem = ti
    if run_b or b_was:   # a continuous block: computed at the first step inactive too
        b_out = np.array([ti, -g * ti])
    b_was = run_b
    if run_a:
        m = z
    elif run_b:
        m = b_out
    rows_m.append(m)
    rows_d.append(d_out)
    rows_z.append(z)

write_trace(os.path.join(here, "action_nested.csv"), t,
            [("y", np.column_stack([np.array(rows_m), np.array(rows_d), np.array(rows_z)]))])
