#!/bin/sh
# inport.sh EXE - root Inports fed from a CSV file.
#
# The input u(t) = 2t is given at t = 0, 1, 2, 3.  With linear
# interpolation the integral y must be t^2 at every step (rk4 integrates
# the piecewise-linear input without error); with --interp hold it must
# be the integral of the held staircase, 0, 0, ..., then 2(t - 1) from
# t = 1 and 2 + 4(t - 2) from t = 2.  Without --input u is 0.
set -u
exe=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'time,u\n0,0\n1,2\n2,4\n3,6\n' >"$tmp/in.csv"
fail=0
"$exe" --quiet --input "$tmp/in.csv" --out "$tmp/lin.csv" || exit 1
"$exe" --quiet --input "$tmp/in.csv" --interp hold --out "$tmp/hold.csv" || exit 1
"$exe" --quiet --out "$tmp/none.csv" || exit 1
awk -F, 'NR > 1 { e = $2 - $1 * $1; if (e < 0) e = -e; if (e > 1e-12) { print "linear: y(" $1 ") = " $2 ", expected " $1 * $1; bad = 1 } }
         END { exit bad }' "$tmp/lin.csv" || fail=1
awk -F, 'NR > 1 { t = $1; x = (t < 1 ? 0 : t < 2 ? 2 * (t - 1) : 2 + 4 * (t - 2));
                  e = $2 - x; if (e < 0) e = -e;
                  if (e > 1e-12) { print "hold: y(" t ") = " $2 ", expected " x; bad = 1 } }
         END { exit bad }' "$tmp/hold.csv" || fail=1
awk -F, 'NR > 1 && ($2 != 0 || $3 != 0) { print "no input: row " NR " is not 0"; bad = 1 } END { exit bad }' \
	"$tmp/none.csv" || fail=1
if [ $fail -eq 0 ]; then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; fi
exit $fail
