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
mkdir -p "$2" && cd "$2" || exit 1
fail=0
header="time,pos,state[1],state[2],area,uin,din[1],din[2]"

# expect STATUS CMD...: runs CMD, stdout to out.txt, stderr to err.txt
expect() {
	want=$1
	shift
	"$@" > out.txt 2> err.txt
	got=$?
	if [ "$got" != "$want" ]; then
		echo "FAIL: '$*' exited $got, expected $want"
		sed 's/^/  | /' err.txt
		fail=1
	fi
}
has() {
	grep -qF -- "$2" "$1" || {
		echo "FAIL: $1 lacks '$2'"
		sed 's/^/  | /' "$1"
		fail=1
	}
}
same() {
	[ "$1" = "$2" ] || { echo "FAIL: got '$1', expected '$2'"; fail=1; }
}
empty() {
	[ ! -s "$1" ] || { echo "FAIL: $1 is not empty"; sed 's/^/  | /' "$1"; fail=1; }
}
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
same "$(tail -n 1 nan.csv | cut -d, -f1)" "0.48999999999999999"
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
same "$(cat err.txt)" "osc: error: writing the trace to stdout: Broken pipe"
{ "$osc" --help 2> err.txt; echo $? > status.txt; } | head -n 1 > /dev/null
# (--help is short enough to fit a pipe: 0, or 1 if the reader was quicker)
case $(cat status.txt) in 0|1) ;; *) echo "FAIL: --help | head: $(cat status.txt)"; fail=1 ;; esac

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
bad nonnum.csv 3 "column 'u': '1x' is not a number"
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
bad nan.csv 3 "column 'u': 'nan' is not finite"
printf 'time,u\n0,1\n1,-Inf\n' > inf.csv
bad inf.csv 3 "column 'u': '-Inf' is not finite"
printf 'time,u\ninf,1\n' > inftime.csv
bad inftime.csv 2 "time 'inf' is not finite"
# absent inputs read 0: d is not in the file
printf 'time,u\n0,1\n' > partial.csv
expect 0 "$osc" --input partial.csv --stop 0 --quiet
same "$(sed -n 2p out.txt)" "0,1,1,0,0,1,0,0"

[ "$fail" -eq 0 ] && echo "faults: all passed"
exit "$fail"
