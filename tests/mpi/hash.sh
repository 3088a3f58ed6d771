#!/bin/sh
# hash.sh BLOCKC DIAGRAM - the partition hash that MPI ranks compare at
# start-up covers every value of the model, not its structure alone.
#
# DIAGRAM is kvasnica_longitudinal (its own 5-rank partition).  Its den
# made tunable="false" and then one coefficient of it changed
# (1.1338 -> 2.1338, a value folded into the generated expressions) must
# give another hash; so must a changed tunable default and a changed
# step.  The same diagram at another path, written to another directory,
# must give the same hash.
set -u
blockc=$1
diagram=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-hash.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0

# hash NAME: generates $tmp/NAME.xml into $tmp/NAME/ and prints the hash
# of its brt_Partition (the string after the model's descriptor)
hash() {
	mkdir -p "$tmp/$1"
	"$blockc" -q --target mpi "$tmp/$1.xml" -o "$tmp/$1" || return 1
	sed -n '/^const brt_Partition/{n;n;s/^\t"\([0-9a-f]*\)",$/\1/p;}' \
		"$tmp/$1/kvasnica_longitudinal_mpi.c"
}
sed 's|<param name="den" value="\[1 1.1338 |<param name="den" tunable="false" value="[1 1.1338 |' \
	"$diagram" >"$tmp/fixed.xml"
sed 's|1.1338|2.1338|' "$tmp/fixed.xml" >"$tmp/fixed2.xml"
sed 's|1.1338|2.1338|' "$diagram" >"$tmp/tunable2.xml"
sed 's|step="0.01"|step="0.02"|' "$diagram" >"$tmp/step.xml"
mkdir -p "$tmp/elsewhere"
cp "$diagram" "$tmp/elsewhere/tunable.xml"
cp "$diagram" "$tmp/tunable.xml"
if cmp -s "$tmp/fixed.xml" "$tmp/fixed2.xml" || cmp -s "$diagram" "$tmp/fixed.xml" ||
   cmp -s "$diagram" "$tmp/step.xml"; then
	echo "FAIL: the edits did not apply to $diagram"
	exit 1
fi
for n in fixed fixed2 tunable tunable2 step elsewhere/tunable; do
	h=$(hash $n)
	if [ -z "$h" ]; then
		echo "FAIL: no partition hash for $n.xml"
		exit 1
	fi
	eval "h_$(echo $n | tr / _)=$h"
done
# differ WHAT A B
differ() {
	if [ "$2" != "$3" ]; then
		echo "ok $1: $2 and $3"
	else
		echo "FAIL $1: both have hash $2"
		fail=1
	fi
}
# shellcheck disable=SC2154 # set by eval above
differ "a fixed coefficient changed (den[2] 1.1338 -> 2.1338, tunable=\"false\")" \
	"$h_fixed" "$h_fixed2"
# shellcheck disable=SC2154
differ "a tunable default changed" "$h_tunable" "$h_tunable2"
# shellcheck disable=SC2154
differ "the step changed" "$h_tunable" "$h_step"
# shellcheck disable=SC2154
differ "den made tunable=\"false\"" "$h_tunable" "$h_fixed"
# shellcheck disable=SC2154
if [ "$h_elsewhere_tunable" = "$h_tunable" ]; then
	echo "ok the same diagram in another directory: the same hash $h_tunable"
else
	echo "FAIL the same diagram in another directory: $h_elsewhere_tunable, not $h_tunable"
	fail=1
fi
exit $fail
