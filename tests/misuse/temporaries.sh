#!/bin/sh
# temporaries.sh BLOCKC ROOT - the temporaries that outputs are written
# to first are created exclusively, under names nobody can guess: a
# symbolic link planted at the name blockc once used for them
# (<output>.tmp.<pid>, the pid known in advance by exec) is left alone
# and the file it points to untouched, for the generated C, blockc graph
# -o and blockc fmt.  The files written get 0666 less the umask, as any
# new file, and no temporary is left behind.
. "$(dirname "$0")/lib.sh"

echo precious >"$tmp/victim"
mkdir "$tmp/out"
# planted DIR-OR-FILE... -- COMMAND...: runs COMMAND with a link to
# $tmp/victim at FILE.tmp.<its pid> for each FILE
planted() {
	files=
	while [ "$1" != -- ]; do files="$files $1"; shift; done
	shift
	# shellcheck disable=SC2016 # $$ is the inner shell's: blockc's pid
	sh -c 'files=$1; shift
	       for f in $files; do ln -s "'"$tmp"'/victim" "$f.tmp.$$"; done
	       exec "$@"' sh "$files" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
}
planted "$tmp/out/mass_spring_damper.c" "$tmp/out/mass_spring_damper.h" -- \
	"$blockc" "$msd" -o "$tmp/out"
rc=$?
if [ $rc -eq 0 ] && [ "$(cat "$tmp/victim")" = precious ] &&
   [ -f "$tmp/out/mass_spring_damper.c" ] && [ ! -L "$tmp/out/mass_spring_damper.c" ] &&
   grep -q 'mass_spring_damper_step' "$tmp/out/mass_spring_damper.c" &&
   [ ! -L "$tmp/out/mass_spring_damper.h" ]; then
	ok "blockc -o: a planted link is not written through"
else
	bad "blockc -o: exit status $rc, victim: $(cat "$tmp/victim" | head -c 60)"
fi

echo precious >"$tmp/victim"
planted "$tmp/g.dot" -- "$blockc" graph "$msd" -o "$tmp/g.dot"
rc=$?
if [ $rc -eq 0 ] && [ "$(cat "$tmp/victim")" = precious ] &&
   [ ! -L "$tmp/g.dot" ] && grep -q '^digraph' "$tmp/g.dot"; then
	ok "graph -o: a planted link is not written through"
else
	bad "graph -o: exit status $rc"
fi

echo precious >"$tmp/victim"
cp "$root/tests/fmt/messy.xml" "$tmp/messy.xml"
planted "$tmp/messy.xml" -- "$blockc" fmt "$tmp/messy.xml"
rc=$?
if [ $rc -eq 0 ] && [ "$(cat "$tmp/victim")" = precious ] &&
   [ ! -L "$tmp/messy.xml" ] &&
   cmp -s "$tmp/messy.xml" "$root/tests/fmt/messy.expected"; then
	ok "fmt: a planted link is not written through"
else
	bad "fmt: exit status $rc"
fi
find "$tmp" -name '*.tmp.*' -type l -exec rm {} +

# modes: 0666 less the umask
for u in 022 077 000; do
	rm -rf "$tmp/m"
	mkdir "$tmp/m"
	(umask $u && "$blockc" "$msd" -o "$tmp/m" &&
	 "$blockc" graph "$msd" -o "$tmp/m/g.dot") >/dev/null 2>&1
	want=$(printf '%o' $((0666 & ~0$u)))
	modes=$(stat -c %a "$tmp/m/mass_spring_damper.c" "$tmp/m/mass_spring_damper.h" \
	        "$tmp/m/g.dot" 2>/dev/null | sort -u)
	if [ "$modes" = "$want" ]; then
		ok "umask $u: new files get $want"
	else
		bad "umask $u: new files get $modes, not $want"
	fi
done
if [ -z "$(find "$tmp" -name '*.tmp.*')" ]; then
	ok "no temporary left behind"
else
	bad "temporaries left behind: $(find "$tmp" -name '*.tmp.*')"
fi
finish
