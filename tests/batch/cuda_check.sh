#!/bin/sh
# cuda_check.sh CUDA SWEEP - a CUDA batch program's self-check: the sweep
# on the GPU, the first 64 instances again on the CPU, compared to the
# program's --check-tol (1e-9 relative to each output's largest value;
# nvcc fuses multiply-adds and the device's libm differs from glibc's in
# the last bits, so not bit for bit).  Without a GPU it says so and exits
# 77, which ctest counts as skipped.
set -u
exe=$1
sweep=$2
out=$("$exe" --sweep "$sweep" --check 64 --out /dev/null 2>&1)
st=$?
echo "$out"
if [ $st -ne 0 ] && echo "$out" | grep -qi "no GPU\|CUDA driver\|no CUDA-capable\|cudaGetDeviceCount"; then
	echo "skipped: no GPU"
	exit 77
fi
exit $st
