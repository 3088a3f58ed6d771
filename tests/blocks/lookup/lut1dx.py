#!/usr/bin/python3
"""lut1dx.py - the diagram lut1dx.xml and its reference trace
lut1dx.ref.csv: Lookup1D's pchip and makima interpolation, the spline's
ends (clamped, natural, periodic) and the extrapolations cubic, constant and nan,
on make_refs.py's table, u swept from beyond the first breakpoint to
beyond the last.  From NumPy and SciPy, never from blockc:

    /usr/bin/python3 tests/blocks/lookup/lut1dx.py

  pchip          scipy.interpolate.PchipInterpolator
  makima         Debian's SciPy is 1.10, and Akima1DInterpolator takes
                 method='makima' from 1.13 only, so makima_slopes below
                 writes the modified Akima slopes (Moler 2019) in NumPy
                 from the formula, and CubicHermiteSpline interpolates
                 with them; it checks that with the weights unmodified
                 the same code is Akima1DInterpolator (to 1e-13)
  spline ends    CubicSpline(bc_type='clamped' / 'natural' / 'periodic')
  cubic          each of them with extrapolate=True (the end pieces
                 continued: MATLAB interp1's 'spline' and 'pchip')
  constant, nan  numpy.interp inside [bp(1), bp(end)], the fill value
                 outside; nan through a RelationalOperator u ~= u (1
                 where NaN), since a trace holds finite values only

The inputs are the model's own bit for bit (make_refs.py's grid and
Ramp).  Then `blockc fmt tests/blocks/lookup/lut1dx.xml` puts the
diagram in canonical form (layout only).
"""
import os

import numpy as np
from scipy.interpolate import (Akima1DInterpolator, CubicHermiteSpline,
                               CubicSpline, PchipInterpolator)

from make_refs import BP1, HERE, TB1, TB1B, ext1, grid, mat, ramp, write, \
    write_ref


