#!/bin/sh
# deps.sh ROOT - a user's install step gets Graphviz, which `blockc graph
# | dot` needs: scripts/deps.sh without --tools (what scripts/example.sh
# runs) installs it, and README's quick start lists the same packages
# as that step installs.  dpkg, apt-get and sudo are stand-ins on PATH
# that report every package missing and record what would be installed;
# nothing is installed.
set -u
root=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-deps.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0
mkdir "$tmp/bin"
printf '#!/bin/sh\nexit 1\n' >"$tmp/bin/dpkg"
printf '#!/bin/sh\n[ "$1" = install ] && shift 3 && echo "$@" >>"%s/installed"\nexit 0\n' \
	"$tmp" >"$tmp/bin/apt-get"
printf '#!/bin/sh\nexec "$@"\n' >"$tmp/bin/sudo"
chmod +x "$tmp/bin/dpkg" "$tmp/bin/apt-get" "$tmp/bin/sudo"

# installs [ARG]: the packages deps.sh ARG would install, sorted, one a line
installs() {
	rm -f "$tmp/installed"
	PATH="$tmp/bin:$PATH" sh "$root/scripts/deps.sh" "$@" >/dev/null 2>&1 ||
		echo "FAIL scripts/deps.sh $* failed" >&2
	tr ' ' '\n' <"$tmp/installed" 2>/dev/null | grep . | sort
}
installs >"$tmp/user"
installs --tools >"$tmp/tools"
if grep -qx graphviz "$tmp/user"; then
	echo "ok scripts/deps.sh installs graphviz for users ($(wc -l <"$tmp/user") packages)"
else
	echo "FAIL scripts/deps.sh without --tools does not install graphviz: $(tr '\n' ' ' <"$tmp/user")"
	fail=1
fi
if grep -qx graphviz "$tmp/tools" && grep -qx valgrind "$tmp/tools"; then
	echo "ok scripts/deps.sh --tools: graphviz and the tests' tools"
else
	echo "FAIL scripts/deps.sh --tools: $(tr '\n' ' ' <"$tmp/tools")"
	fail=1
fi
# README: the first `...` after "Both install the Debian packages"
awk '/^Both install the Debian packages/ { on = 1 } on { printf "%s ", $0 }
     on && /`[^`]*`/ { n++ } n >= 1 && on { exit }' "$root/README.md" |
	sed 's/^[^`]*`\([^`]*\)`.*/\1/' | tr ' ' '\n' | grep . | sort >"$tmp/readme"
if [ -s "$tmp/readme" ] && cmp -s "$tmp/readme" "$tmp/user"; then
	echo "ok README's quick start lists what scripts/deps.sh installs"
else
	echo "FAIL README's quick start and scripts/deps.sh differ:"
	diff "$tmp/readme" "$tmp/user" | sed 's/^/    /'
	fail=1
fi
exit $fail
