#!/usr/bin/python3
"""Reference trace of the golden test of TransportDelay and
VariableTransportDelay (delay.xml).

    /usr/bin/python3 tests/blocks/continuous/delay_reference.py

writes delay.csv beside this script: the outputs of delay.xml on its
grid t_k = k/64, 0 <= t <= 3, with a = 1, from the block's definition
in docs/blocks.md, computed here with NumPy (Debian 12's python3-numpy),
not from anything blockc generates.  The CSV is checked in; rerun this
script only when the diagram or the definition changes, and say so in
the commit.

The definition: the block stores (t, u) at every major step, keeping
the last `buffer` samples; at time t it reads the stored samples older
than t, gives ic while t - delay < t0 (the first sample's time), else
interpolates linearly between the samples around t - delay, holding the
newest where t - delay is later and the oldest where it is earlier.
td_exact and td_vec (delays of 16 and 8 steps) are the delayed inputs in
closed form; td_frac, td_small and td_short are read from the sampled
sine as defined; td_alg is the recurrence y_n = e_(n-16), e_n = s_n -
0.5 y_n; x is classical Runge-Kutta at h = 1/64 on x' = -y(t), y the
delay of x by 1/2 read at the stage times, checked here against the
exact solution of x' = -x(t - 1/2) (method of steps) to rk4's and the
interpolation's error.  The VariableTransportDelay columns are read
from the sampled inputs as defined, the delay input read at t and
clamped to [0, maxdelay]; vtd_alg is td_alg's recurrence.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)

H = 1 / 64.0
N = 3 * 64
T = np.arange(N + 1) * H



def read(ts, vs, t, td, ic):
    if not ts:
        return ic
    use = [k for k in range(len(ts)) if ts[k] < t]
    if not use:
        return ic
    hi = use[-1]
    if td >= ts[hi]:
        return vs[hi]
    if td <= ts[0]:
        return vs[0]
    lo = max(k for k in range(hi + 1) if ts[k] <= td)
    hi = lo + 1
    return vs[lo] + (td - ts[lo]) / (ts[hi] - ts[lo]) * (vs[hi] - vs[lo])


def delayed(u, delay, ic, buffer=1024):
    """The trace of a TransportDelay of the sampled input u (on T)."""
    y = []
    for n, t in enumerate(T):
        td = t - delay
        if n == 0 or not td >= T[0]:   # nothing stored, or before t0
            y.append(ic)
            continue
        lo = max(0, n - buffer)
        y.append(read(list(T[lo:n]), list(u[lo:n]), t, td, ic))
    return np.array(y)


def vdelayed(u, d, maxdelay, ic, buffer=1024):
    """The trace of a VariableTransportDelay of u by the delay input d
    (both sampled on T)."""
    y = []
    for n, t in enumerate(T):
        td = t - min(max(d[n], 0.0), maxdelay)
        if n == 0 or not td >= T[0]:
            y.append(ic)
            continue
        lo = max(0, n - buffer)
        y.append(read(list(T[lo:n]), list(u[lo:n]), t, td, ic))
    return np.array(y)


def cols():
    s = np.sin(T)
    exact = np.where(T >= 0.25, np.sin(T - 0.25), 0.5)
    assert np.max(np.abs(exact - delayed(s, 0.25, 0.5))) < 1e-15
    frac = delayed(s, 0.1, 0.0, 64)
    small = delayed(s, 1 / 128, 0.0, 64)
    assert np.all(small[1:] == s[:-1])
    short = delayed(s, 0.5, 0.0, buffer=8)
    assert np.all(short[32:] == s[24:-8]) and np.all(short[:32] == 0)
    vec = np.array([np.where(T >= 0.125, np.sin(T - 0.125), 1.0),
                    np.where(T >= 0.125, T - 0.125, -1.0)])
    # td_alg: y_n = e_(n-16), e_n = s_n - 0.5 y_n
    alg = np.zeros(N + 1)
    e = np.zeros(N + 1)
    for n in range(N + 1):
        alg[n] = e[n - 16] if n >= 16 else 0.0
        e[n] = s[n] - 0.5 * alg[n]
    # td_int: rk4 on x' = -y, the delay read at the stage times
    x = np.zeros(N + 1)
    x[0] = 1.0
    ts, vs = [], []
    for n in range(N):
        t = T[n]
        ts.append(t)
        vs.append(x[n])

        def f(tau):
            td = tau - 0.5
            if not td >= ts[0]:
                return -1.0
            return -read(ts[-64:], vs[-64:], tau, td, 1.0)
        k1 = f(t)
        k2 = f(t + 0.5 * H)
        k3 = f(t + 0.5 * H)
        k4 = f(t + H)
        x[n + 1] = x[n] + H / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    # the exact DDE solution, piece by piece: x = 1 - t on [0, 1/2],
    # x' = -(1 - (t - 1/2)) on [1/2, 1], ... (polynomials, integrated)
    pieces = [np.polynomial.Polynomial([1.0, -1.0])]
    for j in range(1, 6):
        prev = pieces[-1]
        integrand = -prev(np.polynomial.Polynomial([-0.5, 1.0]))
        p = integrand.integ()
        p = p + (prev(j * 0.5) - p(j * 0.5))
        pieces.append(p)
    xe = np.array([pieces[min(int(t * 2), 5)](t) for t in T])
    assert np.max(np.abs(x - xe)) < 1e-4, np.max(np.abs(x - xe))
    vsine = vdelayed(s, 0.25 + 0.125 * np.sin(2 * T), 1.0, 0.0, 64)
    vclamp = vdelayed(s, T - 1.0, 0.75, 2.0, 64)
    assert np.all(vclamp[1:65] == s[:64])
    vvec = np.array([vdelayed(s, np.full(N + 1, 0.1), 0.5, 0.0, 64),
                     vdelayed(T, np.full(N + 1, 0.3), 0.5, 0.0, 64)])
    return [("td_exact_out", exact), ("td_frac_out", frac),
            ("td_small_out", small), ("td_short_out", short),
            ("td_vec_out", vec), ("td_alg_out", alg), ("x_out", x),
            ("vtd_sine_out", vsine), ("vtd_clamp_out", vclamp),
            ("vtd_vec_out", vvec), ("vtd_alg_out", alg)]


if __name__ == "__main__":
    refcsv.write_trace(os.path.join(HERE, "delay.csv"), T, cols())
