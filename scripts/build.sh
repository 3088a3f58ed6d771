#!/bin/sh
# build.sh [BUILD_DIR] - configures and builds blockc, its runtime, the
# examples and the tests (default directory: build).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j "$(nproc)"
