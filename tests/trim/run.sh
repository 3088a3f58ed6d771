#!/bin/sh
# run.sh - blockc trim and blockc linearize, one part per ctest test:
#
#   sh run.sh PART <blockc> <source root> <scratch directory>
#
# Every expected value is worked out by hand from the diagram's own
# coefficients (each diagram's comment shows how; the few irrational
# numbers, sqrt(1.99), sqrt(8.91), (g/L) cos(pi/6) and its square root,
# evaluated with Python's math module), never taken from blockc:
#
#   lti        linearize tests/trim/lti.xml (StateSpace, two TransferFcns
#              in a lane group): A, B, C, D and the eigenvalues, to 1e-9
#   msd        linearize tests/trim/msd.xml likewise; trim it (msd.trim)
#              to F = 2, x0 = 0.5, v0 = 0 (1e-12), and a run of the model
#              with --params FILE stays there for 10 s
#   pendulum   trim the nonlinear pendulum at 30 degrees (T = 14.715),
#              linearize about the trim file: A and the modes to 1e-9
#   spin       linearize a torque-free SixDofBody spinning about its
#              major axis (nutation, +-2i) and its intermediate one (the
#              tumble, +-1.1547), from Euler's equations (spin.xml)
#   sqrt       a Newton trial into NaN is rejected, the trim still ends
#              at x = 1 (1e-12)
#   shapes     fewer conditions than unknowns (minimum norm), more
#              (consistent least squares), a singular Jacobian; set and
#              input statements
#   table      a model whose only memory is a lookup table's search hint
#              (table.xml): trimmed to F = 1.565 (1e-12) and linearized,
#              A = -2.5, the slope of the table's piece (1e-9)
#   errors     each bad specification in bad/: its file:line: error
#              message, exit status 1 and no parameter file written;
#              bad command lines exit 2; a bad --params file for the
#              model's executable is refused line by line
set -u
part=$1
blockc=$2
root=$3
here=$root/tests/trim
. "$root/tests/runtime/lib.sh"
mkdir -p "$4/$part" && cd "$4/$part" || exit 1
rm -rf ./*

# matrices NAME DIR [TOL]: DIR/{A,B,C,D}.csv against expected/NAME.*.csv
# (those present) and DIR/modes.csv against expected/NAME.modes.csv
matrices() {
	for x in A B C D; do
		[ -f "$here/expected/$1.$x.csv" ] || continue
		awk -v tol="${3:-1e-9}" -f "$here/matcmp.awk" \
			"$here/expected/$1.$x.csv" "$2/$x.csv" > cmp.txt ||
			{ echo "FAIL: $1 $x"; sed 's/^/  | /' cmp.txt; fail=1; }
	done
	awk -v tol="${3:-1e-9}" -v modes=1 -f "$here/matcmp.awk" \
		"$here/expected/$1.modes.csv" "$2/modes.csv" > cmp.txt ||
		{ echo "FAIL: $1 modes"; sed 's/^/  | /' cmp.txt; fail=1; }
}

# value FILE NAME WANT TOL: parameter NAME of parameter file FILE is WANT
value() {
	v=$(sed -n "s/^$2 = //p" "$1")
	if [ -z "$v" ] || ! awk -v a="$v" -v b="$3" -v t="$4" \
		'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; then
		echo "FAIL: $1: $2 = '$v', expected $3 within $4"
		fail=1
	fi
}

case $part in
table)
	expect 0 "$blockc" trim "$here/table.xml" -o t.params
	value t.params F 1.565 1e-12
	value t.params x0 1.25 1e-12
	expect 0 "$blockc" linearize "$here/table.xml" --params t.params -o lin
	awk -F, 'NR == 2 { d = $2 + 2.5; if (d < 0) d = -d; exit !(d <= 1e-9) }' \
		lin/A.csv || { echo "FAIL: table: A is $(sed -n 2p lin/A.csv), not -2.5"; fail=1; }
	;;
lti)
	expect 0 "$blockc" linearize "$here/lti.xml" -o lin
	matrices lti lin
	has out.txt "7 states, 2 inputs, 4 outputs"
	;;
msd)
	expect 0 "$blockc" linearize "$here/msd.xml" -o lin
	matrices msd lin
	expect 0 "$blockc" trim "$here/msd.xml" -o msd.params
	has out.txt "trimmed after"
	has out.txt "blockc trim: wrote msd.params"
	value msd.params F 2 1e-12
	value msd.params x0 0.5 1e-12
	value msd.params v0 0 1e-12
	# a --param applies: with k = 8, F = k x0 = 4,
	# and the file records k
	expect 0 "$blockc" trim "$here/msd.xml" --param k=8 -o k8.params
	value k8.params F 4 1e-12
	value k8.params k 8 0
	# and before the specification's statements: inputs.trim sets m = 4,
	# which a --param m=9 does not change (the file records 4), and its
	# input force = 1 wins over --input force=3 (F = k x0 - 1 = 1)
	expect 0 "$blockc" trim "$here/msd.xml" --spec "$here/inputs.trim" \
		--param m=9 --input force=3 -o m9.params
	value m9.params m 4 0
	value m9.params F 1 1e-12
	# the run starts in trim: position 0.5, velocity 0 throughout
	expect 0 "$blockc" test "$here/msd.xml" --golden g.csv --update \
		--keep exe -q
	expect 0 exe/model --params msd.params --quiet --out trace.csv
	awk -F, 'NR > 1 { d = $2 - 0.5; if (d < 0) d = -d; e = $3 < 0 ? -$3 : $3
		if (d > 1e-12 || e > 1e-12) bad++ } END { exit bad > 0 }' trace.csv ||
		{ echo "FAIL: the run from msd.params leaves the trim"; fail=1; }
	# an input moves the point off equilibrium; the matrices stay
	expect 0 "$blockc" linearize "$here/msd.xml" --input force=1 -o lin3
	has out.txt "largest |dx/dt| at the point: 0.5 (not an equilibrium"
	matrices msd lin3
	# the operating point of a trim file linearizes to the same matrices
	expect 0 "$blockc" linearize "$here/msd.xml" --params msd.params -o lin2
	has out.txt "(an equilibrium, to 1e-9)"
	matrices msd lin2
	;;
pendulum)
	expect 0 "$blockc" trim "$here/pendulum.xml" -o p.params
	value p.params T 14.715 1e-10
	value p.params theta0 0.52359877559829882 1e-12
	value p.params omega0 0 1e-12
	expect 0 "$blockc" linearize "$here/pendulum.xml" --params p.params -o lin
	has out.txt "(an equilibrium, to 1e-9)"
	matrices pendulum lin
	;;
spin)
	# eig DIR RE IM: DIR/modes.csv holds the eigenvalue RE + IM i (1e-9)
	eig() {
		awk -F, -v a="$2" -v b="$3" 'NR > 1 { d = $1 - a; e = $2 - b
			if (d < 0) d = -d; if (e < 0) e = -e
			if (d <= 1e-9 && e <= 1e-9) n++ } END { exit !n }' "$1/modes.csv" ||
			{ echo "FAIL: $1 has no eigenvalue $2 + $3 i"; fail=1; }
	}
	expect 0 "$blockc" linearize "$here/spin.xml" -o major
	has out.txt "13 states, 0 inputs, 3 outputs"
	eig major 0 2
	eig major 0 -2
	expect 0 "$blockc" linearize "$here/spin.xml" --param 'w0=[0 2 0]' -o mid
	eig mid 1.1547005383792515 0
	eig mid -1.1547005383792515 0
	;;
sqrt)
	expect 0 "$blockc" trim "$here/sqrt.xml" -o s.params
	value s.params x0 1 1e-12
	;;
shapes)
	expect 0 "$blockc" trim "$here/msd.xml" --spec "$here/underdetermined.trim" \
		-o u.params
	has err.txt "1 condition for 3 unknowns"
	value u.params x0 0.5 1e-12
	value u.params F 0 1e-12
	value u.params v0 0 1e-12
	expect 0 "$blockc" trim "$here/msd.xml" --spec "$here/overdetermined.trim" \
		-o o.params
	value o.params F 2 1e-12
	value o.params x0 0.5 1e-12
	expect 0 "$blockc" trim "$here/msd.xml" --spec "$here/singular.trim" \
		-o s.params
	has out.txt "Jacobian rank 2"
	expect 0 "$blockc" trim "$here/msd.xml" --spec "$here/inputs.trim" \
		-o i.params
	value i.params F 1 1e-12
	value i.params x0 0.5 1e-12
	value i.params m 4 0
	has i.params "# inputs during the trim (not parameters; give them to the run): force = 1"
	# c's steps are 0 but for the SVD's rounding (eps times the step)
	value s.params c 0.4 1e-12
	value s.params F 2 1e-12
	value s.params x0 0.5 1e-12
	;;
errors)
	# bad/NAME.trim on its diagram: status 1, the message, no file
	check() {
		rm -f out.params
		expect 1 "$blockc" trim "$2" --spec "$here/bad/$1.trim" -o out.params
		has err.txt "$here/bad/$1.trim:$3: error: $4"
		[ ! -e out.params ] || { echo "FAIL: $1 wrote out.params"; fail=1; }
	}
	msd=$here/msd.xml
	check missing_param "$msd" 2 "no tunable parameter 'kk'"
	check missing_state "$msd" 2 "no state 'vv'"
	check missing_output "$msd" 2 "no output 'height'"
	check bad_number "$msd" 2 "expected a number after '='"
	check bad_bounds "$msd" 1 "the lower bound is above the upper"
	check bad_statement "$msd" 1 "unknown statement 'fre'"
	check twice "$msd" 2 "'x0' is free already, on line 1"
	rm -f out.params
	expect 1 "$blockc" trim "$msd" --spec "$here/bad/no_condition.trim" \
		-o out.params
	has err.txt "no_condition.trim: error: no condition"
	check inconsistent "$msd" 5 "output position is 0, not 0.5 within 1e-09"
	has err.txt "more conditions than unknowns"
	has out.txt "NOT trimmed"
	check literal_ic "$root/diagrams/mass_spring_damper.xml" 2 \
		"no tunable parameter sets the initial value of state 'x'"
	check nan_start "$here/sqrt.xml" 3 "derivative x is NaN at the initial guesses"
	check bounded_out "$here/sqrt.xml" 3 "derivative x is 0.41421356237309515, not 0"
	has out.txt "at a bound"
	check few_iterations "$here/sqrt.xml" 3 "derivative x is"
	has err.txt "no trim within 2 iterations"
	# the command line
	expect 2 "$blockc" trim "$msd"
	has err.txt "-o FILE.params is required"
	expect 2 "$blockc" trim "$msd" -o "$msd"
	has err.txt "is the diagram"
	expect 2 "$blockc" linearize "$msd" --frobnicate
	expect 2 "$blockc" trim "$msd" --spec nonexistent.trim -o out.params
	has err.txt "cannot read the trim specification 'nonexistent.trim'"
	[ ! -e out.params ] || { echo "FAIL: wrote out.params"; fail=1; }
	# a guess that breaks the model's parameters (1/m infinite)
	printf 'free m = 0\nfree state x\nderivative v = 0\n' > m0.trim
	expect 1 "$blockc" trim "$msd" --spec m0.trim -o out.params
	has err.txt "the initial guesses do not fit the model: block 'inv_mass'"
	has err.txt "m0.trim:3: error: derivative v is NaN at the initial guesses"
	[ ! -e out.params ] || { echo "FAIL: m0 wrote out.params"; fail=1; }
	# bounds that fix an unknown: no column, the other unknowns trim
	printf 'free F in [2, 2]\nfree state x\nderivative v = 0\n' > fixed.trim
	expect 0 "$blockc" trim "$msd" --spec fixed.trim -o fixed.params
	value fixed.params x0 0.5 1e-12
	expect 1 "$blockc" linearize "$msd" --param nosuch=1 -o lin
	has err.txt "no tunable parameter 'nosuch'"
	[ ! -e lin ] || { echo "FAIL: linearize made lin/"; fail=1; }
	# the executable's --params
	expect 0 "$blockc" test "$msd" --golden g.csv --update --keep exe -q
	printf 'k = 3  # a comment\n\nk = 4\nzz = 1\nm = [1 2]\nc = abc\nv0[2] = 1\n' \
		> bad.params
	expect 2 exe/model --params bad.params --stop 0
	has err.txt "bad.params:3: error: 'k' was set already, on line 1"
	has err.txt "bad.params:4: error: no tunable parameter 'zz'"
	has err.txt "bad.params:5: error: m takes 1 value, not 2"
	has err.txt "bad.params:6: error: the value of c is neither a number"
	has err.txt "bad.params:7: error: 'v0' has 1 element, not 2"
	empty out.txt
	printf 'x0 = 0.25\nm[1] = 4\n' > good.params
	expect 0 exe/model --params good.params --stop 0 --quiet
	has out.txt "0,0.25,0"
	;;
*)
	echo "run.sh: unknown part '$part'"
	exit 2
	;;
esac
exit $fail
