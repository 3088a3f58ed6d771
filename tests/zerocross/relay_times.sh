#!/bin/sh
# relay_times.sh EXE - the switching times of relay_loop.xml under
# --solver cvode against the closed form (relay_loop_ref.py): the first
# switch at t1 = ln(1.5/0.9), then one every d = ln(1.1/0.9).  A
# switch's time is recovered from the first trace row after it, which
# lies on the exact arc x = y + (x_s - y) exp(-(t - t_s)) from the
# switch's point x_s = -0.1 (on) or 0.1 (off): t_s = t - ln((x_s - y) /
# (x - y)).  Fails unless every switch is found and within 1e-9 s.
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" --quiet --solver cvode --rtol 1e-12 --atol 1e-14 \
	--out "$tmp/trace.csv" || exit 1
awk -F, -v tol=1e-9 '
NR == 1 { next }
NR == 2 { y0 = $3; next }
$3 != y0 {
	y = $3; xs = y > 0 ? -0.1 : 0.1
	ts = $1 - log((xs - y) / ($2 - y))
	want = log(1.5 / 0.9) + n * log(1.1 / 0.9)
	err = ts - want; if (err < 0) err = -err
	if (err > worst) worst = err
	printf "switch %2d to %2g: t = %.12f, closed form %.12f, error %.1e\n", \
	       n + 1, y, ts, want, err
	n++; y0 = y
}
END {
	if (n != 23) { printf "FAIL: %d switches, expected 23\n", n; exit 1 }
	printf "%d switches, worst error %.2e s (tolerance %g)\n", n, worst, tol
	if (worst > tol) { print "FAIL"; exit 1 }
}' "$tmp/trace.csv"
