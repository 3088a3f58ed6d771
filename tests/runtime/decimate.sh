#!/bin/sh
# decimate.sh EXE... - a decimated trace is the full trace's rows, byte
# for byte: every N-th step and the last, for N = 7 and 1000 (longer
# than the run).  The runner computes a model's outputs only for the
# rows it writes (and for --check-finite), so this compares that path
# with the one that computes them at every step; the models given have
# discrete states and lookup tables (digital_pid, f16) as well as
# continuous ones.
set -u
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-dec.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0
for exe in "$@"; do
	name=$(basename "$exe")
	"$exe" --quiet --stop 3 --out "$tmp/full.csv" || { echo "FAIL $name: full run"; fail=1; continue; }
	for n in 7 1000; do
		"$exe" --quiet --stop 3 --decimate "$n" --out "$tmp/dec.csv" ||
			{ echo "FAIL $name: --decimate $n"; fail=1; continue; }
		rows=$(($(wc -l <"$tmp/full.csv") - 1))
		awk -v n=$n -v last="$rows" 'NR == 1 || (NR - 2) % n == 0 || NR - 1 == last' \
			"$tmp/full.csv" >"$tmp/want.csv"
		if cmp -s "$tmp/want.csv" "$tmp/dec.csv"; then
			echo "ok $name --decimate $n: $(($(wc -l <"$tmp/dec.csv") - 1)) of $rows rows"
		else
			echo "FAIL $name --decimate $n: the rows differ from the full trace's"
			fail=1
		fi
	done
done
exit $fail
