#!/bin/sh
# mixed.sh A B - a job whose ranks run two builds of one diagram that
# differ in a fixed coefficient alone (A and B: kvasnica_longitudinal on
# its 5 ranks, den tunable="false", den[2] 1.1338 in A, 2.1338 in B) is
# refused at start-up with status 2, naming the first rank that differs;
# A alone runs.
set -u
a=$1
b=$2
. "$(dirname "$0")/launch.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-mpi.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0
q="--quiet --stop 1"

# shellcheck disable=SC2086 # $q: words without spaces
if launch 5 "$a" $q --out "$tmp/a.csv" >"$tmp/out" 2>&1 && [ -s "$tmp/a.csv" ]; then
	echo "ok A alone on 5 ranks"
else
	echo "FAIL A alone on 5 ranks"
	sed 's/^/    /' "$tmp/out" | head -20
	fail=1
fi
# mixed RANKS-OF-A: A on the first ranks, B on the rest
mixed() {
	na=$1
	nb=$((5 - na))
	# shellcheck disable=SC2086 # $mpi_extra: empty or one word; $q: words
	timeout 60 mpirun $mpi_extra -np "$na" "$a" $q --out "$tmp/m.csv" : \
		-np "$nb" "$b" $q --out "$tmp/m.csv" >"$tmp/out" 2>&1
	st=$?
	if [ "$st" -eq 2 ] &&
	   grep -q "rank $na runs a different model or partition" "$tmp/out"; then
		echo "ok $na of A, $nb of B: refused ($(grep different "$tmp/out" | head -1))"
	else
		echo "FAIL $na of A, $nb of B: status $st"
		sed 's/^/    /' "$tmp/out" | head -20
		fail=1
	fi
	if [ -s "$tmp/m.csv" ]; then
		echo "FAIL $na of A, $nb of B: a trace was written"
		fail=1
	fi
	rm -f "$tmp/m.csv"
}
mixed 1
mixed 4
exit $fail
