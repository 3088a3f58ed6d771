#!/usr/bin/python3
"""make_refs.py - the lookup-table tests' diagrams, table files and
reference traces, from NumPy and SciPy (Debian's python3-scipy, 1.10).

    /usr/bin/python3 tests/blocks/lookup/make_refs.py

writes, beside this script, for each test model NAME: NAME.xml (the
diagram: sources sweeping the inputs over every piece, the breakpoints
and beyond both ends of each table), NAME.ref.csv (its outputs at the
trace's times, computed here with SciPy, never with blockc), and the
CSV table files the diagrams name (data/).  It also writes the example
diagrams/lift_table.csv (see lift_cl below).  The references:

  flat          numpy searchsorted (1-D: interp1d kind='previous')
  nearest       interp1d kind='nearest-up' (ties go to the upper point)
  linear        numpy.interp / RegularGridInterpolator(method='linear',
                fill_value=None extrapolates linearly)
  spline        1-D CubicSpline(bc_type='not-a-knot'); 2-D FITPACK's
                RectBivariateSpline(kx=ky=3, s=0), whose interpolating
                knots are the not-a-knot ones; n-D
                RegularGridInterpolator(method='cubic')
  natural       CubicSpline(bc_type='natural'), tensor product by
                successive 1-D interpolation
  akima         Akima1DInterpolator

Clipping evaluates at the input clamped to the breakpoint range; linear
extrapolation continues each end piece's tangent, along every input
beyond its range (the tensor product of the 1-D extensions: for two
inputs f + fx dx + fy dy + fxy dx dy at the nearest corner).

Sources are evaluated as the generated code does (Ramp: initial + t,
Sine: bias + amplitude*sin(frequency*t) with the C library's sin, as
math.sin is), on the runtime's grid t_k = k*h, so every input is the
model's own bit for bit and the discontinuous methods can be compared
exactly; the script checks that no flat or nearest input lies within
1e-9 of a jump.
"""
import math
import os

import numpy as np
from scipy.interpolate import (Akima1DInterpolator, CubicSpline,
                               RectBivariateSpline, RegularGridInterpolator,
                               interp1d)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, '..', '..', '..'))


def grid(h, stop):
    n = int(round(stop / h))
    return [k * h for k in range(n)] + [stop]


def ramp(t, initial, slope=1.0):
    return initial + slope * (t - 0.0)


def sine(t, amplitude, frequency, bias):
    return bias + amplitude * math.sin(frequency * t + 0.0)


def num(v):
    return repr(float(v))


def mat(a):
    """A matrix literal of the expression language: rows by ';'."""
    a = np.atleast_2d(a)
    return '[' + '; '.join(' '.join(num(v) for v in row) for row in a) + ']'


def write_ref(name, times, cols):
    with open(os.path.join(HERE, name + '.ref.csv'), 'w') as f:
        f.write('time,' + ','.join(c for c, _ in cols) + '\n')
        for k, t in enumerate(times):
            f.write(repr(t) + ',' + ','.join(repr(float(v[k])) for _, v in cols)
                    + '\n')


def write(path, text):
    with open(path, 'w') as f:
        f.write(text)


# ---- 1-D references ----------------------------------------------------------

def ext1(f, df, u, lo, hi, extrap):
    """f at u, clipped or continued linearly beyond [lo, hi]."""
    if extrap == 'clip':
        return f(min(max(u, lo), hi))
    if u < lo:
        return f(lo) + df(lo) * (u - lo)
    if u > hi:
        return f(hi) + df(hi) * (u - hi)
    return f(u)


def ref1(x, y, interp, extrap, us):
    lo, hi = x[0], x[-1]
    if interp == 'flat':
        g = interp1d(x, y, kind='previous', bounds_error=False,
                     fill_value=(y[0], y[-1]))
        return [float(g(u)) for u in us]
    if interp == 'nearest':
        g = interp1d(x, y, kind='nearest-up', bounds_error=False,
                     fill_value=(y[0], y[-1]))
        return [float(g(min(max(u, lo), hi))) for u in us]
    if interp == 'linear':
        s = lambda a: (y[1] - y[0]) / (x[1] - x[0]) if a == lo else \
            (y[-1] - y[-2]) / (x[-1] - x[-2])
        return [ext1(lambda a: float(np.interp(a, x, y)), s, u, lo, hi, extrap)
                for u in us]
    if interp == 'akima':
        p = Akima1DInterpolator(x, y)
    else:
        p = CubicSpline(x, y, bc_type='not-a-knot' if interp == 'spline'
                        else 'natural')
    return [ext1(lambda a: float(p(a)), lambda a: float(p(a, 1)), u, lo, hi,
                 extrap) for u in us]


