#!/bin/sh
# decoupled.sh SINGLE MPI NRANKS TRACECMP EXPECT H - the error that
# decoupled coupling (crossing signals one step late) adds to exact
# coupling, reported per output.
#
# The reference is the single process (exact.sh shows exact coupling is
# the same), at the diagram's step H; the run is repeated with H/2, on
# the same output times (--decimate 2).  EXPECT says what the diagram must show:
#   first-order  a delay of one step is an O(h) error: nonzero, and
#                halving h halves it (ratio 0.4 to 0.6 on every output
#                that shows an error)
#   zero         nothing that crosses changes after t = 0 (the signals
#                that cross in the derivatives are Steps at t = 0), so
#                the delay changes nothing: every error is exactly 0
set -u
single=$1
mpi=$2
n=$3
tracecmp=$4
expect=$5
. "$(dirname "$0")/launch.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-mpi.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT

h=$6
h2=$(awk -v h="$h" 'BEGIN { printf "%.15g", h / 2 }')

# errors STEP DECIMATE: "column max-error" lines, decoupled vs single
errors() {
	"$single" --quiet --step "$1" --decimate "$2" --out "$tmp/ref.csv" &&
	launch "$n" "$mpi" --quiet --coupling decoupled --step "$1" \
	    --decimate "$2" --out "$tmp/dec.csv" || return 1
	"$tracecmp" --atol 1e300 "$tmp/dec.csv" "$tmp/ref.csv" |
	    awk '$1 != "time" { print $1, $4 }'
}

errors "$h" 1 >"$tmp/e1" || { echo "FAIL: run at h = $h"; exit 1; }
errors "$h2" 2 >"$tmp/e2" || { echo "FAIL: run at h = $h2"; exit 1; }
echo "decoupled - exact, max |error| per output (h = $h, h/2 = $h2):"
join "$tmp/e1" "$tmp/e2" | awk -v expect="$expect" '
	{
		r = $2 > 0 ? $3 / $2 : 0
		ratio = $2 > 0 ? sprintf("%.3f", r) : "-"
		printf "  %-24s %.3e  %.3e  ratio %s\n", $1, $2, $3, ratio
		if (expect == "zero" && ($2 != 0 || $3 != 0))
			bad = bad " " $1 "(nonzero)"
		if (expect == "first-order" && $2 > 0 && (r < 0.4 || r > 0.6))
			bad = bad " " $1 "(ratio " ratio ")"
		if ($2 > 0)
			shown = 1
	}
	END {
		if (expect == "first-order" && !shown)
			bad = bad " no output shows the delay"
		if (bad != "") {
			print "FAIL:" bad
			exit 1
		}
		print "ok: " expect
	}'
