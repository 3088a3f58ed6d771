# lib.sh - sourced by the runtime's shell tests (cli.sh, faults.sh,
# solvers.sh, params.sh), run in their scratch directory: each check
# that fails prints FAIL and what it saw, and sets fail=1; the test ends
# with "exit $fail".
fail=0

# expect STATUS CMD...: runs CMD, stdout to out.txt, stderr to err.txt
expect() {
	want=$1
	shift
	"$@" > out.txt 2> err.txt
	got=$?
	if [ "$got" != "$want" ]; then
		echo "FAIL: '$*' exited $got, expected $want"
		sed 's/^/  | /' err.txt
		fail=1
	fi
}
# has FILE TEXT: FILE holds the fixed string TEXT
has() {
	grep -qF -- "$2" "$1" || {
		echo "FAIL: $1 lacks '$2'"
		sed 's/^/  | /' "$1"
		fail=1
	}
}
# lacks FILE TEXT: FILE does not hold TEXT
lacks() {
	if grep -qF -- "$2" "$1"; then
		echo "FAIL: $1 has '$2'"
		fail=1
	fi
}
# empty FILE: FILE is empty or absent
empty() {
	[ ! -s "$1" ] || { echo "FAIL: $1 is not empty"; sed 's/^/  | /' "$1"; fail=1; }
}
# same GOT WANTED
same() {
	[ "$1" = "$2" ] || { echo "FAIL: got '$1', expected '$2'"; fail=1; }
}
