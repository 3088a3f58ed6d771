#!/bin/sh
# stop.sh SINGLE BATCH TRACECMP DIR [MPI] - StopSimulation and Display
# (stop.xml) in the single process, with CVODE, in a batch and on 2 MPI
# ranks.
#
# The single process's trace must be DIR/stop.csv exactly (reference.py:
# the last row is t = 0.3125, the first grid time with t >= threshold),
# with every fixed-step method (dp5 to 1e-15), decimated (the stop's row is written off
# the --decimate grid), as a MAT-file (when the runtime has libmatio),
# and with CVODE (same rows, to 1e-9); the run exits 0 with the note
# "stopped by StopSimulation 'stop' at t = 0.3125" on stderr, then the
# Displays' "show_x = 0.3125" and "v = 0.3125 0.1 1e-05"; a threshold
# past the stop time runs to the end (Displays at t = 1.5).  MPI (empty:
# none), 2 ranks: the same trace and stderr from rank 0.  BATCH (empty: none)
# sweeps the threshold over 0.3, 1.3, 2.3: each instance's final outputs
# must be the single process's last row with its threshold, its
# stop_time column reference.py's stop time, and the traced instance 1
# must have the single process's rows up to its stop and NaN after; a
# batch prints no Displays.
set -u
single=$1
batch=$2
cmp=$3
dir=$4
mpi=${5:-}
py=/usr/bin/python3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-stop.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0

bad() {
	echo "FAIL $*"
	fail=1
}

same() {   # what, trace, rtol: the trace is stop.csv, row for row
	if [ "$(wc -l <"$2")" -ne "$(wc -l <"$dir/stop.csv")" ]; then
		bad "$1: $(wc -l <"$2") lines, stop.csv has $(wc -l <"$dir/stop.csv")"
	elif ! "$cmp" --rtol "$3" --atol "$3" "$2" "$dir/stop.csv" >"$tmp/cmp" 2>&1; then
		bad "$1: differs from stop.csv"
		cat "$tmp/cmp"
	else
		echo "ok $1: $(($(wc -l <"$2") - 1)) rows, the last at t = 0.3125"
	fi
}

# the single process, every method: stderr has the note, then the
# Displays' lines of the stop's step
for method in euler heun bs3 rk4 dp5; do
	if ! "$single" --quiet --solver $method --out "$tmp/$method.csv" 2>"$tmp/err"; then
		bad "$method: exit status not 0"
		continue
	fi
	# the Displays show the last row's x, as the trace prints it
	x=$(tail -1 "$tmp/$method.csv" | cut -d, -f2)
	printf '%s\n' "stop: stopped by StopSimulation 'stop' at t = 0.3125" \
		"show_x = $x" "v = $x 0.1 1e-05" >"$tmp/err_ref"
	if ! cmp -s "$tmp/err" "$tmp/err_ref"; then
		bad "$method: stderr is not the note and the Displays:"
		cat "$tmp/err"
	fi
	# dp5's weights do not sum to 1 exactly: x is t to a few ulps
	if [ $method = dp5 ]; then
		same dp5 "$tmp/dp5.csv" 1e-15
	else
		same $method "$tmp/$method.csv" 0
	fi
done

# decimated: rows 0, 7/64, 14/64 and the stop's, 20/64
"$single" --quiet --decimate 7 --out "$tmp/dec.csv" 2>/dev/null || bad "decimated: exit status"
sed -n '1p;2p;9p;16p;22p' "$dir/stop.csv" >"$tmp/dec_ref.csv"
if cmp -s "$tmp/dec.csv" "$tmp/dec_ref.csv"; then
	echo "ok decimated: rows 0, 7, 14 and the stop's, 20"
else
	bad "decimated: not rows 0, 7, 14 and 20 of stop.csv"
	cat "$tmp/dec.csv"
fi

# a MAT-file ends at the same row
if "$single" --quiet --format mat --out "$tmp/run.mat" 2>"$tmp/err"; then
	if "$py" -c "
import sys, scipy.io as sio, numpy as np
m = sio.loadmat(sys.argv[1])
t = m['time'].ravel()
assert len(t) == 21 and t[-1] == 0.3125, t
assert m['x_out'].ravel()[-1] == 0.3125 and m['past_out'].ravel()[-1] == 1
" "$tmp/run.mat"; then
		echo "ok mat: 21 rows, the last at t = 0.3125"
	else
		bad "mat: not the 21 rows of stop.csv"
	fi
elif grep -q 'without libmatio' "$tmp/err"; then
	echo "skip mat: the runtime has no libmatio"
else
	bad "mat: the run failed"
	cat "$tmp/err"
