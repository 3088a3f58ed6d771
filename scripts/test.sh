#!/bin/sh
# test.sh [JOB...] - every test from a fresh clone: installs what is
# missing, builds, and runs the jobs given (default: all of them, in this
# order), each to the end even when one before failed:
#
#   suite     the test suite, ctest on build/ (scripts/build.sh)
#   lint      cppcheck and clang-tidy on the compiler (scripts/lint.sh)
#   sanitize  the suite again, everything built with AddressSanitizer and
#             UndefinedBehaviorSanitizer, in build-asan/ (scripts/sanitize.sh)
#   valgrind  the compiler and the generated executables under memcheck
#             (scripts/valgrind.sh)
#   fuzz      the libFuzzer harness for FUZZ_SECONDS (default 120) from
#             the repository's diagrams (tests/fuzz/run.sh)
#
# Prints each job's result and time; exits 1 if any job failed.  CI
# (.ci/run) runs them all: about 19 minutes on 2 cores (measured: suite
# 207 s, lint 56 s, sanitize 393 s, valgrind 184 s, fuzz 150 s, plus the
# build).
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=${*:-suite lint sanitize valgrind fuzz}
for j in $jobs; do
	case $j in
	suite | lint | sanitize | valgrind | fuzz) ;;
	*) echo "test.sh: unknown job '$j' (suite lint sanitize valgrind fuzz)" >&2
	   exit 2 ;;
	esac
done
tools=
[ "$jobs" = suite ] || tools=--tools
"$root/scripts/deps.sh" $tools || exit 1
"$root/scripts/build.sh" "$root/build" || exit 1

# the fuzzer's progress lines go to build-fuzz/fuzz.log; its statistics
# and any report are shown
fuzz() {
	mkdir -p "$root/build-fuzz"
	log=$root/build-fuzz/fuzz.log
	sh "$root/tests/fuzz/run.sh" "${FUZZ_SECONDS:-120}" >"$log" 2>&1
	fst=$?
	grep -E '^(stat::|Done |==[0-9]+==ERROR|SUMMARY|artifact_prefix|Test unit written)' "$log" |
		tail -40
	[ "$fst" -eq 0 ] || tail -60 "$log"
	return "$fst"
}

failed=
summary=
for j in $jobs; do
	echo "==== test.sh: $j"
	start=$(date +%s)
	case $j in
	suite)    (cd "$root/build" && ctest --output-on-failure -j "$(nproc)") ;;
	lint)     sh "$root/scripts/lint.sh" "$root/build" ;;
	sanitize) sh "$root/scripts/sanitize.sh" "$root/build-asan" ;;
	valgrind) sh "$root/scripts/valgrind.sh" "$root/build" ;;
	fuzz)     fuzz ;;
	esac
	st=$?
	took=$(($(date +%s) - start))
	if [ "$st" -eq 0 ]; then
		summary="$summary
  $j: passed (${took} s)"
	else
		summary="$summary
  $j: FAILED (exit $st, ${took} s)"
		failed="$failed $j"
	fi
done
echo "==== test.sh:$summary"
[ -z "$failed" ]
