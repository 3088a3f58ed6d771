#!/usr/bin/python3
"""matcheck.py MAT CSV - a MAT-file trace (--format mat) holds the CSV
trace of the same run, bit for bit.

Reads MAT with scipy.io.loadmat and CSV (header 'time,<columns>', a
vector output's columns named name[1]..name[w]) with Python's float(),
which rounds correctly, so equal bits mean the CSV's shortest decimals
and the MAT-file's doubles are the same numbers.  The MAT-file must hold
exactly 'time' and one variable per output of the CSV, in the CSV's
order, each rows x width of doubles.  Exits 0, 1 on a difference (what
differs on stdout), 77 when SciPy is missing.
"""
import re
import struct
import sys

try:
    import scipy.io
except ImportError:
    print("skipped: no scipy for", sys.executable)
    sys.exit(77)


def bits(x):
    return struct.pack("<d", x)


def main():
    mat = scipy.io.loadmat(sys.argv[1])
    with open(sys.argv[2]) as f:
        header = f.readline().rstrip("\n").split(",")
        rows = [[float(v) for v in line.rstrip("\n").split(",")] for line in f]
    # the CSV's columns grouped by output: [(name, [column index, ...])]
    groups = []
    for j, h in enumerate(header):
        name = re.sub(r"\[\d+\]$", "", h)
        if groups and groups[-1][0] == name and h != name:
            groups[-1][1].append(j)
        else:
            groups.append((name, [j]))
    names = [k for k in mat if not k.startswith("__")]
    if names != [g[0] for g in groups]:
        print("FAIL: variables %s, expected %s" % (names, [g[0] for g in groups]))
        return 1
    bad = 0
    for name, cols in groups:
        v = mat[name]
        if v.dtype != "float64" or v.shape != (len(rows), len(cols)):
            print("FAIL: %s is %s %s, expected (%d, %d) float64"
                  % (name, v.dtype, v.shape, len(rows), len(cols)))
            bad = 1
            continue
        for i, r in enumerate(rows):
            for e, j in enumerate(cols):
                if bits(v[i, e]) != bits(r[j]):
                    print("FAIL: %s[%d, %d] = %r in the MAT-file, %r in the CSV"
                          % (name, i, e, v[i, e], r[j]))
                    return 1
    if not bad:
        print("%s: %d variables, %d rows, equal to %s bit for bit"
              % (sys.argv[1], len(names), len(rows), sys.argv[2]))
    return bad


sys.exit(main())
