#!/usr/bin/env bash
# Runs the CUDA core test and benchmark on the GPU machine, then rebuilds both
# there with nvcc alone (that machine has no TBB, VTK, toml++ or doctest) as a
# toolchain check, then memcheck. Expects prebuilt binaries (same nvcc 13.0,
# sm_90) in .carry/bin and doctest + Eigen headers in .carry/include (copies of
# /usr/include/doctest and /usr/include/eigen3), `.carry` named in `carry`.
# Usage (repository root): benchmarks/core/run_gpu.sh [bench sizes...]
set -uo pipefail
out=${OUT:-/tmp/sphdem_gpu}
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.sm,clocks.max.sm,clocks.mem --format=csv | tee "$out/gpu.txt"
echo "=== sphdem_cuda_tests (prebuilt)"
.carry/bin/sphdem_cuda_tests 2>&1 | tee "$out/cuda_tests.txt" | tail -4
echo "=== sphdem_cuda_bench (prebuilt)"
.carry/bin/sphdem_cuda_bench "$@" 2>&1 | tee "$out/cuda_bench.txt"
echo "=== nvcc build on the GPU machine"
nvcc --version | tail -1
flags=(-O3 -std=c++17 -arch=sm_90 --extended-lambda --expt-relaxed-constexpr -diag-suppress=20012,20011,20014
       -Iinclude -I.carry/include -I.carry/include/eigen3)
bin=/tmp/sphdem_bin
mkdir -p "$bin"
start=$(date +%s)
timeout 170 nvcc "${flags[@]}" tests/doctest_main.cpp tests/core/cuda_tests.cu -o "$bin/sphdem_cuda_tests" > "$out/build_tests.log" 2>&1 &
p1=$!
timeout 170 nvcc "${flags[@]}" benchmarks/core/cuda_bench.cu -o "$bin/sphdem_cuda_bench" > "$out/build_bench.log" 2>&1 &
p2=$!
wait $p1; r1=$?
wait $p2; r2=$?
echo "nvcc there: tests rc=$r1 bench rc=$r2 in $(( $(date +%s) - start )) s"
tail -5 "$out/build_tests.log" "$out/build_bench.log"
if [ $r1 -eq 0 ]; then "$bin/sphdem_cuda_tests" 2>&1 | tail -2; fi
echo "=== compute-sanitizer memcheck on sphdem_cuda_tests"
timeout 60 compute-sanitizer --tool memcheck .carry/bin/sphdem_cuda_tests > "$out/memcheck.txt" 2>&1
echo "memcheck rc=$?"; tail -3 "$out/memcheck.txt"
