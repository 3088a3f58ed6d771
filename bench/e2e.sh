#!/bin/sh
# e2e.sh - how long a user waits for a big diagram, end to end.
#
#   bench/e2e.sh [BLOCKC] [N ...]
#   bench/e2e.sh --before OLD --after NEW [N ...]
#
# BLOCKC (and OLD, NEW) is an installed blockc (a prefix holding
# bin/blockc and lib/cmake/blockc/BlockcConfig.cmake) or a CMake build
# tree of this project, which is first installed with `cmake --install
# BUILD --prefix TMP/prefix`.  Default: the tree's build/.  N defaults to
# 1000 10000; ask for 100000 by name.
#
# For each N: writes mixed_N.xml with gen_mixed.awk, then builds it as a
# user does: a CMake project of its own in a temporary directory with
# find_package(Blockc REQUIRED) and blockc_add_model(NAME mixed_N DIAGRAM
# mixed_N.xml), configured Release (CMake's default Release flags) and
# built with `cmake --build -j2`.  blockc runs under GNU time (through
# BLOCKC_EXECUTABLE, a wrapper) and so does every compile (through
# CMAKE_C_COMPILER_LAUNCHER), each appending its seconds and peak RSS to
# a log.  The built executable then runs once with --check-finite over
# the diagram's stop time, and twice with --out /dev/null and a --stop
# chosen to take about BENCH_RUN_SECONDS (default 1): once writing every
# row, once writing only the first and the last (--decimate).  One row
# per N and build; with --before/--after both rows, OLD first, and their
# ratio NEW/OLD.  The columns are described in bench/README.md.
#
# Settings, from the environment (the first two keep a build that does
# not finish from hanging or swapping the machine):
#   BENCH_TIMEOUT  seconds per build (default 900); a build stopped at
#                  it is reported as ">900" and the next N goes on;
#   BENCH_MEM_MB   MB (default 8192): `ulimit -v` for every process of
#                  the build, and the build's processes together are
#                  polled twice a second and stopped (reported "mem")
#                  when their resident memory passes it;
#   BENCH_JOBS     make's -j (default 2);
#   BENCH_REPS     rounds per N and build (default 1): each row is then
#                  the median, the builds' order turning round every
#                  other round, as the ratios of one round are noisy on
#                  a shared machine;
#   BENCH_KEEP=1   keeps the temporary directory (its path is printed).
# Needs sh, awk, cmake, a C compiler, GNU time (/usr/bin/time), timeout
# and ps.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
limit=${BENCH_TIMEOUT:-900}
memmb=${BENCH_MEM_MB:-8192}
jobs=${BENCH_JOBS:-2}
runsec=${BENCH_RUN_SECONDS:-1}
reps=${BENCH_REPS:-1}

usage() {
	sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
}

before='' after=''
while [ $# -gt 0 ]; do
	case $1 in
	--before) [ $# -ge 2 ] || { usage >&2; exit 2; }; before=$2; shift 2 ;;
	--after) [ $# -ge 2 ] || { usage >&2; exit 2; }; after=$2; shift 2 ;;
	-h|--help) usage; exit 0 ;;
	--) shift; break ;;
	-*) usage >&2; exit 2 ;;
	*) break ;;
	esac
done
if [ -n "$before" ] || [ -n "$after" ]; then
	if [ -z "$before" ] || [ -z "$after" ]; then
		echo "e2e.sh: --before and --after go together" >&2
		exit 2
	fi
	builds="before after"
else
	one=$root/build
	case ${1:-} in ''|*[!0-9]*) if [ $# -gt 0 ]; then one=$1; shift; fi ;; esac
	builds="blockc"
fi
sizes=${*:-1000 10000}
for n in $sizes; do
	case $n in ''|*[!0-9]*)
		echo "e2e.sh: N must be a number, not '$n'" >&2
		exit 2 ;;
	esac
