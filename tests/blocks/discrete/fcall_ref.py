#!/usr/bin/python3
"""fcall_ref.py - the golden trace of fcall.xml (function-call subsystems).

On the grid t_k = k h, h = 0.01: a FunctionCallGenerator of period P
and offset o calls at the first grid time from each o + n P on, in
integers the steps k = 2 + 5 n (P = 0.05, o = 0.02) and k = ceil(2.5 n)
(P = 0.025).  Each called subsystem counts its calls (the count after
this call) and samples 2 g sin(5 t) (task) or g sin(5 t) (fast), and
both hold between calls, 0 before the first; the generator's own output
is 1 at its calls, else 0.  Writes fcall.csv (time, task_calls,
task_sampled, fast_calls, fast_sampled, call, %.17g).

Run with Debian's python3 (numpy): /usr/bin/python3 fcall_ref.py
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                ".."))
from refcsv import write_trace  # noqa: E402

h, n_steps, g = 0.01, 100, 1.0
t = np.arange(n_steps + 1) * h
task_steps = {2 + 5 * n for n in range(100)}
fast_steps = {math.ceil(2.5 * n) for n in range(100)}


def called(steps, gain):
    count, held, calls, samples = 0, 0.0, [], []
    for k in range(n_steps + 1):
        if k in steps:
            count += 1
            held = gain * (g * np.sin(5 * t[k]))
        calls.append(count)
        samples.append(held)
    return np.array(calls, dtype=float), np.array(samples)


tc, ts = called(task_steps, 2.0)
fc, fs = called(fast_steps, 1.0)
call = np.array([1.0 if k in task_steps else 0.0 for k in range(n_steps + 1)])
here = os.path.dirname(os.path.abspath(__file__))
write_trace(os.path.join(here, "fcall.csv"), t,
            [("task_calls", tc), ("task_sampled", ts), ("fast_calls", fc),
             ("fast_sampled", fs), ("call", call)])
