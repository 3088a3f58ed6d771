#!/bin/sh
# deps.sh - installs the Debian 12 packages blockc needs, if missing.
set -eu
pkgs="build-essential cmake pkg-config libxml2-dev libsundials-dev check clang
      openmpi-bin libopenmpi-dev libomp-dev"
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
