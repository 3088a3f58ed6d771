#!/bin/sh
# run.sh - the tests of blockc diff-trace, the trace comparer.
#
#   run.sh BLOCKC DIR [--large]
#
# DIR holds small hand-written traces whose verdict against golden.csv
# (or nan-golden.csv) is known by construction: the same values spelled
# otherwise, values off by binary-exact amounts at known times, a column
# missing, a trace cut short.  The cases below generate the rest with
# awk: a bump shifted in time by 0.05 s, a spike between the trace's
# samples, sin at 10 Hz against sin at 100 Hz, malformed files.  Each
# case checks the exit status and, where it matters, an exact line of
# the report (the first divergence: time, column, both values) or of
# the error.  --large instead compares traces of 10^6 rows, generated
# here, and checks that each comparison takes a few seconds at most.
#
# Prints "ok NAME" or "FAIL NAME" and what differed for each case, then
# "N passed, M failed"; exits 1 if any case failed.

if [ $# -lt 2 ] || [ ! -x "$1" ] || [ ! -d "$2" ]; then
	echo "usage: run.sh BLOCKC DIR [--large]" >&2
	exit 2
fi
blockc=$1
dir=${2%/}
large=$3

# Messages from strerror() in English, numbers with a '.', always.
LC_ALL=C
export LC_ALL

tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-difftrace.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
trap 'exit 2' HUP INT TERM

pass=0
fail=0

ok() {
	echo "ok $1"
	pass=$((pass + 1))
}

bad() {
	echo "FAIL $1: $2"
	for f in "$tmp/stdout" "$tmp/stderr"; do
		if [ -s "$f" ]; then
			echo "    $(basename "$f"):"
			sed 's/^/    /' "$f"
		fi
	done
	fail=$((fail + 1))
}

# dt NAME STATUS LINE ARGS...: runs blockc diff-trace ARGS and checks its
# exit status, and that LINE (unless empty) is a whole line of what it
# printed: of stdout for status 0 and 1, of stderr for status 2, when
# stdout must stay empty.
dt() {
	name=$1 status=$2 line=$3
	shift 3
	"$blockc" diff-trace "$@" >"$tmp/stdout" 2>"$tmp/stderr"
	st=$?
	where=$tmp/stdout
	[ "$status" -eq 2 ] && where=$tmp/stderr
	if [ "$st" -ne "$status" ]; then
		bad "$name" "exit status $st, expected $status"
	elif [ -n "$line" ] && ! grep -qxF -- "$line" "$where"; then
		bad "$name" "no line '$line' in $(basename "$where")"
	elif [ "$status" -eq 2 ] && [ -s "$tmp/stdout" ]; then
		bad "$name" "wrote a report after an error"
	elif [ "$status" -ne 2 ] && [ -s "$tmp/stderr" ]; then
		bad "$name" "wrote to stderr"
	else
		ok "$name"
	fi
}

# has NAME PATTERN: the last dt's stdout has a line matching the ERE.
has() {
	if grep -qE -- "$2" "$tmp/stdout"; then
		ok "$1"
	else
		bad "$1" "no line matching '$2' in stdout"
	fi
}

g=$dir/golden.csv

if [ "$large" = --large ]; then
	# 10^6 rows of three columns at 1 kHz; the trace differs at its last
	# row only, so the whole of both files must be read to find it.
	awk -v tr="$tmp/large-trace.csv" 'BEGIN {
		print "# 10^6 rows"; print "time,a,b,c"
		print "time,a,b,c" > tr
		for (i = 0; i < 1000000; i++) {
			t = i / 1000
			row = sprintf("%.17g,%.17g,%.17g,%.17g", t, sin(t), cos(t), t * t)
			print row
			if (i == 999999)
				row = sprintf("%.17g,%.17g,%.17g,%.17g", t, sin(t), cos(t), 1)
			print row > tr
		}
	}' >"$tmp/large-golden.csv"
	for c in same differs; do
		trace=$tmp/large-golden.csv status=0
		line="pass: 3 columns within tolerance"
		if [ $c = differs ]; then
			trace=$tmp/large-trace.csv status=1
			line="first divergence: t = 999.999, column c: trace 1, golden 999998.000001, |difference| 999997.000001 > tolerance 0.000999999000001"
		fi
		start=$(date +%s)
		dt "large-$c" $status "$line" "$trace" "$tmp/large-golden.csv"
		secs=$(($(date +%s) - start))
		if [ "$secs" -le 10 ]; then
			ok "large-$c-time"
		else
			bad "large-$c-time" "took $secs s for 10^6 rows"
		fi
	done
	echo "$pass passed, $fail failed"
	[ "$fail" -eq 0 ]
	exit
