#!/bin/sh
# limits.sh - blockc's input limits (docs/diagram-format.md, "Limits") on
# files too big to check in, generated here.
#
#   limits.sh BLOCKC
#
# Each case is compiled with -o pointing at an empty directory; it must
# give exactly the expected stderr and exit status, write nothing after an
# error, and finish within its time bound (seconds, measured on a 2-core
# machine at well under half of it; multiplied by BLOCKC_TIME_SCALE,
# which scripts/sanitize.sh sets for its instrumented build).  Prints "ok NAME" or "FAIL NAME" for
# each, then "N passed, M failed"; exits 1 if any case failed.

if [ $# -ne 1 ] || [ ! -x "$1" ]; then
	echo "usage: limits.sh BLOCKC" >&2
	exit 2
fi
blockc=$1
LC_ALL=C
export LC_ALL

tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-limits.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
trap 'exit 2' HUP INT TERM

pass=0
fail=0
scale=${BLOCKC_TIME_SCALE:-1}

# run NAME SECONDS STATUS [EXPECTED-STDERR-LINE]: compiles $tmp/NAME.xml
# and checks the status, the whole of stderr (one line, or nothing), that
# no file is left after an error, and the time.
run() {
	name=$1 limit=$(($2 * scale)) status=$3 line=$4
	xml=$tmp/$name.xml
	rm -rf "$tmp/out"
	mkdir "$tmp/out"
	start=$(date +%s)
	timeout $((limit * 4)) "$blockc" -o "$tmp/out" "$xml" \
		>"$tmp/stdout" 2>"$tmp/stderr"
	st=$?
	took=$(($(date +%s) - start))
	if [ -n "$line" ]; then
		printf '%s\n' "$line" | sed "s|%FILE%|$xml|" >"$tmp/expected"
	else
		: >"$tmp/expected"
	fi
	why=
	if [ "$st" -ne "$status" ]; then
		why="exit $st, not $status"
	elif ! cmp -s "$tmp/expected" "$tmp/stderr"; then
		why="stderr differs"
	elif [ "$st" -ne 0 ] && [ -n "$(ls -A "$tmp/out")" ]; then
		why="wrote files after an error"
	elif [ "$took" -gt "$limit" ]; then
		why="took ${took}s, more than ${limit}s"
	fi
	if [ -z "$why" ]; then
		echo "ok $name (${took}s)"
		pass=$((pass + 1))
	else
		echo "FAIL $name: $why"
		diff -u "$tmp/expected" "$tmp/stderr" | head -20 | sed 's/^/    /'
		fail=$((fail + 1))
	fi
	rm -f "$xml"
}

# 100 000 nested subsystems: libxml2 stops at 256 elements deep, long
# before any recursive pass of blockc could run out of stack.
awk 'BEGIN { n = 100000
	printf "<diagram name=\"m\">"
	for (i = 0; i < n; i++) printf "<subsystem name=\"s\">"
	for (i = 0; i < n; i++) printf "</subsystem>"
	print "</diagram>" }' >"$tmp/nesting-100000.xml"
run nesting-100000 5 1 \
	"%FILE%:1: error: elements nested more than 256 deep; the limit for subsystems is 64"

# An attribute of 1 200 002 bytes (the limit is 1 MiB).
awk 'BEGIN { printf "<diagram name=\"m\">\n  <param name=\"p\" value=\"["
	for (i = 0; i < 600000; i++) printf "1 "
	print "]\"/>"
	print "  <block type=\"Clock\" name=\"c\"/>"
	print "  <block type=\"Outport\" name=\"y\"/>"
	print "  <line from=\"c\" to=\"y\"/>"
	print "</diagram>" }' >"$tmp/attribute-too-long.xml"
run attribute-too-long 5 1 \
	"%FILE%:2: error: attribute 'value' of 'param' is 1200002 bytes long; the limit is 1048576"

# One element more than the limit of 10^6: refused from a scan of the
# text, before libxml2 builds a tree.
awk 'BEGIN { print "<diagram name=\"m\">"
	for (i = 0; i < 1000000; i++) print "<line from=\"a\" to=\"b\"/>"
	print "</diagram>" }' >"$tmp/too-many-elements.xml"
run too-many-elements 5 1 \
	"%FILE%:1000001: error: more than 1000000 elements; the limit is 1000000 (blocks, subsystems, lines and params together)"

# A file over 64 MiB (sparse: no disk used) is refused from its size.
truncate -s 67108865 "$tmp/file-too-big.xml"
run file-too-big 5 1 \
	"%FILE%: error: file is 67108865 bytes, more than the limit of 67108864"

