#!/bin/sh
# build.sh [BUILD_DIR] - configures and builds blockc, its runtime, the
# examples and the tests (default directory: build).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
# nvcc where the CUDA toolkit puts it, when it is not on PATH
if ! command -v nvcc >/dev/null 2>&1 && [ -z "${CUDACXX:-}" ] &&
   [ -x /usr/local/cuda/bin/nvcc ]; then
	CUDACXX=/usr/local/cuda/bin/nvcc
	export CUDACXX
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j "$(nproc)"