fi

# ---- the hand-written traces -----------------------------------------------

dt identical 0 "pass: 3 columns within tolerance" "$dir/same.csv" "$g"
has identical-table '^alpha +0 +0 +2e-09 +pass$'
dt self 0 "pass: 3 columns within tolerance" "$g" "$g"
dt quiet-pass 0 "pass: 3 columns within tolerance" -q "$g" "$g"
if [ "$(wc -l <"$tmp/stdout")" -eq 1 ]; then
	ok quiet-pass-one-line
else
	bad quiet-pass-one-line "-q printed more than the verdict"
fi

# alpha is 0.5 too high at t = 0.5 and 0.75, v[2] 0.125 at t = 0.25.
dt off 1 "first divergence: t = 0.5, column alpha: trace 2.5, golden 2, |difference| 0.5 > tolerance 0.25" \
	--atol 0.25 --rtol 0 "$dir/off.csv" "$g"
has off-table '^alpha +0\.5 +0\.5 +0\.25 +FAIL \(2 of 5 points\)$'
has off-verdict '^FAIL: 1 of 3 columns out of tolerance$'
# The earliest point over all columns, not the first column's.
dt off-earliest 1 "first divergence: t = 0.25, column v[2]: trace 10.125, golden 10, |difference| 0.125 > tolerance 0.1" \
	--atol 0.1 --rtol 0 "$dir/off.csv" "$g"
dt off-default 1 "FAIL: 2 of 3 columns out of tolerance" "$dir/off.csv" "$g"
dt off-quiet 1 "first divergence: t = 0.5, column alpha: trace 2.5, golden 2, |difference| 0.5 > tolerance 0.25" \
	-q --atol 0.25 --rtol 0 "$dir/off.csv" "$g"
if ! grep -q pass "$tmp/stdout"; then
	ok off-quiet-no-passing-columns
else
	bad off-quiet-no-passing-columns "-q listed a passing column"
fi
# rtol is relative to |golden| at the point: 0.5 <= 0.25 * 2, 0.5 > 0.2 * 2.
dt rtol-pass 0 "" --atol 0 --rtol 0.25 "$dir/off.csv" "$g"
dt rtol-fail 1 "first divergence: t = 0.5, column alpha: trace 2.5, golden 2, |difference| 0.5 > tolerance 0.4" \
	--atol 0 --rtol 0.2 "$dir/off.csv" "$g"

# Per-column tolerances; v covers v[1] and v[2], v[2] itself beats v.
dt col-pass 0 "pass: 3 columns within tolerance" \
	--atol 0.1 --rtol 0 --col alpha=0.5 --col v=0.125 "$dir/off.csv" "$g"
dt col-rtol 0 "" --atol 0.1 --rtol 0 --col alpha=0,0.25 --col 'v[2]=0.125,0' \
	"$dir/off.csv" "$g"
dt col-too-tight 1 "FAIL: 1 of 3 columns out of tolerance" \
	--atol 0.1 --rtol 0 --col alpha=0.4 --col v=0.125 "$dir/off.csv" "$g"
dt col-exact-beats-vector 1 "first divergence: t = 0.25, column v[2]: trace 10.125, golden 10, |difference| 0.125 > tolerance 0.1" \
	--rtol 0 --col alpha=0.5 --col v=0.125 --col 'v[2]=0.1' "$dir/off.csv" "$g"
dt col-no-such-column 2 "$g:3: error: a tolerance for column 'w', but the golden trace has no column 'w' nor 'w[N]'" \
	--col w=1 "$dir/off.csv" "$g"

