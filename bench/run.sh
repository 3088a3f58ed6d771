#!/bin/sh
# run.sh - builds and runs blockc's benchmarks with plain gcc in a
# temporary directory; needs no CMake build of the project.
#
#   bench/run.sh [BLOCKC [rk4|scaling|all]]
#
# BLOCKC defaults to build/blockc/blockc.  rk4: generates
# diagrams/kvasnica_longitudinal.xml with BLOCKC, builds rk4_kvasnica in
# three configurations, "-O2", "-O3 -march=native" and, to compare the
# scalar code alone, "-O2 -fno-tree-vectorize" (each on top of -std=c99
# -Wall -Wextra -pedantic -g, for every file alike), runs them, then
# counts instructions per step with callgrind when valgrind is installed
# (on the -O2 build: valgrind may not know the instructions that
# -march=native picks).  scaling: runs compile_scaling.sh with BLOCKC.
# all (the default): both.
#
# Environment: CC (default gcc), RK4_ARGS (default "--reps 15 --sims 20"),
# and those of compile_scaling.sh.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
blockc=${1:-$root/build/blockc/blockc}
what=${2:-all}
cc=${CC:-gcc}
rk4_args=${RK4_ARGS:---reps 15 --sims 20}
case $blockc in /*) ;; *) blockc=$(pwd)/$blockc ;; esac
if [ ! -x "$blockc" ]; then
	echo "run.sh: no blockc at $blockc (give its path as the first argument)" >&2
	exit 2
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

rk4() {
	mkdir "$tmp/gen"
	"$blockc" "$root/diagrams/kvasnica_longitudinal.xml" -o "$tmp/gen"
	base="-std=c99 -Wall -Wextra -pedantic -g"
	inc="-I$tmp/gen -I$root/runtime -I$here"
	srcs="$here/rk4_kvasnica.c $here/hand_fused.c $here/simulink_style.c $tmp/gen/kvasnica_longitudinal.c"
	for opt in "-O2" "-O3 -march=native" "-O2 -fno-tree-vectorize"; do
		name=$(echo "$opt" | tr -d ' =-')
		echo "== rk4_kvasnica, $cc $opt $base ($($cc -dumpfullversion 2>/dev/null || $cc -dumpversion))"
		# shellcheck disable=SC2086
		$cc $opt $base $inc -o "$tmp/rk4_$name" $srcs -lm
		# shellcheck disable=SC2086
		"$tmp/rk4_$name" $rk4_args
		echo
	done
	if command -v valgrind >/dev/null 2>&1; then
		echo "== instructions per step (callgrind, -O2 build, 1000 steps, the step loop only)"
		for v in $("$tmp/rk4_O2" --list); do
			valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$v" \
			    --toggle-collect="run_$v" "$tmp/rk4_O2" --one "$v" --reps 1 --sims 1 --steps 1000 \
			    >/dev/null 2>&1
			awk -v v="$v" '/^summary:/ { printf "%-10s %8.1f Ir/step\n", v, $2 / 1000 }' "$tmp/cg.$v"
		done
		echo
	fi
}

case $what in
rk4) rk4 ;;
scaling) sh "$here/compile_scaling.sh" "$blockc" ;;
all) rk4; sh "$here/compile_scaling.sh" "$blockc" ;;
*) echo "usage: bench/run.sh [BLOCKC [rk4|scaling|all]]" >&2; exit 2 ;;
esac
