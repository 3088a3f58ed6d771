#!/bin/sh
# f16_gnc.sh BLOCKC EXE DIR - F16_gnc's circling guidance (gnc = 1) in both
# of its modes, as cases: gnc_equator.params (trimmed with subsonic.trim)
# circles the intersection of the equator and the date line, and
# gnc_pole.params (no trim: see the file) the north pole, for 600 s.
# From 100 s on, the distance from the centre, measured as F16_gnc.dml
# measures it (364 567.2 ft per degree; east offset scaled by cos(lat)),
# must stay within 1 000 ft of the 3-nmi radius (18 228.36 ft), the bank
# must be to the left (counter-clockwise), and the aircraft must go
# round: its latitude (equator) or longitude (pole) changes sign at least
# four times.
set -u
blockc=$1
exe=$2
dir=$3
root=$(cd "$dir/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-f16g.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0
# shellcheck source=tests/nasa/f16lib.sh
. "$dir/f16lib.sh"
f16_trim gnc_equator
"$exe" --quiet --params "$tmp/trim.params" --params "$cases/gnc_equator.params" \
	--stop 600 --decimate 10 --out "$tmp/equator.csv" || exit 1
"$exe" --quiet --params "$cases/gnc_pole.params" \
	--stop 600 --decimate 10 --out "$tmp/pole.csv" || exit 1
for c in equator pole; do
	awk -F, -v mode=$c '
	NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "latitude_deg") la = i
		if ($i == "longitude_deg") lo = i; if ($i == "eulerAngle_deg[1]") ph = i }
		next }
	$1 >= 100 {
		lat = $la; lon = $lo
		if (mode == "pole") { r = 364567.2 * (90 - lat); s = lon }
		else { off = lon > 0 ? lon - 180 : lon + 180
			e = off * cos(lat * 3.14159265 / 180)
			r = 364567.2 * sqrt(lat * lat + e * e); s = lat }
		d = r - 18228.36; if (d < 0) d = -d; if (d > worst) worst = d
		if (!n || $ph > maxbank) maxbank = $ph
		if (n++ && (s > 0) != (ps > 0)) flips++
		ps = s
	}
	END {
		printf "F16_gnc, %s circle: radius within %.0f ft of 18 228 ft from 100 to 600 s, bank at most %.1f deg, %d crossings\n", mode, worst, maxbank, flips
		exit !(worst < 1000 && maxbank < -20 && flips >= 4)
	}' "$tmp/$c.csv" || { echo "FAIL: the $c circle"; fail=1; }
done
exit $fail
