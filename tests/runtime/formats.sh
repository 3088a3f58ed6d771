#!/bin/sh
# formats.sh - the trace's --signals and --format, on the osc executable:
# a subset of outputs in the order given, the same numbers as the whole
# trace; bad lists and formats refused (exit 2, nothing written); and,
# where the runtime has libmatio (HAVE_MATIO 1), MAT-files that
# scipy.io.loadmat reads (tests/runtime/matcheck.py, Debian's
# /usr/bin/python3) to the CSV trace's doubles bit for bit, whole and
# for a subset; a MAT-file that cannot be made is a runtime failure.
#
#   sh formats.sh <path to osc> <scratch directory> HAVE_MATIO
# Exits 77 (skipped) when the MAT checks cannot run for want of SciPy.
set -u
osc=$1
have_matio=$3
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
mkdir -p "$2" && cd "$2" || exit 1
rm -f ./*.mat ./*.csv

# column FILE NAME: the column headed NAME, space-separated
column() {
	awk -F, -v n="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; next }
	    { printf "%s%s", sep, $c; sep = " " }' "$1"
}

expect 0 "$osc" --stop 1 --decimate 7 --quiet --out all.csv
expect 0 "$osc" --stop 1 --decimate 7 --quiet --signals din,pos --out sub.csv
same "$(head -n 1 sub.csv)" "time,din[1],din[2],pos"
same "$(wc -l <sub.csv)" "$(wc -l <all.csv)"
for c in time 'din[1]' 'din[2]' pos; do
	same "$(column sub.csv "$c")" "$(column all.csv "$c")"
done
expect 0 "$osc" --stop 0 --signals area
same "$(cat out.txt)" "time,area
0,0"

# bad lists and formats: exit 2, no trace
expect 2 "$osc" --signals pos,nope --out bad.csv
has err.txt "osc: error: --signals: no output 'nope'"
has err.txt "osc: note: the outputs are: pos, state, area, uin, din"
expect 2 "$osc" --signals pos,area,pos
has err.txt "--signals: 'pos' is named twice"
empty out.txt
expect 2 "$osc" --signals 'pos,,area'
has err.txt "--signals 'pos,,area': an empty name"
expect 2 "$osc" --signals 'state[1]'
has err.txt "--signals: no output 'state[1]'"
expect 2 "$osc" --format hdf5 --out bad.csv
has err.txt "--format: expected csv or mat, not 'hdf5'"
[ -e bad.csv ] && { echo "FAIL: a refused run wrote bad.csv"; fail=1; }

if [ "$have_matio" != 1 ]; then
	expect 2 "$osc" --format mat --out t.mat
	has err.txt "--format mat: this runtime was built without libmatio"
	[ -e t.mat ] && { echo "FAIL: a refused run wrote t.mat"; fail=1; }
	exit $fail
fi
expect 2 "$osc" --format mat
has err.txt "--format mat writes a file: give --out FILE"
expect 2 "$osc" --format mat --out -
has err.txt "--format mat writes a file: give --out FILE"

# MAT-files against the CSV traces of the same runs
expect 0 "$osc" --stop 1 --decimate 7 --format mat --out all.mat
same "$(cat err.txt)" "osc: rk4, 100 steps of 0.01 to t = 1; 16 rows to all.mat"
expect 0 "$osc" --stop 1 --decimate 7 --quiet --format mat --signals din,pos --out sub.mat
expect 0 "$osc" --stop 2 --solver cvode --quiet --out cv.csv
expect 0 "$osc" --stop 2 --solver cvode --quiet --format=mat --out cv.mat
expect 1 "$osc" --format mat --out no/such/dir/t.mat
has err.txt "osc: error: cannot create trace 'no/such/dir/t.mat'"
skipped=0
for t in all sub cv; do
	/usr/bin/python3 "$here/matcheck.py" $t.mat $t.csv
	case $? in
	0) ;;
	77) skipped=1 ;;
	*) fail=1 ;;
	esac
done
[ $fail -eq 0 ] && [ $skipped -eq 1 ] && exit 77
exit $fail
