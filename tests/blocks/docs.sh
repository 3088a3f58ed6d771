#!/bin/sh
# docs.sh - docs/blocks.md documents the block library: every type of
# blocks.def that a diagram can place has a row in the block table and a
# section of its own, the table has no other rows, and the count that the
# page states is the library's.  (SixDofAccel and IntegratorOutput are
# made by blockc, for the 6DoF blocks' accelerations and an Integrator's
# output beside its state port, and cannot be placed: a section, no
# row.)
#
#   sh docs.sh <project root>
set -u
root=$1
def=$root/blockc/blocks/blocks.def
doc=$root/docs/blocks.md
fail=0
types=$(grep -o '^BLOCK([A-Z_0-9]*, *"[A-Za-z0-9]*"' "$def" | sed 's/.*"\(.*\)"/\1/')
n=0
for t in $types; do
	grep -q "^### $t\$" "$doc" || { echo "FAIL: $t has no section"; fail=1; }
	case $t in SixDofAccel | IntegratorOutput) continue ;; esac
	n=$((n + 1))
	grep -q "^| \[$t\](#" "$doc" || { echo "FAIL: $t has no row in the block table"; fail=1; }
done
# the block table: from its header to the first line that is not a row
rows=$(awk '/^\| type \| inputs \| outputs \| states \| feedthrough \|$/ { on = 1; next }
	on && /^\|--/ { next } on && /^\| \[/ { n++; next } on { exit } END { print n + 0 }' "$doc")
[ "$rows" -eq "$n" ] || { echo "FAIL: the block table has $rows rows, the library $n placeable types"; fail=1; }
grep -q "^The library has $n block types" "$doc" || {
	echo "FAIL: docs/blocks.md does not say 'The library has $n block types'"
	fail=1
}
[ $fail -eq 0 ] && echo "docs.sh: $n block types, each with a row and a section"
exit $fail
