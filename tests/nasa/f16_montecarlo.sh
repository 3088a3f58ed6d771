#!/bin/sh
# f16_montecarlo.sh BLOCKC SINGLE BATCH DIR [N] [STOP] - a Monte-Carlo of the
# F-16: N (10 000) instances of case 13.1 from its trim (blockc trim),
# each with its own dispersed start (latitude 30 to 42 deg, heading 35 to
# 55 deg, height within 100 ft of the 10 013 ft it holds, the centre of
# mass 20 to 30 % MAC: uniform from --random's xoshiro256**), flown STOP (2) s in
# one CPU batch; then 16 instances spread over the batch, and the last,
# flown again by the single-process executable with the values the batch
# printed: its final row must be the batch's, character for character.
set -u
blockc=$1
single=$2
batch=$3
dir=$4
n=${5:-10000}
stop=${6:-2}
root=$(cd "$dir/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-f16mc.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
# shellcheck source=tests/nasa/f16lib.sh
. "$dir/f16lib.sh"
f16_trim case13p1
# the batch takes parameter files as one row per instance: the trim's and
# the case's NAME = VALUE lines become every instance's --param defaults
set --
while IFS= read -r line; do
	case $line in '#'* | '') continue ;; esac
	set -- "$@" --param "$(echo "$line" | sed 's/ *= */=/')"
done <<EOT
$(cat "$tmp/trim.params" "$cases/case13p1.params")
EOT
if ! "$batch" --quiet "$@" --instances "$n" --stop "$stop" --seed 17 \
	--random lat0=30:42 --random psi0=35:55 --random h0=9913:10113 \
	--random cg=20:30 --out "$tmp/batch.csv"; then
	echo "FAIL: the batch run failed"
	exit 1
fi
head -n 1 "$tmp/batch.csv" | grep -q '^instance,lat0,psi0,h0,cg,' ||
	{ echo "FAIL: the batch's columns: $(head -c 80 "$tmp/batch.csv")"; exit 1; }
rows=$(($(wc -l <"$tmp/batch.csv") - 1))
[ "$rows" -eq "$n" ] || { echo "FAIL: $rows instances written, not $n"; exit 1; }
fail=0
checked=0
for k in $(awk -v n="$n" 'BEGIN { for (i = 0; i < 16; i++) print int(i * n / 16); print n - 1 }'); do
	row=$(sed -n "$((k + 2))p" "$tmp/batch.csv")
	# instance,lat0,psi0,h0,cg,<outputs>
	p=$(echo "$row" | awk -F, '{ printf "--param lat0=%s --param psi0=%s --param h0=%s --param cg=%s", $2, $3, $4, $5 }')
	# shellcheck disable=SC2086 # the options are words without spaces
	"$single" --quiet "$@" $p --stop "$stop" --out "$tmp/one.csv" || { echo "FAIL: instance $k's single run"; fail=1; continue; }
	want=$(echo "$row" | cut -d, -f6-)
	got=$(tail -n 1 "$tmp/one.csv" | cut -d, -f2-)
	if [ "$want" != "$got" ]; then
		echo "FAIL: instance $k ($p): the batch's final outputs are not the single run's"
		fail=1
	fi
	checked=$((checked + 1))
done
echo "f16 Monte-Carlo: $n instances, $stop s each; $checked of them flown alone: $([ $fail = 0 ] && echo 'bit for bit' || echo 'DIFFERENT')"
exit $fail
