#!/bin/sh
# balance.sh BLOCKC MAX DIAGRAM... - `blockc --target mpi --ranks N`
# (N = 2 and 3) shares each diagram's cost out with no rank over MAX
# percent, by the cut report's balance line.  For the NASA 6DoF cases,
# whose gravity, atmosphere and drag loop runs through the 6DoF body,
# that takes a cut through the body (a block without direct
# feedthrough): before, everything but six Constants stayed on rank 0
# (84-88 %).  tests/nasa's mpi_exact_* check that such a partition's
# trace is the single process's byte for byte.
set -u
blockc=$1
max=$2
shift 2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-balance.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0
for d in "$@"; do
	for n in 2 3; do
		name=$(basename "$d" .xml)
		if ! "$blockc" --target mpi --ranks "$n" "$d" -o "$tmp" \
		    >/dev/null 2>"$tmp/report"; then
			echo "FAIL $name --ranks $n: blockc failed"
			sed 's/^/    /' "$tmp/report"
			fail=1
			continue
		fi
		share=$(sed -n 's/^balance: the busiest rank has \([0-9]*\)% of the cost$/\1/p' \
			"$tmp/report")
		cuts=$(sed -n 's/^Per .*//; /^  derivatives:/p' "$tmp/report" | sed 's/^ *//')
		if [ -n "$share" ] && [ "$share" -le "$max" ]; then
			echo "ok $name --ranks $n: the busiest rank has $share % ($cuts)"
		else
			echo "FAIL $name --ranks $n: the busiest rank has ${share:-?} %, over $max %"
			sed 's/^/    /' "$tmp/report" | head -12
			fail=1
		fi
	done
done
exit $fail
