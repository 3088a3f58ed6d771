#!/bin/sh
# golden.sh EXE TRACECMP REFERENCE RTOL ATOL [OPTION...] - runs a model
# (with its options) and compares its trace with a stored reference CSV,
# column by column (tracecmp: |a - r| <= atol + rtol * max|r| of the
# column).  The reference's provenance is stated beside it.
set -u
exe=$1
cmp=$2
ref=$3
rtol=$4
atol=$5
shift 5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" --quiet --out "$tmp/trace.csv" "$@" || exit 1
echo "$(basename "$exe"): trace against $(basename "$ref"), rtol $rtol, atol $atol"
"$cmp" --rtol "$rtol" --atol "$atol" "$tmp/trace.csv" "$ref"
