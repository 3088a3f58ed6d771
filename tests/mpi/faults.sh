#!/bin/sh
# faults.sh MPI5 OTHER2 SAME2 - what a 5-rank generated program does when a
# rank dies or hangs, when it is started on the wrong number of ranks, and
# when its ranks come from different diagrams.
#
# MPI5 is kvasnica_longitudinal partitioned over 5 ranks (the diagram's
# partition), OTHER2 and SAME2 two 2-rank programs of different diagrams.
# Every case must end the whole job within 20 s with a non-zero status
# and a message that names the rank at fault.
set -u
mpi5=$1
other2=$2
same2=$3
. "$(dirname "$0")/launch.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-mpi.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0

# expect NAME STATUS-WANTED PATTERN RANKS ARGS...: STATUS-WANTED is a number
# or "nonzero"; PATTERN an extended regular expression the output must match.
expect() {
	name=$1 want=$2 pattern=$3 n=$4
	shift 4
	start=$(date +%s)
	launch "$n" "$@" >"$tmp/out" 2>&1
	st=$?
	took=$(($(date +%s) - start))
	why=
	if [ "$want" = nonzero ]; then
		[ "$st" -ne 0 ] || why="exit status 0"
	elif [ "$st" -ne "$want" ]; then
		why="exit status $st, not $want"
	fi
	[ "$took" -le 20 ] || why="$why; took $took s"
	grep -Eq "$pattern" "$tmp/out" || why="$why; no message matching '$pattern'"
	if [ -z "$why" ]; then
		echo "ok $name ($took s, status $st): $(grep -E "$pattern" "$tmp/out" | head -1)"
	else
		echo "FAIL $name: $why"
		sed 's/^/    /' "$tmp/out" | head -20
		fail=1
	fi
}

q="--quiet --out $tmp/trace.csv"
expect "rank 3 killed" nonzero "rank 3" 5 "$mpi5" $q --fault 3:500:kill
expect "rank 2 exits" nonzero "rank 2" 5 "$mpi5" $q --fault 2:500:exit
expect "rank 4 hangs" nonzero "rank 4 does not answer" 5 "$mpi5" $q \
	--timeout 3 --fault 4:500:hang
expect "rank 0 hangs" nonzero "rank 0 does not answer" 5 "$mpi5" $q \
	--timeout 3 --fault 0:500:hang
expect "4 ranks for 5" 2 "partitioned for 5 ranks, started on 4" 4 "$mpi5" $q
expect "6 ranks for 5" 2 "partitioned for 5 ranks, started on 6" 6 "$mpi5" $q
# shellcheck disable=SC2086 # $mpi_extra: empty or one word
start=$(date +%s)
timeout 60 mpirun $mpi_extra -np 1 "$other2" $q : -np 1 "$same2" $q \
	>"$tmp/out" 2>&1
st=$?
if [ "$st" -eq 2 ] && grep -q "rank 1 runs a different model or partition" \
    "$tmp/out"; then
	echo "ok two diagrams ($(($(date +%s) - start)) s): $(grep "different" "$tmp/out" | head -1)"
else
	echo "FAIL two diagrams: status $st"
	sed 's/^/    /' "$tmp/out" | head -20
	fail=1
fi
# SIGTERM or SIGINT to rank 0 (the one that writes the trace): the job
# ends with 128 + the signal, rank 0 says so, and the trace ends with a
# whole row (it used to stop wherever stdio's buffer did, unreported).
# Rank 0 is started through sh, which writes its pid, then execs it; the
# signal comes once the trace has rows (so the loop runs, however slowly
# MPI started).
for sig in TERM:143 INT:130; do
	name=${sig%:*} want=${sig#*:}
	rm -f "$tmp/pid0" "$tmp/sig.csv"
	( i=0
	  while [ ! -s "$tmp/sig.csv" ] && [ "$i" -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
	  sleep 0.2; kill -"$name" "$(cat "$tmp/pid0")" ) &
	killer=$!
	# shellcheck disable=SC2086 # $mpi_extra: empty or one word
	timeout 60 mpirun $mpi_extra \
		-np 1 sh -c 'echo $$ > "$0"; exec "$@"' "$tmp/pid0" "$same2" --stop 1e6 --out "$tmp/sig.csv" : \
		-np 1 "$same2" --stop 1e6 --out "$tmp/sig.csv" > "$tmp/out" 2>&1
	st=$?
	wait "$killer"
	why=
	[ "$st" -eq "$want" ] || why="exit status $st, not $want"
	grep -q "rank 0: interrupted at t = .*: the trace ends at the last complete step" "$tmp/out" ||
		why="$why; no message"
	[ "$(tail -c 1 "$tmp/sig.csv" | od -An -c | tr -d ' ')" = '\n' ] ||
		why="$why; the trace does not end with a line end"
	bad=$(awk -F, 'NR == 1 { n = NF } NF != n { b++ } END { print b + 0 }' "$tmp/sig.csv")
	[ "$bad" = 0 ] || why="$why; $bad rows without the header's field count"
	if [ -z "$why" ]; then
		echo "ok SIG$name to rank 0 (status $st, $(wc -l < "$tmp/sig.csv") lines)"
	else
		echo "FAIL SIG$name to rank 0: $why"
		sed 's/^/    /' "$tmp/out" | head -20
		fail=1
	fi
done
exit $fail
