#!/bin/sh
# run.sh - the CPU batch benchmarks.
#
#   bench/batch/run.sh [BUILD_DIR]
#
# 1. kernel: the generated batch kernel of kvasnica_longitudinal against
#    hand_soa.c (the same model, hand-written SoA RK4), side by side in one
#    program on one thread (batch_kvasnica.c), built here with gcc at -O2
#    (the project's flags) and at -O3 -march=native;
# 2. Table 1 of the seed paper (Kvasnica 2022: 50 models, 30 s, h = 0.01:
#    CPU 47.39 ms, GPU 2.37 ms) on this machine: N = 1, 2, 5, 10, 20, 50
#    instances, then 10^3 to 10^6, with the single process (N runs, one
#    after the other: N times the compute of one run, which is measured as
#    the wall time of a 3000 s run writing only its first and last rows,
#    less that of a 0 s run, divided by 100) and the CPU batch
#    program on all cores (its own timing of the run).
# BUILD_DIR (default build) must have the target bench_batch built
# (cmake --build build --target bench_batch); the kernel comparison is
# compiled here from a fresh blockc --target batch.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-bench-batch.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

"$build/blockc/blockc" --target batch "$root/diagrams/kvasnica_longitudinal.xml" \
	-o "$tmp"
echo "== kernel: generated batch vs hand-written SoA (one thread)"
for flags in "-O2" "-O3 -march=native"; do
	# shellcheck disable=SC2086 # flags are words
	gcc -std=c99 -Wall -Wextra -pedantic $flags -fopenmp -I"$root/runtime" \
	    -I"$tmp" -I"$here" "$here/batch_kvasnica.c" "$here/hand_soa.c" -lm \
	    -o "$tmp/bk"
	echo "gcc $flags:"
	OMP_NUM_THREADS=1 "$tmp/bk" --reps 7 | sed 's/^/  /'
done

ns() { date +%s%N; }
single=$build/diagrams/kvasnica_longitudinal
batch=$build/bench/kvasnica_longitudinal_batch
# the compute of one single-process run: T(30 s) - T(0 s), median of 7
i=0
: >"$tmp/t1"
while [ $i -lt 7 ]; do
	a=$(ns); "$single" --stop 0 --quiet --out /dev/null
	b=$(ns); "$single" --stop 3000 --quiet --decimate 1000000000 --out /dev/null
	c=$(ns)
	echo $(( ((c - b) - (b - a)) / 100 )) >>"$tmp/t1"
	i=$((i + 1))
done
t1=$(sort -n "$tmp/t1" | sed -n 4p)
echo "== Table 1 (kvasnica_longitudinal, 30 s, h = 0.01, rk4; ms)"
echo "  one single-process run computes in $(awk -v t="$t1" 'BEGIN { printf "%.3f", t / 1e6 }') ms"
printf "  %8s  %16s  %14s  %10s\n" N "single process" "CPU batch" speed-up
for n in 1 2 5 10 20 50 1000 10000 100000 1000000; do
	s=$("$batch" --instances "$n" --out /dev/null 2>&1 | tail -1 |
	    sed -n 's/.* in \([0-9.]*\) s: .*/\1/p')
	awk -v n="$n" -v t="$t1" -v s="$s" 'BEGIN {
		one = n * t / 1e6
		printf "  %8d  %16.3f  %14.3f  %10.1f\n", n, one, s * 1000, one / (s * 1000)
	}'
done
echo "  (threads: $(nproc); single process = N x one run, not run N times for N > 50)"
