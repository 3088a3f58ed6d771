#!/bin/sh
# run.sh BLOCKC DIR ROOT - blockc graph.
#
# Two small diagrams against their expected DOT text, byte for byte:
# subsystem.xml (nested clusters, root ports, port labels, labels cut
# short) and loop.xml (an algebraic loop in red; the loop reported, exit
# status 1, the graph written all the same).  -o writes the same text;
# an invalid diagram writes nothing.  Where Graphviz is installed, dot
# must accept the graph of every diagram of ROOT/diagrams.
set -u
blockc=$1
dir=$2
root=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }

cd "$dir" || exit 1
if "$blockc" graph subsystem.xml >"$tmp/subsystem.dot" 2>"$tmp/err" &&
   [ ! -s "$tmp/err" ] && cmp -s "$tmp/subsystem.dot" subsystem.dot; then
	ok "subsystem.xml gives subsystem.dot"
else
	bad "subsystem.xml does not give subsystem.dot:"
	cat "$tmp/err"
	diff subsystem.dot "$tmp/subsystem.dot" | head -40
fi
"$blockc" graph loop.xml >"$tmp/loop.dot" 2>"$tmp/err"
rc=$?
if [ $rc -eq 1 ] && cmp -s "$tmp/loop.dot" loop.dot; then
	ok "loop.xml gives loop.dot, exit status 1"
else
	bad "loop.xml: exit status $rc, or not loop.dot:"
	diff loop.dot "$tmp/loop.dot" | head -40
fi
if grep -q "^loop.xml:10: error: algebraic loop: 2 blocks feed each other" \
    "$tmp/err"; then
	ok "the loop is reported as blockc reports it"
else
	bad "the loop is not reported:"
	cat "$tmp/err"
fi

"$blockc" graph subsystem.xml -o "$tmp/o.dot"
if cmp -s "$tmp/o.dot" subsystem.dot; then
	ok "-o FILE writes the same text"
else
	bad "-o FILE writes another text"
fi
"$blockc" graph "$root/tests/diagnostics/malformed-xml.xml" -o "$tmp/bad.dot" \
	2>"$tmp/err"
rc=$?
if [ $rc -eq 1 ] && [ ! -e "$tmp/bad.dot" ] && grep -q 'error: malformed XML' "$tmp/err"
then
	ok "an invalid diagram: reported, exit status 1, nothing written"
else
	bad "an invalid diagram: exit status $rc"
fi
for args in "" "a.xml b.xml" "--bogus subsystem.xml" "subsystem.xml -o"; do
	"$blockc" graph $args >/dev/null 2>&1
	rc=$?
	[ $rc -eq 2 ] && ok "graph $args: exit status 2" ||
		bad "graph $args: exit status $rc, not 2"
done
if "$blockc" graph --help | grep -q '^usage: blockc graph'; then
	ok "--help"
else
	bad "--help"
fi

if command -v dot >/dev/null 2>&1; then
	for d in "$root"/diagrams/*.xml "$root"/diagrams/nasa/*.xml \
	         "$dir"/subsystem.xml "$dir"/loop.xml; do
		name=${d#"$root"/}
		if "$blockc" graph "$d" 2>/dev/null | dot -Tsvg >"$tmp/g.svg" 2>"$tmp/err" &&
		   [ ! -s "$tmp/err" ] && grep -q '</svg>' "$tmp/g.svg"; then
			ok "dot -Tsvg accepts the graph of $name"
		else
			bad "dot -Tsvg on the graph of $name:"
			cat "$tmp/err"
		fi
	done
else
	echo "skip: no dot (Graphviz) to render the graphs"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
