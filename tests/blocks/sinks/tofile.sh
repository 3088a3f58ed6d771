#!/bin/sh
# tofile.sh SINGLE BATCH MPI TRACECMP DIR - ToFile (tofile.xml).
#
# SINGLE, run in an empty working directory, writes tofile_x.csv and
# tofile_v.csv there: each must be reference.py's golden file exactly
# (every value a binary fraction or a constant), tofile_x.csv the main
# trace's bytes under its own header (the same writer), tofile_v.csv
# every third step and the last, also with --stop 0.5 (steps 0, 3 and
# the last, 4) and with CVODE (the same rows to 1e-9).  A file that
# cannot be created (a directory of that name) fails the run before it
# starts: exit status 1, a message naming the file and the block, no
# main trace.  MPI (empty: none), 2 ranks: rank 0 writes the same files
# byte for byte.  BATCH (empty: none) refuses the model: exit status 2.
set -u
single=$1
batch=$2
mpi=$3
cmp=$4
dir=$5
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-tofile.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0

bad() {
	echo "FAIL $*"
	fail=1
}

golden() {   # what, file, golden, tolerance
	if [ ! -f "$2" ]; then
		bad "$1: no $(basename "$2")"
	elif [ "$(wc -l <"$2")" -ne "$(wc -l <"$3")" ]; then
		bad "$1: $(basename "$2") has $(wc -l <"$2") lines, $(basename "$3") $(wc -l <"$3")"
	elif ! "$cmp" --rtol "$4" --atol "$4" "$2" "$3" >"$tmp/cmp" 2>&1; then
		bad "$1: $(basename "$2") differs from $(basename "$3")"
		cat "$tmp/cmp"
	else
		echo "ok $1: $(basename "$2") is $(basename "$3") ($(($(wc -l <"$2") - 1)) rows)"
	fi
}

mkdir "$tmp/one" "$tmp/bad" "$tmp/short" "$tmp/cv" "$tmp/mpi"
(cd "$tmp/one" && "$single" --quiet --out main.csv) || bad "single: exit status"
golden single "$tmp/one/tofile_x.csv" "$dir/tofile_x.golden.csv" 0
golden single "$tmp/one/tofile_v.csv" "$dir/tofile_v.golden.csv" 0
{ echo "time,log_x"; tail -n +2 "$tmp/one/main.csv"; } >"$tmp/main_x.csv"
if cmp -s "$tmp/main_x.csv" "$tmp/one/tofile_x.csv" \
   && [ "$(sed -n 2p "$tmp/one/tofile_v.csv")" = "0,0,0.1,1e-05" ]; then
	echo "ok single: the main trace's spelling of numbers (0.1, 1e-05)"
else
	bad "single: tofile_x.csv is not the main trace's bytes, or tofile_v.csv's numbers not the shortest"
fi

# --stop 0.5: steps 0, 3 and the last, 4
(cd "$tmp/short" && "$single" --quiet --stop 0.5 --out main.csv) || bad "--stop 0.5: exit status"
if [ "$(cut -d, -f1 "$tmp/short/tofile_v.csv" | tr '\n' ' ')" = "time 0 0.375 0.5 " ]; then
	echo "ok --stop 0.5: tofile_v.csv at t = 0, 0.375 and 0.5"
else
	bad "--stop 0.5: tofile_v.csv's times $(cut -d, -f1 "$tmp/short/tofile_v.csv" | tr '\n' ' ')"
fi

# CVODE
(cd "$tmp/cv" && "$single" --quiet --solver cvode --rtol 1e-12 --atol 1e-12 --out main.csv) || bad "cvode: exit status"
golden cvode "$tmp/cv/tofile_x.csv" "$dir/tofile_x.golden.csv" 1e-9
golden cvode "$tmp/cv/tofile_v.csv" "$dir/tofile_v.golden.csv" 1e-9

# a file that cannot be created: before the run, no main trace
mkdir "$tmp/bad/tofile_v.csv"
(cd "$tmp/bad" && "$single" --quiet --out main.csv) 2>"$tmp/err"
st=$?
if [ $st -eq 1 ] && grep -q "cannot create trace 'tofile_v.csv'" "$tmp/err" \
   && grep -q "ToFile 'log_v'" "$tmp/err" && [ ! -e "$tmp/bad/main.csv" ]; then
	echo "ok unwritable: exit status 1 before the run: $(head -1 "$tmp/err")"
else
	bad "unwritable: exit status $st, main.csv $( [ -e "$tmp/bad/main.csv" ] && echo made || echo not made)"
	cat "$tmp/err"
fi

if [ -n "$mpi" ]; then
	. "$dir/../../mpi/launch.sh"
	(cd "$tmp/mpi" && launch 2 "$mpi" --quiet --out main.csv) || bad "mpi: exit status"
	if cmp -s "$tmp/mpi/tofile_x.csv" "$tmp/one/tofile_x.csv" \
	   && cmp -s "$tmp/mpi/tofile_v.csv" "$tmp/one/tofile_v.csv" \
	   && cmp -s "$tmp/mpi/main.csv" "$tmp/one/main.csv"; then
		echo "ok mpi: 2 ranks, the same files byte for byte"
	else
		bad "mpi: the files differ from the single process's"
	fi
fi

if [ -n "$batch" ]; then
	(cd "$tmp" && "$batch" --quiet --sweep k=1:2:3 --out b.csv) 2>"$tmp/err"
	st=$?
	if [ $st -eq 2 ] && grep -q "ToFile 'log_x' writes a file of its own" "$tmp/err"; then
		echo "ok batch: refused, exit status 2: $(head -1 "$tmp/err")"
	else
		bad "batch: exit status $st"
		cat "$tmp/err"
	fi
fi
exit $fail
