#!/bin/sh
# run.sh - the MPI backend's benchmarks, side by side in one run.
#
#   bench/mpi/run.sh [BUILD_DIR [REPS]]
#
# Builds the target bench_mpi in BUILD_DIR (default build, configured
# with MPI) and runs, REPS times (default 5), interleaved:
#
# exchange  pid_loop_mpi on 2 ranks (the controller on rank 1: each rk4
#           stage sends the measurement to rank 1 and the command back:
#           8 one-way messages of 8 to 16 bytes per step; the trace is
#           decimated, so no outputs are gathered), against replay, the
#           same messages in
#           plain MPI_Send/MPI_Recv/MPI_Sendrecv and nothing else.  The
#           ratio is what the generated code, the driver's exchanges and
#           its watchdog cost over raw MPI.  Goal: <= 1.25.
# speedup   mpi_chains (bench/mpi/gen_chains.sh: two halves of 360 sines
#           and 100 transfer functions, one per rank) on 1 process and
#           on 2 ranks, exact and decoupled.  Goal: >= 1.6 with at least
#           20 us of compute per rank per step.
#
# Per-step times: the MPI driver's own loop time (its summary line); for
# the single process, the wall time of a long run less that of a short
# one, divided by the difference in steps, so start-up cancels.  The
# medians of REPS are printed, with the range.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
reps=${2:-5}
. "$here/../../tests/mpi/launch.sh"
cmake --build "$build" --target bench_mpi -j2 >/dev/null
b=$build/bench
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-bench-mpi.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

# us per step, from the MPI summary on stderr
loop_us() {
	launch 2 "$@" --decimate 1000000000 --out /dev/null 2>&1 |
	    sed -n 's/.* \([0-9.]*\) us per step$/\1/p'
}

# ns since the epoch
ns() { date +%s%N; }

# us per step of a single-process run: (T(long) - T(short)) / steps
single_us() {
	exe=$1 h=$2 short=$3 long=$4
	a=$(ns); "$exe" --stop "$short" --decimate 1000000000 --quiet --out /dev/null
	b2=$(ns); "$exe" --stop "$long" --decimate 1000000000 --quiet --out /dev/null
	c=$(ns)
	awk -v a="$a" -v b="$b2" -v c="$c" -v s="$short" -v l="$long" -v h="$h" \
	    'BEGIN { printf "%.3f\n", ((c - b) - (b - a)) / 1000 / ((l - s) / h) }'
}

median() { sort -g | awk '{ v[NR] = $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.3f (%.3f to %.3f)", m, v[1], v[NR] }'; }

: >"$tmp/gen"; : >"$tmp/raw"; : >"$tmp/ratio"
: >"$tmp/one"; : >"$tmp/ex"; : >"$tmp/dec"; : >"$tmp/sx"; : >"$tmp/sd"
i=0
while [ $i -lt "$reps" ]; do
	g=$(loop_us "$b/pid_loop_bench_mpi" --stop 200)
	r=$(launch 2 "$b/pid_loop_mpi_replay" 200000 4 0)
	echo "$g" >>"$tmp/gen"
	echo "$r" >>"$tmp/raw"
	awk -v g="$g" -v r="$r" 'BEGIN { printf "%.4f\n", g / r }' >>"$tmp/ratio"

	one=$(single_us "$b/mpi_chains" 0.001 1 11)
	ex=$(loop_us "$b/mpi_chains_mpi" --stop 10)
	dec=$(loop_us "$b/mpi_chains_mpi" --stop 10 --coupling decoupled)
	echo "$one" >>"$tmp/one"
	echo "$ex" >>"$tmp/ex"
	echo "$dec" >>"$tmp/dec"
	awk -v a="$one" -v b="$ex" 'BEGIN { printf "%.4f\n", a / b }' >>"$tmp/sx"
	awk -v a="$one" -v b="$dec" 'BEGIN { printf "%.4f\n", a / b }' >>"$tmp/sd"
	i=$((i + 1))
done

echo "exchange (pid_loop, 2 ranks, 8 one-way messages per rk4 step), us per step:"
echo "  generated, exact     $(median <"$tmp/gen")"
echo "  raw MPI replay       $(median <"$tmp/raw")"
echo "  ratio                $(median <"$tmp/ratio")   goal <= 1.25"
echo "speedup (mpi_chains), us per step:"
echo "  1 process            $(median <"$tmp/one")"
echo "  2 ranks, exact       $(median <"$tmp/ex")"
echo "  2 ranks, decoupled   $(median <"$tmp/dec")"
echo "  speed-up, exact      $(median <"$tmp/sx")   goal >= 1.6"
echo "  speed-up, decoupled  $(median <"$tmp/sd")   goal >= 1.6"
echo "  compute per rank per step, about half the single process:" \
     "$(awk '{ print $1 / 2 }' "$tmp/one" | median) us (goal >= 20)"
