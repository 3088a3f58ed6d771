#!/bin/sh
# test.sh - the whole test suite from a fresh clone: installs what is
# missing, builds, runs ctest.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/deps.sh"
"$root/scripts/build.sh" "$root/build"
cd "$root/build"
ctest --output-on-failure -j 2
