#!/bin/sh
# cli.sh - the runtime's command line, run for real on the osc executable:
# exit statuses, what goes to stdout and to stderr, and the files written.
#
#   sh cli.sh <path to osc> <scratch directory>
set -u
osc=$1
. "$(dirname "$0")/lib.sh"
mkdir -p "$2" && cd "$2" || exit 1

lines() {
	n=$(wc -l < "$1")
	[ "$n" -eq "$2" ] || { echo "FAIL: $1 has $n lines, expected $2"; fail=1; }
}
# column FILE N: field N of every data row, space-separated
column() {
	awk -F, -v n="$2" 'NR > 1 { printf "%s%s", sep, $n; sep = " " }' "$1"
}

expect 0 "$osc" --help
has out.txt "usage: osc [options]"
has out.txt "--solver NAME"
empty err.txt

# the trace on stdout, the summary on stderr
expect 0 "$osc" --stop 0.1
lines out.txt 12
has out.txt "time,pos,state[1],state[2],area,uin,din[1],din[2]"
same "$(sed -n 2p out.txt)" "0,1,1,0,0,0,0,0"
same "$(cat err.txt)" "osc: rk4, 10 steps of 0.01 to t = 0.1; 11 rows to <stdout>"

# last short step, --quiet, --out
expect 0 "$osc" --stop 1 --step 0.3 --quiet --out t.csv
empty out.txt
empty err.txt
same "$(column t.csv 1)" "0 0.3 0.6 0.8999999999999999 1"

expect 0 "$osc" --stop 1 --decimate 30 --solver ode5 --out=-
same "$(column out.txt 1)" "0 0.3 0.6 0.9 1"

expect 0 "$osc" --stop 0 --param "x0=[0.5, -1]" --param w=2
same "$(sed -n 2p out.txt)" "0,0.5,0.5,-1,0,0,0,0"

# inputs
printf 'time,u\n0,0\n1,10\n' > ramp.csv
expect 0 "$osc" --input ramp.csv --stop 1.5 --step 0.5 --quiet
same "$(column out.txt 6)" "0 5 10 10"
expect 0 "$osc" --input ramp.csv --interp hold --stop 1.5 --step 0.5 --quiet
same "$(column out.txt 6)" "0 0 10 10"

printf 'time,u\n0,1\n1,x\n0.5,2\n' > bad.csv  # line 4 is out of order
expect 1 "$osc" --input bad.csv
empty out.txt
has err.txt "bad.csv:3: error: column 2 ('u') is not a number"
has err.txt "bad.csv:4: error: time 0.5 is not after the previous row's 1 (line 3)"

# cvode and realtime
expect 0 "$osc" --solver cvode --stop 2 --step 0.5
lines out.txt 6
has err.txt "osc: cvode, rtol 1e-10, atol 1e-12, 4 steps of 0.5 to t = 2"
expect 0 "$osc" --realtime --stop 0.05 --step 0.01 --quiet --out rt.csv
empty err.txt
expect 0 "$osc" --realtime --stop 0.05 --step 0.01 --out rt.csv
has err.txt "osc: realtime: 5 steps, "

# bad command lines exit 2
expect 2 "$osc" --step 0
same "$(cat err.txt)" "osc: error: --step: must be > 0, not 0"
empty out.txt
expect 2 "$osc" --solver ode45
expect 2 "$osc" --stop=-1
expect 2 "$osc" --param nope=1
has err.txt "osc: note: the tunable parameters are: w, zeta, x0[2], tkick, kick, cap"
expect 2 "$osc" --realtime --solver cvode
expect 2 "$osc" extra

# failures at run time exit 1, never with a silently short trace
if [ -w /dev/full ]; then
	expect 1 "$osc" --out /dev/full
	has err.txt "osc: error: cannot write trace '/dev/full': No space left on device"
	"$osc" > /dev/full 2> err.txt
	st=$?
	same "$st" 1
	has err.txt "osc: error: writing the trace to stdout: No space left on device"
fi
expect 1 "$osc" --solver cvode --param w=1e200 --out cv.csv
has err.txt "osc: error: cvode failed at t = "

[ "$fail" -eq 0 ] && echo "cli: all passed"
exit "$fail"