def jumps_far(x, interp, us):
    x = np.asarray(x)
    pts = x if interp == 'flat' else (x[1:] + x[:-1]) / 2
    d = min(abs(u - p) for u in us for p in pts)
    assert d > 1e-9, (interp, d)


# ---- tensor-product references ----------------------------------------------------

def tensor(bps, z, interp, extrap, u):
    """Successive 1-D interpolation (natural spline, or not-a-knot) with
    the 1-D extension: the tensor-product interpolant at point u."""
    z = np.asarray(z, dtype=float)
    for k in range(len(bps) - 1, -1, -1):
        x = bps[k]
        lo, hi = x[0], x[-1]
        vals = np.empty(z.shape[:-1])
        for idx in np.ndindex(*z.shape[:-1]):
            p = CubicSpline(x, z[idx], bc_type=interp)
            vals[idx] = ext1(lambda a: float(p(a)), lambda a: float(p(a, 1)),
                             u[k], lo, hi, extrap)
        z = vals
    return float(z)


def multilinear(bps, z, extrap, u):
    g = RegularGridInterpolator(tuple(bps), np.asarray(z), method='linear',
                                bounds_error=False, fill_value=None)
    if extrap == 'clip':
        u = [min(max(a, b[0]), b[-1]) for a, b in zip(u, bps)]
    return float(g([u])[0])


def gridpick(bps, z, interp, u):
    idx = []
    for a, x in zip(u, bps):
        x = np.asarray(x)
        a = min(max(a, x[0]), x[-1])
        if interp == 'flat':
            i = int(np.searchsorted(x, a, side='right')) - 1
        else:
            mids = (x[1:] + x[:-1]) / 2
            i = int(np.searchsorted(mids, a, side='right'))
        idx.append(i)
    return float(np.asarray(z)[tuple(idx)])


def bicubic(bp1, bp2, z, extrap, u1, u2):
    """Not-a-knot bicubic from FITPACK, clipped or tensor-extended."""
    s = RectBivariateSpline(bp1, bp2, z, kx=3, ky=3, s=0)
    c1 = min(max(u1, bp1[0]), bp1[-1])
    c2 = min(max(u2, bp2[0]), bp2[-1])
    v = float(s.ev(c1, c2))
    if extrap == 'clip':
        return v
    d1, d2 = u1 - c1, u2 - c2
    return (v + float(s.ev(c1, c2, dx=1)) * d1 + float(s.ev(c1, c2, dy=1)) * d2
            + float(s.ev(c1, c2, dx=1, dy=1)) * d1 * d2)


# ---- lut1d: every method on one table, a vector input -------------------------------

BP1 = [0, 0.5, 1.25, 2, 3, 3.5, 4]
TB1 = [0.2, 1.1, 0.4, 2.0, 1.5, 1.7, 0.3]
TB1B = [0, 0, 0, 1, 2, 2, 2]      # flat stretches: Akima's degenerate weights


