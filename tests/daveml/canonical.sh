#!/bin/sh
# canonical.sh BLOCKC NASADIR - `blockc import-dml` writes each of NASA's
# DAVE-ML files as a diagram that `blockc fmt --check` accepts, byte for
# byte the same on a second run; the C that the diagram compiles to is
# the same on a second run too.
set -u
blockc=$1 nasa=$2
[ -d "$nasa" ] || { echo "no $nasa: skipped"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-dml.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
for f in "$nasa"/F16/*.dml "$nasa"/models/*.dml; do
	m=$(basename "$f" .dml)
	ok=1
	"$blockc" import-dml "$f" -o "$tmp/$m.xml" && "$blockc" import-dml "$f" >"$tmp/$m.2.xml" || ok=0
	[ $ok -eq 1 ] && cmp -s "$tmp/$m.xml" "$tmp/$m.2.xml" || { echo "FAIL $m: two imports differ"; ok=0; }
	[ $ok -eq 1 ] && "$blockc" fmt --check "$tmp/$m.xml" || { echo "FAIL $m: not canonical"; ok=0; }
	[ $ok -eq 1 ] && "$blockc" "$tmp/$m.xml" -o "$tmp/c1" && "$blockc" "$tmp/$m.xml" -o "$tmp/c2" &&
		cmp -s "$tmp/c1/$m.c" "$tmp/c2/$m.c" || { echo "FAIL $m: the C differs"; ok=0; }
	if [ $ok -eq 1 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); fi
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
