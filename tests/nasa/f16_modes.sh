#!/bin/sh
# f16_modes.sh BLOCKC EXE DIR - the F-16's modes in NASA's case-11 trim
# (10 013 ft, 335 KTAS, SAS and autopilot off): blockc linearize about
# blockc trim's point, each of the classic modes found in its band, and
# the two oscillatory ones it predicts checked against the nonlinear
# model (the executable): the phugoid's period after a 1 % push in speed,
# the Dutch roll's period and damping after a 1 deg/s yaw rate (zero
# crossings and successive peaks, crossings.awk).  Nothing here is a
# number from blockc checked against itself: the bands are what any
# aircraft's modes are (a phugoid of a minute or more, lightly damped; a
# short period of a few rad/s, well damped; a lightly damped Dutch roll;
# a roll subsidence under a second), and the nonlinear runs integrate
# the model, not its Jacobian.
set -u
blockc=$1
exe=$2
dir=$3
root=$(cd "$dir/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-f16m.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0
# shellcheck source=tests/nasa/f16lib.sh
. "$dir/f16lib.sh"
f16_trim case11
"$blockc" linearize "$root/diagrams/f16/f16.xml" --params "$tmp/trim.params" \
	--params "$cases/case11.params" -o "$tmp/lin" >"$tmp/lin.txt" 2>&1 ||
	{ cat "$tmp/lin.txt"; exit 1; }
sed -n '/^modes/,/^  (natural/p' "$tmp/lin.txt"
# the modes: complex pairs by frequency (phugoid the slowest; of the two
# fast ones the Dutch roll is the less damped), real ones: the roll the
# fastest but for the quaternion's constraint mode (-2 qgain exactly)
modes=$(awk -F, 'NR > 1 && $2 > 0 { print "c", $4, $3, $2 }
	NR > 1 && $2 == 0 && ($1 + 2 > 1e-6 || $1 + 2 < -1e-6) { print "r", $1 }' \
	"$tmp/lin/modes.csv" | sort -k1,1 -k2,2g)
echo "$modes" | awk '
	$1 == "c" { n++; w[n] = $2; z[n] = $3; im[n] = $4 }
	$1 == "r" && ($2 < roll) { roll = $2 }
	END {
		bad = 0
		if (n != 3) { print "FAIL: " n " oscillatory modes, not 3"; exit 1 }
		if (z[2] < z[3]) { d = 2; s = 3 } else { d = 3; s = 2 }
		printf "phugoid: period %.4g s, damping %.3g\n", 6.283185307179586 / im[1], z[1]
		printf "short period: %.4g rad/s, damping %.3g\n", w[s], z[s]
		printf "Dutch roll: %.4g rad/s, damping %.3g, period %.4g s\n", w[d], z[d], 6.283185307179586 / im[d]
		printf "roll subsidence: time constant %.3g s\n", -1 / roll
		if (!(6.283185307179586 / im[1] > 30 && z[1] > 0 && z[1] < 0.3)) { print "FAIL: phugoid"; bad = 1 }
		if (!(w[s] > 1 && w[s] < 8 && z[s] > 0.3 && z[s] < 0.9)) { print "FAIL: short period"; bad = 1 }
		if (!(w[d] > 1 && w[d] < 8 && z[d] > 0.02 && z[d] < 0.3)) { print "FAIL: Dutch roll"; bad = 1 }
		if (!(-1 / roll > 0.05 && -1 / roll < 1)) { print "FAIL: roll subsidence"; bad = 1 }
		printf "%.17g %.17g %.17g\n", 6.283185307179586 / im[1], 6.283185307179586 / im[d], z[d] > "'"$tmp/predicted"'"
		exit bad
	}' || fail=1
read -r tph tdr zdr <"$tmp/predicted" || exit 1
run() {
	"$exe" --quiet --params "$tmp/trim.params" --params "$cases/case11.params" \
		"$@" || exit 1
}
run --param 'vned0=[404 404 0]' --stop 400 --decimate 10 --out "$tmp/ph.csv"
run --param 'rates0=[0 0 1]' --stop 8 --out "$tmp/dr.csv"
awk -v col=altitudeRateWrtMsl_ft_min -f "$dir/crossings.awk" "$tmp/ph.csv" >"$tmp/ph.txt"
awk -v col=angleOfSideslip_deg -f "$dir/crossings.awk" "$tmp/dr.csv" >"$tmp/dr.txt"
awk -v tph="$tph" -v tdr="$tdr" -v zdr="$zdr" -v ph="$tmp/ph.txt" -v dr="$tmp/dr.txt" 'BEGIN {
	while ((getline l < ph) > 0) { split(l, f, " "); if (f[1] == "up") u[++nu] = f[2] }
	while ((getline l < dr) > 0) { split(l, f, " ")
		if (f[1] == "up") d[++nd] = f[2]
		if (f[1] == "peak" && f[3] > 0) p[++np] = f[3] }
	bad = 0
	if (nu < 4 || nd < 4 || np < 2) { print "FAIL: too few crossings"; exit 1 }
	t1 = (u[nu] - u[1]) / (nu - 1); t2 = (d[4] - d[1]) / 3
	dl = log(p[1] / p[2]); z = dl / sqrt(4 * 3.141592653589793^2 + dl * dl)
	printf "nonlinear: phugoid period %.4g s (linear %.4g, %.2g %%)\n", t1, tph, 100 * (t1 / tph - 1)
	printf "nonlinear: Dutch roll period %.4g s (linear %.4g, %.2g %%), damping %.3g (linear %.3g)\n", t2, tdr, 100 * (t2 / tdr - 1), z, zdr
	if ((t1 / tph - 1)^2 > 0.02^2) { print "FAIL: phugoid period off by more than 2 %"; bad = 1 }
	if ((t2 / tdr - 1)^2 > 0.02^2) { print "FAIL: Dutch roll period off by more than 2 %"; bad = 1 }
	if ((z / zdr - 1)^2 > 0.1^2) { print "FAIL: Dutch roll damping off by more than 10 %"; bad = 1 }
	exit bad }' || fail=1
exit $fail
