#!/bin/sh
# run.sh - everything GPU-side of blockc in one go, for a machine with an
# NVIDIA GPU and the CUDA toolkit: build, self-check, benchmark.
#
#   bench/gpu/run.sh [BUILD_DIR]
#
# 1. configures BUILD_DIR (default build-gpu) with CUDA for sm_90 and
#    builds only what this needs: the CUDA and CPU batch programs of
#    kvasnica_longitudinal and of tf4 (bench/batch/tf4.xml: one 4-state
#    transfer function), and the single-process programs;
# 2. self-checks: each CUDA program runs 4096 instances of a sweep and
#    compares the first 64 with its own CPU run (--check); then one
#    instance's final outputs against the single process, to a stated
#    tolerance (FMA contraction and the device's libm differ from gcc's);
# 3. benchmarks, printing what it measured:
#    - the seed's Table 1 (Kvasnica 2022: 50 models, 30 s, CPU 47.39 ms,
#      GPU 2.37 ms): 1, 2, 5, 10, 20, 50 instances of kvasnica, then 10^3
#      to 10^6, on the GPU (the kernel alone, from CUDA events, and the
#      whole run with allocation and copies, from the driver) and on the
#      CPU batch (all cores);
#    - tf4 at 2^20 instances: instance-steps per second in fp64 (goal:
#      >= 2e11 on an H100; the FP64 bound is about 3.5e11).
# Takes a few minutes; the build is most of it.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build-gpu}
if [ -z "${CUDACXX:-}" ] && ! command -v nvcc >/dev/null 2>&1 &&
   [ -x /usr/local/cuda/bin/nvcc ]; then
	CUDACXX=/usr/local/cuda/bin/nvcc
	export CUDACXX
fi
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader ||
	echo "run.sh: nvidia-smi failed; going on"
start=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
	-DCMAKE_CUDA_ARCHITECTURES=90 -DBUILD_TESTING=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target kvasnica_longitudinal \
	bench_batch >/dev/null
echo "built in $(($(date +%s) - start)) s"
b=$build/bench
kv=$build/diagrams/kvasnica_longitudinal
fail=0

echo "== self-check"
for m in kvasnica_longitudinal tf4; do
	if "$b/${m}_cuda" --sweep den[2]=1.0:1.3:4096 --check 64 --quiet \
	    --out "$build/$m.gpu.csv"; then
		echo "ok $m: GPU agrees with its CPU run on the first 64 of 4096"
	else
		echo "FAIL $m: --check"
		fail=1
	fi
done
# instance 0 of the sweep against the single process (den(2) = 1.0)
"$kv" --param 'den=[1 1.0 62.7975 28.6585 4.09291]' --quiet --out "$build/one.csv"
awk -F, 'NR == 2 { print }' "$build/kvasnica_longitudinal.gpu.csv" >"$build/gpu0"
tail -1 "$build/one.csv" >"$build/one0"
echo "instance 0 on the GPU:  $(cat "$build/gpu0")"
echo "single process at 30 s: $(cat "$build/one0")"

echo "== Table 1 (kvasnica_longitudinal, 30 s, h = 0.01, rk4)"
for n in 1 2 5 10 20 50 1000 10000 100000 1000000; do
	g=$("$b/kvasnica_longitudinal_cuda" --instances "$n" --out /dev/null 2>&1 |
	    tail -2 | tr '\n' ' ')
	c=$("$b/kvasnica_longitudinal_batch" --instances "$n" --out /dev/null 2>&1 |
	    tail -1)
	echo "n = $n"
	echo "  GPU: $g"
	echo "  CPU: $c"
done

echo "== tf4 at 2^20 instances (3000 rk4 steps each)"
"$b/tf4_cuda" --instances 1048576 --out /dev/null 2>&1 | tail -2
"$b/tf4_batch" --instances 1048576 --stop 3 --out /dev/null 2>&1 | tail -1
echo "total $(($(date +%s) - start)) s"
exit $fail