def lut1d():
    h, stop = 0.01, 7.0
    ts = grid(h, stop)
    u = [ramp(t, -1.503) for t in ts]             # -1.503 .. 5.497
    v = [sine(t, 3.0, 1.3, 2.0) for t in ts]       # -1 .. 5
    cases = [('flat', 'clip'), ('nearest', 'clip'), ('linear', 'clip'),
             ('linear', 'linear'), ('spline', 'clip'), ('spline', 'linear'),
             ('natural', 'clip'), ('natural', 'linear'), ('akima', 'clip'),
             ('akima', 'linear')]
    blocks, lines, cols = [], [], []
    for interp, extrap in cases:
        nm = 'y_%s_%s' % (interp, extrap)
        if interp in ('flat', 'nearest'):
            jumps_far(BP1, interp, u)
        blocks.append('  <block type="Lookup1D" name="%s_f" bp="%s" table="%s" '
                      'interp="%s" extrap="%s"/>\n  <block type="Outport" '
                      'name="%s"/>' % (nm, mat(BP1), mat(TB1), interp, extrap,
                                       nm))
        lines.append('  <line from="u" to="%s_f"/>\n  <line from="%s_f" '
                     'to="%s"/>' % (nm, nm, nm))
        cols.append((nm, ref1(BP1, TB1, interp, extrap, u)))
    blocks.append('  <block type="Lookup1D" name="y_akima2_f" bp="%s" '
                  'table="%s" interp="akima"/>\n  <block type="Outport" '
                  'name="y_akima2"/>' % (mat(BP1), mat(TB1B)))
    lines.append('  <line from="u" to="y_akima2_f"/>\n  <line from="y_akima2_f" '
                 'to="y_akima2"/>')
    cols.append(('y_akima2', ref1(BP1, TB1B, 'akima', 'clip', u)))
    # a vector input: [u; v] through one spline table, elementwise
    blocks.append('  <block type="Mux" name="uv"/>\n  <block type="Lookup1D" '
                  'name="y_vec_f" bp="%s" table="%s" interp="spline" '
                  'extrap="linear"/>\n  <block type="Outport" name="y_vec"/>'
                  % (mat(BP1), mat(TB1)))
    lines.append('  <line from="u" to="uv:1"/>\n  <line from="v" to="uv:2"/>\n'
                 '  <line from="uv" to="y_vec_f"/>\n  <line from="y_vec_f" '
                 'to="y_vec"/>')
    cols.append(('y_vec[1]', ref1(BP1, TB1, 'spline', 'linear', u)))
    cols.append(('y_vec[2]', ref1(BP1, TB1, 'spline', 'linear', v)))
    write(os.path.join(HERE, 'lut1d.xml'), '''<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by make_refs.py: every interpolation and extrapolation of a
     Lookup1D over one non-uniform table, u swept from beyond the first
     breakpoint to beyond the last; and a vector input. -->
<diagram name="lut1d">
  <solver method="rk4" step="0.01" stop="7"/>
  <block type="Ramp" name="u" slope="1" start="0" initial="-1.503"/>
  <block type="Sine" name="v" amplitude="3" frequency="1.3" bias="2"/>
%s
%s
</diagram>
''' % ('\n'.join(blocks), '\n'.join(lines)))
    write_ref('lut1d', ts, cols)


# ---- lut2d -----------------------------------------------------------------------

BP2A = [-1, 0, 0.7, 1.5, 2.5, 4]
BP2B = [0, 1, 1.8, 3, 4.2]
TB2 = np.array([[round(math.sin(x) * math.cos(0.7 * y) + 0.1 * x * y, 4)
                 for y in BP2B] for x in BP2A])


