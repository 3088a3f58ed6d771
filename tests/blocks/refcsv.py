"""The block-library reference scripts' trace writer (imported by
tests/blocks/*/reference.py and the others beside them): a golden trace
as blockc's runner writes one, for tracecmp.

write_trace(path, t, columns): the header 'time,<names>' and a row per
element of t, every number in %.17g (it reads back to the same double).
columns is a list of (name, values): a 1-D array of len(t) values is
one column; a 2-D array is a vector output, one column per element,
named name[1], name[2], ..., and its other axis runs over time.  Every
value must be finite (tracecmp compares finite values).
"""
import numpy as np


def write_trace(path, t, columns):
    t = np.asarray(t, dtype=float)
    header = ["time"]
    data = [t]
    for name, v in columns:
        v = np.asarray(v, dtype=float)
        if v.ndim == 1:
            header.append(name)
            data.append(v)
            continue
        assert v.ndim == 2 and (v.shape[0] == len(t)) != (v.shape[1] == len(t)), name
        if v.shape[0] == len(t):   # time first: the elements are the columns
            v = v.T
        for i in range(v.shape[0]):
            header.append("%s[%d]" % (name, i + 1))
            data.append(v[i])
    for name, v in zip(header, data):
        assert v.shape == t.shape, name
        assert np.all(np.isfinite(v)), name
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in np.array(data).T:
            f.write(",".join("%.17g" % v for v in row) + "\n")
