#!/bin/sh
# run.sh EXE NASACMP CASE DIR [TOL] - runs a NASA check-case model at its
# 0.01 s step, writes every tenth row (the 10 Hz of the reference) and
# compares every column with SIM 05 (nasacmp, tolerances CASE.tol or TOL).
set -u
exe=$1
cmp=$2
case=$3
dir=$4
tol=${5:-$dir/$case.tol}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-nasa.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
ref=$(echo "$case" | sed 's/_flat$//')
"$exe" --quiet --decimate 10 --out "$tmp/trace.csv" || exit 1
echo "$(basename "$exe") against NASA $ref, SIM 05 ($(basename "$tol"))"
"$cmp" "$tmp/trace.csv" "$dir/data/${ref}_sim05.csv" \
       "$dir/data/${ref}_spread.csv" "$tol"