def lut2d():
    h, stop = 0.01, 7.0
    ts = grid(h, stop)
    u1 = [ramp(t, -2.003) for t in ts]            # -2.003 .. 4.997
    u2 = [sine(t, 3.0, 2.3, 2.1) for t in ts]      # -0.9 .. 5.1
    u3 = [sine(t, 1.0, 0.9, 1.0) for t in ts]      # second element of u1
    cases = [('flat', 'clip'), ('nearest', 'clip'), ('linear', 'clip'),
             ('linear', 'linear'), ('spline', 'clip'), ('spline', 'linear'),
             ('natural', 'clip'), ('natural', 'linear')]
    blocks, lines, cols = [], [], []
    for interp, extrap in cases:
        nm = 'z_%s_%s' % (interp, extrap)
        if interp in ('flat', 'nearest'):
            jumps_far(BP2A, interp, u1)
            jumps_far(BP2B, interp, u2)
        blocks.append('  <block type="Lookup2D" name="%s_f" bp1="%s" bp2="%s"\n'
                      '         table="%s"\n         interp="%s" extrap="%s"/>\n'
                      '  <block type="Outport" name="%s"/>'
                      % (nm, mat(BP2A), mat(BP2B), mat(TB2), interp, extrap, nm))
        lines.append('  <line from="u1" to="%s_f:1"/>\n  <line from="u2" '
                     'to="%s_f:2"/>\n  <line from="%s_f" to="%s"/>'
                     % (nm, nm, nm, nm))
        if interp in ('flat', 'nearest'):
            r = [gridpick([BP2A, BP2B], TB2, interp, [a, b])
                 for a, b in zip(u1, u2)]
        elif interp == 'linear':
            r = [multilinear([BP2A, BP2B], TB2, extrap, [a, b])
                 for a, b in zip(u1, u2)]
        elif interp == 'spline':
            r = [bicubic(BP2A, BP2B, TB2, extrap, a, b) for a, b in zip(u1, u2)]
        else:
            r = [tensor([BP2A, BP2B], TB2, 'natural', extrap, [a, b])
                 for a, b in zip(u1, u2)]
        cols.append((nm, r))
    # vector u1 = [u1; u3] against scalar u2: scalar expansion
    blocks.append('  <block type="Mux" name="uv"/>\n  <block type="Lookup2D" '
                  'name="z_vec_f" bp1="%s" bp2="%s"\n         table="%s"\n'
                  '         interp="spline"/>\n  <block type="Outport" '
                  'name="z_vec"/>' % (mat(BP2A), mat(BP2B), mat(TB2)))
    lines.append('  <line from="u1" to="uv:1"/>\n  <line from="u3" to="uv:2"/>\n'
                 '  <line from="uv" to="z_vec_f:1"/>\n  <line from="u2" '
                 'to="z_vec_f:2"/>\n  <line from="z_vec_f" to="z_vec"/>')
    cols.append(('z_vec[1]', [bicubic(BP2A, BP2B, TB2, 'clip', a, b)
                              for a, b in zip(u1, u2)]))
    cols.append(('z_vec[2]', [bicubic(BP2A, BP2B, TB2, 'clip', a, b)
                              for a, b in zip(u3, u2)]))
    write(os.path.join(HERE, 'lut2d.xml'), '''<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by make_refs.py: each method of a Lookup2D on one 6 x 5
     table, u1 a ramp and u2 a sine that both leave the table on each
     side; and a vector u1 with a scalar u2. -->
<diagram name="lut2d">
  <solver method="rk4" step="0.01" stop="7"/>
  <block type="Ramp" name="u1" slope="1" start="0" initial="-2.003"/>
  <block type="Sine" name="u2" amplitude="3" frequency="2.3" bias="2.1"/>
  <block type="Sine" name="u3" amplitude="1" frequency="0.9" bias="1"/>
%s
%s
</diagram>
''' % ('\n'.join(blocks), '\n'.join(lines)))
    write_ref('lut2d', ts, cols)


# ---- lutnd: three and four inputs -------------------------------------------------------

BP3 = [[0, 1, 2, 3.5], [-1, 0, 1, 2], [0, 0.5, 1, 2, 3]]
BP4 = [[0, 1, 2], [-1, 0, 1.5], [0, 1, 2], [0, 2, 3]]


def fn(*x):
    return round(math.sin(x[0]) + math.cos(0.6 * x[1]) * (1 + 0.2 * x[0])
                 + 0.3 * sum((k + 1) * 0.1 * v * v for k, v in enumerate(x[2:])),
                 4)


def table(bps):
    z = np.empty([len(b) for b in bps])
    for idx in np.ndindex(*z.shape):
        z[idx] = fn(*[bps[k][i] for k, i in enumerate(idx)])
    return z