done
if ! /usr/bin/time -f %M true >/dev/null 2>&1; then
	echo "e2e.sh: needs GNU time as /usr/bin/time" >&2
	exit 2
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-e2e.XXXXXX")
if [ "${BENCH_KEEP:-0}" = 1 ]; then
	echo "e2e.sh: keeping $tmp"
else
	trap 'rm -rf "$tmp"' EXIT
	trap 'rm -rf "$tmp"; exit 130' INT TERM
fi

now() { date +%s.%N; }
calc() { awk "BEGIN { $1 }"; }

# prepare LABEL PATH: the prefix to use for PATH, installing a build tree
prepare() {
	case $2 in /*) p=$2 ;; *) p=$(pwd)/$2 ;; esac
	if [ -f "$p/lib/cmake/blockc/BlockcConfig.cmake" ]; then
		echo "$p"
	elif [ -f "$p/CMakeCache.txt" ]; then
		if ! cmake --install "$p" --prefix "$tmp/$1/prefix" \
		    >"$tmp/$1.install.log" 2>&1; then
			echo "e2e.sh: cmake --install $p failed:" >&2
			tail -5 "$tmp/$1.install.log" >&2
			exit 1
		fi
		echo "$tmp/$1/prefix"
	else
		echo "e2e.sh: $p is neither an installed blockc nor a build tree" >&2
		exit 2
	fi
}

# The compiler launcher: runs one compile under GNU time, appending
# "cc SECONDS RSS_KB SOURCE" to $E2E_CCLOG (run bare without it).
cat >"$tmp/cc-launcher" <<'EOF'
#!/bin/sh
[ -n "${E2E_CCLOG:-}" ] || exec "$@"
src=- prev=
for a; do
	[ "$prev" = -c ] && src=$a
	prev=$a
done
exec /usr/bin/time -a -o "$E2E_CCLOG" -f "cc %e %M ${src##*/}" "$@"
EOF
chmod +x "$tmp/cc-launcher"

for b in $builds; do
	mkdir -p "$tmp/$b"
	case $b in before) src=$before ;; after) src=$after ;; *) src=$one ;; esac
	pfx=$(prepare "$b" "$src")
	if [ ! -x "$pfx/bin/blockc" ]; then
		echo "e2e.sh: no $pfx/bin/blockc" >&2
		exit 2
	fi
	eval "prefix_$b=\$pfx"
	# blockc under GNU time: "blockc SECONDS RSS_KB" to $E2E_BCLOG (the
	# seconds from date, finer than GNU time's hundredths)
	cat >"$tmp/$b/blockc" <<EOF
#!/bin/sh
[ -n "\${E2E_BCLOG:-}" ] || exec "$pfx/bin/blockc" "\$@"
a=\$(date +%s.%N)
/usr/bin/time -o "\$E2E_BCLOG.rss" -f %M "$pfx/bin/blockc" "\$@"
rc=\$?
z=\$(date +%s.%N)
echo "blockc \$(awk "BEGIN { printf \\"%.3f\\", \$z - \$a }") \$(tail -1 "\$E2E_BCLOG.rss")" >>"\$E2E_BCLOG"
exit \$rc
EOF
	chmod +x "$tmp/$b/blockc"
done

echo "machine: $(uname -sm), $(getconf _NPROCESSORS_ONLN) CPUs," \
    "load $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?')"
echo "compiler: $(cc --version 2>/dev/null | head -1)"
for b in $builds; do
	eval "echo \"$b: \$prefix_$b\""
done
echo "limits: $limit s and $memmb MB per build, -j$jobs"

fmt='%7s %-6s %7s %9s %8s %8s %8s %8s %-6s %8s %8s %5s\n'
printf "$fmt" N build blocks "gen lines" "blockc s" "cc s" "total s" "peak MB" by \
    "step ns" "bare ns" exp

