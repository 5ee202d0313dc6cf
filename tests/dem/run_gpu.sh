#!/usr/bin/env bash
# Runs the DEM CUDA tests on the GPU machine: the prebuilt binary (nvcc 13, sm_90) carried in
# .carry/bin, then a rebuild there with nvcc alone (doctest headers carried in .carry/include)
# as a toolchain check. Usage (repository root): tests/dem/run_gpu.sh
set -uo pipefail
out=${OUT:-/tmp/sphdem_dem_gpu}
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv | tee "$out/gpu.txt"
echo "=== sphdem_dem_cuda_tests (prebuilt)"
.carry/bin/sphdem_dem_cuda_tests -s 2>&1 | grep -E "MESSAGE|ERROR|test cases|assertions|Status" | tee "$out/dem_cuda_tests.txt"
echo "=== nvcc build on the GPU machine"
flags=(-O3 -std=c++17 -arch=sm_90 --extended-lambda --expt-relaxed-constexpr -diag-suppress=20012,20011,20014
       -Iinclude -I.carry/include -I/usr/include/eigen3 -I.carry/include/eigen3)
start=$(date +%s)
timeout 200 nvcc "${flags[@]}" tests/dem/main.cpp tests/dem/cuda_tests.cu -o /tmp/sphdem_dem_cuda_tests > "$out/nvcc.log" 2>&1
rc=$?
echo "nvcc rc=$rc in $(( $(date +%s) - start )) s"; tail -5 "$out/nvcc.log"
if [ $rc -eq 0 ]; then /tmp/sphdem_dem_cuda_tests 2>&1 | tail -3 | tee "$out/dem_cuda_tests_rebuilt.txt"; fi