# Columns: missing from the trace fails, extra in the trace is a note.
dt missing 1 "FAIL: 1 missing from the trace" "$dir/missing.csv" "$g"
has missing-table '^v\[2\] +missing from the trace +FAIL$'
has missing-note "^note: trace column 'beta' is not in the golden trace, not compared$"
dt extra 0 "note: trace column 'beta' is not in the golden trace, not compared" \
	"$dir/extra.csv" "$g"

# Time ranges: a trace that stops early, or goes on past the golden.
dt short 1 "first divergence: t = 0.5: the trace ends, the golden trace goes on to t = 1" \
	"$dir/short.csv" "$g"
has short-verdict '^FAIL: the time ranges differ$'
dt long 1 "first divergence: t = 1.25: no golden value, the golden trace ends at t = 1" \
	"$dir/long.csv" "$g"
has long-time "^time: 1 trace row after the golden trace ends \(t = 1\): FAIL$"

# NaN equals NaN, an infinity the same infinity, and nothing else.
ng=$dir/nan-golden.csv
dt nan-same 0 "pass: 2 columns within tolerance" "$dir/nan-same.csv" "$ng"
dt nan-number 1 "first divergence: t = 1, column a: trace 2, golden nan, not equal (a NaN or an infinity equals only itself)" \
	"$dir/nan-number.csv" "$ng"
dt inf-finite 1 "first divergence: t = 2, column b: trace 1e+308, golden inf, not equal (a NaN or an infinity equals only itself)" \
	--atol inf "$dir/inf-finite.csv" "$ng"

# ---- time shifts and the tube ----------------------------------------------

# A bump, sin^2 over [0.5, 1.5] and 0 around it, at 100 Hz on [0, 2]:
# the trace is the golden delayed by 0.05 s.
bump() {
	awk -v d="$1" 'BEGIN {
		pi = atan2(0, -1); print "time,y"
		for (i = 0; i <= 200; i++) {
			t = i / 100; u = t - d
			y = u > 0.5 && u < 1.5 ? sin(pi * (u - 0.5))^2 : 0
			printf "%.17g,%.17g\n", t, y
		}
	}'
}
bump 0 >"$tmp/bump-golden.csv"
bump 0.05 >"$tmp/bump-late.csv"
bg=$tmp/bump-golden.csv bl=$tmp/bump-late.csv
dt shift-none 1 "FAIL: 1 of 1 columns out of tolerance" --atol 1e-6 "$bl" "$bg"
dt shift-0.06 0 "pass: 1 column within tolerance" --atol 1e-6 --shift 0.06 "$bl" "$bg"
dt shift-0.04 1 "FAIL: 1 of 1 columns out of tolerance" --atol 1e-6 --shift 0.04 "$bl" "$bg"
dt tube-none 1 "FAIL: 1 of 1 columns out of tolerance" --atol 1e-6 --tube "$bl" "$bg"
dt tube-0.06 0 "pass: 1 column within tolerance" --atol 1e-6 --tube --shift 0.06 "$bl" "$bg"
dt tube-0.04 1 "FAIL: 1 of 1 columns out of tolerance" --atol 1e-6 --tube --shift 0.04 "$bl" "$bg"

# A spike in the golden (100 Hz) between two samples of the trace (10
# Hz): the trace's samples pass, its curve leaves the tube.
awk 'BEGIN { print "time,y"; for (i = 0; i <= 100; i++)
	printf "%.17g,%d\n", i / 100, i == 35 }' >"$tmp/spike-golden.csv"
awk 'BEGIN { print "time,y"; for (i = 0; i <= 10; i++)
	printf "%.17g,0\n", i / 10 }' >"$tmp/spike-trace.csv"
dt spike-samples 0 "pass: 1 column within tolerance" --atol 0.5 --rtol 0 \
	"$tmp/spike-trace.csv" "$tmp/spike-golden.csv"
dt spike-tube 1 "first divergence: t = 0.35, column y: trace 0 (interpolated), golden 1, |difference| 1 > tolerance 0.5" \
	--atol 0.5 --rtol 0 --tube "$tmp/spike-trace.csv" "$tmp/spike-golden.csv"

