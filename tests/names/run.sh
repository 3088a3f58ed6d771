#!/bin/sh
# run.sh BLOCKC DIR - the C names test.  gen.sh writes diagrams whose
# block, subsystem, port and parameter names are reserved words and
# macros, longer than C99's 63 significant characters, or another name's
# generated identifier.  For each: blockc must accept it; its c, batch and
# mpi sources must compile without a warning under gcc and clang with
# -std=c99 -Wall -Wextra -pedantic -Werror, and the model as C++ under
# g++; no identifier may pass 63 characters; and the single-process
# executable (built and run by blockc test, with the options in
# NAME.args if any) must give at t = 0 the values worked out by hand in
# NAME.expect, under the user's own column names.
set -u
blockc=$1
here=$2
root=$here/../..
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }

sh "$here/gen.sh" "$tmp" || exit 1
for d in "$tmp"/*.xml; do
	name=$(basename "$d" .xml)
	out=$tmp/$name
	mkdir -p "$out"
	if ! "$blockc" "$d" -o "$out" ||
	   ! "$blockc" --target batch "$d" -o "$out" ||
	   ! "$blockc" -q --target mpi --ranks 2 "$d" -o "$out"; then
		bad "$name: blockc failed"
		continue
	fi
	ok "$name: blockc accepts it"
	for cc in gcc clang; do
		command -v $cc >/dev/null 2>&1 || continue
		for src in "$out"/*.c; do
			cflags=
			case $src in *_batch.c) cflags=-fopenmp ;; esac
			if $cc -std=c99 -Wall -Wextra -pedantic -Werror -O1 $cflags -c \
			    -I"$root/runtime" -I"$out" "$src" -o "$tmp/x.o" \
			    2>"$tmp/cc.log"; then
				ok "$name: $(basename "$src") compiles cleanly with $cc"
			else
				bad "$name: $(basename "$src"): $cc warnings or errors"
				head -20 "$tmp/cc.log"
			fi
		done
	done
	# nvcc compiles the model as C++ (--target cuda): C++'s keywords too
	if command -v g++ >/dev/null 2>&1; then
		if g++ -x c++ -std=c++14 -Wall -Wextra -Werror -fsyntax-only \
		    -I"$root/runtime" "$out/$name.c" 2>"$tmp/cc.log"; then
			ok "$name: $name.c compiles as C++ (g++)"
		else
			bad "$name: $name.c is not valid C++"
			head -20 "$tmp/cc.log"
		fi
	fi
	# no identifier of the C (strings and comments aside) passes the 63
	# characters C99 tells apart
	long=$(cat "$out"/*.c "$out"/*.h | grep -v '^ \*\|^/\*' |
	       sed -e 's|/\*.*\*/||g' -e 's|"[^"]*"||g' |
	       grep -oE '[A-Za-z_][A-Za-z0-9_]{63,}' | head -3)
	if [ -n "$long" ]; then
		bad "$name: identifiers longer than 63 characters: $long"
	else
		ok "$name: every identifier within 63 characters"
	fi
	args=
	[ -f "$tmp/$name.args" ] && args=$(cat "$tmp/$name.args")
	# shellcheck disable=SC2086 # the run options, one word each
	if ! "$blockc" test "$d" --update --golden "$tmp/$name.csv" -q \
	    -- --stop 0 $args >"$tmp/run.log" 2>&1; then
		bad "$name: the model did not build or run"
		head -20 "$tmp/run.log"
		continue
	fi
	# the first row after the header, as "column value" lines
	grep -v '^#' "$tmp/$name.csv" | head -2 | awk -F, '
		NR == 1 { for (i = 1; i <= NF; i++) col[i] = $i; next }
		{ for (i = 1; i <= NF; i++) print col[i], $i }' >"$tmp/$name.got"
	while read -r col want; do
		got=$(awk -v c="$col" '$1 == c { print $2 }' "$tmp/$name.got")
		if [ -z "$got" ]; then
			bad "$name: no column '$col' in the trace"
		elif awk -v g="$got" -v w="$want" 'BEGIN {
		    if (w == "inf" || w == "-inf") exit !(g == w)
		    exit !(g + 0 == w + 0) }'; then
			ok "$name: $col = $want"
		else
			bad "$name: $col = $got, not $want"
		fi
	done <"$tmp/$name.expect"
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