def makima_slopes(x, y, modified=True):
    """Akima's slopes, with Moler's modified weights when modified:
    the secants m, two more at each end extrapolated linearly, then at
    each breakpoint (w1 m(i-1) + w2 m(i)) / (w1 + w2), w1 = |m(i+1) -
    m(i)| (+ |m(i+1) + m(i)|/2), w2 = |m(i-1) - m(i-2)| (+ |m(i-1) +
    m(i-2)|/2), the mean of m(i-1) and m(i) where both vanish."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    m = np.diff(y) / np.diff(x)
    m = np.concatenate([[3 * m[0] - 2 * m[1], 2 * m[0] - m[1]], m,
                        [2 * m[-1] - m[-2], 3 * m[-1] - 2 * m[-2]]])
    dm = np.abs(np.diff(m))
    w = dm + 0.5 * np.abs(m[1:] + m[:-1]) if modified else dm
    w1, w2 = w[2:], w[:-2]
    big = np.max(w1 + w2)
    s = 0.5 * (m[3:] + m[:-3])
    ok = w1 + w2 > 1e-9 * big
    with np.errstate(invalid='ignore'):
        s[ok] = ((w1 * m[1:-2] + w2 * m[2:-1]) / (w1 + w2))[ok]
    return s


def interpolant(interp, ends, x, y):
    if interp == 'pchip':
        return PchipInterpolator(x, y)
    if interp == 'makima':
        return CubicHermiteSpline(x, y, makima_slopes(x, y))
    # extrapolate=True: the end pieces (periodic ends would otherwise
    # extrapolate periodically)
    return CubicSpline(x, y, bc_type={'notaknot': 'not-a-knot'}.get(ends,
                                                                      ends),
                       extrapolate=True)


def ref(interp, ends, extrap, fill, x, y, us):
    lo, hi = x[0], x[-1]
    if interp == 'linear':
        p = lambda a, nu=0: np.interp(a, x, y)  # noqa: E731
    else:
        p = interpolant(interp, ends, x, y)
    out = []
    for u in us:
        if extrap == 'cubic':
            out.append(float(p(u)))
        elif extrap in ('constant', 'nan'):
            v = fill if u < lo or u > hi else float(p(u))
            if extrap == 'nan':   # the flag u ~= u
                v = 1.0 if v != v else 0.0
            out.append(v)
        else:
            out.append(ext1(lambda a: float(p(a)), lambda a: float(p(a, 1)),
                            u, lo, hi, extrap))
    return out


TBP = [0.2, 1.1, 0.4, 2.0, 1.5, 1.7, 0.2]   # periodic: first = last
TBP3 = [1.0, -0.5, 1.0]                      # with BP3P: 3 points
BP3P = [0, 1.5, 4]


CASES = [  # name, table, interp, ends, extrap, fill
    ('pchip_clip', TB1, 'pchip', None, 'clip', None),
    ('pchip_linear', TB1, 'pchip', None, 'linear', None),
    ('pchip_cubic', TB1, 'pchip', None, 'cubic', None),
    ('pchip_flat', TB1B, 'pchip', None, 'clip', None),
    ('makima_clip', TB1, 'makima', None, 'clip', None),
    ('makima_linear', TB1, 'makima', None, 'linear', None),
    ('makima_cubic', TB1, 'makima', None, 'cubic', None),
    ('makima_flat', TB1B, 'makima', None, 'clip', None),
    ('spline_cubic', TB1, 'spline', 'notaknot', 'cubic', None),
    ('clamped_clip', TB1, 'spline', 'clamped', 'clip', None),
    ('clamped_linear', TB1, 'spline', 'clamped', 'linear', None),
    ('clamped_cubic', TB1, 'spline', 'clamped', 'cubic', None),
    ('ends_natural_cubic', TB1, 'spline', 'natural', 'cubic', None),
    ('periodic_clip', TBP, 'spline', 'periodic', 'clip', None),
    ('periodic_cubic', TBP, 'spline', 'periodic', 'cubic', None),
    ('periodic3', TBP3, 'spline', 'periodic', 'clip', None),
    ('linear_constant', TB1, 'linear', None, 'constant', -2.5),
    ('pchip_constant', TB1, 'pchip', None, 'constant', 7.0),
    ('spline_nan', TB1, 'spline', 'notaknot', 'nan', float('nan')),
]


def main():
    # the hand-written makima is Akima1DInterpolator without Moler's terms
    xs = np.linspace(-0.5, 4.5, 1001)
    for y in (TB1, TB1B):
        a = Akima1DInterpolator(BP1, y)
        h = CubicHermiteSpline(BP1, y, makima_slopes(BP1, y, modified=False))
        xc = np.clip(xs, BP1[0], BP1[-1])
        assert np.max(np.abs(a(xc) - h(xc))) < 1e-13
    h, stop = 0.01, 7.0
    ts = grid(h, stop)
    u = [ramp(t, -1.503) for t in ts]
    blocks, lines, cols = [], [], []
    for nm, tb, interp, ends, extrap, fill in CASES:
        bp = BP3P if nm == 'periodic3' else BP1
        attrs = 'interp="%s"' % interp
        if ends and ends != 'notaknot':
            attrs += ' ends="%s"' % ends
        attrs += ' extrap="%s"' % extrap
        if extrap == 'constant':
            attrs += ' fill="%r"' % fill
        blocks.append('  <block type="Lookup1D" name="%s_f" bp="%s" table="%s"'
                      ' %s/>' % (nm, mat(bp), mat(tb), attrs))
        src = nm + '_f'
        if extrap == 'nan':
            blocks.append('  <block type="RelationalOperator" name="%s_isnan" '
                          'operator="~="/>' % nm)
            lines.append('  <line from="%s_f" to="%s_isnan:1"/>\n  <line '
                         'from="%s_f" to="%s_isnan:2"/>' % (nm, nm, nm, nm))
            src = nm + '_isnan'
        blocks.append('  <block type="Outport" name="y_%s"/>' % nm)
        lines.append('  <line from="u" to="%s_f"/>\n  <line from="%s" '
                     'to="y_%s"/>' % (nm, src, nm))
        cols.append(('y_' + nm, ref(interp, ends, extrap, fill, bp, tb, u)))
    write(os.path.join(HERE, 'lut1dx.xml'), '''<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by lut1dx.py: Lookup1D's pchip and makima, the spline's
     ends and the extrapolations cubic, constant and nan, u swept from
     beyond the first breakpoint to beyond the last. -->
<diagram name="lut1dx">
  <solver method="rk4" step="0.01" stop="7"/>
  <block type="Ramp" name="u" slope="1" start="0" initial="-1.503"/>
%s
%s
</diagram>
''' % ('\n'.join(blocks), '\n'.join(lines)))
    write_ref('lut1dx', ts, cols)


if __name__ == '__main__':
    main()
