#!/bin/sh
# f16.sh BLOCKC EXE NASACMP CASE DIR - flies NASA's F-16 check case CASE
# (11, 13p1, 13p2, 13p3) the way a user flies a new one: blockc trim with
# diagrams/f16/cases/subsonic.trim and the case's parameter file, then
# the model's executable from the trim's file and the case's, at its
# 0.01 s step to the end of the reference, every tenth row written;
# nasacmp compares every column with SIM 05 (f16_caseCASE.tol).
set -u
blockc=$1
exe=$2
cmp=$3
case=$4
dir=$5
root=$(cd "$dir/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-f16.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
ref=$dir/data/f16_case${case}_sim05.csv
stop=$(tail -n 1 "$ref" | cut -d, -f1)
# shellcheck source=tests/nasa/f16lib.sh
. "$dir/f16lib.sh"
f16_trim "case$case"
sed -n '1,8p' "$tmp/trim.txt"
"$exe" --quiet --params "$tmp/trim.params" --params "$cases/case$case.params" \
	--stop "$stop" --decimate 10 --out "$tmp/trace.csv" || exit 1
echo "$(basename "$exe") against NASA F-16 case $case, SIM 05 (f16_case$case.tol)"
"$cmp" "$tmp/trace.csv" "$ref" "$dir/data/f16_case${case}_spread.csv" \
	"$dir/f16_case$case.tol"
