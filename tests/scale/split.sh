#!/bin/sh
# split.sh - a function written in parts computes what the whole function
# does, bit for bit.  Each diagram is built and run whole (--split-blocks
# -1: the plain path), then with its functions cut into parts of 1, 2
# and 5 blocks, so that nearly every signal crosses a part and lives in
# the Signals struct; every trace must equal the whole one exactly
# (atol = rtol = 0), and so must the CPU batch target's traced instance
# in parts of 2 blocks.
#
#   sh split.sh <blockc> <scratch directory> DIAGRAM.xml...
set -u
blockc=$1
mkdir -p "$2" && cd "$2" || exit 1
shift 2
fail=0
n=0
for d in "$@"; do
	name=$(basename "$d" .xml)
	# lookup tables read beside their diagram
	if ! "$blockc" test "$d" --golden "$name.whole.csv" --update \
		--split-blocks -1 -q > "$name.log" 2>&1; then
		echo "FAIL: $name: the whole build"
		sed 's/^/  | /' "$name.log"
		fail=1
		continue
	fi
	for k in 1 2 5; do
		rm -rf "$name.$k"
		if ! "$blockc" test "$d" --golden "$name.whole.csv" --atol 0 \
			--rtol 0 --split-blocks "$k" --keep "$name.$k" -q \
			> "$name.$k.log" 2>&1; then
			echo "FAIL: $name: in parts of $k blocks, the trace differs"
			sed 's/^/  | /' "$name.$k.log" | head -20
			fail=1
			continue
		fi
		if ! grep -q "_Signals s;" "$name.$k"/*.c; then
			echo "FAIL: $name: --split-blocks $k wrote no parts"
			fail=1
		fi
		n=$((n + 1))
	done
	# the CPU batch target of a big model steps each instance with the
	# single process's own step, in parts
	if ! "$blockc" test "$d" --target batch --golden "$name.whole.csv" \
		--atol 0 --rtol 0 --split-blocks 2 -q > "$name.batch.log" 2>&1; then
		echo "FAIL: $name: the batch target in parts of 2 blocks differs"
		sed 's/^/  | /' "$name.batch.log" | head -20
		fail=1
	else
		n=$((n + 1))
	fi
done
echo "split.sh: $n split builds (single process and batch) equal their whole build"
exit $fail
