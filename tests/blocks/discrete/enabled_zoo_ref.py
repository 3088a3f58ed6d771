#!/usr/bin/python3
"""enabled_zoo_ref.py - the golden trace of enabled_zoo.xml.

The semantics of docs/blocks.md (EnablePort, TriggerPort), step by step
on t_k = k h, h = 0.01, with g(t) = sin(2 t) the control signal:

- held: enabled while g(t_k) > 0, decided at each major step and kept
  for the step; an Integrator of 1 then gains h per enabled step, and
  holds while disabled.  A UnitDelay at 0.1 s inside it samples the
  integral at its hits while enabled.
- reset: the same, but enabled again its Integrator restarts from its
  ic 0.5 and, disabled, its output is 0.
- count: a triggered subsystem (either edge of g: from <= 0 to > 0 or
  from >= 0 to < 0 between major steps) that adds 1 to a UnitDelay at
  each edge: the number of edges.
Writes enabled_zoo_ref.csv, columns y[1]..y[4] (%.17g).

Run with Debian's python3 (numpy): /usr/bin/python3 enabled_zoo_ref.py
"""
import numpy as np

h, n = 0.01, 300
x_held, d_mem, d_held = 0.0, 0.0, 0.0
x_reset, reset_prev = 0.0, False
gprev, count = 0.0, 0.0
rows = []
for k in range(n + 1):
    t = k * h
    g = np.sin(2.0 * t)
    on = g > 0.0
    # held: the integral, and its delay at 0.1 s while enabled
    if k % 10 == 0 and on:
        d_out = d_mem
    else:
        d_out = d_held
    # reset: restarts at 0.5 when enabled again; 0 while disabled
    rst = on and not reset_prev
    if rst:
        x_reset = 0.5
    y_reset = x_reset if on else 0.0
    # count: either edge
    edge = (g > 0.0 and gprev <= 0.0) or (g < 0.0 and gprev >= 0.0)
    if edge:
        count = count + 1.0
    rows.append((t, x_held, d_out, y_reset, count))
    # update, then the step
    if k % 10 == 0 and on:
        d_held = d_out
        d_mem = x_held
    reset_prev = on
    gprev = g
    if on:
        x_held = x_held + h
        x_reset = x_reset + h

with open("enabled_zoo_ref.csv", "w") as f:
    f.write("time,y[1],y[2],y[3],y[4]\n")
    for r in rows:
        f.write(",".join("%.17g" % v for v in r) + "\n")
