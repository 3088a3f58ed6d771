#!/bin/sh
# run.sh - builds and runs bench_sixdof with plain gcc in a temporary
# directory; needs no CMake build of the project.
#
#   bench/sixdof/run.sh [BLOCKC [ARGS...]]
#
# BLOCKC defaults to build/blockc/blockc.  Generates
# diagrams/nasa/atmos_06.xml with it, builds bench_sixdof twice, "-O2" and
# "-O3 -march=native" (each on top of -std=c99 -Wall -Wextra -pedantic -g,
# for every file alike, the generated one too), and runs both with ARGS
# (bench_sixdof's options).  When valgrind is installed, it then counts
# the instructions per step of each variant with callgrind, on the -O2
# build.  Environment: CC (default gcc).
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
blockc=${1:-$root/build/blockc/blockc}
[ $# -gt 0 ] && shift
cc=${CC:-gcc}
case $blockc in /*) ;; *) blockc=$(pwd)/$blockc ;; esac
if [ ! -x "$blockc" ]; then
	echo "run.sh: no blockc at $blockc (give its path as the first argument)" >&2
	exit 2
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-sixdof.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

mkdir "$tmp/gen"
"$blockc" "$root/diagrams/nasa/atmos_06.xml" -o "$tmp/gen"
base="-std=c99 -Wall -Wextra -pedantic -g"
inc="-I$tmp/gen -I$root/runtime -I$here"
srcs="$here/bench_sixdof.c $here/hand_ecef.c $tmp/gen/atmos_06.c"
for opt in "-O2" "-O3 -march=native"; do
	name=$(echo "$opt" | tr -d ' =-')
	echo "== bench_sixdof, $cc $opt $base ($($cc -dumpfullversion 2>/dev/null || $cc -dumpversion))"
	# shellcheck disable=SC2086
	$cc $opt $base $inc -o "$tmp/bench_$name" $srcs -lm
	"$tmp/bench_$name" "$@"
	echo
done
if command -v valgrind >/dev/null 2>&1; then
	echo "== instructions per step (callgrind, -O2 build, 1000 steps, the step loop only)"
	for v in generated hand; do
		valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$v" \
		    --toggle-collect="run_$v" "$tmp/bench_O2" --one "$v" --rounds 1 --sims 1 --steps 1000 \
		    >/dev/null 2>&1
		awk -v v="$v" '/^summary:/ { printf "%-10s %8.1f Ir/step\n", v, $2 / 1000 }' "$tmp/cg.$v"
	done
fi
