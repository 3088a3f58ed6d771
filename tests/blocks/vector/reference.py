#!/usr/bin/python3
"""Reference trace of the golden test of blocks_vector.c's blocks.

    /usr/bin/python3 tests/blocks/vector/reference.py

writes vector.csv beside this script: the outputs of vector.xml on its
grid t_k = k/64, computed here with NumPy (Debian 12's python3-numpy)
from the block definitions in docs/blocks.md, not from anything blockc
generates.  The CSV is checked in; rerun this script only when the
diagram or a definition changes, and say so in the commit.

- CrossProduct: np.cross.
- QuatMultiply: the Hamilton product in its vector form, n0 = q0 r0 -
  qv . rv, nv = q0 rv + r0 qv + qv x rv (np.dot, np.cross), not the
  component formula blockc writes: the same values, rounded in another
  order (a few ulps).
- QuatConjugate, QuatInverse, QuatNormalize, QuatModulus: [q0, -qv],
  [q0, -qv] / |q|^2, q / |q|, |q| = np.linalg.norm (|q|^2 the square of
  the rounded norm: a few ulps from blockc's sum of squares).
- int_mod, the integral of |q| = sqrt(0.25 + x^2 + z^2 + k^2): SciPy's
  quad at each grid time (rk4's own error at h = 1/64 is below 1e-9 of
  it).
"""
import os
import sys

import numpy as np
from scipy.integrate import quad

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)
T = np.arange(4 * 64 + 1) / 64.0


def hamilton(q, r):
    n0 = q[:, 0] * r[:, 0] - np.einsum("ij,ij->i", q[:, 1:], r[:, 1:])
    nv = (q[:, :1] * r[:, 1:] + r[:, :1] * q[:, 1:] +
          np.cross(q[:, 1:], r[:, 1:]))
    return np.column_stack([n0, nv])


def cols():
    k = 0.75
    x = T - 2
    z = 1 - 0.5 * T
    c = np.full_like(T, 0.5)
    kc = np.full_like(T, k)
    a = np.column_stack([x, z, c])
    b = np.column_stack([z, kc, x])
    q = np.column_stack([c, x, z, kc])
    r = np.column_stack([z, c, kc, x])
    qz = np.column_stack([x, 0 * T, 0 * T, 0 * T])
    mod = np.linalg.norm(q, axis=1)
    qinv = q * np.array([1, -1, -1, -1]) / (mod * mod)[:, None]
    unit = np.zeros_like(q)
    unit[:, 0] = 1
    assert np.allclose(hamilton(q, qinv), unit, rtol=0, atol=1e-15)
    f = lambda s: np.sqrt(0.25 + (s - 2) ** 2 + (1 - s / 2) ** 2 + k * k)
    integral = np.array([quad(f, 0, t, epsabs=1e-13, epsrel=1e-13)[0]
                         for t in T])
    return [
        ("axb_out", np.cross(a, b)),
        ("bxa_out", np.cross(b, a)),
        ("qr_out", hamilton(q, r)),
        ("rq_out", hamilton(r, q)),
        ("qc_out", q * np.array([1, -1, -1, -1])),
        ("qi_out", qinv),
        ("qn_out", q / mod[:, None]),
        ("qm_out", mod),
        ("qzm_out", np.linalg.norm(qz, axis=1)),
        ("int_mod_out", integral),
    ]


def write(name, columns):
    refcsv.write_trace(os.path.join(HERE, name + ".csv"), T, columns)


if __name__ == "__main__":
    write("vector", cols())
