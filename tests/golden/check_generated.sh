#!/bin/sh
# check_generated.sh BLOCKC ROOT - the generated/ golden set.
#
# For every diagram in ROOT/diagrams: blockc's output must equal the
# checked-in ROOT/generated/<model>/ byte for byte, must be identical on a
# second run, and must compile without a warning under gcc and clang with
# -std=c99 -Wall -Wextra -pedantic -Werror.  Then a one-parameter edit of
# the Kvasnica diagram must change exactly one line of generated code.
# To refresh the golden set after a deliberate change: scripts/regenerate.sh.
set -u
blockc=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }

for d in "$root"/diagrams/*.xml "$root"/diagrams/nasa/*.xml "$root"/diagrams/f16/*.xml; do
	name=$(basename "$d" .xml)
	rel=${d#"$root"/diagrams/}
	rel=${rel%.xml}   # generated/<rel>: nasa/atmos_01 for diagrams/nasa/
	mkdir -p "$tmp/a/$name" "$tmp/b/$name"
	target=c
	grep -q 'partition="' "$d" && target=mpi
	if ! "$blockc" -q --target $target "$d" -o "$tmp/a/$name" ||
	   ! "$blockc" --target batch "$d" -o "$tmp/a/$name" ||
	   ! "$blockc" --target cuda "$d" -o "$tmp/a/$name"; then
		bad "$name: blockc failed"
		continue
	fi
	"$blockc" -q --target $target "$d" -o "$tmp/b/$name"
	"$blockc" --target batch "$d" -o "$tmp/b/$name"
	"$blockc" --target cuda "$d" -o "$tmp/b/$name"
	if diff -r "$tmp/a/$name" "$root/generated/$rel" >"$tmp/diff"; then
		ok "$name: matches generated/$rel"
	else
		bad "$name: differs from generated/$rel (run scripts/regenerate.sh)"
		head -40 "$tmp/diff"
	fi
	if diff -r "$tmp/a/$name" "$tmp/b/$name" >/dev/null; then
		ok "$name: deterministic"
	else
		bad "$name: two runs differ"
	fi
	for cc in gcc clang; do
		command -v $cc >/dev/null 2>&1 || continue
		for src in "$tmp/a/$name"/*.c; do
			cflags=
			case $src in *_batch.c) cflags=-fopenmp ;; esac
			f=$(basename "$src")
			if $cc -std=c99 -Wall -Wextra -pedantic -Werror -O2 $cflags -c \
			    -I"$root/runtime" -I"$tmp/a/$name" "$src" -o "$tmp/$name.o" \
			    2>"$tmp/cc.log"; then
				ok "$name: $f compiles cleanly with $cc"
			else
				bad "$name: $f: $cc warnings or errors"
				cat "$tmp/cc.log"
			fi
		done
	done
	# the model is valid C++ too: nvcc compiles it into the CUDA target
	if command -v g++ >/dev/null 2>&1; then
		if g++ -x c++ -std=c++14 -Wall -Wextra -Werror -fsyntax-only \
		    -I"$root/runtime" "$tmp/a/$name/$name.c" 2>"$tmp/cc.log"; then
			ok "$name: $name.c compiles as C++ (g++)"
		else
			bad "$name: $name.c is not valid C++"
			cat "$tmp/cc.log"
		fi
	fi
	nvcc=${CUDACXX:-$(command -v nvcc || echo /usr/local/cuda/bin/nvcc)}
	if [ -x "$nvcc" ]; then
		if "$nvcc" -O2 -arch=sm_75 --expt-relaxed-constexpr \
		    -Xcompiler -Wall,-Wextra -Werror all-warnings \
		    -c -I"$root/runtime" -I"$tmp/a/$name" \
		    "$tmp/a/$name/${name}_cuda.cu" -o "$tmp/$name.o" 2>"$tmp/cc.log"; then
			ok "$name: ${name}_cuda.cu compiles cleanly with nvcc"
		else
			bad "$name: ${name}_cuda.cu: nvcc warnings or errors"
			cat "$tmp/cc.log"
		fi
	else
		echo "skip $name: no nvcc for ${name}_cuda.cu"
	fi
done

# One parameter value changed in the diagram: one line changes.
sed 's/1\.1338 62\.7975/1.2 62.7975/' "$root/diagrams/kvasnica_longitudinal.xml" \
	>"$tmp/kvasnica_longitudinal.xml"
mkdir -p "$tmp/edit"
"$blockc" "$tmp/kvasnica_longitudinal.xml" -o "$tmp/edit"
n=$(diff "$tmp/edit/kvasnica_longitudinal.c" "$tmp/a/kvasnica_longitudinal/kvasnica_longitudinal.c" | grep -c '^>')
h=$(diff "$tmp/edit/kvasnica_longitudinal.h" "$tmp/a/kvasnica_longitudinal/kvasnica_longitudinal.h" | grep -c '^>')
if [ "$n" -eq 1 ] && [ "$h" -eq 0 ]; then
	ok "one parameter edit changes one generated line"
else
	bad "one parameter edit changed $n lines of the source and $h of the header"
fi

# One block's wiring changed (the spring and the damper swap inputs of the
# Sum): every changed line of the generated source lies in that block's
# group (from its "/* Sum 'net_force'" comment to the next blank line),
# but for the model hash in the descriptor, which the wiring is part of.
sed -e 's|<line from="damper" to="net_force:2"/>|<line from="spring" to="net_force:2"/>|' \
    -e 's|<line from="spring" to="net_force:3"/>|<line from="damper" to="net_force:3"/>|' \
	"$root/diagrams/mass_spring_damper.xml" >"$tmp/mass_spring_damper.xml"
mkdir -p "$tmp/wire"
"$blockc" "$tmp/mass_spring_damper.xml" -o "$tmp/wire"
old=$tmp/a/mass_spring_damper/mass_spring_damper.c
new=$tmp/wire/mass_spring_damper.c
# the group of each changed line, on the side where it stands
outside=$( { diff --old-line-format='o %dn
' --new-line-format='n %dn
' --unchanged-line-format= "$old" "$new"; } |
	awk -v old="$old" -v new="$new" '
		function group(file, n,   line, k, g) {
			g = "-"
			for (k = 1; (getline line < file) > 0 && k <= n; k++) {
				if (line ~ /^\t\/\* [A-Za-z]+ '\''/)
					g = line
				else if (line == "")
					g = "-"
				if (k == n && line ~ /^\t"[0-9a-f]+",$/)
					g = "hash"
			}
			close(file)
			return g
		}
		{ g = group($1 == "o" ? old : new, $2)
		  if (g != "hash" && g !~ /'\''net_force'\''/) print $1 " " $2 ": " g }')
changed=$(diff "$old" "$new" | grep -c '^[<>]')
if [ "$changed" -gt 0 ] && [ -z "$outside" ]; then
	ok "a wiring edit changes only its block's group ($changed lines)"
else
	bad "a wiring edit changed $changed lines, these outside its block:"
	echo "$outside"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