# build LABEL N REP: builds and runs mixed_N with build LABEL, for the
# REP-th time; sets the row's fields r_*
build() {
	b=$1 n=$2
	d=$tmp/$b/n$n/r$3
	mkdir -p "$d"
	cp "$tmp/mixed_$n.xml" "$d/"
	cat >"$d/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.18)
project(e2e_mixed_$n C)
find_package(Blockc REQUIRED)
blockc_add_model(NAME mixed_$n DIAGRAM mixed_$n.xml)
EOF
	eval "pfx=\$prefix_$b"
	r_bc=- r_cc=- r_total=- r_peak=- r_by=- r_step=- r_bare=-
	r_status=ok
	if ! cmake -S "$d" -B "$d/build" -DCMAKE_BUILD_TYPE=Release \
	    -DCMAKE_PREFIX_PATH="$pfx" -DBLOCKC_EXECUTABLE="$tmp/$b/blockc" \
	    -DCMAKE_C_COMPILER_LAUNCHER="$tmp/cc-launcher" \
	    >"$d/configure.log" 2>&1; then
		r_status=configure
		echo "e2e.sh: $b, N = $n: cmake configure failed:" >&2
		tail -5 "$d/configure.log" >&2
		return
	fi
	: >"$d/cc.log"
	: >"$d/blockc.log"
	rm -f "$d/rc" "$d/pgid" "$d/t1"
	t0=$(now)
	# timeout leads a process group of its own (the build), which the
	# memory watch below stops as a whole
	(
		ulimit -v $((memmb * 1024)) 2>/dev/null || true
		set +e
		E2E_CCLOG=$d/cc.log E2E_BCLOG=$d/blockc.log \
		sh -c 'echo $$ >"$0"; exec timeout -k 10 "$1" cmake --build "$2" -j "$3"' \
		    "$d/pgid" "$limit" "$d/build" "$jobs" >"$d/build.log" 2>&1
		rc=$?
		now >"$d/t1"
		echo $rc >"$d/rc"
	) &
	sampled=0 killed=
	while [ ! -s "$d/rc" ]; do
		if [ -s "$d/pgid" ]; then
			g=$(cat "$d/pgid")
			set -- $(ps -e -o pgid=,rss= | awk -v g="$g" \
			    '$1 == g { s += $2; if ($2 > m) m = $2 } END { print s + 0, m + 0 }')
			[ "$2" -gt "$sampled" ] && sampled=$2
			if [ -z "$killed" ] && [ "$1" -gt $((memmb * 1024)) ]; then
				killed=mem
				kill -KILL -- "-$g" 2>/dev/null || true
			fi
		fi
		sleep 0.5
	done
	wait
	rc=$(cat "$d/rc")
	t1=$(cat "$d/t1")
	r_total=$(calc "printf \"%.2f\", $t1 - $t0")
	if [ -n "$killed" ]; then
		r_status=mem
	elif [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
		r_status=timeout
	elif [ "$rc" -ne 0 ]; then
		if grep -qi 'out of memory\|memory exhausted\|cannot allocate' "$d/build.log"; then
			r_status=mem
		else
			r_status=failed
			echo "e2e.sh: $b, N = $n: the build failed (status $rc):" >&2
			grep -i 'error' "$d/build.log" | head -5 >&2 || tail -5 "$d/build.log" >&2
		fi
	fi
	bc=$(awk '$1 == "blockc" { print $2; exit }' "$d/blockc.log")
	bcm=$(awk '$1 == "blockc" { print $3; exit }' "$d/blockc.log")
	ccm=$(awk '$1 == "cc" && $3 > m { m = $3 } END { print m + 0 }' "$d/cc.log")
	[ -n "$bc" ] && r_bc=$bc
	# GNU time's figures are exact; the watch's count only where a
	# process was stopped before GNU time could report it
	[ "$r_status" = ok ] && sampled=0
	if [ -n "$bcm" ] && [ "$bcm" -ge "$ccm" ] && [ "$bcm" -ge "$sampled" ]; then
		r_peak=$bcm r_by=blockc
	elif [ "$ccm" -ge "$sampled" ] && [ "$ccm" -gt 0 ]; then
		r_peak=$ccm r_by=cc
	else
		r_peak=$sampled r_by=seen
	fi
	r_peak=$(calc "printf \"%.0f\", $r_peak / 1024")
	case $r_status in
	ok)
		[ -n "$bc" ] && r_cc=$(calc "printf \"%.2f\", $r_total - $bc")
		;;
	timeout)
		r_total=">$limit"
		[ -n "$bc" ] || [ -s "$d/cc.log" ] || r_bc=">$limit"
		[ -n "$bc" ] && r_cc=">$(calc "printf \"%.0f\", $limit - $bc")"
		return
		;;
	*)
		r_total=$r_status
		return
		;;
	esac
	run "$d/build/mixed_$n" "$d" "$n"
}

