#!/bin/sh
# ball_times.sh EXE - the impact times of ball.xml under --solver cvode
# against the closed form (ball_ref.py): t_1 = sqrt(2 h0 / g), then
# t_(k+1) = t_k + 2 e^k v_1 / g with v_1 = g t_1.  An impact's time is
# recovered from the first trace row after it, which lies on the exact
# parabola from (t_i, h = 0): with s = t - t_i, h = v s + g s^2 / 2
# gives s = (sqrt(v^2 + 2 g h) - v) / g.  (rtol 1e-14: see CMakeLists.txt.)  Fails unless all 7 impacts are
# found, each within 1e-9 s.
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" --quiet --solver cvode --rtol 1e-14 --atol 1e-16 \
	--out "$tmp/trace.csv" || exit 1
awk -F, -v tol=1e-9 '
BEGIN { g = 9.81; e = 0.8; t1 = sqrt(2 * 10 / g); v1 = g * t1; want = t1 }
NR == 1 { next }
NR > 2 && $3 > v0 {
	s = (sqrt($3 * $3 + 2 * g * $2) - $3) / g
	ti = $1 - s
	err = ti - want; if (err < 0) err = -err
	if (err > worst) worst = err
	printf "impact %d: t = %.12f, closed form %.12f, error %.1e\n", \
	       n + 1, ti, want, err
	n++; want += 2 * e ^ n * v1 / g
}
{ v0 = $3 }
END {
	if (n != 7) { printf "FAIL: %d impacts, expected 7\n", n; exit 1 }
	printf "%d impacts, worst error %.2e s (tolerance %g)\n", n, worst, tol
	if (worst > tol) { print "FAIL"; exit 1 }
}' "$tmp/trace.csv"
