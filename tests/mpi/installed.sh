#!/bin/sh
# installed.sh BUILD DIAGRAM [NVCC] - after `cmake --install BUILD`, a
# user's project that calls find_package(Blockc) and blockc_add_mpi_model
# gets the MPI program (the MPI runtime is installed and the package
# finds it), builds it, and the program's trace on 2 ranks is the single
# process's byte for byte.  DIAGRAM is pid_loop (its own 2-rank
# partition).  With NVCC (the build's CUDA compiler), a project that
# enables CUDA builds blockc_add_cuda_model's program too (CUDA::cudart
# found by the package).
set -u
build=$1
diagram=$2
nvcc=${3:-}
. "$(dirname "$0")/launch.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/blockc-inst.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0

if ! cmake --install "$build" --prefix "$tmp/inst" >"$tmp/install.log" 2>&1; then
	echo "FAIL cmake --install"
	tail -20 "$tmp/install.log"
	exit 1
fi
if [ -f "$tmp/inst/lib/libbrt_mpi.a" ]; then
	echo "ok the MPI runtime is installed: lib/libbrt_mpi.a"
else
	echo "FAIL no lib/libbrt_mpi.a in the installed tree"
	fail=1
fi
mkdir -p "$tmp/user"
cp "$diagram" "$tmp/user/pid_loop.xml"
cat >"$tmp/user/CMakeLists.txt" <<'EOT'
cmake_minimum_required(VERSION 3.18)
project(user_mpi C)
find_package(Blockc REQUIRED)
blockc_add_model(NAME pid_loop DIAGRAM pid_loop.xml)
blockc_add_mpi_model(NAME pid_loop DIAGRAM pid_loop.xml)
if(NOT TARGET pid_loop_mpi)
  message(FATAL_ERROR "blockc_add_mpi_model made no target pid_loop_mpi")
endif()
EOT
b=$tmp/user/build
if ! cmake -S "$tmp/user" -B "$b" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$tmp/inst" >"$tmp/configure.log" 2>&1; then
	echo "FAIL configuring the user's project"
	tail -20 "$tmp/configure.log"
	exit 1
fi
echo "ok configured: blockc_add_mpi_model made pid_loop_mpi"
if ! cmake --build "$b" >"$tmp/build.log" 2>&1; then
	echo "FAIL building the user's project"
	tail -20 "$tmp/build.log"
	exit 1
fi
echo "ok built pid_loop and pid_loop_mpi against the installed runtime"
"$b/pid_loop" --quiet --out "$tmp/one.csv" || fail=1
if launch 2 "$b/pid_loop_mpi" --quiet --out "$tmp/mpi.csv" >"$tmp/run.log" 2>&1 &&
   cmp -s "$tmp/one.csv" "$tmp/mpi.csv"; then
	echo "ok mpirun -np 2 pid_loop_mpi: the single process's trace, byte for byte ($(wc -l <"$tmp/one.csv") rows)"
else
	echo "FAIL mpirun -np 2 pid_loop_mpi"
	sed 's/^/    /' "$tmp/run.log" | head -20
	fail=1
fi
if [ -n "$nvcc" ]; then
	mkdir -p "$tmp/cuda"
	cp "$diagram" "$tmp/cuda/pid_loop.xml"
	cat >"$tmp/cuda/CMakeLists.txt" <<'EOT'
cmake_minimum_required(VERSION 3.18)
project(user_cuda C CUDA)
find_package(Blockc REQUIRED)
blockc_add_cuda_model(NAME pid_loop DIAGRAM pid_loop.xml)
EOT
	b=$tmp/cuda/build
	if cmake -S "$tmp/cuda" -B "$b" -DCMAKE_BUILD_TYPE=Release \
	    -DCMAKE_CUDA_COMPILER="$nvcc" -DCMAKE_CUDA_ARCHITECTURES=75 \
	    -DCMAKE_PREFIX_PATH="$tmp/inst" >"$tmp/cuda.log" 2>&1 &&
	   cmake --build "$b" >>"$tmp/cuda.log" 2>&1 && [ -x "$b/pid_loop_cuda" ]; then
		echo "ok built pid_loop_cuda against the installed runtime"
	else
		echo "FAIL blockc_add_cuda_model in a user's project"
		tail -20 "$tmp/cuda.log"
		fail=1
	fi
fi
exit $fail
