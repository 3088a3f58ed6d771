#!/bin/sh
# solvers.sh - only the methods asked for are generated: the diagram's,
# those of <solver solvers=...>, and blockc --solvers.  A run's --solver
# naming another is refused with a message that says how to get it; the
# ones generated run, and agree with the same method generated among all
# of them (bit for bit: the same code).
#
#   sh solvers.sh <blockc> <mass_spring_damper.xml> <scratch directory>
set -u
blockc=$1
diagram=$2
. "$(dirname "$0")/lib.sh"
mkdir -p "$3" && cd "$3" || exit 1

# build NAME DIAGRAM [RUN OPTIONS]: the model's executable in NAME/model,
# through blockc test (generate, compile, link, run once)
build() {
	d=$1
	dia=$2
	shift 2
	rm -rf "$d"
	expect 0 "$blockc" test "$dia" --golden "$d.golden.csv" --update \
		--keep "$d" -q -- "$@"
}

# the diagram's rk4 alone
build plain "$diagram"
has plain/mass_spring_damper.c "only rk4 is generated"
lacks plain/mass_spring_damper.c "_step_dp5"
expect 0 plain/model --stop 3 --out rk4.csv
expect 0 plain/model --stop 3 --solver cvode --out cvode.csv
rm -f dp5.csv
expect 2 plain/model --stop 3 --solver dp5 --out dp5.csv
has err.txt "--solver dp5: not generated for this model (it has rk4, cvode)"
has err.txt 'solvers="dp5"'
[ -e dp5.csv ] && { echo "FAIL: a refused run wrote its trace"; fail=1; }

# every method: rk4 gives the same trace, dp5 runs
"$blockc" --solvers all "$diagram" -o . > /dev/null 2>&1 ||
	{ echo "FAIL: blockc --solvers all"; fail=1; }
for m in euler heun bs3 rk4 dp5; do
	has mass_spring_damper.c "mass_spring_damper_step_$m("
done
sed 's|solver method="rk4"|solver method="rk4" solvers="dp5, ode3"|' "$diagram" > some.xml
build some some.xml --solver dp5
has some/mass_spring_damper.c "mass_spring_damper_step_dp5("
has some/mass_spring_damper.c "mass_spring_damper_step_bs3("
lacks some/mass_spring_damper.c "mass_spring_damper_step_heun("
expect 0 some/model --stop 3 --out rk4_some.csv
cmp -s rk4.csv rk4_some.csv || { echo "FAIL: rk4 differs with more methods"; fail=1; }
expect 0 some/model --stop 3 --solver dp5 --out dp5.csv
expect 0 some/model --stop 3 --solver ode3 --out bs3.csv
expect 2 some/model --stop 3 --solver euler
has err.txt "(it has bs3, rk4, dp5, cvode)"
cmp -s rk4.csv dp5.csv && { echo "FAIL: dp5 gave rk4's trace"; fail=1; }

# blockc test adds the method a run asks for
build asked "$diagram" --solver heun --stop 1
has asked/mass_spring_damper.c "mass_spring_damper_step_heun("

expect 2 "$blockc" --solvers rk5 "$diagram" -o .
has err.txt "--solvers: unknown solver method 'rk5'"
exit $fail
