#!/bin/sh
# mpi.sh - the MPI driver (runtime/mpi.c) run for real with mpirun on the
# two-rank duo model: traces against the single-process program, the
# decoupled coupling's order, and the ways a job must fail, fast.
#
#   sh mpi.sh <mpirun> <duo> <duo_mpi> <duo_mpi_other> <scratch directory>
#
# duo_mpi_other is duo_mpi built with another partition hash.
set -u
mpirun=$1
single=$2
prog=$3
other=$4
mkdir -p "$5" && cd "$5" || exit 1
fail=0

# Open MPI refuses root without these, and more ranks than cores
# without --oversubscribe (mpiexec calls itself OpenRTE).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpiopts=
if "$mpirun" --version 2>&1 | grep -qiE "open ?mpi|openrte"; then
	mpiopts=--oversubscribe
fi

# job NP ARGS...: runs the MPI program on NP ranks under a 30 s timeout,
# stdout to out.txt, stderr to err.txt; sets rc and secs (wall time)
job() {
	np=$1
	shift
	t0=$(date +%s)
	timeout 30 "$mpirun" $mpiopts -np "$np" "$prog" "$@" > out.txt 2> err.txt
	rc=$?
	secs=$(( $(date +%s) - t0 ))
}
show() {
	sed 's/^/  | /' err.txt | head -40
}
# expect STATUS WHAT: the last job exited STATUS
expect() {
	if [ "$rc" != "$1" ]; then
		echo "FAIL: $2: exited $rc, expected $1"
		show
		fail=1
	fi
}
# fast WHAT: the last job exited non-zero within 20 s
fast() {
	if [ "$rc" = 0 ] || [ "$secs" -ge 20 ]; then
		echo "FAIL: $2: exited $rc after $secs s, expected a failure within 20 s"
		show
		fail=1
	fi
}
# has FILE TEXT: FILE holds the fixed string TEXT
has() {
	grep -qF -- "$2" "$1" || {
		echo "FAIL: $1 lacks '$2'"
		sed 's/^/  | /' "$1" | head -40
		fail=1
	}
}
# once FILE TEXT: TEXT is on exactly one line of FILE
once() {
	n=$(grep -cF -- "$2" "$1")
	[ "$n" = 1 ] || {
		echo "FAIL: $1 has '$2' on $n lines, expected 1"
		sed 's/^/  | /' "$1" | head -40
		fail=1
	}
}
same_file() {
	cmp -s "$1" "$2" || {
		echo "FAIL: $1 and $2 differ: $(cmp "$1" "$2" 2>&1)"
		fail=1
	}
}
# maxdiff A B: the largest |difference| of the output columns of two traces
maxdiff() {
	paste -d, "$1" "$2" | awk -F, 'NR > 1 {
		for (i = 2; i <= 3; i++) {
			d = $i - $(i + 3); if (d < 0) d = -d; if (d > m) m = d
		}
	} END { printf "%.6g\n", m }'
}

# ---- exact coupling: the single-process trace, byte for byte -----------
"$single" --out single.csv --quiet || { echo "FAIL: $single"; fail=1; }
job 2 --out mpi.csv
expect 0 "exact"
same_file single.csv mpi.csv
has err.txt "duo: rk4, 1000 steps of 0.01 to t = 10; 1001 rows to mpi.csv on 2 ranks, exact coupling"
# x1 = cos t, x2 = -sin t
err=$(awk -F, 'NR > 1 {
	d = $2 - cos($1); if (d < 0) d = -d; if (d > m) m = d
	d = $3 + sin($1); if (d < 0) d = -d; if (d > m) m = d
} END { printf "%.3g\n", m }' mpi.csv)
echo "exact rk4, h = 0.01: max error against cos/sin $err"
awk -v e="$err" 'BEGIN { exit !(e < 1e-8) }' || {
	echo "FAIL: error $err against cos/sin"
	fail=1
}

# --signals on rank 0's trace; --format mat (where the runtime has
# libmatio and SciPy is there: matcheck.py exits 77 without it): the
# single process's CSV numbers, bit for bit
"$single" --out sub.csv --quiet --signals x2 || { echo "FAIL: $single --signals"; fail=1; }
job 2 --out mpi_sub.csv --signals x2
expect 0 "--signals"
same_file sub.csv mpi_sub.csv
if "$single" --stop 0 --format mat --out probe.mat --quiet 2>/dev/null; then
	job 2 --out mpi.mat --format mat
	expect 0 "--format mat"
	/usr/bin/python3 "$(dirname "$0")/../matcheck.py" mpi.mat single.csv >/dev/null
	case $? in 0|77) ;; *) echo "FAIL: mpi.mat is not single.csv"; fail=1 ;; esac
fi

# the trace on stdout; euler, parameters, decimation, a short last step
"$single" --solver euler --stop 2 --step 0.03 --decimate 7 --param w=2 \
	--param "x0=[0.5 1]" > single.csv 2> /dev/null
