#!/bin/sh
# valgrind.sh [BUILD_DIR] - the compiler and the generated executables
# under valgrind's memcheck: no invalid access, no uninitialised value
# used, no leak (definite, indirect or possible).  Needs a built
# BUILD_DIR (default: build, from scripts/build.sh).  Runs as many
# valgrinds at once as there are cores; VG_ORIGINS=1 adds
# --track-origins=yes (twice as slow: for finding where a reported
# uninitialised value came from).
#
#   - blockc on every diagram of diagrams/ for each target (c, batch,
#     cuda; mpi where it partitions), and on every test diagram of tests/
#     for the c target;
#   - blockc on every case of the diagnostics corpus (the error paths);
#   - blockc fmt --check and blockc graph on the diagrams of diagrams/,
#     blockc diff-trace on two traces;
#   - every generated model executable of BUILD_DIR (a directory NAME_gen
#     beside an executable NAME; not the benchmarks) for a short run: single-process ones with
#     their own solver and with CVODE, batch ones (NAME_batch_t) over 3
#     instances on one thread.  Not the MPI ones, which mpirun starts
#     (Open MPI keeps memory to the end by design: scripts/sanitize.sh
#     checks them for invalid accesses), nor the CUDA ones.
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd) || exit 2
blockc=$build/blockc/blockc
jobs=$(nproc)
[ -x "$blockc" ] || { echo "valgrind.sh: no $blockc (build first)" >&2; exit 2; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-vg.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
vg="valgrind -q --error-exitcode=99 --leak-check=full
    --errors-for-leak-kinds=definite,indirect,possible"
[ "${VG_ORIGINS:-0}" = 1 ] && vg="$vg --track-origins=yes"
vg=$(echo $vg)   # one line: it goes into one.sh below

# the runs, one per line: a command (words without spaces)
cmds=$tmp/cmds
: >"$cmds"
add() { echo "$*" >>"$cmds"; }
for d in "$root"/diagrams/*.xml "$root"/diagrams/nasa/*.xml "$root"/diagrams/f16/*.xml; do
	for t in c batch cuda; do
		add "$blockc" -q --target $t "$d" -o "$tmp/out"
	done
	grep -q 'partition="' "$d" && add "$blockc" -q --target mpi "$d" -o "$tmp/out"
	add "$blockc" graph "$d" -o "$tmp/out/graph.dot"
done
find "$root/tests" -name '*.xml' -not -path "$root/tests/diagnostics/*" |
	sort | while read -r d; do
	add "$blockc" -q "$d" -o "$tmp/out"
done
for d in "$root"/tests/diagnostics/*.xml; do
	args=
	[ -f "${d%.xml}.args" ] && args=$(cat "${d%.xml}.args")
	add "$blockc" $args "$d" -o "$tmp/empty"
done
add "$blockc" fmt --check "$root"/diagrams/*.xml "$root"/diagrams/nasa/*.xml "$root"/diagrams/f16/*.xml
find "$build" -path "$build/bench" -prune -o -type d -name '*_gen' -print |
	sort | while read -r g; do
	exe=${g%_gen}
	[ -f "$exe" ] && [ -x "$exe" ] || continue
	case $exe in
	*_mpi | *_auto[0-9] | *_cuda_t | *_cuda) ;;
	*_batch_t | *_batch)
		add "$exe" --instances 3 --stop 0.5 --threads 1 \
			--quiet --out "$tmp/run/batch.csv" ;;
	*)
		add "$exe" --stop 1 --quiet --out "$tmp/run/trace.csv"
		add "$exe" --stop 0.5 --solver cvode --quiet --out "$tmp/run/cvode.csv" ;;
	esac
done
mkdir -p "$tmp/out" "$tmp/empty" "$tmp/res"
# two traces for diff-trace: the same model with two step sizes
kv=$build/diagrams/kvasnica_longitudinal
"$kv" --stop 2 --quiet --out "$tmp/a.csv" &&
	"$kv" --stop 2 --step 0.005 --quiet --out "$tmp/b.csv" &&
	add "$blockc" diff-trace "$tmp/a.csv" "$tmp/b.csv" --plot "$tmp/out/d.svg"

# one.sh N CMD...: runs CMD under valgrind in its own scratch directory
# (the outputs of runs at the same time must not meet), keeps its output
# when valgrind reported something
cat >"$tmp/one.sh" <<ONE
n=\$1; shift
export OMP_NUM_THREADS=1
mkdir -p "$tmp/w\$n/out" "$tmp/w\$n/empty" "$tmp/w\$n/run"
set -- \$(echo "\$*" | sed "s|$tmp/out|$tmp/w\$n/out|g; s|$tmp/empty|$tmp/w\$n/empty|g; s|$tmp/run|$tmp/w\$n/run|g")
$vg "\$@" >"$tmp/w\$n/log" 2>&1
st=\$?
# 99: valgrind found errors; "valgrind: ..." lines: it could not run
if [ \$st -eq 99 ] || grep -q '^valgrind: ' "$tmp/w\$n/log"; then
	{ echo "FAIL (valgrind, exit \$st): \$*"; head -40 "$tmp/w\$n/log"; } >"$tmp/res/\$n"
fi
rm -rf "$tmp/w\$n"
ONE
runs=$(wc -l <"$cmds")
awk '{ print NR, $0 }' "$cmds" | xargs -P "$jobs" -L 1 sh "$tmp/one.sh"
fail=$(ls "$tmp/res" | wc -l)
cat "$tmp"/res/* 2>/dev/null
echo "valgrind.sh: $runs runs, $fail with errors"
[ "$fail" -eq 0 ]