def lutnd():
    h, stop = 0.01, 6.0
    ts = grid(h, stop)
    us = [[ramp(t, -1.003) for t in ts],           # -1 .. 5
          [sine(t, 2.0, 1.7, 0.513) for t in ts],   # -1.5 .. 2.5
          [sine(t, 2.0, 1.1, 1.507) for t in ts],   # -0.5 .. 3.5
          [sine(t, 2.0, 0.7, 1.493) for t in ts]]
    z3, z4 = table(BP3), table(BP4)
    blocks, lines, cols = [], [], []

    def block(nm, bps, z, interp, extrap):
        d = len(bps)
        bp = ' '.join('bp%d="%s"' % (k + 1, mat(b)) for k, b in enumerate(bps))
        blocks.append('  <block type="LookupND" name="%s_f" dims="%d" %s\n'
                      '         table="%s"\n         interp="%s" extrap="%s"/>\n'
                      '  <block type="Outport" name="%s"/>'
                      % (nm, d, bp, mat(z.reshape(-1, z.shape[-1])), interp,
                         extrap, nm))
        for k in range(d):
            lines.append('  <line from="u%d" to="%s_f:%d"/>' % (k + 1, nm, k + 1))
        lines.append('  <line from="%s_f" to="%s"/>' % (nm, nm))

    pts3 = list(zip(*us[:3]))
    pts4 = list(zip(*us))
    for interp, extrap in [('linear', 'clip'), ('linear', 'linear'),
                           ('nearest', 'clip'), ('flat', 'clip')]:
        nm = 'w3_%s_%s' % (interp, extrap)
        block(nm, BP3, z3, interp, extrap)
        if interp == 'linear':
            cols.append((nm, [multilinear(BP3, z3, extrap, p) for p in pts3]))
        else:
            for k in range(3):
                jumps_far(BP3[k], interp, us[k])
            cols.append((nm, [gridpick(BP3, z3, interp, p) for p in pts3]))
    # not-a-knot tricubic: RegularGridInterpolator 'cubic' at clipped points
    block('w3_spline_clip', BP3, z3, 'spline', 'clip')
    rgi = RegularGridInterpolator(tuple(BP3), z3, method='cubic')
    cols.append(('w3_spline_clip', [
        float(rgi([[min(max(a, b[0]), b[-1]) for a, b in zip(p, BP3)]])[0])
        for p in pts3]))
    block('w3_natural_linear', BP3, z3, 'natural', 'linear')
    cols.append(('w3_natural_linear', [tensor(BP3, z3, 'natural', 'linear', p)
                                       for p in pts3]))
    block('w4_linear_linear', BP4, z4, 'linear', 'linear')
    cols.append(('w4_linear_linear', [multilinear(BP4, z4, 'linear', p)
                                      for p in pts4]))
    block('w4_spline_linear', BP4, z4, 'spline', 'linear')
    cols.append(('w4_spline_linear', [tensor(BP4, z4, 'not-a-knot', 'linear', p)
                                      for p in pts4]))
    write(os.path.join(HERE, 'lutnd.xml'), '''<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by make_refs.py: LookupND with three inputs (4 x 4 x 5) and
     four (3 x 3 x 3 x 3), linear, nearest, flat and tensor-product
     splines, each input leaving its range on both sides. -->
<diagram name="lutnd">
  <solver method="rk4" step="0.01" stop="6"/>
  <block type="Ramp" name="u1" slope="1" start="0" initial="-1.003"/>
  <block type="Sine" name="u2" amplitude="2" frequency="1.7" bias="0.513"/>
  <block type="Sine" name="u3" amplitude="2" frequency="1.1" bias="1.507"/>
  <block type="Sine" name="u4" amplitude="2" frequency="0.7" bias="1.493"/>
%s
%s
</diagram>
''' % ('\n'.join(blocks), '\n'.join(lines)))
    write_ref('lutnd', ts, cols)


# ---- lutcsv: the same tables from files ------------------------------------------------------

