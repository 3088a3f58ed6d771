#!/usr/bin/python3
"""Reference traces of the golden tests of blocks_sources.c's blocks.

    /usr/bin/python3 tests/blocks/sources/reference.py

writes sources_time.csv and sources_discrete.csv beside this script: the
outputs of the diagrams of the same names on their grid t_k = k/64,
computed here with NumPy and SciPy (Debian 12's python3-numpy and
python3-scipy) from the block definitions in docs/blocks.md, not from
anything blockc generates.  The CSVs are checked in; rerun this script
only when a diagram or a definition changes, and say so in the commit.

- Chirp: scipy.signal.chirp, method 'linear', phi = -90 (its cosine made
  the sine that the block's definition states).
- RepeatingSequence: np.interp over one period of the points, at
  np.mod(t, period); the jump of a repeated time takes the later value.
- SignalGenerator: the sine from np.sin; the square and sawtooth in Hz
  decided in exact rationals (Fraction) on the grid, so that the edges
  the grid meets (the square's at t = 2 and 4) are exact, and in rad/s
  from scipy.signal.square and sawtooth (no edge on the grid).
- Counter, DigitalClock: the sample hits counted here, k >= M and
  (k - M) mod N = 0 for a period N h and offset M h; before the first
  hit, what the initial memory gives (docs/blocks.md, "Before the first
  hit"): a count of 0, the first draw, the DigitalClock's t = 0.
- RandomNumber, UniformRandomNumber, BandLimitedWhiteNoise: SplitMix64
  in Python integers
  (mod 2^64) and Box-Muller in NumPy doubles, as docs/blocks.md and
  runtime/brt_random.h state the algorithm: draw n of seed s uses
  uniforms k = 2n+1 and 2n+2, u_k = (mix(s + k*0x9E3779B97F4A7C15) >> 11)
  * 2^-53, g = sqrt(-2 log(1 - u_2n+1)) cos(2 pi u_2n+2); the uniform
  draw n is u_(n+1).
"""
import os
import sys
from fractions import Fraction as F

import numpy as np
import scipy.signal

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import refcsv  # noqa: E402  (tests/blocks/refcsv.py)
H = F(1, 64)
N = 256                        # stop 4 s
K = np.arange(N + 1)
T = K / 64.0


def write(name, cols):
    refcsv.write_trace(os.path.join(HERE, name + ".csv"), T, cols)


def chirp(f0, t1, f1):
    return scipy.signal.chirp(T, f0, t1, f1, method="linear", phi=-90)


def repseq(times, values):
    period = times[-1]
    tau = np.mod(T, period)
    return np.interp(tau, times, values)


