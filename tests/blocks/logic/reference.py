#!/usr/bin/python3
"""Reference trace of the golden test of blocks_logic.c's blocks.

    /usr/bin/python3 tests/blocks/logic/reference.py

writes logic.csv beside this script: the outputs of logic.xml on its grid
t_k = k/64, computed here with NumPy (Debian 12's python3-numpy) from the
block definitions in docs/blocks.md, not from anything blockc generates.
The CSV is checked in; rerun this script only when the diagram or a
definition changes, and say so in the commit.

The detectors, HitCrossing and Backlash are stepped here over the grid,
one major step at a time: the output from the input now and the memory
(the input, or for Backlash the output, of the step before), then the
memory.  Their inputs are the Ramps and RepeatingSequences of the diagram
evaluated on the grid with np.interp; every edge the test is about lies
on the grid.  Every value is exact in binary, so the trace agrees to the
bit.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)
N = 256
T = np.arange(N + 1) / 64.0


def repseq(times, values):
    return np.interp(np.mod(T, times[-1]), times, values)


def stepped(u, ic, f):
    """Per step k: f(u_k, p) with p the input of step k-1, ic at k = 0."""
    p = np.broadcast_to(np.asarray(ic, dtype=float), u[0].shape).copy()
    out = []
    for uk in u:
        out.append(f(uk, p))
        p = uk
    return np.array(out)


def detect_rise(u, ic=0.0):
    return stepped(u, ic, lambda v, p: ((v > 0) & ~(p > 0)).astype(float))


def detect_fall(u, ic=0.0):
    return stepped(u, ic, lambda v, p: ((v < 0) & ~(p < 0)).astype(float))


def detect_change(u, ic=0.0):
    return stepped(u, ic, lambda v, p: (v != p).astype(float))


def hit(u, offset, direction):
    up = lambda v, p: (p < offset) & (v >= offset)
    down = lambda v, p: (p > offset) & (v <= offset)
    f = {"rising": up, "falling": down,
         "either": lambda v, p: up(v, p) | down(v, p)}[direction]
    out = stepped(u, 0.0, lambda v, p: f(v, p).astype(float))
    out[0] = 0                  # no crossing at the first step
    return out


def backlash(u, width, ic=0.0):
    y = np.broadcast_to(np.asarray(ic, dtype=float), u[0].shape).copy()
    out = []
    h = 0.5 * width
    for v in u:
        y = np.where(v > y + h, v - h, np.where(v < y - h, v + h, y))
        out.append(y)
    return np.array(out)


def cvf(u, offset, gain):
    return np.where(u > 0, gain * u + offset,
                    np.where(u < 0, gain * u - offset, u))


def satdyn(up, u, lo):
    return np.minimum(np.maximum(u, lo), up)   # fmin(fmax(u, lo), up)


def dzdyn(up, u, lo):
    return np.where(u > up, u - up, np.where(u >= lo, 0.0, u - lo))


def running(u, reset, ic, f):
    """function(u, reset ? ic : p), p the output of the step before."""
    ic = np.broadcast_to(np.asarray(ic, dtype=float), u[0].shape)
    p = ic.copy()
    out = []
    for uk, rk in zip(u, reset):
        p = f(uk, np.where(rk != 0, ic, p))
        out.append(p)
    return np.array(out)


def itdyn(up, u, lo, lo_open=False, hi_open=False):
    a = (u > lo) if lo_open else (u >= lo)
    b = (u < up) if hi_open else (u <= up)
    return (a & b).astype(float)


def cols():
    off = 0.5
    x = T - 2
    z = 0.5 - 0.5 * T
    tri = repseq([0, 1, 2], [-1, 1, -1])
    stairs = repseq([0, 1, 1, 2, 2, 3], [0, 0, 1, 1, -1, -1])
    assert stairs[64] == 1 and stairs[128] == -1 and stairs[192] == 0
    xt = np.stack([x, tri], axis=1)           # rows: steps
    bl = backlash(tri, 0.5)
    up = 1.5 - 0.5 * T
    lo = -0.25
    upv = np.array([1.0, 0.5])
    rst = (T >= 2.5).astype(float)      # the Step at 2.5, compared == 1
    c = [
        ("rise_tri_out", detect_rise(tri)),
        ("rise_stairs_out", detect_rise(stairs)),
        ("rise_z0_out", detect_rise(z)),
        ("rise_z1_out", detect_rise(z, 1.0)),
        ("rise_vec_out", detect_rise(xt)),
        ("fall_tri_out", detect_fall(tri)),
        ("fall_stairs_out", detect_fall(stairs)),
        ("fall_x_out", detect_fall(x, -1.0)),
        ("fall_vec_out", detect_fall(xt, [0.0, -1.0])),
        ("chg_stairs_out", detect_change(stairs)),
        ("chg_z_out", detect_change(z, 0.5)),
        ("chg_vec_out", detect_change(xt)),
        ("hc_x_out", hit(x, 0.0, "either")),
        ("hc_up_out", hit(tri, 0.5, "rising")),
        ("hc_down_out", hit(tri, 0.5, "falling")),
        ("hc_either_out", hit(tri, 0.0, "either")),
        ("hc_peak_out", hit(tri, 1.0, "rising")),
        ("hc_vec_out", hit(xt, -0.5, "either")),
        ("hc_tun_out", hit(tri, off, "falling")),
        ("bl_out", bl),
        ("bl_default_out", backlash(x, 1.0)),
        ("bl_vec_out", backlash(xt, 1.5, [-1.0, 0.25])),
        ("bl_zero_out", backlash(tri, 0.0)),
        ("bl_tun_out", backlash(tri, off)),
        ("cvf_x_out", cvf(x, 1.0, 2.0)),
        ("cvf_default_out", cvf(tri, 1.0, 1.0)),
        ("cvf_vec_out", cvf(xt, np.array([1.0, 0.5]), np.array([0.5, 3.0]))),
        ("cvf_widen_out", cvf(z[:, None], np.array([0.25, 0.5, 0.75]), 0.0)),
        ("satd_out", satdyn(up, tri, lo)),
        ("satd_vec_out", satdyn(upv, xt, lo)),
        ("dzd_out", dzdyn(up, tri, lo)),
        ("dzd_vec_out", dzdyn(upv, xt, lo)),
        ("mmr_max_out", running(tri, rst, 0.0, np.fmax)),
        ("mmr_min_out", running(tri, stairs, 0.5, np.fmin)),
        ("mmr_vec_out", running(xt, rst, [-3.0, 0.0], np.fmax)),
        ("itd_out", itdyn(up, tri, lo)),
        ("itd_open_out", itdyn(up, tri, lo, True, True)),
        ("itd_vec_out", itdyn(upv, xt, lo, False, True)),
        # held over each step: h times the sum of the samples before
        ("int_bl_out", np.concatenate([[0.0], np.cumsum(bl[:-1])]) / 64),
    ]
    assert hit(x, 0.0, "either")[128] == 1          # x reaches 0 at t = 2
    return c


def write(name, columns):
    refcsv.write_trace(os.path.join(HERE, name + ".csv"), T, columns)


if __name__ == "__main__":
    write("logic", cols())
