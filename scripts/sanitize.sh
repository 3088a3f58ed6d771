#!/bin/sh
# sanitize.sh [BUILD_DIR] - the whole test suite with the compiler, the
# runtime and every generated model built under AddressSanitizer and
# UndefinedBehaviorSanitizer (default directory: build-asan).  Any
# sanitizer report fails the test it happens in.  The CUDA programs are
# left out (nvcc does not take the host sanitizers); models that tests
# build themselves (blockc test, the generated-code check) are compiled
# with the same flags through CC and CFLAGS.
#
# Leaks are looked for everywhere but in the processes that mpirun
# starts: Open MPI keeps memory to the end on purpose and unloads its
# plugins at MPI_Finalize, so LeakSanitizer sees their allocations from
# "<unknown module>" and no suppression can name them.  Those tests
# (every name with "mpi") run second, with detect_leaks=0, and so does
# every rank that tests/mpi/launch.sh starts in another test; their
# invalid accesses and undefined behaviour still fail them.  Time bounds of the
# tests (tests/diagnostics/limits.sh) are stretched by BLOCKC_TIME_SCALE.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-asan}
jobs=$(nproc)
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug \
	-DCMAKE_C_FLAGS="$san -fno-omit-frame-pointer -O1" \
	-DCMAKE_EXE_LINKER_FLAGS="$san" \
	-DCMAKE_CUDA_COMPILER=CMAKE_CUDA_COMPILER-NOTFOUND >/dev/null
cmake --build "$build" -j "$jobs" >"$build/build.log" 2>&1 ||
	{ tail -50 "$build/build.log"; exit 1; }
CC="cc $san"
CFLAGS="$san"
LDFLAGS="$san"
LSAN_OPTIONS=suppressions=$root/scripts/lsan.supp:print_suppressions=0
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
BLOCKC_TIME_SCALE=4
export CC CFLAGS LDFLAGS LSAN_OPTIONS UBSAN_OPTIONS BLOCKC_TIME_SCALE
cd "$build"
st=0
ASAN_OPTIONS=detect_leaks=1:exitcode=97 \
	ctest --output-on-failure -j "$jobs" -E mpi || st=1
ASAN_OPTIONS=detect_leaks=0:exitcode=97 \
	ctest --output-on-failure -j "$jobs" -R mpi || st=1
exit $st