# ---- different sample times ------------------------------------------------

# sin at 10 Hz against sin at 100 Hz on [0, 10]: linear interpolation
# errs by at most h^2/8 max|sin''| = 0.00125, and nearly that much at
# the peaks.
sine() {
	awk -v n="$1" 'BEGIN { print "time,s"; for (i = 0; i <= 10 * n; i++)
		printf "%.17g,%.17g\n", i / n, sin(i / n) }'
}
sine 10 >"$tmp/sin10.csv"
sine 100 >"$tmp/sin100.csv"
dt rates-pass 0 "pass: 1 column within tolerance" --atol 0.0013 --rtol 0 \
	"$tmp/sin100.csv" "$tmp/sin10.csv"
dt rates-tight 1 "FAIL: 1 of 1 columns out of tolerance" --atol 0.001 --rtol 0 \
	"$tmp/sin100.csv" "$tmp/sin10.csv"
dt rates-other-way 0 "pass: 1 column within tolerance" --atol 0 --rtol 0 \
	"$tmp/sin10.csv" "$tmp/sin100.csv"

# ---- the plot --------------------------------------------------------------

dt plot 1 "plot: $tmp/p1.svg, 1 failing column" --atol 0.25 --rtol 0 \
	--plot "$tmp/p1.svg" "$dir/off.csv" "$g"
if [ -f "$tmp/p1.svg" ] && grep -qF '>alpha</text>' "$tmp/p1.svg" &&
   grep -qF '<path d="M' "$tmp/p1.svg" && grep -qF '</svg>' "$tmp/p1.svg" &&
   ! grep -qF '>v[1]</text>' "$tmp/p1.svg"; then
	ok plot-content
else
	bad plot-content "no SVG with a path and alpha's panel alone"
fi
"$blockc" diff-trace --atol 0.25 --rtol 0 --plot "$tmp/p2.svg" \
	"$dir/off.csv" "$g" >/dev/null 2>&1
if cmp -s "$tmp/p1.svg" "$tmp/p2.svg"; then
	ok plot-deterministic
else
	bad plot-deterministic "two runs drew different files"
fi
dt plot-none 0 "plot: no column fails, $tmp/p0.svg not written" \
	--plot "$tmp/p0.svg" "$dir/same.csv" "$g"
if [ ! -e "$tmp/p0.svg" ]; then
	ok plot-none-no-file
else
	bad plot-none-no-file "wrote a plot though nothing fails"
fi
dt plot-shift 1 "plot: $tmp/p4.svg, 1 failing column" --atol 1e-6 --tube \
	--shift 0.04 --plot "$tmp/p4.svg" "$bl" "$bg"
# A golden trace from a pipe cannot be read twice: the report, then
# exit 2 for the plot not drawn.
mkfifo "$tmp/fifo.csv"
cat "$g" >"$tmp/fifo.csv" &
"$blockc" diff-trace --atol 0.25 --rtol 0 --plot "$tmp/p5.svg" "$dir/off.csv" \
	"$tmp/fifo.csv" >"$tmp/stdout" 2>"$tmp/stderr"
st=$?
wait
if [ $st -eq 2 ] && [ ! -e "$tmp/p5.svg" ] &&
   grep -qxF "plot: $tmp/p5.svg not written" "$tmp/stdout" &&
   grep -qxF "FAIL: 1 of 3 columns out of tolerance" "$tmp/stdout" &&
   grep -qxF "$tmp/fifo.csv: error: cannot be read a second time for the plot: Illegal seek" "$tmp/stderr"; then
	ok plot-pipe
else
	bad plot-pipe "exit status $st, expected 2 with the report and the error"
fi

# ---- bad input: FILE:LINE: error, exit 2 -----------------------------------

# badfile NAME CONTENT MESSAGE: CONTENT (printf) as the trace, then as the
# golden, must give "FILE:MESSAGE" with FILE its path.
badfile() {
	f=$tmp/$1.csv
	printf "$2" >"$f"
	dt "bad-$1-trace" 2 "$f:$3" "$f" "$g"
	dt "bad-$1-golden" 2 "$f:$3" "$g" "$f"
}
badfile empty '' "1: error: empty file: no header line"
badfile comments '# provenance\n\n# nothing else\n' \
	"3: error: no header line: only comments and blank lines"
