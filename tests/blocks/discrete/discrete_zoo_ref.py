#!/usr/bin/python3
"""discrete_zoo_ref.py - the golden trace of discrete_zoo.xml.

Each block's difference equation (docs/blocks.md, which follows
Simulink's documented ones), evaluated tick by tick on the model's grid
t_k = k h, h = 0.01: at a hit of a block's rate (period P and offset O
in steps: k >= O and (k - O) % P == 0) the output is computed from the
memory and the inputs of the same tick, then the memory is updated;
between hits the output holds.  The Integrator of the held UnitDelay
output integrates a constant over each step, so it is the running sum
of h * ud.  Writes discrete_zoo_ref.csv (%.17g), columns y[1]..y[13] in
the order of the diagram's Mux.

Run with Debian's python3 (numpy): /usr/bin/python3 discrete_zoo_ref.py
"""
import numpy as np

h, n = 0.01, 200


def hit(k, period, offset=0):
    return k >= offset and (k - offset) % period == 0


def clip(v, lo, hi):
    return min(max(v, lo), hi)


zoh = 0.0
ud_x, ud_y = 0.5, 0.5
udo_x, udo_y = -0.25, -0.25
mem_x = 0.0
dif_x, dif_y = 1.0, 0.0
dib_x, dib_y = 0.0, 0.0
dit_x, dit_prev, dit_y = 0.0, 0.0, 0.0
dtf_x, dtf_y = [0.0, 0.0], 0.0
dss_x, dss_y = [0.0, 0.0], 0.0
relay_on = False
rl_y0, rl_t0, rl_started = 0.0, 0.0, False
integ = 0.0
rows = []
for k in range(n + 1):
    t = k * h
    src = np.sin(3.0 * t)
    fast = np.sin(6.0 * t)
    kick = 0.0 if t < 1.0 else 1.0
    # outputs at tick k
    if hit(k, 5):
        zoh = src
    if hit(k, 10):
        ud_y = ud_x
    if hit(k, 10, 3):
        udo_y = udo_x
    mem_y = mem_x
    if hit(k, 5):
        dif_y = dif_x
        dib_y = clip(dib_x + 0.05 * zoh, -0.2, 0.3)
        reset = kick > 0.0 and dit_prev <= 0.0
        dit_y = (0.0 if reset else dit_x) + 0.5 * 0.05 * zoh
        dtf_y = 0.2 * dtf_x[0] + 0.5 * dtf_x[1]
    if hit(k, 2):
        dss_y = dss_x[0] + 0.2 * src
    on = src >= 0.5 or (src > -0.5 and relay_on)
    relay_y = 2.0 if on else -1.0
    if rl_started:
        dt = t - rl_t0
        rl_y = min(max(fast, rl_y0 + -1.0 * dt), rl_y0 + 2.0 * dt)
    else:
        rl_y = fast
    rows.append([t, zoh, ud_y, udo_y, mem_y, dif_y, dib_y, dit_y, dtf_y,
                 dss_y, relay_y, rl_y, integ, kick])
    # updates at tick k
    if hit(k, 2):
        dss_x = [0.9 * dss_x[0] + 0.1 * dss_x[1] + src,
                 -0.1 * dss_x[0] + 0.8 * dss_x[1] + 0.5 * src]
    if hit(k, 5):
        dif_x = dif_y + 2.0 * 0.05 * zoh
        dib_x = dib_y
        dit_x = dit_y + 0.5 * 0.05 * zoh
        dit_prev = kick
        dtf_x = [dtf_x[1], zoh - 0.1 * dtf_x[0] + 0.6 * dtf_x[1]]
    if hit(k, 10):
        ud_x = src
    if hit(k, 10, 3):
        udo_x = src
    mem_x = src
    relay_on = on
    rl_y0, rl_t0, rl_started = rl_y, t, True
    integ = integ + h * ud_y

with open("discrete_zoo_ref.csv", "w") as f:
    f.write("time," + ",".join("y[%d]" % i for i in range(1, 14)) + "\n")
    for r in rows:
        f.write(",".join("%.17g" % v for v in r) + "\n")
