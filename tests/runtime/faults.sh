#!/bin/sh
# faults.sh - the single-process runtime under faults, run for real on the
# osc executable: --check-finite, trace write errors (a full disk, a
# closed pipe), SIGINT and SIGTERM, --stop-on-overrun, bad input CSVs.
# Each fault must end with a message, a non-zero exit status and a trace
# whose last line is a whole row; none may exit 0 with a short trace.
#
#   sh faults.sh <path to osc> <scratch directory>
set -u
osc=$1
. "$(dirname "$0")/lib.sh"
mkdir -p "$2" && cd "$2" || exit 1
header="time,pos,state[1],state[2],area,uin,din[1],din[2]"

# whole FILE: FILE is a header and at least one row, and its last line is
# a complete row: as many fields as the header, every one a number
whole() {
	awk -F, 'NR == 1 { n = NF; next }
	         { last = $0; nf = NF; rows++ }
	         END {
	             if (rows < 1) { print "no rows"; exit 1 }
	             if (nf != n) { print "last row has " nf " fields, not " n; exit 1 }
	             for (i = 1; i <= nf; i++) {
	                 split(last, f, ",")
	                 if (f[i] !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) {
	                     print "field " i " of the last row: " f[i]; exit 1 } }
	         }' "$1" || { echo "FAIL: $1 does not end with a whole row"; fail=1; }
}
# signal SIG STATUS CMD...: runs CMD in the foreground (so SIGINT is not
# ignored as in a background job), sends SIG after 0.3 s, expects STATUS
signal() {
	sig=$1 want=$2
	shift 2
	rm -f pid.txt
	( while [ ! -s pid.txt ]; do sleep 0.05; done
	  sleep 0.3; kill -"$sig" "$(cat pid.txt)" ) &
	killer=$!
	sh -c 'echo $$ > pid.txt; exec "$@"' sh "$@" > out.txt 2> err.txt
	got=$?
	wait "$killer"
	[ "$got" = "$want" ] || {
		echo "FAIL: '$*' with SIG$sig exited $got, expected $want"
		sed 's/^/  | /' err.txt
		fail=1
	}
}

# ---- --check-finite: cap = -inf drives the area integrator to -inf ----
for s in rk4 euler cvode; do
	expect 1 "$osc" --check-finite --param cap=-inf --solver "$s" --stop 1
	same "$(cat out.txt)" "$header
0,1,1,0,0,0,0,0"
	has err.txt "osc: error: state area is -inf at t = 0.01"
	has err.txt "osc: note: --check-finite stopped the run; the trace ends with the row before t = 0.01"
done
# an infinite kick at t = 0.5: the last stage of the step to 0.5 sees it
expect 1 "$osc" --check-finite --param kick=inf --param tkick=0.5 --out nan.csv
has err.txt "osc: error: state plant[2] is inf at t = 0.5"
whole nan.csv
same "$(tail -n 1 nan.csv | cut -d, -f1)" "0.49"
# at t = 0: only the header
expect 1 "$osc" --check-finite --param "x0=[inf 0]" --solver cvode
same "$(cat out.txt)" "$header"
has err.txt "osc: error: state plant[1] is inf at t = 0"
# without the option the NaN goes on, silently, as before
expect 0 "$osc" --param kick=inf --param tkick=0.5 --stop 1 --quiet
has out.txt "nan"

# ---- trace write errors ----
if [ -w /dev/full ]; then
	expect 1 "$osc" --out /dev/full
	has err.txt "osc: error: cannot write trace '/dev/full': No space left on device"
	"$osc" --stop 1000 > /dev/full 2> err.txt
	same "$?" 1
	has err.txt "osc: error: writing the trace to stdout: No space left on device"
fi
# a closed pipe: SIGPIPE is ignored, the write fails with EPIPE (100000
# rows, far more than a pipe holds, so the reader is gone before the end)
{ "$osc" --stop 1000 2> err.txt; echo $? > status.txt; } | head -n 1 > out.txt
same "$(cat status.txt)" 1
same "$(cat out.txt)" "$header"
has err.txt "osc: error: writing the trace to stdout: Broken pipe"
has err.txt " whole lines of the trace reached stdout, no part of a line after them"

{ "$osc" --help 2> err.txt; echo $? > status.txt; } | head -n 1 > /dev/null
# (--help is short enough to fit a pipe: 0, or 1 if the reader was quicker)
case $(cat status.txt) in 0|1) ;; *) echo "FAIL: --help | head: $(cat status.txt)"; fail=1 ;; esac

