#!/usr/bin/env bash
# On the GPU machine (carry .carry/soil, built from build/soil as README.md says): the CUDA
# checks that CI can only compile. Each result line goes to stdout; logs land in $OUT.
#   sphdem_dem_cuda_tests        DEM, coupling and soil_gradient: CUDA against Serial
#   sphdem_soil_cuda_collapse    3D Bui collapse, CUDA against Serial (1 %), with and without
#                                gradient correction; lists against option::CellSweep and
#                                exec::Cuda against exec::CudaAsync (1e-12 m); then 1e6 soil
#                                particles on CUDA alone
#   sphdem_cuda_tests            core CUDA checks, where the binary was carried too
# env: TESTS_DIR (the binaries, default .carry/soil), TESTS_LIB (libcudart, default TESTS_DIR),
#      TESTS_1E6 (1; 0 leaves out the 1e6-particle run, for a short call)
set -o pipefail
C=${TESTS_DIR:-$PWD/.carry/soil}
export LD_LIBRARY_PATH=${TESTS_LIB:-$C}:${LD_LIBRARY_PATH:-}
out=${OUT:-/tmp}
nvidia-smi -L
nvidia-smi --query-gpu=name,memory.total,clocks.max.sm --format=csv,noheader
run() {  # name, timeout, command...
  local name=$1 lim=$2; shift 2
  local t0=$SECONDS
  timeout "$lim" "$@" > "$out/$name.log" 2>&1
  echo "== $name: rc $? in $((SECONDS - t0)) s"
  tail -n 6 "$out/$name.log"
}
[ -x "$C/sphdem_cuda_tests" ] && run cuda_tests 120 "$C/sphdem_cuda_tests"
run dem_cuda_tests 120 "$C/sphdem_dem_cuda_tests"
run collapse_3d 120 "$C/sphdem_soil_cuda_collapse" 0.01 0.5 1 0
run collapse_3d_gc 120 "$C/sphdem_soil_cuda_collapse" 0.01 0.5 1 1
run collapse_3d_cells 120 "$C/sphdem_soil_cuda_collapse" 0.01 0.5 0 0 1
run collapse_3d_async 120 "$C/sphdem_soil_cuda_collapse" 0.01 0.5 0 0 2
run collapse_3d_lean 120 "$C/sphdem_soil_cuda_collapse" 0.01 0.5 0 0 3
[ "${TESTS_1E6:-1}" = 1 ] && run collapse_1e6 150 "$C/sphdem_soil_cuda_collapse" 0.001 0.01 0 0
true
