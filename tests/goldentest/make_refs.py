#!/usr/bin/python3
"""Writes mass_spring_damper.exact.csv: the exact solution of
diagrams/mass_spring_damper.xml (its comment derives it), every 0.1 s to
t = 20, for the blockc test golden-trace tests.  Independent of blockc:
closed form, evaluated with Python's math."""
import math
import os

m, c, k = 1.0, 0.4, 4.0
wn = math.sqrt(k / m)
zeta = c / (2 * math.sqrt(k * m))
sigma = zeta * wn
wd = wn * math.sqrt(1 - zeta * zeta)

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "mass_spring_damper.exact.csv"), "w") as f:
    f.write("# mass_spring_damper (diagrams/): the exact solution, "
            "tests/goldentest/make_refs.py\n")
    f.write("time,position,velocity\n")
    for i in range(201):
        t = i / 10
        tau = t - 1
        if tau < 0:
            x = v = 0.0
        else:
            e = math.exp(-sigma * tau)
            x = (1 / k) * (1 - e * (math.cos(wd * tau) +
                                    (sigma / wd) * math.sin(wd * tau)))
            v = e * math.sin(wd * tau) / (m * wd)
        f.write("%r,%r,%r\n" % (t, x, v))
