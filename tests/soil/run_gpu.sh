#!/usr/bin/env bash
# GPU machine: builds the soil CUDA program with CMake (CUDA arch 90; doctest's
# package config carried in .carry/cmake/doctest), falls back to plain nvcc and
# then to a carried prebuilt binary, and runs
#  1. the 3D Bui collapse (dx = 10 mm, 0.5 s) on exec::Cuda and exec::Serial,
#     failing when the runouts differ by more than 1 %;
#  2. larger 3D collapses on the GPU only, for the particle-steps/s figure.
# Usage (repository root): tests/soil/run_gpu.sh
set -uo pipefail
out=${OUT:-/tmp/sphdem_soil_gpu}
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv | tee "$out/gpu.txt"
b=/tmp/sphdem_soil_build
bin=$b/tests/soil/sphdem_soil_cuda_collapse
start=$(date +%s)
if cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CUDA_ARCHITECTURES=90 -DSPHDEM_BUILD_EXAMPLES=OFF \
     -DSPHDEM_BUILD_BENCHMARKS=OFF -Ddoctest_DIR="$PWD/.carry/cmake/doctest" > "$out/cmake.log" 2>&1 &&
   cmake --build "$b" --target sphdem_soil_cuda_collapse -j 8 >> "$out/cmake.log" 2>&1; then
  echo "cmake build: ok in $(( $(date +%s) - start )) s"
else
  echo "cmake build failed (tail of log below); trying nvcc"; tail -15 "$out/cmake.log"
  bin=/tmp/sphdem_soil_cuda_collapse
  nvcc -O3 -std=c++17 -arch=sm_90 --extended-lambda --expt-relaxed-constexpr -diag-suppress=20012,20011,20014 \
    -Iinclude -I/usr/include/eigen3 -I.carry/include/eigen3 tests/soil/cuda_collapse.cu -o "$bin" > "$out/nvcc.log" 2>&1 ||
    { echo "nvcc failed; using the carried prebuilt binary"; tail -5 "$out/nvcc.log"; bin=.carry/bin/sphdem_soil_cuda_collapse; }
fi
echo "=== 3D collapse dx = 0.01, 0.5 s: CUDA vs Serial"
"$bin" 0.01 0.5 1 2>&1 | tee "$out/compare.txt"
rc=${PIPESTATUS[0]}
for dx in 0.005 0.0025; do
  echo "=== 3D collapse dx = $dx, 0.3 s, CUDA only"
  "$bin" $dx 0.3 0 2>&1 | tee "$out/gpu_dx$dx.txt"
done
exit $rc
