#!/bin/sh
# deps.sh [--tools] - installs the Debian 12 packages blockc needs, if
# missing: what builds and runs it, Graphviz included (blockc graph's
# output is drawn with its dot) and libmatio (MAT-file traces; the build
# goes on without it), and with --tools what its checks use
# (scripts/test.sh: valgrind, cppcheck, clang-tidy, clang's runtime for
# libFuzzer, SciPy to read MAT-files back).
set -eu
pkgs="build-essential cmake pkg-config libxml2-dev libsundials-dev liblapack-dev
      check clang openmpi-bin libopenmpi-dev libomp-dev graphviz libmatio-dev"
[ "${1:-}" = --tools ] && pkgs="$pkgs valgrind cppcheck clang-tidy libclang-rt-14-dev
      python3-scipy"
missing=
for p in $pkgs; do
	dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
sudo=
[ "$(id -u)" -eq 0 ] || sudo=sudo
echo "deps.sh: installing$missing"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing >/dev/null
