#!/usr/bin/python3
"""lutmore.py - the reference trace of lutmore.xml (Prelookup,
InterpolationUsingPrelookup, DirectLookupTable, LookupDynamic), from
NumPy and SciPy (Debian's python3-scipy), never from blockc:

    /usr/bin/python3 tests/blocks/lookup/lutmore.py

writes lutmore.ref.csv beside it.  The tables are lutmore.xml's (the
2-D one is lut2d's, the 3-D and 4-D ones lutnd's, from make_refs.py's
formulas).  The references:

  Prelookup      k from numpy.searchsorted, f = (u - bp(k))/(bp(k+1) - bp(k))
                 at u clamped to the breakpoints (clip) or not (linear)
  Interpolation  numpy.interp (1-D) and RegularGridInterpolator
  UsingPrelookup (method='linear', fill_value=None extrapolates), at
                 clamped points for clip; d<D> (the pair minus the
                 LookupND) is 0: compared exactly
  DirectLookup   the table at the index truncated and clipped (numpy)
  LookupDynamic  numpy.interp through the moved breakpoints, each end
                 piece continued for extrap=linear
  ldbad, ldbadx  LookupDynamic on breakpoints that are not increasing:
                 the rule docs/blocks.md states (dynamic_scan below)
  pc, mk         Lookup1D pchip and makima: lut1dx.py's references
  area           the RK4 step of x' = y_ip1x(t), which for an input
                 that depends on t alone is Simpson's rule on each step

The inputs are evaluated as the generated code does (Ramp: initial +
slope*t, Sine with the C library's sin, as math.sin is) on the
runtime's grid t_k = k*h; the script checks that no input lies within
1e-9 of a jump of k or of a direct lookup's index.
"""
import math
import os
import sys

import numpy as np
from scipy.interpolate import RegularGridInterpolator

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))
from refcsv import write_trace  # noqa: E402
from lut1dx import ref as ref1x  # noqa: E402

H, STOP = 0.01, 7.0
BP1 = [0, 0.5, 1.25, 2, 3, 3.5, 4]
TB1 = [0.2, 1.1, 0.4, 2.0, 1.5, 1.7, 0.3]
BP2A = [-1, 0, 0.7, 1.5, 2.5, 4]
BP2B = [0, 1, 1.8, 3, 4.2]
TB2 = np.array([[round(math.sin(x) * math.cos(0.7 * y) + 0.1 * x * y, 4)
                 for y in BP2B] for x in BP2A])
BP3 = [[0, 1, 2, 3.5], [-1, 0, 1, 2], [0, 0.5, 1, 2, 3]]
BP4 = [[0, 1, 2], [-1, 0, 1.5], [0, 1, 2], [0, 2, 3]]


def fn(*x):
    return round(math.sin(x[0]) + math.cos(0.6 * x[1]) * (1 + 0.2 * x[0])
                 + 0.3 * sum((k + 1) * 0.1 * v * v
                             for k, v in enumerate(x[2:])), 4)


def table(bps):
    z = np.empty([len(b) for b in bps])
    for idx in np.ndindex(*z.shape):
        z[idx] = fn(*[bps[k][i] for k, i in enumerate(idx)])
    return z


def sine(t, amplitude, frequency, bias):
    return bias + amplitude * math.sin(frequency * t + 0.0)


def inputs(t):
    return (-1.503 + t, sine(t, 3.0, 2.3, 2.1), sine(t, 2.0, 1.1, 1.507),
            sine(t, 2.0, 0.7, 1.493))


def far(us, pts):
    d = min(abs(u - p) for u in us for p in pts)
    assert d > 1e-9, d


def prelookup(u, bp, extrap):
    bp = np.asarray(bp, float)
    if extrap == 'clip':
        u = min(max(u, bp[0]), bp[-1])
    k = int(np.searchsorted(bp, u, side='right')) - 1
    k = min(max(k, 0), len(bp) - 2)
    return k, (u - bp[k]) / (bp[k + 1] - bp[k])


def lin1(u, x, y, extrap):
    if extrap == 'linear' and u < x[0]:
        return y[0] + (y[1] - y[0]) / (x[1] - x[0]) * (u - x[0])
    if extrap == 'linear' and u > x[-1]:
        return y[-1] + (y[-1] - y[-2]) / (x[-1] - x[-2]) * (u - x[-1])
    return float(np.interp(u, x, y))


def multilinear(bps, z, extrap, u):
    g = RegularGridInterpolator(tuple(np.asarray(b, float) for b in bps),
                                np.asarray(z), method='linear',
                                bounds_error=False, fill_value=None)
    if extrap == 'clip':
        u = [min(max(a, b[0]), b[-1]) for a, b in zip(u, bps)]
    return float(g([u])[0])


