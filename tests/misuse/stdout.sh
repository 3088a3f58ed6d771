#!/bin/sh
# stdout.sh BLOCKC ROOT - every command that writes to standard output
# fails, with a message, when that output cannot be written (/dev/full:
# a full disk; writing to it is harmless): blockc -d, --help, graph,
# fmt --stdout and --check, diff-trace and test.  The status is the one
# each command gives for a file it cannot write: 1 for the compiler,
# graph and fmt, 2 for diff-trace and test.  The same commands into
# /dev/null succeed.
. "$(dirname "$0")/lib.sh"
dt=$root/tests/difftrace
msg="blockc: error: cannot write standard output: No space left on device"
[ -w /dev/full ] || { echo "skip: no /dev/full"; exit 0; }

# full WHAT STATUS COMMAND...
full() {
	what=$1 want=$2
	shift 2
	"$@" >/dev/full 2>"$tmp/stderr"
	got=$?
	if [ "$got" -eq "$want" ] && has "$tmp/stderr" "$msg"; then
		ok "$what >/dev/full: exit status $want, with the message"
	else
		bad "$what >/dev/full: exit status $got, not $want"
	fi
	"$@" >/dev/null 2>&1
	case $? in
	0|1) ok "$what >/dev/null: no error";;
	*) bad "$what >/dev/null";;
	esac
}
full "blockc -d sort" 1 "$blockc" -d sort "$msd"
full "blockc -d read -o DIR" 1 "$blockc" -d read -o "$tmp" "$msd"
full "blockc --help" 1 "$blockc" --help
full "blockc graph" 1 "$blockc" graph "$msd"
full "blockc fmt --stdout" 1 "$blockc" fmt --stdout "$msd"
full "blockc fmt --check" 1 "$blockc" fmt --check "$root/tests/fmt/messy.xml"
full "blockc diff-trace" 2 "$blockc" diff-trace "$dt/same.csv" "$dt/golden.csv"
full "blockc diff-trace (failing)" 2 "$blockc" diff-trace "$dt/off.csv" "$dt/golden.csv"
full "blockc test" 2 "$blockc" test "$msd" --golden "$exact" --atol 1e-8 \
	--rtol 0 -- --decimate 10
finish