def frac(p):
    return p - (p.numerator // p.denominator)


def square_hz(a, f):
    return np.array([a if frac(F(f) * k * H) < F(1, 2) else -a for k in K])


def saw_hz(a, f):
    return np.array([a * float(2 * frac(F(f) * k * H) - 1) for k in K])


def sources_time():
    k = 0.75
    rs = repseq([0, 2], [0, 2])
    jump = repseq([0, 0.5, 0.5, 1.5], [1, 1, -1, -1])
    assert jump[32] == -1 and jump[31] == 1     # t = 0.5: the later value
    cols = [
        ("ch_default_out", chirp(0.1, 100, 1)),
        ("ch_fast_out", chirp(0.5, 2, 3)),
        ("ch_down_out", chirp(2, 4, 0.25)),
        ("rs_default_out", rs),
        ("rs_jump_out", jump),
        ("rs_dec_out", repseq([0, 0.3, 1], [2, -1, 0.5])),
        ("rs_end_out", repseq([0, 1, 1], [0, 2, -1])),
        ("rs_tun_out", repseq([0, 1, 2], [0, k, 0])),
        ("sg_default_out", np.sin(T)),
        ("sg_sine_hz_out", 2 * np.sin(2 * np.pi * 0.75 * T)),
        ("sg_square_hz_out", square_hz(1, 1.25)),
        ("sg_saw_hz_out", saw_hz(3, 0.5)),
        ("sg_square_out", 0.5 * scipy.signal.square(3 * T)),
        ("sg_saw_out", scipy.signal.sawtooth(5 * T)),
        ("sg_tun_out", saw_hz(k, 1)),
        # integral of rs_tun, the triangle of peak k at 1 and period 2:
        # k per period, k tau^2/2 up to tau = 1, k - k (2 - tau)^2/2 after
        ("int_rs_out", k * np.floor(T / 2) +
         np.where(np.mod(T, 2) <= 1, k * np.mod(T, 2) ** 2 / 2,
                  k - k * (2 - np.mod(T, 2)) ** 2 / 2)),
    ]
    return cols


def hits(period, offset=F(0)):
    """Per step k: the number of the last hit at or before k (0, 1, ...),
    or -1 before the first."""
    n, m = int(period / H), int(offset / H)
    assert n * H == period and m * H == offset
    return np.array([-1 if k < m else (k - m) // n for k in K])


def held(j, values):
    """values[j] at each step; before the first hit (j = -1), values[0]:
    a block without feedthrough shows what its initial memory gives (a
    count of 0: the Counter's 0, the random blocks' draw 0), and the
    DigitalClock, whose values[0] is not its time 0, is given its own."""
    values = np.asarray(values, dtype=float)
    return values[np.maximum(j, 0)]


M64 = (1 << 64) - 1


def splitmix(z):
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def uniform(s, k):
    return float(splitmix((s + k * 0x9E3779B97F4A7C15) & M64) >> 11) * 2.0 ** -53


def randn(s, count):
    u1 = np.array([1.0 - uniform(s, 2 * n + 1) for n in range(count)])
    u2 = np.array([uniform(s, 2 * n + 2) for n in range(count)])
    return np.sqrt(-2.0 * np.log(u1)) * np.cos(2 * np.pi * u2)


def randu(s, count):
    """Uniform draw n of seed s: u_(n+1)."""
    return np.array([uniform(s, n + 1) for n in range(count)])


def sources_discrete():
    m = 0.5
    j16 = hits(F(1, 16))
    j_off = hits(F(1, 8), F(1, 32))
    j4 = hits(F(1, 4))
    j_clk = hits(F(1, 2), F(1, 8))
    j64 = hits(H)
    j_bw2 = hits(F(1, 4), F(1, 16))
    cnt = held(j16, np.arange(N + 1) % 8)
    g0 = randn(0, N + 1)
    cols = [
        ("cnt_out", cnt),
        ("cnt_off_out", held(j_off, np.arange(N + 1) % 3)),
        ("cnt_zero_out", held(j4, np.zeros(N + 1))),
        ("dclk_out", held(j4, np.arange(N + 1) * 0.25)),
        ("dclk_off_out", np.where(j_clk >= 0,
                                  held(j_clk, 0.125 + np.arange(N + 1) * 0.5),
                                  0.0)),        # t = 0 before the first hit
        ("rn_out", held(j16, g0)),
        ("rn2_out", held(hits(F(1, 8)), 1 + np.sqrt(4.0) * randn(42, N + 1))),
        ("rn_tun_out", held(j64, m + np.sqrt(0.25) * randn(4294967295, N + 1))),
        ("ru_out", held(j16, -1 + 2.0 * randu(0, N + 1))),
        ("ru2_out", held(hits(F(1, 8), F(1, 16)), 2 + 3.0 * randu(99, N + 1))),
        ("ru_tun_out", held(hits(F(1, 32)), m + (2 - m) * randu(1, N + 1))),
        ("bw_out", held(j16, np.sqrt(0.1 / 0.0625) * randn(23341, N + 1))),
        ("bw2_out", held(j_bw2, np.sqrt(0.02 / 0.25) * randn(7, N + 1))),
        # the held count integrated: h times the sum of the samples before
        ("int_cnt_out", np.concatenate([[0.0], np.cumsum(cnt[:-1])]) / 64),
    ]
    return cols


if __name__ == "__main__":
    write("sources_time", sources_time())
    write("sources_discrete", sources_discrete())
