#!/bin/sh
# params.sh - a run's parameter values get the checks that blockc gives
# the diagram's: a --param (or a batch instance's value) that breaks a
# condition blockc checked (lower <= upper, off <= on, rising >= 0 >=
# falling), or that makes a coefficient derived from the parameters
# infinite (a transfer function's leading denominator coefficient 0,
# which blockc refuses in a diagram as "the denominator ... is zero"),
# is refused with a message naming the block, exit status 2 and no
# trace; the diagram's own values and sound ones run.
#
#   sh params.sh <blockc> <kvasnica_longitudinal.xml> <limits.xml>
#                <kvasnica batch executable> <scratch directory>
set -u
blockc=$1
kvasnica=$2
limits=$3
batch=$4
. "$(dirname "$0")/lib.sh"
mkdir -p "$5" && cd "$5" || exit 1

# build NAME DIAGRAM: the model's executable in NAME/model (blockc test)
build() {
	rm -rf "$1"
	expect 0 "$blockc" test "$2" --golden "$1.golden.csv" --update \
		--keep "$1" -q
}

build k "$kvasnica"
expect 0 k/model --stop 0.1
expect 0 k/model --stop 0.1 --param 'den=[2 1 2 3 4]'
expect 2 k/model --stop 0.1 --param 'den=[0 1 2 3 4]'
has err.txt "the parameter values given do not fit the model"
has err.txt "derived from the parameters, is inf"
has err.txt "block 'V_throttle'"
empty out.txt
expect 2 k/model --stop 0.1 --param 'den=[0 0 0 0 0]' --out k0.csv
has err.txt "derived from the parameters, is"
[ -e k0.csv ] && { echo "FAIL: a refused run wrote its trace"; fail=1; }

build l "$limits"
expect 0 l/model
expect 0 l/model --param lo=0.5 --param hi=0.5
expect 2 l/model --param lo=0.6 --param hi=0.5
has err.txt "Saturation 'sat' has lower limit above its upper limit"
empty out.txt
expect 2 l/model --param off=0.3
has err.txt "Relay 'relay' switches off above where it switches on"
expect 2 l/model --param rise=-1
has err.txt "RateLimiter 'rate' needs rising >= 0"
expect 2 l/model --param fall=0.1
has err.txt "RateLimiter 'rate' needs rising >= 0"
# blockc refuses a parameter that is not finite; so does a run
expect 2 l/model --param hi=inf
has err.txt "parameter 'hi' is infinite, not a finite number"

# batch: every instance's values, the first that fails named
expect 0 "$batch" --sweep 'den[1]=1:2:3' --stop 0.1
expect 2 "$batch" --sweep 'den[1]=-1:1:3' --stop 0.1 --out b.csv
has err.txt "instance 1: its parameter values do not fit the model"
has err.txt "derived from the parameters, is"
[ -s b.csv ] && { echo "FAIL: a refused batch wrote results"; fail=1; }
expect 2 "$batch" --instances 4 --param 'den=[0 1 2 3 4]' --stop 0.1
has err.txt "do not fit the model"

exit $fail
