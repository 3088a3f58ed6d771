#!/bin/sh
# run.sh - NASA's F-16 (diagrams/f16/f16.xml): the targets of its issue,
# measured side by side in one run; needs a CMake build (build/).
#
#   sh bench/f16/run.sh [BUILD]
#
# 1. One RK4 step: bench_f16 on the generated code, plain gcc -O2 (and
#    -O3 -march=native), one core, case 13.1 from its trim (the autopilot
#    on, the elevator and throttle saturating after the step at 5 s).
#    With valgrind: the instructions per step and the functions that
#    take them (callgrind, 200 steps), which says which lookups dominate.
# 2. The trim of case 11: blockc trim's own figure (the solve, not the
#    compiles around it) and its values.
# 3. A Monte-Carlo: 10 000 instances of case 13.1, 20 s each, dispersed
#    starts, in one CPU batch on every core.
# Environment: CC (default gcc).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
case $build in /*) ;; *) build=$(pwd)/$build ;; esac
blockc=$build/blockc/blockc
cc=${CC:-gcc}
cases=$root/diagrams/f16/cases
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-f16b.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

echo "== trim of case 11 (blockc trim, diagrams/f16/cases/subsonic.trim)"
"$blockc" trim "$root/diagrams/f16/f16.xml" --spec "$cases/subsonic.trim" \
	--params "$cases/case11.params" -o "$tmp/trim11.params" | sed -n '1,8p'
"$blockc" trim "$root/diagrams/f16/f16.xml" --spec "$cases/subsonic.trim" \
	--params "$cases/case13p1.params" -o "$tmp/trim.params" >/dev/null
# the scalar NAME = VALUE lines of the trim's file and the case's
args=$(cat "$tmp/trim.params" "$cases/case13p1.params" |
	sed -n 's/^\([A-Za-z_][A-Za-z0-9_]*\) = \([^[]*\)$/\1=\2/p' | tr '\n' ' ')

mkdir "$tmp/gen"
"$blockc" -q "$root/diagrams/f16/f16.xml" -o "$tmp/gen"
for opt in "-O2" "-O3 -march=native"; do
	name=$(echo "$opt" | tr -d ' =-')
	echo
	echo "== one RK4 step, case 13.1, $cc $opt ($($cc -dumpfullversion 2>/dev/null || $cc -dumpversion))"
	# shellcheck disable=SC2086
	$cc $opt -std=c99 -g -I"$tmp/gen" -I"$root/runtime" -o "$tmp/bench_$name" \
		"$here/bench_f16.c" "$tmp/gen/f16.c" -lm
	# shellcheck disable=SC2086
	"$tmp/bench_$name" $args
done
if command -v valgrind >/dev/null 2>&1; then
	echo
	echo "== instructions per step and where they go (callgrind, -O2, 200 steps)"
	# shellcheck disable=SC2086
	valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" \
		--toggle-collect=f16_step "$tmp/bench_O2" --steps 200 --rounds 1 $args \
		>/dev/null 2>&1
	awk '/^summary:/ { printf "%.0f Ir per step\n", $2 / 200 }' "$tmp/cg"
	callgrind_annotate --inclusive=no "$tmp/cg" 2>/dev/null |
		awk '/Ir/ && /file:function/ { on = 1; next } on && NF >= 2 && n < 14 { print; n++ }'
fi

echo
echo "== Monte-Carlo: 10 000 instances of case 13.1, 20 s each, CPU batch"
set --
while IFS= read -r line; do
	case $line in '#'* | '') continue ;; esac
	set -- "$@" --param "$(echo "$line" | sed 's/ *= */=/')"
done <<EOT
$(cat "$tmp/trim.params" "$cases/case13p1.params")
EOT
s=$(date +%s.%N)
"$build/tests/nasa/f16_batch_t" --quiet "$@" --instances 10000 --stop 20 \
	--random lat0=30:42 --random psi0=35:55 --random h0=9913:10113 \
	--random cg=20:30 --stats --stats-out "$tmp/stats.txt" --out "$tmp/mc.csv"
e=$(date +%s.%N)
echo "$s $e" | awk -v th="$(nproc)" '{ d = $2 - $1; printf "%.2f s wall on %d threads: %.0f ns per instance-step\n", d, th, 1e9 * d / (10000 * 2000) }'
grep -E "altitudeMsl_ft|eulerAngle_deg\[2\]" "$tmp/stats.txt" | head -3