def dynamic_scan(u, bp, t, extrap):
    """docs/blocks.md's LookupDynamic for any breakpoints: the first
    piece i with u < bp(i+1), scanning from the first; with clip the
    first value at or below bp(1) and the last value from the last
    breakpoint on, with linear the end pieces beyond."""
    n = len(bp)
    seg = lambda i: t[i] + (u - bp[i]) / (bp[i + 1] - bp[i]) * (t[i + 1] - t[i])  # noqa: E501,E731
    if extrap == 'clip' and u <= bp[0]:
        return t[0]
    for i in range(n - 1 if extrap == 'clip' else n - 2):
        if u < bp[i + 1]:
            return seg(i)
    return t[-1] if extrap == 'clip' else seg(n - 2)


def direct(u, n):
    return min(max(int(math.trunc(u)), 0), n - 1)


def main():
    n = int(round(STOP / H))
    ts = [k * H for k in range(n)] + [STOP]
    z3, z4 = table(BP3), table(BP4)
    us = [inputs(t) for t in ts]
    u1, u2, u3, u4 = (np.array(c) for c in zip(*us))
    far(u1, BP1 + BP2A + BP3[0] + BP4[0])
    far(u2, BP1 + BP2B + BP3[1] + BP4[1])
    far(u3, BP3[2] + BP4[2])
    far(u4, BP4[3])
    ix = [-1.503 + 1.3 * t for t in ts]
    jx = [sine(t, 3.0, 1.7, 2.03) for t in ts]
    far(ix, range(-2, 10))
    far(jx, range(-2, 10))
    wob = [0.2 * math.sin(0.9 * t) for t in ts]
    cols = []
    p1 = [prelookup(u, BP1, 'clip') for u in u1]
    p1x = [prelookup(u, BP1, 'linear') for u in u1]
    p2 = [prelookup(u, BP1, 'clip') for u in u2]
    cols += [('k1', [k for k, _ in p1]), ('f1', [f for _, f in p1]),
             ('k1x', [k for k, _ in p1x]), ('f1x', [f for _, f in p1x]),
             ('k1v', np.array([[k for k, _ in p1], [k for k, _ in p2]])),
             ('f1v', np.array([[f for _, f in p1], [f for _, f in p2]]))]
    zero = np.zeros(len(ts))
    ip1x = lambda u: lin1(u, BP1, TB1, 'linear')  # noqa: E731
    cols += [('y_ip1', [lin1(u, BP1, TB1, 'clip') for u in u1]),
             ('y_ip1x', [ip1x(u) for u in u1]),
             ('y_ip1v', np.array([[lin1(u, BP1, TB1, 'clip') for u in u1],
                                  [lin1(u, BP1, TB1, 'clip') for u in u2]])),
             ('dd1', zero), ('dd1x', zero),
             ('y_ip2', [multilinear([BP2A, BP2B], TB2, 'linear', [a, b])
                        for a, b in zip(u1, u2)]),
             ('dd2', zero),
             ('y_ip3', [multilinear(BP3, z3, 'clip', [a, b, c])
                        for a, b, c in zip(u1, u2, u3)]),
             ('dd3', zero),
             ('y_ip4', [multilinear(BP4, z4, 'linear', [a, b, c, d])
                        for a, b, c, d in zip(u1, u2, u3, u4)]),
             ('dd4', zero)]
    cols += [('y_dl1', [TB1[direct(i, 7)] for i in ix]),
             ('y_dl2', [TB2[direct(i, 6), direct(j, 5)]
                        for i, j in zip(ix, jx)]),
             ('y_dlc', np.array([TB2[:, direct(j, 5)] for j in jx]))]
    bpd = [np.asarray(BP1, float) + w for w in wob]
    cols += [('y_ld', [lin1(u, b, TB1, 'clip') for u, b in zip(u1, bpd)]),
             ('y_ldx', [lin1(u, b, TB1, 'linear') for u, b in zip(u1, bpd)]),
             ('y_ldv', np.array([[lin1(u, b, TB1, 'clip')
                                  for u, b in zip(u1, bpd)],
                                 [lin1(u, b, TB1, 'clip')
                                  for u, b in zip(u2, bpd)]]))]
    bad, tbad = [0, 1, 1, 0.5, 2, 4], [0, 1, 2, 3, 4, 5]
    far(u1, bad)
    cols += [('y_ldbad', [dynamic_scan(u, bad, tbad, 'clip') for u in u1]),
             ('y_ldbadx', [dynamic_scan(u, bad, tbad, 'linear') for u in u1])]
    cols += [('y_pc', ref1x('pchip', None, 'cubic', None, BP1, TB1, u1)),
             ('y_mk', np.array([ref1x('makima', None, 'constant', -1.0, BP1,
                                      TB1, u) for u in (u1, u2)]))]
    # area: RK4 of x' = ip1x(u1(t)), the stages at t, t + h/2, t + h
    x, area = 0.0, []
    for k, t in enumerate(ts):
        area.append(x)
        if k + 1 < len(ts):
            h = ts[k + 1] - t
            x += h / 6 * (ip1x(-1.503 + t) + 4 * ip1x(-1.503 + t + h / 2)
                          + ip1x(-1.503 + t + h))
    cols.append(('y_area', area))
    write_trace(os.path.join(HERE, 'lutmore.ref.csv'), ts, cols)


if __name__ == '__main__':
    main()
