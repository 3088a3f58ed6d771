#!/bin/sh
# exact.sh SINGLE MPI NRANKS [MPI-OPTION...] - exact coupling reproduces
# the single process bit for bit.
#
# SINGLE is a model's single-process executable, MPI the same diagram
# built with --target mpi, NRANKS its rank count.  For every fixed-step
# method, and once with a decimated trace, the trace of
# `mpirun -np NRANKS MPI` must equal SINGLE's byte for byte: the
# reference is the single process, which the trace tests check against
# CVODE.  The MPI-OPTIONs (--coupling decoupled, where nothing crosses
# in the derivatives) go to the MPI runs only.  EXACT_METHODS, when set,
# names the methods to run instead (those a model was generated with).
set -u
single=$1
mpi=$2
n=$3
shift 3
mpiopts="$*"
. "$(dirname "$0")/launch.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-mpi.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0

check() {
	what=$1
	shift
	if ! "$single" --quiet --out "$tmp/one.csv" "$@"; then
		echo "FAIL $what: the single process failed"
		fail=1
		return
	fi
	# shellcheck disable=SC2086 # the options are words without spaces
	if ! launch "$n" "$mpi" $mpiopts --quiet --out "$tmp/mpi.csv" "$@"; then
		echo "FAIL $what: the $n-rank run failed"
		fail=1
		return
	fi
	if cmp -s "$tmp/one.csv" "$tmp/mpi.csv"; then
		echo "ok $what: $n ranks${mpiopts:+ ($mpiopts)}, identical ($(wc -l <"$tmp/one.csv") rows)"
	else
		echo "FAIL $what: the $n-rank trace differs from the single process"
		cmp "$tmp/one.csv" "$tmp/mpi.csv" | head -1
		fail=1
	fi
}

for method in ${EXACT_METHODS:-euler heun bs3 rk4 dp5}; do
	check "$method" --solver "$method"
done
check "decimated" --decimate 7
exit $fail