badfile no-time 'alpha,time\n1,0\n' "1: error: the first column is 'alpha', not 'time'"
badfile no-header '0,1,0,10\n' "1: error: the first column is '0', not 'time'"
badfile twice 'time,alpha,alpha\n0,1,1\n' \
	"1: error: column 'alpha' appears twice (columns 2 and 3)"
badfile unnamed 'time,alpha,,v[1]\n' "1: error: column 3 has no name"
badfile ragged '# c\ntime,alpha,v[1],v[2]\n0,1,0,10\n0.25,1.5,0.5\n' \
	"4: error: 3 fields, but the header (line 2) has 4"
badfile not-a-number 'time,alpha,v[1],v[2]\n0,1,0,10\n0.25,1.5,0.5x,10\n' \
	"3: error: column 'v[1]': '0.5x' is not a number"
badfile empty-field 'time,alpha,v[1],v[2]\n0,1,,10\n' "2: error: column 'v[1]' is empty"
badfile time-repeated 'time,alpha,v[1],v[2]\n0,1,0,10\n0.25,1,0,10\n\n0.25,1,0,10\n' \
	"5: error: time 0.25 is not after 0.25 (line 3): times must increase strictly"
badfile time-backwards 'time,alpha,v[1],v[2]\n0.5,1,0,10\n0.25,1,0,10\n' \
	"3: error: time 0.25 is not after 0.5 (line 2): times must increase strictly"
badfile time-nan 'time,alpha,v[1],v[2]\nnan,1,0,10\n' \
	"2: error: time 'nan' is not a finite number"
badfile nul 'time,alpha,v[1],v[2]\n0,1\0000,0,10\n' "2: error: a NUL byte: not a text file"
f=$tmp/header-only.csv
printf '# nothing ran\ntime,alpha,v[1],v[2]\n' >"$f"
dt bad-golden-no-rows 2 "$f:2: error: no rows after the header" "$g" "$f"
dt trace-no-rows 1 "first divergence: t = 0: the trace has no rows" "$f" "$g"
dt bad-golden-only-time 2 "$tmp/time.csv:1: error: no columns beside time: nothing to compare" \
	"$g" "$(printf 'time\n0\n' >"$tmp/time.csv"; echo "$tmp/time.csv")"
dt missing-file 2 "$tmp/nonexistent.csv: error: cannot open: No such file or directory" \
	"$tmp/nonexistent.csv" "$g"
dt directory 2 "$tmp: error: cannot read: Is a directory" "$g" "$tmp"

# ---- the command line ------------------------------------------------------

dt help 0 "usage: blockc diff-trace [options] TRACE.csv GOLDEN.csv" --help
dt no-files 2 "usage: blockc diff-trace [options] TRACE.csv GOLDEN.csv"
dt one-file 2 "usage: blockc diff-trace [options] TRACE.csv GOLDEN.csv" "$g"
dt three-files 2 "blockc diff-trace: error: more than two files given" "$g" "$g" "$g"
dt unknown-option 2 "blockc diff-trace: error: unknown or incomplete option '--frobnicate'" \
	--frobnicate "$g" "$g"
dt option-without-value 2 "blockc diff-trace: error: unknown or incomplete option '--atol'" \
	"$g" "$g" --atol
dt negative-atol 2 "blockc diff-trace: error: --atol takes a number >= 0, not '-1'" \
	--atol -1 "$g" "$g"
dt bad-rtol 2 "blockc diff-trace: error: --rtol takes a number >= 0, not 'x'" \
	--rtol x "$g" "$g"
dt bad-col 2 "blockc diff-trace: error: --col takes NAME=ATOL[,RTOL], not 'alpha'" \
	--col alpha "$g" "$g"
dt bad-col-rtol 2 "blockc diff-trace: error: --col's RTOL takes a number >= 0, not 'y'" \
	--col alpha=1,y "$g" "$g"
dt bad-shift 2 "blockc diff-trace: error: --shift takes a finite number" \
	--shift inf "$g" "$g"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
