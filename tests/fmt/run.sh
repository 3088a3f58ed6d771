#!/bin/sh
# run.sh BLOCKC DIR ROOT - blockc fmt.
#
# Every diagram of ROOT/diagrams is in canonical form; DIR/messy.xml gives
# the hand-written DIR/messy.expected, also in place and from CRLF lines;
# fmt(fmt(x)) == fmt(x) for every diagram of the project; comments and
# the spelling of numbers survive; --check's exit status and list; an
# invalid diagram is reported as blockc reports it and no file is
# touched; command-line mistakes exit with status 2.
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

# the project's own diagrams
if "$blockc" fmt --check "$root"/diagrams/*.xml "$root"/diagrams/nasa/*.xml \
    >"$tmp/out" 2>&1; then
	ok "diagrams/ and diagrams/nasa/ are canonical"
else
	bad "not canonical (run blockc fmt on them):"
	cat "$tmp/out"
fi

# the messy diagram, printed, in place, and with CRLF line ends
if "$blockc" fmt --stdout "$dir/messy.xml" >"$tmp/stdout.xml" &&
   cmp -s "$tmp/stdout.xml" "$dir/messy.expected"; then
	ok "messy.xml gives messy.expected"
else
	bad "messy.xml does not give messy.expected:"
	diff "$dir/messy.expected" "$tmp/stdout.xml" | head -40
fi
cp "$dir/messy.xml" "$tmp/messy.xml"
if "$blockc" fmt "$tmp/messy.xml" && cmp -s "$tmp/messy.xml" "$dir/messy.expected"
then
	ok "in place: the file becomes messy.expected"
else
	bad "in place: the file is not messy.expected"
fi
if ls "$tmp" | grep -q '\.tmp\.'; then
	bad "a temporary file was left behind"
else
	ok "no temporary file left behind"
fi
sed 's/$/\r/' "$dir/messy.xml" >"$tmp/crlf.xml"
if "$blockc" fmt --stdout "$tmp/crlf.xml" | cmp -s - "$dir/messy.expected"; then
	ok "CRLF line ends give the same text"
else
	bad "CRLF line ends give another text"
fi

# idempotence: over every diagram of the project that fmt accepts
n=0
for f in "$root"/diagrams/*.xml "$root"/diagrams/nasa/*.xml \
         "$root"/tests/*/*.xml "$root"/tests/*/*/*.xml; do
	[ -f "$f" ] || continue
	"$blockc" fmt --stdout "$f" >"$tmp/once.xml" 2>/dev/null || continue
	"$blockc" fmt --stdout "$tmp/once.xml" >"$tmp/twice.xml"
	if ! cmp -s "$tmp/once.xml" "$tmp/twice.xml"; then
		bad "fmt(fmt(x)) != fmt(x) for $f"
		diff "$tmp/once.xml" "$tmp/twice.xml" | head -20
	fi
	n=$((n + 1))
done
[ "$n" -gt 50 ] && ok "fmt(fmt(x)) == fmt(x) for the $n diagrams of the project" ||
	bad "idempotence checked on $n diagrams only"
cp "$dir/messy.expected" "$tmp/canonical.xml"
touch -d '2000-01-01' "$tmp/canonical.xml"
"$blockc" fmt "$tmp/canonical.xml"
if [ -z "$(find "$tmp/canonical.xml" -newer "$dir/messy.expected")" ] &&
   cmp -s "$tmp/canonical.xml" "$dir/messy.expected"; then
	ok "a canonical file is left untouched"
else
	bad "a canonical file was rewritten"
fi

# comments and numbers as written
for s in 'A diagram written by hand, carelessly' '<!-- spelled as written -->' \
         '      its indentation too (the spaces ending a line go).' \
         '<!-- trailing --> <!-- and another -->' '<!-- after the root -->' \
         'value="1e3"' 'value=".50"' 'stop="1E1"' 'after="+2"' 'time="1.0"' \
         "k=\"k*[1 0.5]'\""; do
	if grep -qF -- "$s" "$tmp/stdout.xml"; then
		ok "kept: $s"
	else
		bad "lost: $s"
	fi
done

# --check
"$blockc" fmt --check "$dir/messy.xml" "$tmp/canonical.xml" >"$tmp/out" 2>&1
rc=$?
if [ $rc -eq 1 ] &&
   [ "$(cat "$tmp/out")" = "$dir/messy.xml: not in canonical form" ]; then
	ok "--check lists the file that is not canonical, exit status 1"
else
	bad "--check: exit status $rc, output:"
	cat "$tmp/out"
fi
if "$blockc" fmt --check "$tmp/canonical.xml" >"$tmp/out" 2>&1 &&
   [ ! -s "$tmp/out" ]; then
	ok "--check on a canonical file: exit status 0, nothing printed"
else
	bad "--check on a canonical file"
fi

# invalid diagrams: the error as blockc gives it, and no file touched
cp "$dir/malformed.xml" "$tmp/malformed.xml"
cp "$dir/messy.xml" "$tmp/messy2.xml"
cp "$root/tests/diagnostics/doctype-refused.xml" "$tmp/doctype.xml"
"$blockc" fmt "$tmp/messy2.xml" "$tmp/malformed.xml" "$tmp/doctype.xml" \
	>"$tmp/out" 2>"$tmp/err"
rc=$?
"$blockc" "$tmp/malformed.xml" 2>"$tmp/blockc.err" >/dev/null
if [ $rc -eq 1 ] &&
   grep -q "^$tmp/malformed.xml:8: error: malformed XML" "$tmp/err" &&
   grep -qF "$(head -1 "$tmp/blockc.err")" "$tmp/err" &&
   grep -q "^$tmp/doctype.xml:3: error: a DOCTYPE is not allowed" "$tmp/err"
then
	ok "invalid diagrams: reported as blockc reports them, exit status 1"
else
	bad "invalid diagrams: exit status $rc, messages:"
	cat "$tmp/err"
fi
if cmp -s "$tmp/malformed.xml" "$dir/malformed.xml" &&
   cmp -s "$tmp/messy2.xml" "$dir/messy.xml" &&
   cmp -s "$tmp/doctype.xml" "$root/tests/diagnostics/doctype-refused.xml"; then
	ok "invalid diagrams: no file touched, not even the valid one"
else
	bad "invalid diagrams: a file was changed"
fi
"$blockc" fmt --check "$tmp/malformed.xml" >/dev/null 2>&1
rc=$?
[ $rc -eq 1 ] && ok "--check on a malformed file: exit status 1" ||
	bad "--check on a malformed file: exit status $rc"

# the command line
for args in "" "--bogus $tmp/canonical.xml" "--check --stdout $tmp/canonical.xml"
do
	"$blockc" fmt $args >/dev/null 2>&1
	rc=$?
	[ $rc -eq 2 ] && ok "fmt $args: exit status 2" ||
		bad "fmt $args: exit status $rc, not 2"
done
if "$blockc" fmt --help | grep -q '^usage: blockc fmt'; then
	ok "--help"
else
	bad "--help"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