# run EXE DIR N: the finite check and the timing runs; sets r_step, r_bare
run() {
	exe=$1
	if ! timeout 600 "$exe" --check-finite --quiet --out /dev/null \
	    2>"$2/check.log"; then
		echo "e2e.sh: mixed_$3 is not finite over its stop time:" >&2
		head -3 "$2/check.log" >&2
		r_step=nonfinite
		return
	fi
	h=$(sed -n 's/.*<solver[^>]* step="\([^"]*\)".*/\1/p' "$tmp/mixed_$3.xml")
	stop=$(sed -n 's/.*<solver[^>]* stop="\([^"]*\)".*/\1/p' "$tmp/mixed_$3.xml")
	a=$(now)
	timeout 600 "$exe" --quiet --out /dev/null || true
	z=$(now)
	# whole steps for about $runsec seconds, no fewer than the diagram's
	s=$(calc "t = $z - $a; k = $stop / $h * ($runsec / (t > 1e-3 ? t : 1e-3));
	    if (k < $stop / $h) k = $stop / $h; printf \"%.0f\", k")
	r_step=$(timed "$exe" "$s" "$h" 1 "$2")
	r_bare=$(timed "$exe" "$s" "$h" "$s" "$2")
}

# timed EXE STEPS H DECIMATE DIR: ns per step of EXE over STEPS steps
timed() {
	a=$(now)
	timeout 600 "$1" --stop "$(calc "printf \"%.17g\", $2 * $3")" --decimate "$4" \
	    --out /dev/null 2>"$5/run.log" || { echo failed; return; }
	z=$(now)
	# the runtime's own count of the steps it took
	k=$(sed -n 's/.*: [a-z0-9]*, \([0-9]*\) steps of .*/\1/p' "$5/run.log")
	calc "printf \"%.0f\", ($z - $a) * 1e9 / ${k:-$2}"
}

# ratio A B: B/A for two fields; "<x" or ">x" where one is a ">limit"
ratio() {
	awk -v a="$1" -v b="$2" 'BEGIN {
		la = a ~ /^>/; lb = b ~ /^>/
		sub(/^>/, "", a); sub(/^>/, "", b)
		if (a !~ /^[0-9.]+$/ || b !~ /^[0-9.]+$/ || (la && lb) || a + 0 == 0)
			print "-"
		else
			printf "%s%.2f\n", la ? "<" : lb ? ">" : "", b / a
	}'
}

# median "A:B:... A:B:..." K: the median of the K-th fields (the lower
# of the middle two for an even count)
median() {
	echo "$1" | awk -v k="$2" '{
		for (i = 1; i <= NF; i++) { split($i, f, ":"); v[i] = f[k] }
		for (i = 2; i <= NF; i++)
			for (j = i; j > 1 && v[j - 1] + 0 > v[j] + 0; j--) {
				t = v[j]; v[j] = v[j - 1]; v[j - 1] = t
			}
		print v[int((NF + 1) / 2)]
	}'
}

