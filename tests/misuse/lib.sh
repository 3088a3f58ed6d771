# lib.sh - sourced by the tests of tests/misuse: each is run as
#   sh NAME.sh BLOCKC ROOT
# and prints "ok WHAT" or "FAIL WHAT" per check, then "N passed, M failed",
# exiting 1 if any check failed.  $tmp is a fresh directory, removed at
# exit; $msd is diagrams/mass_spring_damper.xml and $exact its exact
# solution (tests/goldentest).
set -u
if [ $# -lt 2 ] || [ ! -x "$1" ] || [ ! -d "$2" ]; then
	echo "usage: $0 BLOCKC ROOT" >&2
	exit 2
fi
blockc=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root=$(cd "$2" && pwd)
msd=$root/diagrams/mass_spring_damper.xml
exact=$root/tests/goldentest/mass_spring_damper.exact.csv
# Messages from strerror() in English, always.
LC_ALL=C
export LC_ALL
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-misuse.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
trap 'exit 2' HUP INT TERM
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok $1"; }
bad() {
	fail=$((fail + 1))
	echo "FAIL $1"
	for f in "$tmp/stdout" "$tmp/stderr"; do
		[ -s "$f" ] && sed 's/^/    /' "$f"
	done
	return 0
}
# check WHAT CONDITION...: ok if the command CONDITION succeeds
check() {
	what=$1
	shift
	if "$@"; then ok "$what"; else bad "$what"; fi
}
# run STATUS COMMAND...: runs it, stdout and stderr into $tmp/stdout and
# $tmp/stderr; succeeds if it exits with STATUS
run() {
	want=$1
	shift
	"$@" >"$tmp/stdout" 2>"$tmp/stderr"
	got=$?
	[ "$got" -eq "$want" ] || { echo "    exit status $got, not $want"; return 1; }
}
# has FILE LINE: FILE has LINE, whole
has() { grep -qxF -- "$2" "$1"; }
finish() {
	echo "$pass passed, $fail failed"
	[ "$fail" -eq 0 ]
}
