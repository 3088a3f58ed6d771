#!/usr/bin/python3
"""Reference trace of the golden test of the routing blocks.

    /usr/bin/python3 tests/blocks/routing/reference.py

writes routing.csv beside this script: the outputs of routing.xml on its
grid t_k = k/64, computed here with NumPy (Debian 12's python3-numpy)
from the wiring that docs/blocks.md's visibility rules give, not from
anything blockc generates.  The CSV is checked in; rerun this script only
when the diagram or a definition changes, and say so in the commit.

- a = k*s, s = sin(2t), read through the global Goto 'A';
- ia, the integral of a: exactly 0.375 (1 - cos 2t) (rk4's own error at
  h = 1/64 is below 1e-9 of it);
- l = 0.5 t, the root's own local Goto 'L' (the one in sub/inner is not
  seen from the root);
- y = 2 (s + st), st the step (3 from t = 1 on), through the scoped Goto
  'B' and the local 'L' of sub/inner;
- the bus outer = {signal1: {a: s, b: r, c: [st; r]}, signal2: k*s}
  through a Goto, a From and sub2's ports: bc = [st; r] (signal1.c),
  bka = -k s (-signal2), bac = [s; st; r] ([signal1.a; signal1.c]),
  bb = r (signal1.b of the bus handed back by sub2);
- v3 = [s; st; r]: rsy = v3 (Reshape); asy = v3 with element 3 set to
  k s and element 1 to 5; as1y = v3 with elements 1 and 3 set to -1;
  ivy = v3(k), k = clip(trunc(t - 1/2), 1, 3); iv0y = v3(k0 + 1),
  k0 = clip(trunc(t - 1/2), 0, 2) (NumPy's trunc and clip).
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)
T = np.arange(4 * 64 + 1) / 64.0


def cols():
    k = 0.75
    s = np.sin(2 * T)
    st = np.where(T < 1, 0.0, 3.0)
    r = 0.5 * T
    v3 = np.column_stack([s, st, r])
    c = T - 0.5
    return [
        ("a", k * s),
        ("ia", 0.5 * k * (1 - np.cos(2 * T))),
        ("l", r),
        ("y", 2 * (s + st)),
        ("bc", np.column_stack([st, r])),
        ("bka", -k * s),
        ("bac", np.column_stack([s, st, r])),
        ("bb", r),
        ("rsy", v3),
        ("asy", np.column_stack([np.full_like(T, 5.0), st, k * s])),
        ("as1y", np.column_stack([-np.ones_like(T), st, -np.ones_like(T)])),
        ("ivy", v3[np.arange(len(T)), np.clip(np.trunc(c), 1, 3).astype(int) - 1]),
        ("iv0y", v3[np.arange(len(T)), np.clip(np.trunc(c), 0, 2).astype(int)]),
    ]


if __name__ == "__main__":
    refcsv.write_trace(os.path.join(HERE, "routing.csv"), T, cols())
