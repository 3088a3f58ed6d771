#!/bin/sh
# valgrind.sh [BUILD_DIR] - the compiler and the generated executables
# under valgrind's memcheck: no invalid access, no uninitialised value
# used, no leak (definite, indirect or possible).  Needs a built
# BUILD_DIR (default: build, from scripts/build.sh).
#
#   - blockc on every diagram of diagrams/, for each target (c, batch,
#     cuda; mpi where it partitions), into a scratch directory;
#   - blockc on every case of the diagnostics corpus (the error paths);
#   - each example executable of build/diagrams/ for a short run, with
#     its own solver and with CVODE (not the MPI ones, which mpirun
#     starts; Open MPI keeps memory to the end by design).
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
blockc=$build/blockc/blockc
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-vg.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
vg="valgrind -q --error-exitcode=99 --leak-check=full
    --errors-for-leak-kinds=definite,indirect,possible --track-origins=yes"
runs=0
mkdir -p "$tmp/empty"
fail=0
check() {
	runs=$((runs + 1))
	$vg "$@" >"$tmp/out" 2>&1
	if [ $? -eq 99 ]; then
		fail=$((fail + 1))
		echo "FAIL (valgrind): $*"
		head -40 "$tmp/out"
	fi
}

for d in "$root"/diagrams/*.xml "$root"/diagrams/nasa/*.xml; do
	for t in c batch cuda; do
		check "$blockc" -q --target $t "$d" -o "$tmp"
	done
	if grep -q 'partition="' "$d"; then
		check "$blockc" -q --target mpi "$d" -o "$tmp"
	fi
done
for d in "$root"/tests/diagnostics/*.xml; do
	args=
	[ -f "${d%.xml}.args" ] && args=$(cat "${d%.xml}.args")
	check "$blockc" $args "$d" -o "$tmp/empty"
done
for exe in "$build"/diagrams/*; do
	[ -f "$exe" ] && [ -x "$exe" ] || continue
	case $exe in *_mpi) continue ;; esac   # they run under mpirun
	check "$exe" --stop 1 --quiet --out "$tmp/trace.csv"
	check "$exe" --stop 0.5 --solver cvode --quiet --out "$tmp/trace.csv"
done
echo "valgrind.sh: $runs runs, $fail with errors"
[ "$fail" -eq 0 ]
