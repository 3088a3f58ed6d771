#!/bin/sh
# check_mixed.sh - gen_mixed.awk's diagram through every CPU backend.
#
#   bench/check_mixed.sh [BUILD [N]]
#
# BUILD is a CMake build tree of this project with blockc, brt and
# brt_batch built (and brt_mpi, for the MPI part; default: the tree's
# build/), N the diagram's size (default 300).  Writes mixed_N.xml and
#   - compiles it with `blockc`, builds it with gcc -O2 and runs it with
#     --check-finite over its stop time: every state and output finite;
#   - `blockc --target batch`: a sweep of 4 instances over kp, whose
#     final outputs must all be finite, instance 0's those of the single
#     process with the same kp bit for bit;
#   - `blockc --target mpi --ranks 2`, built with mpicc and run on 2
#     ranks (oversubscribed): its trace must be the single process's,
#     bit for bit.  Left out, and said so, without mpicc, mpirun or
#     brt_mpi.
# Exits 1 if any check fails.  Needs sh, awk, gcc; the batch build takes
# about a minute at N = 1000.
set -u

here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
n=${2:-300}
case $build in /*) ;; *) build=$(pwd)/$build ;; esac
blockc=$build/blockc/blockc
rt=$here/../runtime
lib=$build/runtime
if [ ! -x "$blockc" ] || [ ! -f "$lib/libbrt.a" ]; then
	echo "check_mixed.sh: no blockc or libbrt.a in $build" >&2
	exit 2
fi
libs=$(sed -n 's/^BRT_LINK_LIBRARIES:INTERNAL=//p' "$build/CMakeCache.txt" | tr ';' ' ')
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-mixed.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
m=mixed_$n
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }
# main TEMPLATE OUT: a main() from one of the runtime's templates
main() { sed "s/@BLOCKC_MODEL@/$m/g" "$rt/$1" >"$2"; }

awk -v n="$n" -f "$here/gen_mixed.awk" >"$tmp/$m.xml"
echo "$(sed -n 2p "$tmp/$m.xml")"

mkdir "$tmp/c" "$tmp/batch" "$tmp/mpi"
main model_main.c.in "$tmp/c/main.c"
if "$blockc" "$tmp/$m.xml" -o "$tmp/c" &&
   gcc -std=c99 -O2 -I"$rt" -I"$tmp/c" "$tmp/c/main.c" "$tmp/c/$m.c" \
       -L"$lib" -lbrt $libs -lm -o "$tmp/c/$m"; then
	if "$tmp/c/$m" --check-finite --quiet --out "$tmp/c/trace.csv"; then
		ok "blockc: builds, every state and output finite over the stop time"
	else
		bad "blockc: not finite over the stop time"
	fi
else
	bad "blockc: generating or building $m"
fi

main batch_main.c.in "$tmp/batch/main.c"
if "$blockc" --target batch "$tmp/$m.xml" -o "$tmp/batch" &&
   gcc -std=c99 -O2 -fopenmp -I"$rt" -I"$tmp/batch" "$tmp/batch/main.c" \
       "$tmp/batch/${m}_batch.c" -L"$lib" -lbrt_batch -lbrt $libs -lm \
       -o "$tmp/batch/$m"; then
	"$tmp/batch/$m" --sweep kp=1:3:4 --out "$tmp/batch/final.csv" 2>/dev/null
	"$tmp/c/$m" --param kp=1 --quiet --out "$tmp/c/kp1.csv"
	# instance 0, without its instance and kp columns, against the last row
	a=$(awk -F, 'NR == 2 { $1 = ""; $2 = ""; print }' OFS=, "$tmp/batch/final.csv" | cut -c3-)
	b=$(tail -1 "$tmp/c/kp1.csv" | cut -d, -f2-)
	if awk -F, 'NR > 1 { for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) exit 1 }
	    END { exit NR != 5 }' "$tmp/batch/final.csv"; then
		ok "--target batch: 4 instances, every final output finite"
	else
		bad "--target batch: final outputs not finite (or missing)"
	fi
	if [ -n "$a" ] && [ "$a" = "$b" ]; then
		ok "--target batch: instance 0 is the single process, bit for bit"
	else
		bad "--target batch: instance 0 differs from the single process"
	fi
else
	bad "--target batch: generating or building $m"
fi

if ! command -v mpicc >/dev/null || ! command -v mpirun >/dev/null ||
   [ ! -f "$lib/libbrt_mpi.a" ]; then
	echo "skipped --target mpi: no mpicc, mpirun or $lib/libbrt_mpi.a"
else
	main mpi_main.c.in "$tmp/mpi/main.c"
	if "$blockc" -q --target mpi --ranks 2 "$tmp/$m.xml" -o "$tmp/mpi" &&
	   mpicc -std=c99 -O2 -I"$rt" -I"$tmp/mpi" "$tmp/mpi/main.c" "$tmp/mpi/$m.c" \
	       "$tmp/mpi/${m}_mpi.c" -L"$lib" -lbrt_mpi -lbrt $libs -lm \
	       -o "$tmp/mpi/$m"; then
		mpirun --oversubscribe --allow-run-as-root -n 2 "$tmp/mpi/$m" \
		    --out "$tmp/mpi/trace.csv" >/dev/null 2>&1
		if cmp -s "$tmp/mpi/trace.csv" "$tmp/c/trace.csv"; then
			ok "--target mpi --ranks 2: the trace is the single process's, bit for bit"
		else
			bad "--target mpi --ranks 2: the trace differs (or the run failed)"
		fi
	else
		bad "--target mpi --ranks 2: generating or building $m"
	fi
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
