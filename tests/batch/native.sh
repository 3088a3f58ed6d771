#!/bin/sh
# native.sh ROOT BUILD - blockc_add_batch_model(... NATIVE) and the cache
# variable BLOCKC_BATCH_NATIVE, in a user's project against the installed
# blockc (cmake --install BUILD):
#
#   - NATIVE puts -O3 -march=native on the batch executable's compile
#     line, after the build type's -O; a target without it has neither;
#   - -DBLOCKC_BATCH_NATIVE=ON puts them on every batch target;
#   - NATIVE on a cuda model is refused;
#   - the native program builds, runs, and its final outputs are those of
#     the plain one bit for bit (-std=c99: no contraction into FMAs).
set -u
root=$1
build=$2
msd=$root/diagrams/mass_spring_damper.xml
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-native.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "ok $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }

# flags DIR TARGET: the C compile flags of TARGET in build DIR, one line
flags() {
	sed -n 's/^C_FLAGS = //p' "$1/CMakeFiles/$2.dir/flags.make" 2>/dev/null
}
# native FLAGS: -march=native present and the last -O is -O3
native() {
	echo "$1" | awk '{ for (i = 1; i <= NF; i++) { if ($i ~ /^-O/) o = $i;
	    if ($i == "-march=native") m = 1 } } END { exit !(m && o == "-O3") }'
}

if ! cmake --install "$build" --prefix "$tmp/inst" >"$tmp/install.log" 2>&1; then
	bad "cmake --install"
	cat "$tmp/install.log"
	echo "$pass passed, $fail failed"
	exit 1
fi
mkdir -p "$tmp/user"
cp "$msd" "$tmp/user/"
cat >"$tmp/user/CMakeLists.txt" <<'EOT'
cmake_minimum_required(VERSION 3.18)
project(user_native C)
find_package(Blockc REQUIRED)
blockc_add_batch_model(NAME mass_spring_damper DIAGRAM mass_spring_damper.xml
                       EXECUTABLE msd_plain)
blockc_add_batch_model(NAME mass_spring_damper DIAGRAM mass_spring_damper.xml
                       EXECUTABLE msd_native
                       NATIVE)
if(CUDA_NATIVE)
  blockc_add_cuda_model(NAME mass_spring_damper DIAGRAM mass_spring_damper.xml
                        NATIVE)
endif()
EOT
b=$tmp/user/build
if cmake -S "$tmp/user" -B "$b" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_PREFIX_PATH="$tmp/inst" >"$tmp/configure.log" 2>&1; then
	f=$(flags "$b" msd_native)
	if native "$f"; then
		ok "NATIVE: -O3 -march=native after the build type's flags ($f)"
	else
		bad "NATIVE: not on the compile line: '$f'"
	fi
	f=$(flags "$b" msd_plain)
	if [ -n "$f" ] && ! echo "$f" | grep -q -- '-march=native'; then
		ok "without NATIVE: the build type's flags only ($f)"
	else
		bad "without NATIVE: '$f'"
	fi
	if cmake --build "$b" >"$tmp/build.log" 2>&1; then
		"$b/msd_plain" --sweep k=2:6:9 --out "$tmp/plain.csv" 2>/dev/null
		"$b/msd_native" --sweep k=2:6:9 --out "$tmp/native.csv" 2>/dev/null
		if [ -s "$tmp/plain.csv" ] && cmp -s "$tmp/plain.csv" "$tmp/native.csv"; then
			ok "the native program's final outputs are the plain one's, bit for bit"
		else
			bad "native and plain final outputs differ"
			diff "$tmp/plain.csv" "$tmp/native.csv" | head -5
		fi
	else
		bad "building the user's project"
		tail -20 "$tmp/build.log"
	fi
else
	bad "configuring the user's project"
	tail -20 "$tmp/configure.log"
fi

b=$tmp/user/build-all
if cmake -S "$tmp/user" -B "$b" -DCMAKE_BUILD_TYPE=Release -DBLOCKC_BATCH_NATIVE=ON \
    -DCMAKE_PREFIX_PATH="$tmp/inst" >"$tmp/configure-all.log" 2>&1 &&
   native "$(flags "$b" msd_plain)"; then
	ok "BLOCKC_BATCH_NATIVE=ON: on every batch target ($(flags "$b" msd_plain))"
else
	bad "BLOCKC_BATCH_NATIVE=ON: '$(flags "$b" msd_plain)'"
	tail -5 "$tmp/configure-all.log"
fi

b=$tmp/user/build-cuda
if cmake -S "$tmp/user" -B "$b" -DCUDA_NATIVE=ON \
    -DCMAKE_PREFIX_PATH="$tmp/inst" >"$tmp/configure-cuda.log" 2>&1; then
	bad "NATIVE on a cuda model was accepted"
elif grep -q "NATIVE is for batch models" "$tmp/configure-cuda.log"; then
	ok "NATIVE on a cuda model is refused"
else
	bad "NATIVE on a cuda model: another failure"
	tail -10 "$tmp/configure-cuda.log"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
