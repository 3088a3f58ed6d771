#!/bin/sh
# threshold.sh - where a model's functions should be cut into parts.
#
#   bench/threshold.sh [BUILD_DIR [N ...]]
#
# For each N (default 200 400 800 1600), writes a gen_mixed diagram of N
# blocks and builds it twice with the blockc of BUILD_DIR (default
# build): whole (--split-blocks -1: one function each, the stages fused
# by the C compiler) and in parts of 200 blocks (--split-blocks 200, what
# blockc does by itself above 400 blocks).  Prints per build the seconds
# of gcc -O2 on the model's .c, and the nanoseconds per rk4 step of the
# executable (its run over --stop S writing only the first and last rows,
# less a run of 0 s, best of 3), and the ratios parts/whole.  blockc's
# FUSE_MAX (emit_c.c) is set from these figures.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=${1:-$root/build}
[ $# -gt 0 ] && shift
sizes=${*:-200 400 800 1600}
blockc=$build/blockc/blockc
brt=$build/runtime/libbrt.a
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-threshold.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
libs="-lsundials_cvode -lsundials_nvecserial -lsundials_sunlinsoldense -lsundials_sunmatrixdense -lm"
now() { date +%s.%N; }
steps=20000   # --stop 200 at h = 0.01

printf '%6s %12s %12s %12s %12s %8s %8s\n' N "cc whole s" "cc parts s" \
	"ns/step whole" "ns/step parts" "cc ratio" "ns ratio"
for n in $sizes; do
	awk -v n="$n" -f "$here/gen_mixed.awk" > "$tmp/mixed_$n.xml"
	for how in whole parts; do
		d=$tmp/$how$n
		mkdir -p "$d"
		k=-1
		[ $how = parts ] && k=200
		"$blockc" --split-blocks $k "$tmp/mixed_$n.xml" -o "$d"
		sed "s/@BLOCKC_MODEL@/mixed_$n/g" "$root/runtime/model_main.c.in" \
			> "$d/main.c"
		a=$(now)
		gcc -O2 -std=c99 -I"$root/runtime" -I"$d" -c "$d/mixed_$n.c" -o "$d/m.o"
		b=$(now)
		gcc -O2 -std=c99 -I"$root/runtime" -I"$d" "$d/main.c" "$d/m.o" "$brt" \
			$libs -o "$d/model"
		cc=$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2f", b - a }')
		best=
		for _ in 1 2 3; do
			a=$(now); "$d/model" --stop 0 --out /dev/null 2>/dev/null
			b=$(now); "$d/model" --stop 200 --decimate 1000000 --out /dev/null 2>/dev/null
			c=$(now)
			t=$(awk -v a="$a" -v b="$b" -v c="$c" -v s=$steps \
				'BEGIN { printf "%.0f", ((c - b) - (b - a)) * 1e9 / s }')
			if [ -z "$best" ] || [ "$t" -lt "$best" ]; then best=$t; fi
		done
		eval "cc_$how=$cc ns_$how=$best"
	done
	awk -v n="$n" -v cw="$cc_whole" -v cp="$cc_parts" -v nw="$ns_whole" \
		-v np="$ns_parts" 'BEGIN { printf "%6d %12s %12s %12s %12s %8.2f %8.2f\n",
		n, cw, cp, nw, np, cp / cw, np / nw }'
done
