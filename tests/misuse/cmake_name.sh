#!/bin/sh
# cmake_name.sh BLOCKC ROOT - blockc_add_model(NAME x DIAGRAM d.xml) whose
# diagram is named otherwise stops CMake at configure time with one
# error at the diagram's <diagram> line naming both names (it used to
# run blockc and fail in the C compiler on a file never made); the MPI
# and batch functions too.  The name is read past comments and across
# lines; a NAME that agrees configures.
set -u
blockc=$1
root=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-name.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }

mkdir -p "$tmp/user"
# the name on the line after <diagram, and a comment before it that
# holds another <diagram name=...>
{
	echo '<?xml version="1.0" encoding="UTF-8"?>'
	echo '<!-- not this one: <diagram name="x">'
	echo '     two lines of comment -->'
	sed -n '/<diagram name=/,$p' "$root/diagrams/mass_spring_damper.xml" |
		sed 's|<diagram name="mass_spring_damper">|<diagram\n    name="mixed">|'
} >"$tmp/user/d.xml"
if ! grep -q 'name="mixed"' "$tmp/user/d.xml"; then
	bad "the test diagram was not made"
	exit 1
fi

# configure FUNCTION NAME: a project calling FUNCTION(NAME NAME DIAGRAM d.xml)
configure() {
	cat >"$tmp/user/CMakeLists.txt" <<EOT
cmake_minimum_required(VERSION 3.18)
project(user_name C)
set(BLOCKC_EXECUTABLE "$blockc")
include("$root/cmake/Blockc.cmake")
add_library(brt INTERFACE)
add_library(brt_mpi INTERFACE)
add_library(brt_batch INTERFACE)
$1(NAME $2 DIAGRAM d.xml)
EOT
	rm -rf "$tmp/build"
	cmake -S "$tmp/user" -B "$tmp/build" >"$tmp/log" 2>&1
}

for fn in blockc_add_model blockc_add_mpi_model blockc_add_batch_model; do
	if configure $fn x; then
		bad "$fn(NAME x) of diagram 'mixed' configured"
	elif tr -s ' \n' '  ' <"$tmp/log" |
	     grep -q "d.xml:4: error: $fn(NAME x): the diagram is named 'mixed', not 'x'"; then
		ok "$fn(NAME x) of diagram 'mixed': stopped at d.xml:4, naming both"
	else
		bad "$fn(NAME x) of diagram 'mixed': another failure"
		sed 's/^/    /' "$tmp/log" | head -20
	fi
	if [ -d "$tmp/build/x_gen" ] || [ -d "$tmp/build/x_mpi_gen" ]; then
		bad "$fn: an output directory was made"
	fi
	if configure $fn mixed; then
		ok "$fn(NAME mixed): configures"
	else
		bad "$fn(NAME mixed) did not configure"
		sed 's/^/    /' "$tmp/log" | head -20
	fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
