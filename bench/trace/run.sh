#!/bin/sh
# run.sh - what writing the trace costs a long run, side by side in one
# run: the 3000 s Kvasnica run (diagrams/kvasnica_longitudinal.xml, rk4,
# h = 0.01: 300 000 steps, 6 outputs) as its executable runs it
#
#   compute   --decimate 1000000000: the first and the last row only
#   printf    every row, each number %.17g through vsnprintf (the writer
#             before brt_dtoa, printf_row.c)
#   dtoa      every row, each number brt_dtoa's shortest (the runtime's)
#   mat       every row, --format mat (MAT-file v5), when the runtime
#             was built with libmatio
#
# and prints each one's best time of REPS (default 5) rounds, the
# variants taking turns within each round, with its ratio to compute.
# It checks that the printf and dtoa traces hold the same doubles.
#
#   bench/trace/run.sh [BLOCKC] [REPS]
#
# BLOCKC defaults to build/blockc/blockc.  Builds with plain gcc (CC) at
# -O2 from the runtime's sources in a temporary directory, the traces
# written there too (TMPDIR: a disk or a tmpfs, say which when quoting).
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
blockc=${1:-$root/build/blockc/blockc}
reps=${2:-5}
cc=${CC:-gcc}
case $blockc in /*) ;; *) blockc=$(pwd)/$blockc ;; esac
if [ ! -x "$blockc" ]; then
	echo "run.sh: no blockc at $blockc (give its path as the first argument)" >&2
	exit 2
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-trace.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM

m=kvasnica_longitudinal
mkdir "$tmp/gen"
"$blockc" -q "$root/diagrams/$m.xml" -o "$tmp/gen"
sed "s/@BLOCKC_MODEL@/$m/g" "$root/runtime/model_main.c.in" >"$tmp/main.c"
flags="-std=c99 -O2 -I$tmp/gen -I$root/runtime"
libs="-lsundials_cvode -lsundials_nvecserial -lsundials_sunlinsoldense -lsundials_sunmatrixdense -lm"
# --format mat where libmatio is (as runtime/CMakeLists.txt builds it)
extra=
if pkg-config --exists matio 2>/dev/null; then
	flags="$flags -DBRT_HAVE_MATIO $(pkg-config --cflags matio)"
	extra=$(pkg-config --libs matio)
fi
objs=
for f in "$root"/runtime/*.c; do
	b=$(basename "$f" .c)
	case $b in batch|mpi|trim|linearize|oppoint|brt_linalg) continue ;; esac
	[ "$b" = mat ] && [ -z "$extra" ] && continue
	# shellcheck disable=SC2086
	$cc $flags -c "$f" -o "$tmp/$b.o"
	objs="$objs $tmp/$b.o"
done
# the printf build: trace.c's brt_trace_row renamed out of the way
# shellcheck disable=SC2086
$cc $flags -Dbrt_trace_row=brt_trace_row_dtoa -c "$root/runtime/trace.c" -o "$tmp/trace_printf.o"
# shellcheck disable=SC2086
$cc $flags -o "$tmp/dtoa" "$tmp/main.c" "$tmp/gen/$m.c" $objs $libs $extra
# shellcheck disable=SC2086,SC2046 # word lists without spaces
$cc $flags -o "$tmp/printf" "$tmp/main.c" "$tmp/gen/$m.c" "$here/printf_row.c" \
	$(echo "$objs" | sed "s|$tmp/trace.o|$tmp/trace_printf.o|") $libs $extra
variants="compute printf dtoa"
if "$tmp/dtoa" --help | grep -q -- '--format'; then
	variants="$variants mat"
fi

# now VARIANT: runs it once, prints its wall time in seconds
now() {
	case $1 in
	compute) set -- dtoa --decimate 1000000000 --out "$tmp/compute.csv" ;;
	printf) set -- printf --out "$tmp/printf.csv" ;;
	dtoa) set -- dtoa --out "$tmp/dtoa.csv" ;;
	mat) set -- dtoa --format mat --out "$tmp/trace.mat" ;;
	esac
	exe=$1
	shift
	t0=$(date +%s%N)
	"$tmp/$exe" --quiet --stop 3000 "$@"
	t1=$(date +%s%N)
	echo $(((t1 - t0) / 1000))
}

for v in $variants; do
	echo 999999999999 >"$tmp/best.$v"
done
r=0
while [ $r -lt "$reps" ]; do
	for v in $variants; do
		us=$(now "$v")
		[ "$us" -lt "$(cat "$tmp/best.$v")" ] && echo "$us" >"$tmp/best.$v"
	done
	r=$((r + 1))
done

# the same doubles in both traces (awk reads numbers with strtod)
if ! cmp -s "$tmp/printf.csv" "$tmp/dtoa.csv"; then
	awk -F, 'NR == FNR { a[FNR] = $0; next }
	    { n = split(a[FNR], p, ",")
	      if (n != NF) { print "row " FNR ": field counts differ"; bad = 1; exit 1 }
	      for (i = 1; i <= NF; i++)
	          if (FNR > 1 ? p[i] + 0 != $i + 0 : p[i] != $i) {
	              print "row " FNR " column " i ": " p[i] " vs " $i; bad = 1; exit 1 } }
	    END { exit bad }' "$tmp/printf.csv" "$tmp/dtoa.csv" || {
		echo "run.sh: the printf and dtoa traces differ" >&2
		exit 1
	}
fi

c=$(cat "$tmp/best.compute")
echo "== the 3000 s $m run (300 000 rk4 steps), best of $reps, $cc -O2, traces in ${TMPDIR:-/tmp}"
for v in $variants; do
	us=$(cat "$tmp/best.$v")
	case $v in
	compute) what="first and last rows only" f="$tmp/compute.csv" ;;
	printf) what="every row, %.17g (vsnprintf)" f="$tmp/printf.csv" ;;
	dtoa) what="every row, brt_dtoa" f="$tmp/dtoa.csv" ;;
	mat) what="every row, --format mat" f="$tmp/trace.mat" ;;
	esac
	awk -v v="$v" -v w="$what" -v us="$us" -v c="$c" -v b="$(wc -c <"$f")" \
	    'BEGIN { printf "%-8s %8.3f s  %6.2fx  %10d bytes  %s\n", v, us / 1e6, us / c, b, w }'
done