rev=
for b in $builds; do rev="$b $rev"; done
growth=
for n in $sizes; do
	awk -v n="$n" -f "$here/gen_mixed.awk" >"$tmp/mixed_$n.xml"
	blocks=$(sed -n 's/.*n = [0-9]*: \([0-9]*\) blocks.*/\1/p' "$tmp/mixed_$n.xml")
	for b in $builds; do
		eval "acc_$b='' bad_$b=''"
	done
	# REPS rounds; the builds' order turns round every other round
	rep=1
	while [ "$rep" -le "$reps" ]; do
		order=$builds
		[ $((rep % 2)) -eq 0 ] && order=$rev
		for b in $order; do
			eval "[ -z \"\$bad_$b\" ]" || continue
			build "$b" "$n" "$rep"
			if [ "$r_status" = ok ]; then
				case $r_step$r_bare in *[!0-9]*|'') r_status=run ;; esac
			fi
			if [ "$r_status" = ok ]; then
				eval "acc_$b=\"\$acc_$b \$r_bc:\$r_cc:\$r_total:\$r_step:\$r_bare:\$r_peak:\$r_by\""
			else
				# a failed or stopped round is the row, and the last
				eval "bad_$b=\"\$r_bc \$r_cc \$r_total \$r_step \$r_bare \$r_peak \$r_by\""
			fi
		done
		rep=$((rep + 1))
	done
	for b in $builds; do
		eval "acc=\$acc_$b bad=\$bad_$b"
		if [ -n "$bad" ]; then
			# shellcheck disable=SC2086
			set -- $bad
			r_bc=$1 r_cc=$2 r_total=$3 r_step=$4 r_bare=$5 r_peak=$6 r_by=$7
		else
			r_bc=$(median "$acc" 1) r_cc=$(median "$acc" 2)
			r_total=$(median "$acc" 3) r_step=$(median "$acc" 4)
			r_bare=$(median "$acc" 5)
			# the largest peak of the rounds
			set -- $(echo "$acc" | awk '{ for (i = 1; i <= NF; i++) {
			    split($i, f, ":"); if (f[6] + 0 >= m) { m = f[6] + 0; w = f[7] } }
			    print m, w }')
			r_peak=$1 r_by=$2
		fi
		# the model's files: <m>.c, <m>.h and, for a big model, its
		# private header and part files
		r_lines=$(cat "$tmp/$b/n$n/r1/build/mixed_${n}_gen/mixed_$n"*.[ch] \
		    2>/dev/null | wc -l | tr -d ' ')
		[ "$r_lines" = 0 ] && r_lines=-
		eval "prev=\${last_$b:-}"
		e=-
		case $r_total in
		*[!0-9.]*) ;;
		*)
			if [ -n "$prev" ]; then
				e=$(calc "split(\"$prev\", f, \":\");
				    printf \"%.2f\", log($r_total / f[2]) / log($n / f[1])")
				growth="$growth
$b ${prev%%:*} -> $n: $e"
			fi
			eval "last_$b=\$n:\$r_total"
			;;
		esac
		printf "$fmt" "$n" "$b" "$blocks" "$r_lines" "$r_bc" "$r_cc" "$r_total" \
		    "$r_peak" "$r_by" "$r_step" "$r_bare" "$e"
		eval "s_$b=\"\$r_lines \$r_bc \$r_cc \$r_total \$r_peak \$r_step \$r_bare\""
	done
	if [ "$builds" = "before after" ]; then
		# shellcheck disable=SC2086
		set -- $s_before $s_after
		printf "$fmt" "$n" "ratio" "" "$(ratio "$1" "$8")" "$(ratio "$2" "$9")" \
		    "$(ratio "$3" "${10}")" "$(ratio "$4" "${11}")" "$(ratio "$5" "${12}")" "" \
		    "$(ratio "$6" "${13}")" "$(ratio "$7" "${14}")" ""
	fi
done
if [ "$reps" -gt 1 ]; then
	echo "each row: the median of $reps rounds (peak MB: the largest); a stopped or failed round ends its build's rounds and is its row"
fi
if [ -n "$growth" ]; then
	echo "growth exponent of the total time, log(t2/t1)/log(N2/N1):$growth"
fi
