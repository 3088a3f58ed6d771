#!/bin/sh
# example.sh - the main job: generate, build and run the seed paper's
# longitudinal aircraft model (diagrams/kvasnica_longitudinal.xml) with
# blockc's rk4 and with CVODE, and print the results beside the paper's.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/deps.sh"
"$root/scripts/build.sh" "$root/build" >/dev/null
exe=$root/build/diagrams/kvasnica_longitudinal
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$exe" --quiet --out "$out/rk4.csv"
"$exe" --quiet --solver cvode --rtol 1e-12 --atol 1e-14 --out "$out/cvode.csv"
echo "kvasnica_longitudinal: unit steps of throttle and elevator at t = 0, 30 s"
echo "(generated C in build/diagrams/kvasnica_longitudinal_gen/, traces rk4 h = 0.01 and CVODE rtol 1e-12)"
echo
awk -F, '
FNR == 1 { for (i = 1; i <= NF; i++) col[FILENAME, $i] = i; next }
{
	for (k in want) {
		c = col[FILENAME, k]
		v = $c + 0
		last[FILENAME, k] = v
		if (!((FILENAME, k) in peak) || (v < 0 ? -v : v) > (peak[FILENAME, k] < 0 ? -peak[FILENAME, k] : peak[FILENAME, k]))
			peak[FILENAME, k] = v
	}
}
BEGIN {
	split("V_from_throttle V_from_elevator alpha_from_throttle alpha_from_elevator", order, " ")
	for (i in order) want[order[i]] = 1
	label["V_from_throttle"] = "dV from throttle [m/s]"
	label["V_from_elevator"] = "dV from elevator [m/s]"
	label["alpha_from_throttle"] = "dalpha from throttle [rad]"
	label["alpha_from_elevator"] = "dalpha from elevator [rad]"
	paper["V_from_throttle"] = "31.0192 / 31.0174"
	paper["V_from_elevator"] = "-15.6142"
	paper["alpha_from_throttle"] = "-0.1237 / -0.1247"
	paper["alpha_from_elevator"] = "-0.0714"
}
END {
	r = ARGV[1]; c = ARGV[2]
	printf "%-28s %-19s %12s %12s %12s %12s\n", "response", "paper (MPI/CUDA)", "rk4 t=30", "CVODE t=30", "rk4 peak", "CVODE peak"
	for (i = 1; i <= 4; i++) {
		k = order[i]
		printf "%-28s %-19s %12.6f %12.6f %12.6f %12.6f\n", label[k], paper[k], last[r, k], last[c, k], peak[r, k], peak[c, k]
	}
}' "$out/rk4.csv" "$out/cvode.csv"
