#!/bin/sh
# formats.sh - the trace's --signals, on the osc executable: a subset of
# outputs in the order given, the same numbers as the whole trace; bad
# lists refused (exit 2, nothing written).
#
#   sh formats.sh <path to osc> <scratch directory>
set -u
osc=$1
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib.sh"
mkdir -p "$2" && cd "$2" || exit 1
rm -f ./*.mat ./*.csv

# column FILE NAME: the column headed NAME, space-separated
column() {
	awk -F, -v n="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; next }
	    { printf "%s%s", sep, $c; sep = " " }' "$1"
}

expect 0 "$osc" --stop 1 --decimate 7 --quiet --out all.csv
expect 0 "$osc" --stop 1 --decimate 7 --quiet --signals din,pos --out sub.csv
same "$(head -n 1 sub.csv)" "time,din[1],din[2],pos"
same "$(wc -l <sub.csv)" "$(wc -l <all.csv)"
for c in time 'din[1]' 'din[2]' pos; do
	same "$(column sub.csv "$c")" "$(column all.csv "$c")"
done
expect 0 "$osc" --stop 0 --signals area
same "$(cat out.txt)" "time,area
0,0"

# bad lists: exit 2, no trace
expect 2 "$osc" --signals pos,nope --out bad.csv
has err.txt "osc: error: --signals: no output 'nope'"
has err.txt "osc: note: the outputs are: pos, state, area, uin, din"
expect 2 "$osc" --signals pos,area,pos
has err.txt "--signals: 'pos' is named twice"
empty out.txt
expect 2 "$osc" --signals 'pos,,area'
has err.txt "--signals 'pos,,area': an empty name"
expect 2 "$osc" --signals 'state[1]'
has err.txt "--signals: no output 'state[1]'"
exit $fail
