#!/usr/bin/env bash
# Builds and runs the CUDA core test and benchmark on the GPU machine with nvcc
# alone (that machine has no TBB, VTK, toml++ or doctest). Expects doctest and
# Eigen headers carried in .carry/include (copies of /usr/include/doctest and
# /usr/include/eigen3); prebuilt binaries in .carry/bin are the fallback.
# Usage (repository root): benchmarks/core/run_gpu.sh [bench sizes...]
set -uo pipefail
out=${OUT:-/tmp/sphdem_gpu}
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.sm,clocks.max.sm,clocks.mem --format=csv | tee "$out/gpu.txt"
nvcc --version | tail -1
flags=(-O3 -std=c++17 -arch=sm_90 --extended-lambda --expt-relaxed-constexpr -diag-suppress=20012,20011,20014
       -Iinclude -I.carry/include -I.carry/include/eigen3)
bin=/tmp/sphdem_bin
mkdir -p "$bin"
start=$(date +%s)
nvcc "${flags[@]}" tests/core/main.cpp tests/core/cuda_tests.cu -o "$bin/sphdem_cuda_tests" > "$out/build_tests.log" 2>&1 &
p1=$!
nvcc "${flags[@]}" benchmarks/core/cuda_bench.cu -o "$bin/sphdem_cuda_bench" > "$out/build_bench.log" 2>&1 &
p2=$!
wait $p1; r1=$?
wait $p2; r2=$?
echo "nvcc build on the GPU machine: tests rc=$r1 bench rc=$r2 in $(( $(date +%s) - start )) s"
for t in sphdem_cuda_tests sphdem_cuda_bench; do
  if [ ! -x "$bin/$t" ]; then
    echo "using the carried prebuilt $t"; cp ".carry/bin/$t" "$bin/$t"
    tail -20 "$out/build_${t#sphdem_cuda_}.log" 2>/dev/null
  fi
done
echo "=== sphdem_cuda_tests"
"$bin/sphdem_cuda_tests" 2>&1 | tee "$out/cuda_tests.txt" | tail -4
echo "=== sphdem_cuda_bench"
"$bin/sphdem_cuda_bench" "$@" 2>&1 | tee "$out/cuda_bench.txt"
echo "=== compute-sanitizer memcheck on sphdem_cuda_tests"
timeout 150 compute-sanitizer --tool memcheck "$bin/sphdem_cuda_tests" > "$out/memcheck.txt" 2>&1
echo "memcheck rc=$?"; tail -3 "$out/memcheck.txt"