fi

# CVODE: the same grid, x to its tolerance
if "$single" --quiet --solver cvode --rtol 1e-12 --atol 1e-12 --out "$tmp/cv.csv" 2>"$tmp/err"; then
	grep -q "stopped by StopSimulation 'stop' at t = 0.3125" "$tmp/err" || bad "cvode: no note"
	same cvode "$tmp/cv.csv" 1e-9
else
	bad "cvode: exit status not 0"
fi

# no stop before the stop time: the whole grid, no note, the Displays
# at t = 1.5
"$single" --quiet --param threshold=2.3 --out "$tmp/full.csv" 2>"$tmp/err" || bad "threshold 2.3: exit status"
printf '%s\n' "show_x = 1.5" "v = 1.5 0.1 1e-05" >"$tmp/err_ref"
if [ "$(wc -l <"$tmp/full.csv")" -eq 98 ] && cmp -s "$tmp/err" "$tmp/err_ref" \
   && [ "$(tail -1 "$tmp/full.csv")" = "1.5,1.5,0" ]; then
	echo "ok threshold 2.3: 97 rows to t = 1.5, no note, the Displays at 1.5"
else
	bad "threshold 2.3: not the whole grid without a note"
	cat "$tmp/err"
fi

# MPI (when given): rank 0 prints the note and the Displays
if [ -n "$mpi" ]; then
	. "$dir/../../mpi/launch.sh"
	printf '%s\n' "stop: stopped by StopSimulation 'stop' at t = 0.3125" \
		"show_x = 0.3125" "v = 0.3125 0.1 1e-05" >"$tmp/err_ref"
	if launch 2 "$mpi" --quiet --out "$tmp/mpi.csv" 2>"$tmp/err" \
	   && cmp -s "$tmp/err" "$tmp/err_ref" && cmp -s "$tmp/mpi.csv" "$tmp/rk4.csv"; then
		echo "ok mpi: 2 ranks, the same trace, note and Displays"
	else
		bad "mpi: not the single process's trace, note and Displays"
		cat "$tmp/err"
	fi
fi

[ -n "$batch" ] || exit $fail

# the batch: instances 0, 1, 2 with thresholds 0.3, 1.3, 2.3
if ! "$batch" --quiet --sweep threshold=0.3:2.3:3 --trace 1 \
    --trace-out "$tmp/trace.csv" --out "$tmp/batch.csv" 2>"$tmp/err"; then
	bad "batch: the run failed"
	exit 1
fi
[ -s "$tmp/err" ] && bad "batch: stderr not empty: $(cat "$tmp/err")"
if [ "$(head -1 "$tmp/batch.csv")" != "instance,threshold,x_out,past_out,stop_time" ]; then
	bad "batch: header $(head -1 "$tmp/batch.csv")"
fi
for i in 0 1 2; do
	row=$(sed -n "$((i + 2))p" "$tmp/batch.csv")
	thr=$(echo "$row" | cut -d, -f2)
	outs=$(echo "$row" | cut -d, -f3,4)
	ts=$(echo "$row" | cut -d, -f5)
	want=$("$py" "$dir/reference.py" --time "$thr")
	"$single" --quiet --param threshold="$thr" --out "$tmp/one$i.csv" 2>/dev/null
	last=$(tail -1 "$tmp/one$i.csv")
	if [ "$ts,$outs" = "$last" ] && [ "$ts" = "$want" ]; then
		echo "ok batch instance $i (threshold $thr): stops at t = $ts, final outputs identical"
	else
		bad "batch instance $i (threshold $thr): '$ts,$outs', single '$last', stop time wanted $want"
	fi
done
# instance 1 stops at 1.3125, row 85 of 97: the rows up to it, then NaN
n1=$(wc -l <"$tmp/one1.csv")
head -n "$n1" "$tmp/trace.csv" | tail -n +2 >"$tmp/t1"
tail -n +2 "$tmp/one1.csv" >"$tmp/t2"
after=$(tail -n +"$((n1 + 1))" "$tmp/trace.csv" | grep -cv ',nan,nan$')
rows=$(($(wc -l <"$tmp/trace.csv") - 1))
if cmp -s "$tmp/t1" "$tmp/t2" && [ "$after" -eq 0 ] && [ "$rows" -eq 97 ]; then
	echo "ok batch trace of instance 1: its $((n1 - 1)) rows, then $((rows - n1 + 1)) of NaN"
else
	bad "batch trace of instance 1: not the single process's rows then NaN ($after others)"
	sed -n "$((n1 - 1)),$((n1 + 2))p" "$tmp/trace.csv"
fi
exit $fail
