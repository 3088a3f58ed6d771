#!/bin/sh
# run.sh - builds the libFuzzer harness fuzz_blockc.c with clang from the
# compiler's sources and runs it.
#
#   tests/fuzz/run.sh [SECONDS [JOBS]]      (default 60 seconds, 1 job)
#
# Builds in build-fuzz/ (at the repository root) with
# -fsanitize=fuzzer,address,undefined (Debian: clang, libclang-rt-14-dev),
# seeds the corpus build-fuzz/corpus with every diagram of the repository
# (tests/**/*.xml, diagrams/**/*.xml), and fuzzes for SECONDS with the
# dictionary blockc.dict and inputs of at most 64 KiB.  New inputs stay in
# build-fuzz/corpus for the next run; a crash is written to
# build-fuzz/crash-*; replay it with
#   BLOCKC_FUZZ_VERBOSE=1 build-fuzz/fuzz_blockc build-fuzz/crash-...
# Exits non-zero if the fuzzer found a crash.  Leak detection is off: the
# harness longjmps out of the compiler when it stops at 100 errors.
set -e
seconds=${1:-60}
jobs=${2:-1}
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$root/build-fuzz
mkdir -p "$out/corpus"
cc=${CC:-clang}

# rebuilt only when a source is newer than the harness
if [ ! -x "$out/fuzz_blockc" ] || [ -n "$(find "$root/blockc" "$root/tests/fuzz" \
     -newer "$out/fuzz_blockc" \( -name '*.[ch]' -o -name '*.rng' -o -name '*.def' \))" ]; then
cmake -DIN="$root/blockc/front/diagram.rng" -DOUT="$out/schema_rng.c" \
      -DNAME=blockc_schema_rng -DNAME_SRC=blockc/front/diagram.rng \
      -P "$root/cmake/embed.cmake"
srcs=$(ls "$root"/blockc/*.c "$root"/blockc/*/*.c | grep -v '/main\.c$')
# shellcheck disable=SC2086 # the word lists of srcs and pkg-config
$cc -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
    -fno-sanitize-recover=undefined -I"$root/blockc" \
    $(pkg-config --cflags libxml-2.0) \
    -o "$out/fuzz_blockc" "$root/tests/fuzz/fuzz_blockc.c" $srcs \
    "$out/schema_rng.c" -Wl,--wrap=exit $(pkg-config --libs libxml-2.0) -lm
fi

seeds=$out/seeds
rm -rf "$seeds"
mkdir -p "$seeds"
find "$root/tests" "$root/diagrams" -name '*.xml' -size -64k | while read -r f; do
	cp "$f" "$seeds/$(echo "$f" | sed "s|^$root/||; s|/|_|g")"
done
cd "$out"
# the backends' files (fuzz_blockc.c), removed at the end
TMPDIR=$out/scratch
export TMPDIR
rm -rf "$TMPDIR"
mkdir -p "$TMPDIR"
trap 'rm -rf "$out/scratch"' EXIT
par=
[ "$jobs" -gt 1 ] && par="-jobs=$jobs -workers=$jobs"  # logs in fuzz-N.log
# shellcheck disable=SC2086 # par: zero or two words
ASAN_OPTIONS=detect_leaks=0 ./fuzz_blockc -max_total_time="$seconds" \
	-max_len=65536 -timeout=10 -rss_limit_mb=2048 $par -dict="$root/tests/fuzz/blockc.dict" \
	-print_final_stats=1 corpus "$seeds"