# a full disk part way through the trace (a 64 KiB tmpfs, where this
# runs as root): the file is cut back to its last whole row, and says so
if [ "$(id -u)" = 0 ] && mkdir -p disk && mount -t tmpfs -o size=64k tmpfs disk 2>/dev/null; then
	expect 1 "$osc" --stop 1000 --out disk/t.csv
	has err.txt "osc: error: cannot write trace 'disk/t.csv': No space left on device"
	has err.txt " whole lines of the trace reached 'disk/t.csv', no part of a line after them"
	whole disk/t.csv
	same "$(tail -c 1 disk/t.csv | od -An -c | tr -d ' ')" '\n'
	umount disk
else
	echo "note: no tmpfs (not root?): the part-way full disk is not tested"
fi

# ---- SIGINT and SIGTERM: the trace closed after a whole row ----
signal TERM 143 "$osc" --realtime --stop 1e9 --step 0.001 --out sig.csv
has err.txt "osc: interrupted at t = "
has err.txt ": the trace ends at the last complete step"
whole sig.csv
signal INT 130 "$osc" --stop 1e9 --decimate 1000 --out sig.csv
has err.txt "osc: interrupted at t = "
whole sig.csv
signal INT 130 "$osc" --solver cvode --stop 1e9 --step 0.001 --decimate 100 --out sig.csv
whole sig.csv

# SIGTERM while the trace's write blocks on a pipe nobody reads: the run
# stops at once (not when the reader wakes 3 s later), 143, and the pipe
# holds whole rows
rm -f done.txt late.txt pid.txt
( while [ ! -s pid.txt ]; do sleep 0.05; done
  sleep 0.5; kill -TERM "$(cat pid.txt)"; sleep 1
  [ -e done.txt ] || echo late > late.txt ) &
killer=$!
{ sh -c 'echo $$ > pid.txt; exec "$@"' sh "$osc" --stop 1e6 2> err.txt; echo $? > status.txt; : > done.txt; } |
	{ sleep 3; cat > piped.csv; }
wait "$killer"
same "$(cat status.txt)" 143
[ ! -e late.txt ] || { echo "FAIL: SIGTERM did not stop a write blocked on a pipe"; fail=1; }
has err.txt "osc: interrupted while writing the trace: it ends at its last whole row"
whole piped.csv

# 10^10 steps: a warning before the run starts (SIGTERM ends it here)
signal TERM 143 "$osc" --step 1e-9 --stop 10 --decimate 100000 --out many.csv
has err.txt "osc: warning: --stop 10 with --step 1e-09 makes 10000000000 steps, more than 1e9: this run will take long (SIGINT stops it at a whole row)"
whole many.csv
# 10^15 + 1 would be too many for the grid's exact times: refused
expect 2 "$osc" --step 1e-15 --stop 2 --out never.csv
has err.txt "osc: error: --stop 2 with --step 1e-15 makes more than 1e15 steps"

# ---- --stop-on-overrun: no machine makes a step of 0.1 us ----
expect 1 "$osc" --realtime --stop-on-overrun --step 1e-7 --stop 1 --out rt.csv
has err.txt "osc: error: realtime overrun: step "
has err.txt "after its deadline (--stop-on-overrun)"
whole rt.csv
expect 0 "$osc" --realtime --step 1e-7 --stop 1e-5 --out rt.csv
has err.txt " overruns; lateness"
expect 2 "$osc" --stop-on-overrun
same "$(cat err.txt)" "osc: error: --stop-on-overrun needs --realtime"

