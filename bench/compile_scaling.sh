#!/bin/sh
# compile_scaling.sh - how blockc's compile time grows with diagram size.
#
#   bench/compile_scaling.sh [BLOCKC [N ...]]
#
# For each N (default 1000 10000 100000) writes a synthetic diagram of N
# blocks with gen_chain.awk (a Step, a chain of Gains with Integrators and
# Sums with Integrator feedback mixed in), runs `BLOCKC chain_N.xml -o DIR`
# three times and prints, per N, the best wall time, the peak RSS (with
# GNU time, when /usr/bin/time is it), the time per block and the time
# over N log2 N normalised to the first row: a column that stays near 1
# means growth no worse than n log n.  "exp" is the growth exponent
# between a row and the one before, log(t2/t1)/log(N2/N1).
#
# A run that takes longer than BENCH_SLOW seconds (default 60) is not
# repeated, and one that takes longer than BENCH_TIMEOUT (default 600) is
# stopped and reported as ">BENCH_TIMEOUT".  Needs only sh, awk and date;
# uses timeout(1) and GNU time when present.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
blockc=${1:-$here/../build/blockc/blockc}
if [ $# -gt 0 ]; then shift; fi
sizes=${*:-1000 10000 100000}
slow=${BENCH_SLOW:-60}
limit=${BENCH_TIMEOUT:-600}

case $blockc in /*) ;; *) blockc=$(pwd)/$blockc ;; esac
if [ ! -x "$blockc" ]; then
	echo "compile_scaling.sh: no blockc at $blockc (give its path as the first argument)" >&2
	exit 2
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-scaling.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

# seconds since the epoch, with nanoseconds where date(1) has %N
now() {
	t=$(date +%s.%N)
	case $t in *N*) date +%s ;; *) echo "$t" ;; esac
}

gnutime=
if [ -x /usr/bin/time ] && /usr/bin/time -f %M true >/dev/null 2>&1; then
	gnutime=/usr/bin/time
fi
tmo=
if command -v timeout >/dev/null 2>&1; then
	tmo="timeout $limit"
fi

echo "blockc: $blockc"
echo "machine: $(uname -sm), $(getconf _NPROCESSORS_ONLN 2>/dev/null || echo '?') CPUs"
printf '%8s %10s %6s %9s %10s %12s %6s\n' N seconds runs "RSS MB" "us/block" "t/(NlogN)" exp
rows=
for n in $sizes; do
	awk -v n="$n" -f "$here/gen_chain.awk" > "$tmp/chain_$n.xml"
	best="" rss="" runs=0 status=ok
	for _ in 1 2 3; do
		rm -rf "$tmp/out"
		mkdir "$tmp/out"
		t0=$(now)
		if [ -n "$gnutime" ]; then
			set +e
			$tmo $gnutime -f %M -o "$tmp/rss" "$blockc" "$tmp/chain_$n.xml" -o "$tmp/out" > "$tmp/log" 2>&1
			rc=$?
			set -e
		else
			set +e
			$tmo "$blockc" "$tmp/chain_$n.xml" -o "$tmp/out" > "$tmp/log" 2>&1
			rc=$?
			set -e
		fi
		t1=$(now)
		runs=$((runs + 1))
		if [ $rc -eq 124 ]; then
			status=timeout
			break
		elif [ $rc -ne 0 ]; then
			echo "compile_scaling.sh: blockc failed on chain_$n.xml (status $rc):" >&2
			head -5 "$tmp/log" >&2
			exit 1
		fi
		t=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
		best=$(awk -v a="${best:-$t}" -v b="$t" 'BEGIN { print (b < a ? b : a) }')
		if [ -n "$gnutime" ]; then
			r=$(tail -1 "$tmp/rss")
			rss=$(awk -v a="${rss:-0}" -v b="$r" 'BEGIN { print (b > a ? b : a) }')
		fi
		if awk -v t="$t" -v s="$slow" 'BEGIN { exit !(t > s) }'; then
			break
		fi
	done
	if [ $status = timeout ]; then
		printf '%8s %10s %6s\n' "$n" ">$limit" "$runs"
		continue
	fi
	rows="$rows $n:$best"
	echo "$rows" | awk -v n="$n" -v t="$best" -v runs="$runs" -v rss="${rss:-}" '
	{
		split($1, f, ":")
		n0 = f[1]; t0 = f[2]
		if (NF > 1) { split($(NF - 1), g, ":"); np = g[1]; tp = g[2] }
	}
	END {
		norm = (t / (n * log(n) / log(2))) / (t0 / (n0 * log(n0) / log(2)))
		e = (NF > 1 && tp > 0 && t > 0) ? sprintf("%.2f", log(t / tp) / log(n / np)) : "-"
		printf "%8d %10.3f %6d %9s %10.2f %12.2f %6s\n", n, t, runs,
		    rss == "" ? "-" : sprintf("%.1f", rss / 1024), 1e6 * t / n, norm, e
	}'
done
echo "best of up to 3 runs (1 when a run takes over ${slow} s); t/(NlogN) is 1 for the first N"