# 10^5 blocks in a chain compile (2.4 s measured): no pass is quadratic
# in the length of a path, none recurses along it.
awk 'BEGIN { n = 100000
	print "<diagram name=\"m\">"
	print "  <block type=\"Clock\" name=\"c\"/>"
	for (i = 0; i < n - 2; i++) printf "  <block type=\"Gain\" name=\"g%d\" k=\"1\"/>\n", i
	print "  <block type=\"Outport\" name=\"y\"/>"
	print "  <line from=\"c\" to=\"g0\"/>"
	for (i = 1; i < n - 2; i++) printf "  <line from=\"g%d\" to=\"g%d\"/>\n", i - 1, i
	printf "  <line from=\"g%d\" to=\"y\"/>\n", n - 3
	print "</diagram>" }' >"$tmp/blocks-100000.xml"
run blocks-100000 15 0

# Widths (issue 16): three parameters, each a concatenation of the one
# before, ask for a 10^8-wide vector in 4 kB (over 10 GB before); b has
# 10^6 elements, the limit for a value, and c is refused at its second.
awk 'BEGIN { print "<diagram name=\"m\">"
	printf "  <param name=\"a\" tunable=\"false\" value=\"["
	for (i = 0; i < 1000; i++) printf "1 "
	print "]\"/>"
	printf "  <param name=\"b\" tunable=\"false\" value=\"["
	for (i = 0; i < 1000; i++) printf "a "
	print "]\"/>"
	printf "  <param name=\"c\" tunable=\"false\" value=\"["
	for (i = 0; i < 100; i++) printf "b "
	print "]\"/>"
	print "  <block type=\"Constant\" name=\"k\" value=\"c\"/>"
	print "  <block type=\"Outport\" name=\"y\"/>"
	print "  <line from=\"k\" to=\"y\"/>"
	print "</diagram>" }' >"$tmp/value-1e8.xml"
bs=$(awk 'BEGIN { for (i = 0; i < 100; i++) printf "b "; }')
run value-1e8 5 1 "$(printf '%s\n%s\n%s' \
	"%FILE%:4: error: in 'value': the concatenation has more than 1000000 elements (1x2000000 so far); the limit for a value is 1000000 at column 4" \
	"%FILE%:4: note: [$bs]" \
	"%FILE%:4: note:    ^")"

# constant N W: a diagram of N Constants, each W wide ([a a ...] of a
# 1x1000 a), each read by an Outport; with MUX, the first two also feed
# a Mux
constant() {
	awk -v n="$1" -v w="$2" -v mux="${3:-}" 'BEGIN { print "<diagram name=\"m\">"
	printf "  <param name=\"a\" tunable=\"false\" value=\"["
	for (i = 0; i < 1000; i++) printf "1 "
	print "]\"/>"
	printf "  <param name=\"c\" tunable=\"false\" value=\"["
	for (i = 0; i < w / 1000; i++) printf "a "
	print "]\"/>"
	for (i = 1; i <= n; i++) {
		printf "  <block type=\"Constant\" name=\"k%d\" value=\"c\"/>\n", i
		printf "  <block type=\"Outport\" name=\"y%d\"/>\n", i
		printf "  <line from=\"k%d\" to=\"y%d\"/>\n", i, i
	}
	if (mux) {
		print "  <block type=\"Mux\" name=\"both\"/>"
		print "  <block type=\"Outport\" name=\"y\"/>"
		print "  <line from=\"k1\" to=\"both:1\"/>"
		print "  <line from=\"k2\" to=\"both:2\"/>"
		print "  <line from=\"both\" to=\"y\"/>"
	}
	print "</diagram>" }'
}
# One signal 10^5 wide compiles; 10^5 + 1000 is refused at its block, and
# so is a Mux of two 60 000-wide signals.
constant 1 100000 >"$tmp/width-100000.xml"
run width-100000 5 0
constant 1 101000 >"$tmp/width-101000.xml"
run width-101000 5 1 \
	"%FILE%:4: error: output 1 of Constant 'k1' is 101000 wide; the limit for a signal is 100000"
constant 2 60000 mux >"$tmp/width-mux.xml"
run width-mux 5 1 \
	"%FILE%:10: error: output 1 of Mux 'both' is 120000 wide; the limit for a signal is 100000"
# The signals together: 11 of 10^5 are refused at the eleventh.
constant 11 100000 >"$tmp/signals-1100000.xml"
run signals-1100000 5 1 \
	"%FILE%:34: error: with Constant 'k11' the model's signals have more than 1000000 elements together; the limit is 1000000"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
