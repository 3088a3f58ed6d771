#!/usr/bin/python3
"""leadlag_ref.py - the golden trace of leadlag.xml (LeadLag).

Computes the diagram's outputs independently of blockc: each LeadLag,
Y(z)/U(z) = gain (z - zero)/(z - pole) from rest, is
scipy.signal.lfilter([gain, -gain zero], [1, -pole], u) over its input
sampled at the hits t_n = 0.05 n, the outputs held between them, on the
grid t_k = 0.01 k, 0 <= t <= 2.  Writes leadlag_ref.csv.  Run with
Debian's python3 (numpy, scipy): /usr/bin/python3 leadlag_ref.py
"""
import os
import sys

import numpy as np
from scipy.signal import lfilter

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)

H, EVERY = 0.01, 5
K = 200
TK = np.arange(K + 1) * H
HITS = np.arange(0, K + 1, EVERY)


def held(u, zero, pole, gain):
    """The trace of a LeadLag of the input u (on the grid TK)."""
    y = lfilter([gain, -gain * zero], [1.0, -pole], u[HITS])
    return np.repeat(y, EVERY)[:K + 1]


def cols():
    u = np.sin(3 * TK)
    one = np.ones(K + 1)
    lead = held(u, 0.9, 0.5, 2.0)
    # y(1) = gain u(1) - gain zero u(0) + pole y(0), y(0) = gain u(0) = 0
    assert lead[0] == 0 and np.isclose(lead[5], 2 * u[5] - 1.8 * u[0])
    return [("ll_lead_out", lead),
            ("ll_lag_out", held(u, 0.3, 0.95, 0.5)),
            ("ll_vec_out", np.array([held(u, 0.5, 0.8, 1.0),
                                     held(one, 0.5, 0.8, 1.0)])),
            ("ll_zero_out", held(u, 0.5, 0.8, 0.0)),
            ("ll_tun_out", held(u, 0.5, -0.6, 1.5))]


if __name__ == "__main__":
    refcsv.write_trace(os.path.join(HERE, "leadlag_ref.csv"), TK, cols())
