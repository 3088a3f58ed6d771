#!/bin/sh
# inputs.sh BLOCKC ROOT - no command writes over its own inputs or over
# files it did not make: blockc test --update --golden DIAGRAM, --plot
# DIAGRAM or GOLDEN, diff-trace --plot TRACE or GOLDEN, graph -o DIAGRAM
# are refused (also through another name: a link), and so is a
# generated file that would replace the diagram; blockc test --keep
# takes a new or empty directory only, so a user's main.c, trace.csv and
# build.log are never overwritten.  Each refusal exits 2, names the
# clash, and leaves every file as it was.
. "$(dirname "$0")/lib.sh"
dt=$root/tests/difftrace

cp "$msd" "$tmp/d.xml"
ln -s d.xml "$tmp/alias.xml"
cp "$exact" "$tmp/g.csv"
cp "$dt/off.csv" "$tmp/t.csv"
same() {
	cmp -s "$tmp/d.xml" "$msd" && cmp -s "$tmp/g.csv" "$exact" &&
	cmp -s "$tmp/t.csv" "$dt/off.csv"
}
# refused WHAT MESSAGE COMMAND...
refused() {
	what=$1 msg=$2
	shift 2
	if run 2 "$@" && grep -qF -- "$msg" "$tmp/stderr" && same; then
		ok "$what: refused, nothing written"
	else
		bad "$what"
		cp "$msd" "$tmp/d.xml"
		cp "$exact" "$tmp/g.csv"
		cp "$dt/off.csv" "$tmp/t.csv"
	fi
}
refused "test --update --golden DIAGRAM" \
	"blockc test: error: --golden '$tmp/d.xml' is the diagram" \
	"$blockc" test "$tmp/d.xml" --golden "$tmp/d.xml" --update
refused "test --update --golden LINK-TO-DIAGRAM" \
	"blockc test: error: --golden '$tmp/alias.xml' is the diagram" \
	"$blockc" test "$tmp/d.xml" --golden "$tmp/alias.xml" --update
refused "test --plot DIAGRAM" \
	"blockc test: error: --plot '$tmp/d.xml' is the diagram" \
	"$blockc" test "$tmp/d.xml" --golden "$tmp/g.csv" --atol 1e-9 \
	--rtol 0 --plot "$tmp/d.xml" -- --decimate 10
refused "test --plot GOLDEN" \
	"blockc test: error: --plot '$tmp/g.csv' is the golden trace" \
	"$blockc" test "$tmp/d.xml" --golden "$tmp/g.csv" --atol 1e-9 \
	--rtol 0 --plot "$tmp/g.csv" -- --decimate 10
refused "diff-trace --plot GOLDEN" \
	"blockc diff-trace: error: --plot '$tmp/g.csv' is the golden trace" \
	"$blockc" diff-trace "$tmp/t.csv" "$tmp/g.csv" --plot "$tmp/g.csv"
refused "diff-trace --plot TRACE" \
	"blockc diff-trace: error: --plot '$tmp/t.csv' is the trace" \
	"$blockc" diff-trace "$tmp/t.csv" "$tmp/g.csv" --plot "$tmp/t.csv"
refused "graph -o DIAGRAM" \
	"blockc graph: error: -o '$tmp/alias.xml' is the diagram" \
	"$blockc" graph "$tmp/d.xml" -o "$tmp/alias.xml"

# the compiler: no generated file over the diagram (a model m read from m.h)
mkdir "$tmp/gen"
cp "$msd" "$tmp/gen/mass_spring_damper.h"
if run 1 "$blockc" "$tmp/gen/mass_spring_damper.h" -o "$tmp/gen" &&
   has "$tmp/stderr" "blockc: error: cannot write '$tmp/gen/mass_spring_damper.h': it is the diagram this run reads" &&
   cmp -s "$tmp/gen/mass_spring_damper.h" "$msd" &&
   [ "$(ls -A "$tmp/gen")" = mass_spring_damper.h ]; then
	ok "blockc m.h -o its directory: refused, nothing written"
else
	bad "blockc m.h -o its directory"
fi

# --keep: a new or empty directory
mkdir "$tmp/user"
for f in main.c trace.csv build.log; do echo "mine: $f" >"$tmp/user/$f"; done
cp "$msd" "$tmp/user/mass_spring_damper.xml"
if (cd "$tmp/user" && run 2 "$blockc" test mass_spring_damper.xml --golden \
    "$exact" --atol 1e-8 --rtol 0 --keep . -- --decimate 10) &&
   grep -qF "blockc test: error: --keep '.' is not empty" "$tmp/stderr" &&
   [ "$(cat "$tmp/user/main.c" "$tmp/user/trace.csv" "$tmp/user/build.log")" = \
     "$(printf 'mine: main.c\nmine: trace.csv\nmine: build.log')" ] &&
   [ "$(ls -A "$tmp/user" | wc -l)" -eq 4 ]; then
	ok "--keep . beside the user's files: refused, nothing written"
else
	bad "--keep . beside the user's files"
fi
mkdir "$tmp/empty"
if run 0 "$blockc" test "$msd" --golden "$exact" --atol 1e-8 --rtol 0 \
    --keep "$tmp/empty" -- --decimate 10 && [ -x "$tmp/empty/model" ] &&
   [ -s "$tmp/empty/trace.csv" ]; then
	ok "--keep EMPTY-DIRECTORY: the build is kept there"
else
	bad "--keep EMPTY-DIRECTORY"
fi
if run 0 "$blockc" test "$msd" --golden "$exact" --atol 1e-8 --rtol 0 \
    --keep "$tmp/new" -- --decimate 10 && [ -s "$tmp/new/trace.csv" ]; then
	ok "--keep NEW-DIRECTORY: made, the build kept there"
else
	bad "--keep NEW-DIRECTORY"
fi
echo x >"$tmp/file"
if run 2 "$blockc" test "$msd" --golden "$exact" --keep "$tmp/file" &&
   grep -qF "blockc test: error: --keep '$tmp/file' is not a directory" \
   "$tmp/stderr" && [ "$(cat "$tmp/file")" = x ]; then
	ok "--keep FILE: refused"
else
	bad "--keep FILE"
fi
finish
