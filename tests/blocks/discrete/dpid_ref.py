#!/usr/bin/python3
"""dpid_ref.py - the golden trace of dpid.xml (DiscretePID).

Computes the diagram's outputs independently of blockc, from the
block's difference equations in docs/blocks.md (Simulink's discrete PID
Controller, parallel form, forward-Euler integrator and filter) at its
hits t_n = 0.05 n, the outputs held between them, on the grid t_k =
0.01 k, 0 <= t <= 3:

    d(n) = N (D e(n) - xf(n)),  v(n) = P e(n) + xi(n) + d(n)
    y(n) = min(max(v(n), lower), upper)
    xf(n+1) = xf(n) + T d(n)
    xi(n+1) = xi(n) + T I e(n)        (no limits)
    xi(n+1) = xi(n)                   (clamping, while v > upper and
                                       I e > 0 or v < lower and I e < 0)
    xi(n+1) = xi(n) + T (I e(n) + Kb (y(n) - v(n)))   (backcalc)

with xi(0) = ic, xf(0) = 0.  The loop's plant 1/(s + 1) is stepped
exactly over each 0.01 s with its input held (x <- u + (x - u) e^-h).
Writes dpid_ref.csv.  Run with Debian's python3 (numpy):
/usr/bin/python3 dpid_ref.py
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)

H, T, STOP, EVERY = 0.01, 0.05, 3.0, 5
K = int(round(STOP / H))
TK = np.arange(K + 1) * H


class Pid:
    def __init__(self, P=1.0, I=1.0, D=0.0, N=100.0, ic=0.0,
                 upper=math.inf, lower=-math.inf, antiwindup="clamping",
                 Kb=1.0):
        self.P, self.I, self.D, self.N = P, I, D, N
        self.upper, self.lower, self.aw, self.Kb = upper, lower, antiwindup, Kb
        self.xi, self.xf = ic, 0.0
        self.clamped = 0

    def hit(self, e):
        d = self.N * (self.D * e - self.xf)
        v = self.P * e + self.xi + d
        y = min(max(v, self.lower), self.upper)
        ie = self.I * e
        if self.aw == "backcalc":
            self.xi = self.xi + T * (ie + self.Kb * (y - v))
        elif (v > self.upper and ie > 0) or (v < self.lower and ie < 0):
            self.clamped += 1
        else:
            self.xi = self.xi + T * ie
        self.xf = self.xf + T * d
        return y


def run():
    pids = {
        "dpid_default": Pid(),
        "dpid_full": Pid(P=2, D=0.5, N=10),
        "dpid_clamp": Pid(I=3, D=0.2, N=10, upper=0.8, lower=-0.8),
        "dpid_back": Pid(I=3, D=0.2, N=10, upper=0.8, lower=-0.8,
                         antiwindup="backcalc", Kb=2),
        "dpid_ic": Pid(P=0, I=2, ic=-1),
        "dpid_tun": Pid(P=1.5, I=0.5, D=0.1, N=5, upper=1),
    }
    loop = Pid(P=3, I=4, upper=2, lower=-2, antiwindup="backcalc")
    out = {name: np.zeros(K + 1) for name in list(pids) + ["dpid_loop", "plant"]}
    held = {name: 0.0 for name in out}
    x = 0.0
    for k in range(K + 1):
        t = TK[k]
        if k % EVERY == 0:
            e = math.sin(2 * t)
            for name, p in pids.items():
                held[name] = p.hit(e)
            held["dpid_loop"] = loop.hit(1.0 - x)
        for name in pids:
            out[name][k] = held[name]
        out["dpid_loop"][k] = held["dpid_loop"]
        out["plant"][k] = x
        u = held["dpid_loop"]
        x = u + (x - u) * math.exp(-H)
    # the limits and both anti-windups act: without them the traces differ
    assert pids["dpid_clamp"].clamped > 5
    assert np.max(np.abs(out["dpid_clamp"] - out["dpid_back"])) > 0.05
    assert np.max(out["dpid_loop"]) == 2.0
    return [(name + "_out", out[name]) for name in
            ["dpid_default", "dpid_full", "dpid_clamp", "dpid_back",
             "dpid_ic", "dpid_tun", "dpid_loop", "plant"]]


if __name__ == "__main__":
    refcsv.write_trace(os.path.join(HERE, "dpid_ref.csv"), TK, run())
