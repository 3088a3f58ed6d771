#!/usr/bin/python3
"""delay_zoo_ref.py - the golden trace of delay_zoo.xml.

Independent of blockc: each block's output sequence over its hits is
made here from its definition (docs/blocks.md, Simulink's blocks of the
same names), then held between hits on the model's grid t_k = k h,
h = 0.01.  A rate of period P and offset O (in steps) hits at k >= O
with (k - O) % P == 0; before its first hit a block without
feedthrough shows its initial memory.

- Delay, TappedDelay, Difference, DiscreteDerivative: closed forms on
  the sampled input, u(n - N) with the ic for n < N.
- DiscreteFIR, DiscreteFilter: scipy.signal.lfilter(b, a, u), which
  takes b and a in ascending powers of z^-1 and normalises by a[0]
  (Simulink's Discrete Filter convention).
- DiscreteZeroPole: scipy.signal.zpk2tf, then lfilter with b padded at
  its front to the length of a (descending powers of z to z^-1).

Writes delay_zoo_ref.csv (%.17g), columns y[1]..y[23] in the order of
the diagram's Mux.  Run with Debian's python3 (python3-numpy,
python3-scipy): /usr/bin/python3 delay_zoo_ref.py
"""
import numpy as np
from scipy import signal

h, steps = 0.01, 100
g = 2.0
ticks = np.arange(steps + 1)
t = ticks * h


def src(tt):
    return np.sin(3.0 * tt)


def fast(tt):
    return np.sin(7.0 * tt + 0.5)


def hits(period, offset=0):
    return [k for k in ticks if k >= offset and (k - offset) % period == 0]


def held(period, offset, seq, before):
    """The per-hit outputs seq (one row per hit) held on the grid."""
    seq = np.atleast_2d(np.asarray(seq, dtype=float).T).T
    out = np.empty((steps + 1, seq.shape[1]))
    hk = hits(period, offset)
    j = -1
    for k in ticks:
        if j + 1 < len(hk) and hk[j + 1] == k:
            j += 1
        out[k] = seq[j] if j >= 0 else before
    return out


def delayed(u, n, ic):
    """u(i - n) for each hit i, ic[n - i - 1]... before: ic for i < n
    (ic indexed by how far back: ic_back[j] is u(-1 - j))."""
    return np.array([u[i - n] if i >= n else ic(n - i - 1)
                     for i in range(len(u))])


def sample(f, period, offset=0):
    return f(np.array(hits(period, offset)) * h)


cols = []
# Delay d3: length 3, ic 0.25, 0.05 s
u = sample(src, 5)
cols.append(held(5, 0, delayed(u, 3, lambda j: 0.25), [0.25]))
# Delay dvec: length 2, ic [1 2], 0.02 s, on [src fast]
ua, ub = sample(src, 2), sample(fast, 2)
cols.append(held(2, 0, np.column_stack([delayed(ua, 2, lambda j: 1.0),
                                        delayed(ub, 2, lambda j: 2.0)]),
                 [1.0, 2.0]))
# Difference: ic 0.1 is u(-1), 0.05 s
u = sample(src, 5)
cols.append(held(5, 0, u - np.concatenate([[0.1], u[:-1]]), [0.0]))
# DiscreteDerivative: K = g, T = 0.02, ic 0.3 the previous K u/T
T = 0.02
u = sample(src, 2)
uprev = np.concatenate([[0.3 * T / g], u[:-1]])
cols.append(held(2, 0, g * (u - uprev) / T, [0.0]))
# TappedDelay td: length 3, newest first, ic [1 2 3] = [u(-1) u(-2) u(-3)]
u = sample(src, 5)
ic = [1.0, 2.0, 3.0]
cols.append(held(5, 0, np.column_stack([delayed(u, j, lambda b: ic[b])
                                        for j in (1, 2, 3)]), ic))
