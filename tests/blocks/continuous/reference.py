#!/usr/bin/python3
"""Reference trace of the golden test of blocks_continuous.c's blocks.

    /usr/bin/python3 tests/blocks/continuous/reference.py

writes continuous.csv beside this script: the outputs of continuous.xml
on its grid t_k = k/64, computed here with SciPy and NumPy (Debian 12's
python3-scipy and python3-numpy) from the block definitions in
docs/blocks.md, not from anything blockc generates.  The CSV is checked
in; rerun this script only when the diagram or a definition changes, and
say so in the commit.

- ZeroPole: scipy.signal.lsim of scipy.signal.ZerosPolesGain with the
  input 1 from t = 0 (the Step at time 0): lsim's matrix exponential of
  a constant input is exact to rounding, so the trace test measures
  rk4's own error (h = 1/64: below 1e-9).
- Derivative: the difference quotient (u_k - u_(k-1))/(t_k - t_(k-1)) of
  the inputs on the grid (every step, or every 16th for the sample time
  of 0.25 s), 0 at the first; exact in binary for t^2 and the triangle.
"""
import os
import sys

import numpy as np
import scipy.signal

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)
N = 256
T = np.arange(N + 1) / 64.0


def step_response(zeros, poles, gain):
    sys = scipy.signal.ZerosPolesGain(zeros, poles, gain)
    _, y, _ = scipy.signal.lsim(sys, np.ones_like(T), T)
    return y


def quotient(u, t, every=1):
    """At the hits k = 0, every, 2 every, ...: (u_k - u_prev)/(t_k -
    t_prev), 0 at the first; held between the hits."""
    out = np.zeros_like(u)
    last = None
    for k in range(len(t)):
        if k % every == 0:
            y = 0.0 if last is None else (u[k] - u[last]) / (t[k] - t[last])
            last = k
        out[k] = y
    return out


def cols():
    p = 2.0
    sq = T * T
    tri = np.interp(np.mod(T, 2), [0, 1, 2], [-1, 1, -1])
    der_sq = quotient(sq, T)
    c = [
        ("zp1_out", step_response([], [-1], 1)),
        ("zp2_out", step_response([-3], [-1, -2], 2)),
        ("zp_bi_out", step_response([-1, -4], [-2, -3], 0.5)),
        ("zp_gain_out", np.full_like(T, 3.0)),
        ("zp_double_out", step_response([], [-0.5, -0.5], 0.25)),
        ("zp_tun_out", step_response([], [-p], p)),
        ("der_sq_out", der_sq),
        ("der_tri_out", quotient(tri, T)),
        ("der_vec_out[1]", der_sq),
        ("der_vec_out[2]", quotient(tri, T)),
        ("der_slow_out", quotient(sq, T, 16)),
        # held over each step: h times the sum of the samples before
        ("int_der_out", np.concatenate([[0.0], np.cumsum(der_sq[:-1])]) / 64),
    ]
    assert np.all(der_sq[1:] == T[1:] + T[:-1])
    return c


def write(name, columns):
    refcsv.write_trace(os.path.join(HERE, name + ".csv"), T, columns)


if __name__ == "__main__":
    write("continuous", cols())
