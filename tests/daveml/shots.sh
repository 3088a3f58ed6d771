#!/bin/sh
# shots.sh BLOCKC DMLCHECK MODEL.dml NAME block|import|internal - NASA's staticShots
# of a DAVE-ML file through the code blockc generates for it.
#
# block: a diagram of root Inports, a DaveML block of the file and root
# Outports (dmlcheck diagram); import: the diagram `blockc import-dml`
# writes; internal: that with --internal, whose every other variable is
# an output too, compared with the shots' internalValues as well.
# Each is built and run by `blockc test` (--update only makes
# the run's trace; the comparison is dmlcheck's), staticShot k as the
# input row at time k, held; dmlcheck compares every checkOutputs value
# with NASA's, within the shot's tolerance.  A file without check data
# must still compile and run (its inputs 0), and says so; NAME.shots.xml
# beside this script, if there is one, gives it check data.
set -u
blockc=$1 dmlcheck=$2 model=$3 name=$4 mode=$5
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-dml.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
case $model in /*) ;; *) model=$PWD/$model ;; esac
[ -f "$model" ] || { echo "no $model: skipped"; exit 77; }
# check data of our own for a model without: tests/daveml/NAME.shots.xml
shots=$(dirname "$0")/$name.shots.xml
if [ -f "$shots" ]; then
	dml() { "$dmlcheck" -s "$shots" "$@"; }
else
	dml() { "$dmlcheck" "$@"; }
fi
n=$(dml count "$model") || exit 1
stop=$((n > 0 ? n - 1 : 0))
if [ "$mode" = import ] || [ "$mode" = internal ]; then
	opt=
	[ "$mode" = internal ] && opt=--internal
	# shellcheck disable=SC2086 # $opt: one word or none
	"$blockc" import-dml "$model" $opt --name "$name" -o "$tmp/$name.xml" || exit 1
	dml inputs "$model" "$tmp/in.csv" varid || exit 1
else
	dml diagram "$model" "$model" "$name" >"$tmp/$name.xml" || exit 1
	dml inputs "$model" "$tmp/in.csv" || exit 1
fi
input="--input $tmp/in.csv --interp hold"
[ "$n" -eq 0 ] && input=
# shellcheck disable=SC2086 # $input: words, no blanks in $tmp
"$blockc" test "$tmp/$name.xml" --golden "$tmp/trace.csv" --update -- \
	$input --step 1 --stop "$stop" \
	>"$tmp/test.log" 2>&1 || { cat "$tmp/test.log"; exit 1; }
if [ "$n" -eq 0 ]; then
	echo "$(basename "$model"): no staticShots; compiled and ran"
	exit 0
fi
if [ "$mode" = internal ]; then
	dml compare "$model" "$tmp/trace.csv" internal
else
	dml compare "$model" "$tmp/trace.csv"
fi
