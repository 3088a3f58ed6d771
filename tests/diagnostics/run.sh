#!/bin/sh
# run.sh - the diagnostics tests of blockc.
#
#   run.sh BLOCKC DIR
#
# DIR holds one small diagram per rule, NAME.xml, named after the rule it
# breaks, and beside it NAME.expected: a first line "exit N" (blockc's exit
# status) and then exactly the lines blockc must write to stderr, with
# %FILE% standing for the path of the diagram as it is passed to blockc
# (DIR/NAME.xml).  Each diagram is compiled with -o pointing at an empty
# directory, which must still be empty afterwards when the exit status is
# not 0: no file is written after an error.  When NAME.args exists, its
# words are passed to blockc before the diagram (--target mpi, say).  A
# few command-line cases follow the corpus.
#
# Prints "ok NAME" or "FAIL NAME" and a diff for each case, then
# "N passed, M failed"; exits 1 if any case failed.

if [ $# -ne 2 ] || [ ! -x "$1" ] || [ ! -d "$2" ]; then
	echo "usage: run.sh BLOCKC DIR" >&2
	exit 2
fi
blockc=$1
dir=${2%/}

# Messages from strerror() and libxml2 in English, always.
LC_ALL=C
export LC_ALL

tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-diag.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
trap 'exit 2' HUP INT TERM

pass=0
fail=0

# check NAME EXPECTED-FILE STATUS STDERR-FILE [OUTDIR]: compares and reports.
check() {
	name=$1 expected=$2 status=$3 stderr=$4 outdir=$5
	why=
	{ echo "exit $status"; cat "$stderr"; } >"$tmp/actual"
	if ! cmp -s "$expected" "$tmp/actual"; then
		why="stderr or exit status differs"
	elif [ -s "$tmp/stdout" ]; then
		why="wrote to stdout"
	elif [ -n "$outdir" ] && [ "$status" -ne 0 ] &&
	     [ -n "$(ls -A "$outdir")" ]; then
		why="wrote files after an error: $(ls -A "$outdir" | tr '\n' ' ')"
	fi
	if [ -z "$why" ]; then
		echo "ok $name"
		pass=$((pass + 1))
	else
		echo "FAIL $name: $why"
		diff -u "$expected" "$tmp/actual" | sed 's/^/    /'
		if [ -s "$tmp/stdout" ]; then
			echo "    stdout:"
			sed 's/^/    /' "$tmp/stdout"
		fi
		fail=$((fail + 1))
	fi
}

# Replaces every %FILE% of the expected file $1 by $2, into $tmp/expected.
substitute() {
	FILE=$2 awk '{
		out = ""
		while ((i = index($0, "%FILE%")) > 0) {
			out = out substr($0, 1, i - 1) ENVIRON["FILE"]
			$0 = substr($0, i + 6)
		}
		print out $0
	}' "$1" >"$tmp/expected"
}

for xml in "$dir"/*.xml; do
	[ -e "$xml" ] || continue
	name=$(basename "$xml" .xml)
	if [ ! -f "$dir/$name.expected" ]; then
		echo "FAIL $name: no $name.expected"
		fail=$((fail + 1))
		continue
	fi
	substitute "$dir/$name.expected" "$xml"
	rm -rf "$tmp/out"
	mkdir "$tmp/out"
	args=
	[ -f "$dir/$name.args" ] && args=$(cat "$dir/$name.args")
	# shellcheck disable=SC2086 # the words of NAME.args, split
	"$blockc" $args -o "$tmp/out" "$xml" >"$tmp/stdout" 2>"$tmp/stderr"
	check "$name" "$tmp/expected" $? "$tmp/stderr" "$tmp/out"
done

# ---- the command line ------------------------------------------------------

# cmdline NAME EXPECTED-STATUS EXPECTED-STDERR-FIRST-LINE ARGS...: runs
# blockc with ARGS and checks the status and the first line of stderr
# (the usage text after it is not this test's business).
cmdline() {
	name=$1 status=$2 line=$3
	shift 3
	{ echo "exit $status"; echo "$line"; } >"$tmp/expected"
	"$blockc" "$@" >"$tmp/stdout" 2>"$tmp/stderr.all"
	st=$?
	sed -n 1p "$tmp/stderr.all" >"$tmp/stderr"
	check "cmdline-$name" "$tmp/expected" $st "$tmp/stderr" ""
}

good=$tmp/good.xml
cat >"$good" <<'EOF'
<diagram name="good">
  <block type="Clock" name="c"/>
  <block type="Outport" name="y"/>
  <line from="c" to="y"/>
</diagram>
EOF
mkdir "$tmp/cl" "$tmp/empty"

cmdline no-argument 2 "usage: blockc [options] DIAGRAM.xml"
cmdline missing-file 1 \
	"$tmp/no-such-diagram.xml: error: cannot open: No such file or directory" \
	-o "$tmp/empty" "$tmp/no-such-diagram.xml"
cmdline directory-as-diagram 1 "$tmp/cl: error: not a regular file" \
	-o "$tmp/empty" "$tmp/cl"
cmdline output-directory-under-a-file 2 \
	"blockc: error: cannot make output directory '$good/sub': '$good' is not a directory" \
	-o "$good/sub" "$good"
cmdline output-not-a-directory 2 \
	"blockc: error: output '$good' is not a directory" -o "$good" "$good"
cmdline unknown-option 2 "blockc: error: unknown or incomplete option '--frobnicate'" \
	--frobnicate "$good"
cmdline option-without-argument 2 "blockc: error: unknown or incomplete option '-o'" \
	"$good" -o
cmdline two-diagrams 2 "blockc: error: more than one diagram given" \
	-o "$tmp/empty" "$good" "$good"
cmdline unknown-target 2 "blockc: error: unknown target 'fortran'" \
	--target fortran "$good"
cmdline ranks-without-mpi 2 "blockc: error: --ranks needs --target mpi" \
	--ranks 2 "$good"
cmdline ranks-not-a-number 2 \
	"blockc: error: --ranks takes a number of ranks, 1 to 4096, not 'two'" \
	--target mpi --ranks two "$good"
cmdline unknown-dump-pass 2 \
	"blockc: error: unknown pass 'parse' for -d (read, elab, sort)" -d parse "$good"
if [ -z "$(ls -A "$tmp/empty")" ]; then
	echo "ok cmdline-no-output"
	pass=$((pass + 1))
else
	echo "FAIL cmdline-no-output: a failed command line wrote files:" \
	     $(ls -A "$tmp/empty")
	fail=$((fail + 1))
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