# TappedDelay tdo: length 2, oldest first, ic -1, 0.05 s from 0.02 s
u = sample(fast, 5, 2)
cols.append(held(5, 2, np.column_stack([delayed(u, j, lambda b: -1.0)
                                        for j in (2, 1)]), [-1.0, -1.0]))
# DiscreteFIR fir, 0.02 s
cols.append(held(2, 0, signal.lfilter([0.5, 0.3, -0.1 * g], [1.0],
                                      sample(src, 2)), [0.0]))
# DiscreteFIR fir0 on [src fast], 0.05 s from 0.02 s
b0 = [0.0, 1.0, 0.5]
cols.append(held(5, 2, np.column_stack(
    [signal.lfilter(b0, [1.0], sample(src, 5, 2)),
     signal.lfilter(b0, [1.0], sample(fast, 5, 2))]), [0.0, 0.0]))
# DiscreteFilter filt (den[0] = g normalises), 0.02 s
cols.append(held(2, 0, signal.lfilter([0.2, 0.3], [g, -0.8, 0.3],
                                      sample(src, 2)), [0.0]))
# DiscreteFilter filt2 (num longer than den), 0.05 s
cols.append(held(5, 0, signal.lfilter([1.0, 0.5, 0.25], [1.0, -0.5],
                                      sample(src, 5)), [0.0]))


def zpk_filter(z, p, k, u):
    b, a = signal.zpk2tf(z, p, k)
    b = np.concatenate([np.zeros(len(a) - len(b)), b])
    return signal.lfilter(b, a, u)


# DiscreteZeroPole zp on fast, 0.02 s; zp2 on src, 0.05 s
cols.append(held(2, 0, zpk_filter([0.5], [0.9, -0.3], 0.75 * g,
                                  sample(fast, 2)), [0.0]))
cols.append(held(5, 0, zpk_filter([-1.0, 0.2], [0.8, 0.5], 0.7,
                                  sample(src, 5)), [0.0]))
cols.append(src(t).reshape(-1, 1))


def edge(now, before):
    """Simulink's rising or falling edge (reset="either")."""
    rising = (now > 0 and before <= 0) or (now == 0 and before < 0)
    falling = (now < 0 and before >= 0) or (now == 0 and before > 0)
    return rising or falling


# Delay dreset: length 2, ic 0.5, 0.05 s, reset="either" by fast: a
# reset at hit n makes both delayed samples ic, so y(n) = ic, and the
# register then takes u(n); r(-1) = 0.
u, r = sample(src, 5), sample(fast, 5)
last = -1       # the hit of the last reset, if any
seq = []
for n in range(len(u)):
    if edge(r[n], r[n - 1] if n > 0 else 0.0):
        last = n
    # u(n - 2) unless a reset at n - 1 or n put ic there
    seq.append(u[n - 2] if n >= 2 and last < n - 1 else 0.5)
cols.append(held(5, 0, seq, [0.0]))
# Delay dloop: length 3, ic 0.1, 0.02 s, in the loop v = src + y,
# y(n) = v(n - 3): the Sum at the hit adds the delay's output of the same
# hit, and the delay stores that sum.
u = sample(src, 2)
y = np.empty(len(u))
for n in range(len(u)):
    y[n] = u[n - 3] + y[n - 3] if n >= 3 else 0.1
cols.append(held(2, 0, y, [0.1]))
# Filters of degree 0, no memory: gains, 0.02 s
u = sample(src, 2)
cols.append(held(2, 0, signal.lfilter([2.0], [4.0], u), [0.0]))
cols.append(held(2, 0, zpk_filter([], [], 3.0, u), [0.0]))
cols.append(held(2, 0, signal.lfilter([5.0], [1.0], u), [0.0]))

y = np.hstack(cols)
with open("delay_zoo_ref.csv", "w") as f:
    f.write("time," + ",".join("y[%d]" % i
                               for i in range(1, y.shape[1] + 1)) + "\n")
    for k in ticks:
        f.write(",".join("%.17g" % v for v in [t[k]] + list(y[k])) + "\n")