job 2 --solver euler --stop 2 --step 0.03 --decimate 7 --param w=2 \
	--param "x0=[0.5 1]" --quiet
expect 0 "euler to stdout"
same_file single.csv out.txt
[ -s err.txt ] && { echo "FAIL: --quiet wrote to stderr"; show; fail=1; }

# inputs from rank 0, on both ranks
printf 'time,u\n0,0\n0.75,1\n1.5,-2\n' > u.csv
"$single" --input u.csv --stop 2 --step 0.1 --out single.csv --quiet
job 2 --input u.csv --stop 2 --step 0.1 --out mpi.csv --quiet
expect 0 "inputs"
same_file single.csv mpi.csv
has mpi.csv "2,"

# ---- decoupled coupling: a one-step delay, first order -----------------
for h in 0.01 0.005; do
	"$single" --step $h --stop 5 --out exact_$h.csv --quiet
	job 2 --coupling decoupled --step $h --stop 5 --out dec_$h.csv
	expect 0 "decoupled, h = $h"
	has err.txt "on 2 ranks, decoupled coupling"
done
e1=$(maxdiff exact_0.01.csv dec_0.01.csv)
e2=$(maxdiff exact_0.005.csv dec_0.005.csv)
echo "decoupled rk4, max error against exact: h = 0.01: $e1, h = 0.005: $e2"
awk -v a="$e1" -v b="$e2" 'BEGIN { r = b / a; printf "  ratio %.3f\n", r
	exit !(a > 0 && r > 0.4 && r < 0.6) }' || {
	echo "FAIL: decoupled coupling is not first order"
	fail=1
}

# ---- start-up failures: every rank exits 2, one message ----------------
for np in 1 3; do
	job $np --out bad.csv
	expect 2 "-np $np"
	fast "-np $np"
	once err.txt "duo: error: partitioned for 2 ranks, started on $np (run it with mpirun -np 2)"
done
[ -e bad.csv ] && { echo "FAIL: a wrong -np created the trace"; fail=1; }

# two programs whose partitions differ (MPMD)
t0=$(date +%s)
timeout 30 "$mpirun" $mpiopts -np 1 "$prog" : -np 1 "$other" > out.txt 2> err.txt
rc=$?
secs=$(( $(date +%s) - t0 ))
fast "different programs"
once err.txt "duo: error: rank 1 runs a different model or partition (hash 0f0f0f0f0f0f0f0f, rank 0 has a3f19c07d25e64b8)"

# bad command lines: rank 0 reports each error once
job 2 --bogus --coupling loose --fault 5:1 --timeout 0
expect 2 "bad options"
once err.txt "duo: error: unknown option '--bogus'; try --help"
once err.txt "duo: error: --coupling: expected exact or decoupled, not 'loose'"
once err.txt "duo: error: --fault 5:1: rank 5 does not exist; the partition has ranks 0 to 1"
once err.txt "duo: error: --timeout: expected a number of seconds > 0, not '0'"
# the single-process loop's fault options are refused, not ignored
job 2 --check-finite --realtime --stop-on-overrun
expect 2 "--check-finite, --stop-on-overrun"
once err.txt "duo: error: --check-finite: not available on MPI ranks yet"
once err.txt "duo: error: --stop-on-overrun: not available on MPI ranks yet"
job 2 --solver cvode
expect 2 "cvode"
once err.txt "duo: error: the cvode solver does not run under MPI"
job 2 --out no/such/dir/t.csv
expect 1 "trace not created"
once err.txt "duo: error: cannot create trace 'no/such/dir/t.csv'"
# --help before the rank count is checked
job 1 --help
expect 0 "--help"
has out.txt "usage: duo [options]"
has out.txt "--coupling MODE"
has out.txt "--fault R:K[:KIND]"

# a write error at run time names the rank
if [ -w /dev/full ]; then
	job 2 --out /dev/full
	expect 1 "/dev/full"
	has err.txt "duo: rank 0: error: cannot write trace '/dev/full': No space left on device"
fi

# ---- faults once running: the job ends within 20 s, naming rank 1 -------
for kind in exit kill abort hang; do
	job 2 --fault 1:50:$kind --timeout 3 --out fault.csv
	echo "fault $kind: exit status $rc after $secs s"
	fast "--fault 1:50:$kind"
	cat out.txt err.txt > all.txt
	has all.txt "duo: rank 1: injected fault '$kind' at step 50"
	if [ "$kind" = hang ]; then
		has err.txt "duo: rank 0: error: no data from rank 1 for 3 s (exchange outputs phase 0 at t = 0.5); rank 1 does not answer: it has stopped or died"
	fi
done
# rank 0 hangs: rank 1's watchdog names it
job 2 --fault 0:20:hang --timeout 2 --out fault.csv
fast "--fault 0:20:hang"
has err.txt "duo: rank 1: error: no data from rank 0 for 2 s (input broadcast at t = 0.2); rank 0 does not answer: it has stopped or died"

[ "$fail" -eq 0 ] && echo "mpi: all passed"
exit "$fail"
