#!/bin/sh
# share.sh - identical derived coefficients are stored once and read by
# every block that has them, in the single process and in batch, after
# --param too (share.xml says how).
#
#   sh share.sh <blockc> <share.xml> <scratch directory>
set -u
blockc=$1
diagram=$2
mkdir -p "$3" && cd "$3" || exit 1
fail=0
bad() { echo "FAIL: $*"; fail=1; }

rm -rf c b
"$blockc" test "$diagram" --golden golden.csv --update --keep c -q \
	> c.log 2>&1 || { bad "blockc test"; sed 's/^/  | /' c.log; exit 1; }
grep -q 'tf2_a\|tf2_c' c/share.h && bad "tf2 has fields of its own"
grep -q 'tf3_a' c/share.h || bad "tf3 lost its fields"
grep -q 'p->tf1_c\[0\] \* x->tf2\[0\]' c/share.c || bad "tf2 does not read tf1's"
for args in "" "--param w=3" "--param z=0.05 --param w=0.7"; do
	# shellcheck disable=SC2086 # words
	c/model $args --out run.csv 2> run.log || { bad "run $args"; continue; }
	# y1 and y2 bit for bit; y3, computed apart, within 1e-12 of them
	awk -F, -v args="$args" 'NR > 1 {
		if ($2 != $3) { print "FAIL: " args ": y1 " $2 " != y2 " $3 " at t = " $1; bad = 1; exit }
		d = $2 - $4; if (d < 0) d = -d
		m = $2 < 0 ? -$2 : $2
		if (d > 1e-12 * (m > 1 ? m : 1)) { print "FAIL: " args ": y3 " $4 " far from " $2 " at t = " $1; bad = 1; exit }
		n++ }
		END { if (!bad && n < 500) { print "FAIL: " args ": " n " rows"; bad = 1 } exit bad }' run.csv || fail=1
done
c/model --param w=3 --out w3.csv 2>/dev/null
cmp -s w3.csv golden.csv && bad "--param w=3 changed nothing"
# the batch target reads the same fields
"$blockc" test "$diagram" --target batch --golden golden.csv --atol 0 \
	--rtol 0 -q > b.log 2>&1 || { bad "batch differs"; sed 's/^/  | /' b.log; }
[ $fail -eq 0 ] && echo "share.sh: tf2 reads tf1's coefficients, in every run"
exit $fail