# ---- input CSVs: refused before anything is simulated ----
# bad FILE LINE MESSAGE: --input FILE exits 1 with "FILE:LINE: error: MESSAGE"
# and writes no trace at all
bad() {
	rm -f never.csv
	expect 1 "$osc" --input "$1" --out never.csv
	has err.txt "$1:$2: error: $3"
	[ ! -e never.csv ] || { echo "FAIL: --input $1 wrote a trace"; fail=1; }
}
printf 'time,u\n0,1\n1,2,3\n' > fields.csv
bad fields.csv 3 "3 fields, expected 2 as in the header"
printf 'time,u\n0,1\n1,1x\n' > nonnum.csv
bad nonnum.csv 3 "column 2 ('u') is not a number"
printf 'time,u\n0,1\n2,1\n1,1\n' > order.csv
bad order.csv 4 "time 1 is not after the previous row's 2 (line 3)"
printf 'time,u\n0,1\n0,2\n' > equal.csv
bad equal.csv 3 "time 0 is not after the previous row's 0 (line 2)"
printf 'u,d[1]\n0,1\n' > notime.csv
bad notime.csv 1 "the first column is 'u', expected 'time'"
printf 'time,u,speed\n0,1,2\n' > unknown.csv
bad unknown.csv 1 "column 'speed' is no input of osc (see --help)"
printf 'time,u,u\n0,1,2\n' > twice.csv
bad twice.csv 1 "column 'u' appears twice (columns 2 and 3)"
: > empty.csv
bad empty.csv 1 "empty file; expected a header 'time,<input columns>'"
printf 'time,u\n' > norows.csv
bad norows.csv 1 "no data rows after the header"
printf 'time,u\n0,1\n1,nan\n' > nan.csv
bad nan.csv 3 "column 2 ('u') is not finite"
printf 'time,u\n0,1\n1,-Inf\n' > inf.csv
bad inf.csv 3 "column 2 ('u') is not finite"
printf 'time,u\ninf,1\n' > inftime.csv
bad inftime.csv 2 "column 1 (time) is not finite"
# a cell's text never reaches a message: the cell is named instead
printf 'time,u\n0,1\n1,hunter2\n' > secret.csv
bad secret.csv 3 "column 2 ('u') is not a number"
grep -q hunter2 err.txt && { echo "FAIL: a message quotes a cell"; fail=1; }
# NUL bytes: refused at their line and column
printf 'time,u\n0,1\n1,2\0003\n' > nul.csv
bad nul.csv 3 "NUL byte in column 4: a CSV file is text"
# a byte-order mark (a spreadsheet's CSV UTF-8) is skipped
printf '\357\273\277time,u\n0,3\n' > bom.csv
expect 0 "$osc" --input bom.csv --stop 0 --quiet
same "$(sed -n 2p out.txt)" "0,1,1,0,0,3,0,0"
# only regular files and FIFOs: /dev/zero would never end
expect 1 "$osc" --input /dev/zero --out never.csv
same "$(cat err.txt)" "osc: error: cannot read input '/dev/zero': not a regular file or a FIFO"
[ ! -e never.csv ] || { echo "FAIL: --input /dev/zero wrote a trace"; fail=1; }
# a FIFO is a stream the user asked for: read to its end
rm -f in.fifo
mkfifo in.fifo
# (the writer gives up after 10 s, so a run that never opens the FIFO
# fails the test instead of hanging it)
timeout 10 sh -c "printf 'time,u\n0,4\n' > in.fifo" &
expect 0 "$osc" --input in.fifo --stop 0 --quiet
wait
same "$(sed -n 2p out.txt)" "0,1,1,0,0,4,0,0"
# ... and SIGTERM stops a run that waits for the FIFO's writer at once
signal TERM 143 timeout -s KILL 5 "$osc" --input in.fifo --out never.csv
has err.txt "osc: interrupted while opening input 'in.fifo'"
# ... and one that waits for data from a writer that sends none
sleep 5 > in.fifo &
writer=$!
signal TERM 143 timeout -s KILL 5 "$osc" --input in.fifo --out never.csv
kill "$writer" 2> /dev/null
wait "$writer" 2> /dev/null
has err.txt "osc: interrupted while reading input 'in.fifo'"
# values -1e308 and 1e308 one second apart: the slope overflows, the
# value never does: exactly -1e308 at 0, 0 at 0.5 (the mean), 1e308 at 1
printf 'time,u\n0,-1e308\n1,1e308\n' > huge.csv
expect 0 "$osc" --input huge.csv --step 0.5 --stop 1 --quiet
same "$(cut -d, -f1,6 out.txt | tr '\n' ' ')" "time,uin 0,-1e+308 0.5,0 1,1e+308 "
# times -1e308 and 1e308: the span overflows; t = 0 is half way
printf 'time,u\n-1e308,0\n1e308,10\n' > wide.csv
expect 0 "$osc" --input wide.csv --stop 0 --quiet
same "$(sed -n 2p out.txt | cut -d, -f6)" "5"
# absent inputs read 0: d is not in the file
printf 'time,u\n0,1\n' > partial.csv
expect 0 "$osc" --input partial.csv --stop 0 --quiet
same "$(sed -n 2p out.txt)" "0,1,1,0,0,1,0,0"

[ "$fail" -eq 0 ] && echo "faults: all passed"
exit "$fail"
