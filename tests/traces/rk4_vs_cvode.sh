#!/bin/sh
# rk4_vs_cvode.sh EXE TRACECMP MODEL - golden-trace test of one example.
#
# Runs the example with its diagram's fixed-step solver and again with
# CVODE (BDF, rtol 1e-12, atol 1e-14: the independent reference), on the
# same output grid, and compares every output column.  The tolerance is
# relative to each signal's largest magnitude; it is set per example from
# the solver's expected global error and stated here:
#   kvasnica_longitudinal  1e-6   rk4, h = 0.01, 16 states, fastest mode
#                                 about 7.9 rad/s (h*w = 0.08); measured
#                                 6.3e-7 on alpha_from_elevator, 3.8e-9 on dV
#   mass_spring_damper     1e-7   rk4, h = 0.01; measured 5.8e-9 (the step at
#                                 t = 1 lies on the grid and a Step switches
#                                 at major steps, so it costs no accuracy)
#   pid_loop               1e-8   rk4, h = 0.001; measured 1.5e-9.  The
#                                 saturation and the clamped integrator make
#                                 the right-hand side only piecewise smooth,
#                                 which is why this one is not tighter
#   lane_oscillators       1e-6   rk4, h = 0.01, two oscillators in one lane
#                                 loop (w = 3 is the fast one: h*w = 0.03);
#                                 measured 3.6e-8
#   limited_integrators    1e-9   rk4, h = 0.01, Integrators that reach their
#                                 limits on the grid (exactly, so no error
#                                 from the limit) in lane groups; measured
#                                 6.0e-10
#   block_zoo              1e-8   rk4, h = 0.005, every block of the library
#                                 in one smooth model (tests/traces)
set -u
exe=$1
cmp=$2
model=$3
case $model in
kvasnica_longitudinal) rtol=1e-6 ;;
mass_spring_damper) rtol=1e-7 ;;
pid_loop) rtol=1e-8 ;;
block_zoo) rtol=1e-8 ;;
lane_oscillators) rtol=1e-6 ;;
limited_integrators) rtol=1e-9 ;;
*) echo "unknown model $model"; exit 2 ;;
esac
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" --out "$tmp/fixed.csv" || exit 1
"$exe" --solver cvode --rtol 1e-12 --atol 1e-14 --out "$tmp/cvode.csv" || exit 1
echo "$model: fixed-step trace against CVODE (rtol 1e-12), tolerance $rtol of scale"
"$cmp" --rtol "$rtol" "$tmp/fixed.csv" "$tmp/cvode.csv"
