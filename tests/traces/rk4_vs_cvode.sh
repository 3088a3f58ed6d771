#!/bin/sh
# rk4_vs_cvode.sh EXE TRACECMP MODEL - golden-trace test of one example.
#
# Runs the example with its diagram's fixed-step solver and again with
# CVODE (BDF, rtol 1e-12, atol 1e-14: the independent reference), on the
# same output grid, and compares every output column.  The tolerance is
# relative to each signal's largest magnitude; it is set per example from
# the solver's expected global error and stated here:
#   kvasnica_longitudinal  1e-6   rk4, h = 0.01: the bound; the
#                                 measured error is well below it
#   mass_spring_damper     1e-6   rk4, h = 0.01, smooth after the step at t = 1
#   pid_loop               1e-4   rk4, h = 0.001, but the saturated actuator and
#                                 clamped integrator make the right-hand side
#                                 only piecewise smooth: rk4 loses its order
#                                 at each switch
set -u
exe=$1
cmp=$2
model=$3
case $model in
kvasnica_longitudinal) rtol=1e-6 ;;
mass_spring_damper) rtol=1e-6 ;;
pid_loop) rtol=1e-4 ;;
*) echo "unknown model $model"; exit 2 ;;
esac
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" --out "$tmp/fixed.csv" || exit 1
"$exe" --solver cvode --rtol 1e-12 --atol 1e-14 --out "$tmp/cvode.csv" || exit 1
echo "$model: fixed-step trace against CVODE (rtol 1e-12), tolerance $rtol of scale"
"$cmp" --rtol "$rtol" "$tmp/fixed.csv" "$tmp/cvode.csv"
