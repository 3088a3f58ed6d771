#!/bin/sh
# big.sh - a big model built by CMake with its functions' parts in files
# of their own runs, every output finite at every row, and computes what
# the same model written as one file computes, bit for bit.
#
#   sh big.sh <blockc> <model executable> <diagram.xml> <its generated dir>
#             <scratch directory>
set -u
blockc=$1
exe=$2
diagram=$3
gen=$4
mkdir -p "$5" && cd "$5" || exit 1
fail=0
name=$(basename "$diagram" .xml)

[ -f "$gen/${name}_part2.c" ] && [ -f "$gen/${name}_private.h" ] || {
	echo "FAIL: $gen holds no part files"
	fail=1
}
"$exe" --out parts.csv 2> run.log || {
	echo "FAIL: the model's run"
	sed 's/^/  | /' run.log
	exit 1
}
rows=$(awk 'END { print NR - 1 }' parts.csv)
bad=$(awk -F, 'NR > 1 { for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9]/ ||
	$i ~ /[nN][aA][nN]|[iI][nN][fF]/) n++ } END { print n + 0 }' parts.csv)
[ "$rows" -gt 100 ] || { echo "FAIL: only $rows rows"; fail=1; }
[ "$bad" -eq 0 ] || { echo "FAIL: $bad values not finite"; fail=1; }
# the whole model in one file, through blockc test, against that trace
if ! "$blockc" test "$diagram" --golden parts.csv --atol 0 --rtol 0 -q \
	> whole.log 2>&1; then
	echo "FAIL: the one-file build differs from the parts' build"
	sed 's/^/  | /' whole.log | head -20
	fail=1
fi
echo "big.sh: $name, $rows rows of $(head -1 parts.csv | tr ',' '\n' | wc -l) columns"
exit $fail