def lutcsv():
    h, stop = 0.01, 7.0
    ts = grid(h, stop)
    u1 = [ramp(t, -2.003) for t in ts]
    u2 = [sine(t, 3.0, 2.3, 2.1) for t in ts]
    os.makedirs(os.path.join(HERE, 'data'), exist_ok=True)
    with open(os.path.join(HERE, 'data', 'curve.csv'), 'w') as f:
        f.write('# a Lookup1D table: breakpoint, value\nu,y\n')
        for x, y in zip(BP1, TB1):
            f.write('%s, %s\n' % (num(x), num(y)))
    with open(os.path.join(HERE, 'data', 'surface.csv'), 'w') as f:
        f.write('# a Lookup2D table: bp2 across the top, bp1 down the left\n')
        f.write('u1\\u2,' + ','.join(num(y) for y in BP2B) + '\n')
        for x, row in zip(BP2A, TB2):
            f.write(num(x) + ',' + ','.join(num(v) for v in row) + '\n')
        f.write('\n')
    with open(os.path.join(HERE, 'data', 'grid.csv'), 'w') as f:
        f.write('u1,u2,y\n')
        for i, x in enumerate(BP2A):
            for j, y in enumerate(BP2B):
                f.write('%s,%s,%s\n' % (num(x), num(y), num(TB2[i, j])))
    cols = [('c_akima', ref1(BP1, TB1, 'akima', 'linear', u1)),
            ('s_spline', [bicubic(BP2A, BP2B, TB2, 'linear', a, b)
                          for a, b in zip(u1, u2)]),
            ('g_linear', [multilinear([BP2A, BP2B], TB2, 'clip', [a, b])
                          for a, b in zip(u1, u2)])]
    write_ref('lutcsv', ts, cols)


# ---- the example: a lift coefficient over angle of attack and flap ----------------------------

ALPHA = list(range(-10, 44))             # degrees: 54 angles of attack
FLAP = [0, 1, 5, 10, 20, 25, 30]         # degrees: 7 flap settings


def lift_cl(alpha, flap):
    """Made-up, smooth and plausible: a lift slope of 0.1 per degree
    from zero lift at -2 deg, raised by the flaps, up to a rounded stall
    (CLmax growing with flap, stall angle falling), then decaying toward
    a flat plate's 0.9 sin(2 alpha).  Not data of any aircraft."""
    dcl = 1.3 * math.sin(math.radians(flap) * 2.5) if flap < 36 else 1.3
    a = math.radians(alpha)
    attached = 0.1 * (alpha + 2.0) + dcl
    stall = 15.0 - 0.12 * flap
    clmax = 1.45 + 0.75 * dcl
    # a smooth minimum of the linear lift and CLmax, then the decay
    soft = 0.12
    lin = attached - soft * math.log1p(math.exp((attached - clmax) / soft))
    sep = 1.0 / (1.0 + math.exp(-(alpha - stall - 2.0) / 2.5))
    plate = 0.9 * math.sin(2 * a) + 0.2 * dcl
    return round((1 - sep) * lin + sep * plate, 5)


def lift_table():
    with open(os.path.join(ROOT, 'diagrams', 'lift_table.csv'), 'w') as f:
        f.write('# Lift coefficient CL over angle of attack (rows, deg) and\n'
                '# effective flap deflection (columns, deg): made up by\n'
                '# tests/blocks/lookup/make_refs.py (lift_cl), smooth and\n'
                '# plausible, in the shape of the seed paper\'s Boeing table\n'
                '# (54 angles of attack x 7 flap settings).  Not real data.\n')
        f.write('alpha\\flap,' + ','.join(str(v) for v in FLAP) + '\n')
        for a in ALPHA:
            f.write(str(a) + ',' + ','.join(num(lift_cl(a, fl)) for fl in FLAP)
                    + '\n')
    z = np.array([[lift_cl(a, fl) for fl in FLAP] for a in ALPHA])
    h, stop = 0.01, 20.0
    ts = grid(h, stop)
    alpha = [ramp(t, -12.003, 2.85) for t in ts]   # -12 .. 45 deg
    flap = [sine(t, 17.0, 0.9, 15.0) for t in ts]  # -2 .. 32 deg
    cols = [('CL', [bicubic(np.array(ALPHA, float), np.array(FLAP, float), z,
                            'clip', a, b) for a, b in zip(alpha, flap)])]
    with open(os.path.join(HERE, 'lift_table.ref.csv'), 'w') as f:
        f.write('time,alpha_deg,flap_deg,CL\n')
        for k, t in enumerate(ts):
            f.write('%r,%r,%r,%r\n' % (t, alpha[k], flap[k], cols[0][1][k]))


if __name__ == '__main__':
    lut1d()
    lut2d()
    lutnd()
    lutcsv()
    lift_table()
