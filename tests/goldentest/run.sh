#!/bin/sh
# run.sh BLOCKC ROOT BUILD - the golden-trace workflow of `blockc test`,
# on diagrams/mass_spring_damper.xml and its exact solution
# (mass_spring_damper.exact.csv, make_refs.py):
#
#   - RK4 at 0.01 s is within 1e-8 of the exact solution (c and batch);
#     at 1e-9 it is not, and the first divergence is reported;
#   - --update writes a golden file with provenance that then passes;
#     an edited diagram says it changed, a reformatted one does not;
#   - a missing golden file and a broken diagram are refused;
#   - the installed tool (cmake --install BUILD) does the same, and runs
#     fmt, graph and diff-trace; a user's CMake project gets the test
#     from blockc_add_trace_test().
set -u
blockc=$1
root=$2
build=$3
here=$root/tests/goldentest
msd=$root/diagrams/mass_spring_damper.xml
exact=$here/mass_spring_damper.exact.csv
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-golden.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }
# expect STATUS PATTERN NAME -- COMMAND...: runs it, checks both
expect() {
	want=$1 pattern=$2 name=$3
	shift 4
	"$@" >"$tmp/out" 2>&1
	got=$?
	if [ "$got" -ne "$want" ]; then
		bad "$name: exit $got, expected $want"
		cat "$tmp/out"
	elif [ -n "$pattern" ] && ! grep -q -- "$pattern" "$tmp/out"; then
		bad "$name: no '$pattern' in"
		cat "$tmp/out"
	else
		ok "$name"
	fi
}

expect 0 "pass: 2 columns" "rk4 within 1e-8 of the exact solution" -- \
	"$blockc" test "$msd" --golden "$exact" --atol 1e-8 --rtol 0 -- --decimate 10
expect 0 "pass: 2 columns" "the batch backend, against the same golden" -- \
	"$blockc" test "$msd" --golden "$exact" --atol 1e-8 --rtol 0 \
	--target batch -- --decimate 10
expect 1 "first divergence: t = 2.1, column velocity: trace 0.3286484" \
	"at 1e-9 it fails, at the first divergence" -- \
	"$blockc" test "$msd" --golden "$exact" --atol 1e-9 --rtol 0 -- --decimate 10
expect 1 "" "... and draws the failing column" -- \
	"$blockc" test "$msd" --golden "$exact" --atol 1e-9 --rtol 0 \
	--plot "$tmp/fail.svg" -- --decimate 10
if grep -q velocity "$tmp/fail.svg" 2>/dev/null; then
	ok "the picture names the failing column"
else
	bad "no picture of the failing column"
fi

# --update, provenance, a changed and a reformatted diagram
expect 0 "wrote" "--update writes the golden file" -- \
	"$blockc" test "$msd" --golden "$tmp/msd.csv" --update -- --decimate 10
if grep -q '^# diagram: mass_spring_damper, canonical hash [0-9a-f]\{16\}$' \
	"$tmp/msd.csv" && grep -q '^# solver: rk4 step 0.01 stop 20$' \
	"$tmp/msd.csv" && grep -q '^# run: --decimate 10$' "$tmp/msd.csv"; then
	ok "its provenance: canonical hash, solver, run options"
else
	bad "provenance lines missing"
	head -6 "$tmp/msd.csv"
fi
expect 0 "pass: 2 columns" "and it passes" -- \
	"$blockc" test "$msd" --golden "$tmp/msd.csv" -- --decimate 10
sed 's/name="c" value="0.4"/name="c" value="0.41"/' "$msd" >"$tmp/edited.xml"
expect 1 "has changed since this golden trace was made" \
	"an edited diagram says it changed (and fails)" -- \
	"$blockc" test "$tmp/edited.xml" --golden "$tmp/msd.csv" -- --decimate 10
sed 's|<block type="Gain" name="damper" k="c"/>|<block   name="damper"  k="c" type="Gain" />|' \
	"$msd" >"$tmp/reformatted.xml"
if cmp -s "$msd" "$tmp/reformatted.xml"; then
	bad "the reformatting test changed nothing"
fi
"$blockc" test "$tmp/reformatted.xml" --golden "$tmp/msd.csv" -- \
	--decimate 10 >"$tmp/out" 2>&1
if [ $? -eq 0 ] && ! grep -q "has changed" "$tmp/out"; then
	ok "a reformatted diagram keeps its hash"
else
	bad "a reformatted diagram looks changed"
	cat "$tmp/out"
fi
expect 2 "no golden trace" "a missing golden file" -- \
	"$blockc" test "$msd" --golden "$tmp/none.csv"
expect 1 "error" "a broken diagram" -- \
	"$blockc" test "$root/tests/diagnostics/duplicate-block-name.xml" \
	--golden "$tmp/msd.csv"
expect 2 "" "no --golden" -- "$blockc" test "$msd"

# the installed tool, and a user's project
if cmake --install "$build" --prefix "$tmp/inst" >"$tmp/install.log" 2>&1; then
	expect 0 "pass: 2 columns" "the installed blockc test" -- \
		"$tmp/inst/bin/blockc" test "$msd" --golden "$exact" --atol 1e-8 \
		--rtol 0 -- --decimate 10
	expect 0 "" "the installed blockc fmt --check" -- \
		"$tmp/inst/bin/blockc" fmt --check "$msd"
	expect 0 "digraph" "the installed blockc graph" -- \
		"$tmp/inst/bin/blockc" graph "$msd"
	expect 0 "pass" "the installed blockc diff-trace" -- \
		"$tmp/inst/bin/blockc" diff-trace "$exact" "$exact"
	mkdir -p "$tmp/user"
	cp "$msd" "$exact" "$tmp/user/"
	cat >"$tmp/user/CMakeLists.txt" <<'EOT'
cmake_minimum_required(VERSION 3.18)
project(user_project C)
find_package(Blockc REQUIRED)
enable_testing()
blockc_add_model(NAME mass_spring_damper DIAGRAM mass_spring_damper.xml)
blockc_add_trace_test(NAME msd_golden DIAGRAM mass_spring_damper.xml
                      GOLDEN mass_spring_damper.exact.csv ATOL 1e-8 RTOL 0
                      ARGS --decimate 10)
EOT
	if cmake -S "$tmp/user" -B "$tmp/user/build" \
	    -DCMAKE_PREFIX_PATH="$tmp/inst" >"$tmp/user.log" 2>&1 &&
	   cmake --build "$tmp/user/build" >>"$tmp/user.log" 2>&1 &&
	   (cd "$tmp/user/build" && ctest --output-on-failure) \
	    >>"$tmp/user.log" 2>&1; then
		ok "a user's project: find_package(Blockc), blockc_add_trace_test"
	else
		bad "a user's project"
		tail -30 "$tmp/user.log"
	fi
else
	bad "cmake --install"
	cat "$tmp/install.log"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
