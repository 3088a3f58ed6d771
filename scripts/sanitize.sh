#!/bin/sh
# sanitize.sh [BUILD_DIR] - the whole test suite with the compiler, the
# runtime and every generated model built under AddressSanitizer and
# UndefinedBehaviorSanitizer (default directory: build-asan).  Any
# sanitizer report fails the test it happens in.  The CUDA programs are
# left out (nvcc does not take the host sanitizers); models that tests
# build themselves (blockc test, the generated-code check) are compiled
# with the same flags through CC and CFLAGS.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-asan}
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug \
	-DCMAKE_C_FLAGS="$san -fno-omit-frame-pointer -O1" \
	-DCMAKE_EXE_LINKER_FLAGS="$san" \
	-DCMAKE_CUDA_COMPILER=CMAKE_CUDA_COMPILER-NOTFOUND >/dev/null
cmake --build "$build" -j "$(nproc)"
CC="cc $san"
CFLAGS="$san"
LDFLAGS="$san"
# Open MPI's libraries keep memory to the end on purpose
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:exitcode=97
LSAN_OPTIONS=suppressions=$root/scripts/lsan.supp:print_suppressions=0
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export CC CFLAGS LDFLAGS ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
cd "$build"
ctest --output-on-failure -j 2
