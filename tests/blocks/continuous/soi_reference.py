#!/usr/bin/python3
"""Reference trace of the golden test of the SecondOrderIntegrator
(soi.xml).

    /usr/bin/python3 tests/blocks/continuous/soi_reference.py

writes soi.csv beside this script: the outputs of soi.xml on its grid
t_k = k/64, 0 <= t <= 4, from the block's definition in docs/blocks.md,
computed here with NumPy (Debian 12's python3-numpy) in closed form,
not from anything blockc generates.  The CSV is checked in; rerun this
script only when the diagram or the definition changes, and say so in
the commit.

Under the constant acceleration g = -1 each motion is, piece by piece,
x = x_a + v_a (t - t_a) + g (t - t_a)^2 / 2, v = v_a + g (t - t_a); the
pieces start where a limit is reached (all on the grid): at the
terminal speed v stays at dxlower (x linear), on the ground x stays at
xlower with v = 0, and at xupper v is set to 0 and the fall begins.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)
T = np.arange(4 * 64 + 1) / 64.0
G = -1.0


def pieces(spec):
    """spec: [(t_a, x_a, v_a, acc)], each piece from t_a to the next."""
    x = np.zeros_like(T)
    v = np.zeros_like(T)
    for j, (ta, xa, va, acc) in enumerate(spec):
        tb = spec[j + 1][0] if j + 1 < len(spec) else np.inf
        m = (T >= ta) & (T < tb)
        s = T[m] - ta
        x[m] = xa + va * s + acc * s * s / 2
        v[m] = va + acc * s
    return x, v


def cols():
    free = pieces([(0, 1, 0, G)])
    ground = pieces([(0, 9 / 8, 0, G), (1.5, 0, 0, 0)])
    term = pieces([(0, 1, 0, G), (0.5, 0.875, -0.5, 0)])
    both = pieces([(0, 1, 0, G), (0.5, 0.875, -0.5, 0), (2.25, 0, 0, 0)])
    up = pieces([(0, 0, 2, G), (1, 1.5, 0, G)])
    c = []
    for name, (x, v) in (("soi_free", free), ("soi_ground", ground),
                         ("soi_term", term), ("soi_both", both),
                         ("soi_up", up)):
        c += [(name + "_x", x), (name + "_dx", v)]
    return c


def write(name, columns):
    refcsv.write_trace(os.path.join(HERE, name + ".csv"), T, columns)


if __name__ == "__main__":
    write("soi", cols())
