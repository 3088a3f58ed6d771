#!/bin/sh
# identical.sh SINGLE BATCH SWEEP TEMPLATE - a CPU batch instance is the
# single process, bit for bit.
#
# BATCH (a --target batch program) runs the sweep SWEEP (NAME=LO:HI:N) and
# traces instance 1.  For every instance, SINGLE (the single-process
# program of the same diagram) runs with --param printf(TEMPLATE, value),
# with value the instance's parameter exactly as the batch printed it;
# its last trace row must equal the instance's final outputs in the batch
# CSV character for character (both print with brt_dtoa), and the traced
# instance's rows must equal SINGLE's whole trace.  The reference is the
# single process, which the trace tests check against CVODE.  A model
# with a StopSimulation adds a last column, stop_time, to the batch CSV:
# it must be the time of SINGLE's last row, and the traced instance's
# rows after its stop must be nan.
# BATCH_OPTS, when set, are further options of BATCH's run (--cpu: a CUDA
# program's host path).
set -u
single=$1
batch=$2
sweep=$3
template=$4
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-batch.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0

# shellcheck disable=SC2086 # the options are words without spaces
if ! "$batch" ${BATCH_OPTS:-} --quiet --sweep "$sweep" --trace 1 --trace-out "$tmp/trace.csv" \
    --out "$tmp/batch.csv"; then
	echo "FAIL: the batch run failed"
	exit 1
fi
n=$(($(wc -l <"$tmp/batch.csv") - 1))
stops=0
head -1 "$tmp/batch.csv" | grep -q ',stop_time$' && stops=1
i=0
while [ $i -lt $n ]; do
	row=$(sed -n "$((i + 2))p" "$tmp/batch.csv")
	value=$(echo "$row" | cut -d, -f2)
	outputs=$(echo "$row" | cut -d, -f3-)
	if [ $stops -eq 1 ]; then
		stop_time=${outputs##*,}
		outputs=${outputs%,*}
	fi
	# shellcheck disable=SC2059 # the template is ours
	param=$(printf "$template" "$value")
	if ! "$single" --quiet --param "$param" --out "$tmp/one.csv"; then
		echo "FAIL instance $i: the single process failed with --param $param"
		fail=1
	else
		last=$(tail -1 "$tmp/one.csv" | cut -d, -f2-)
		if [ $stops -eq 1 ] &&
		   [ "$(tail -1 "$tmp/one.csv" | cut -d, -f1)" != "$stop_time" ]; then
			echo "FAIL instance $i ($param): stopped at $stop_time in the batch, at $(tail -1 "$tmp/one.csv" | cut -d, -f1) alone"
			fail=1
		fi
		if [ "$last" = "$outputs" ]; then
			echo "ok instance $i ($param): final outputs identical"
		else
			echo "FAIL instance $i ($param):"
			echo "  batch  $outputs"
			echo "  single $last"
			fail=1
		fi
		if [ $i -eq 1 ]; then
			# the traced instance: the same rows, the columns renamed
			tail -n +2 "$tmp/one.csv" >"$tmp/t2"
			rows=$(wc -l <"$tmp/t2")
			tail -n +2 "$tmp/trace.csv" | head -n "$rows" >"$tmp/t1"
			# after a stop, the traced instance's rows hold nan only
			if [ $stops -eq 1 ] && ! tail -n +$((rows + 2)) "$tmp/trace.csv" |
			    awk -F, '{ for (k = 2; k <= NF; k++) if ($k != "nan") exit 1 }'; then
				echo "FAIL instance 1: rows after its stop are not nan"
				fail=1
			fi
			if cmp -s "$tmp/t1" "$tmp/t2" &&
			   { [ $stops -eq 1 ] ||
			     [ "$(wc -l <"$tmp/trace.csv")" -eq $((rows + 1)) ]; }; then
				echo "ok instance 1: trace identical ($(wc -l <"$tmp/t1") rows)"
			else
				echo "FAIL instance 1: its trace differs from the single process"
				cmp "$tmp/t1" "$tmp/t2" | head -1
				fail=1
			fi
		fi
	fi
	i=$((i + 1))
done
exit $fail
