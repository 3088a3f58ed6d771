#!/bin/sh
# lint.sh [BUILD_DIR] - static analysis of the compiler (blockc/, its
# folders too):
# cppcheck (warning, style, performance and portability checks, with the
# suppressions of scripts/cppcheck.supp) and clang-tidy (the checks of
# .clang-tidy, every finding an error), with the compile commands of
# BUILD_DIR (default: build, from scripts/build.sh).  Exits non-zero on
# any finding.
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
jobs=$(nproc)
if [ ! -f "$build/compile_commands.json" ]; then
	echo "lint.sh: no $build/compile_commands.json (run scripts/build.sh)" >&2
	exit 2
fi
cd "$root"
st=0

echo "cppcheck: blockc/*.c blockc/*/*.c"
# __GNUC__: the configuration that is built (BLOCKC_NORETURN is then
# noreturn, which the checks of what follows an internal error need)
cppcheck --enable=warning,style,performance,portability --std=c99 \
	--inline-suppr --suppressions-list=scripts/cppcheck.supp \
	--error-exitcode=1 --quiet -j "$jobs" -D__GNUC__=12 -I blockc \
	--template='{file}:{line}: {severity}: {message} [{id}]' \
	blockc/*.c blockc/*/*.c || st=1

echo "clang-tidy: blockc/*.c blockc/*/*.c (.clang-tidy)"
ls blockc/*.c blockc/*/*.c | xargs -P "$jobs" -n 4 clang-tidy -p "$build" --quiet \
	>"$build/clang-tidy.log" 2>&1 || st=1
grep -E 'warning:|error:' "$build/clang-tidy.log"
[ "$st" -eq 0 ] && echo "lint.sh: no findings"
exit $st
