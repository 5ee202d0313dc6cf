#!/usr/bin/env bash
# On the GPU machine: the soil-step benchmark (collapse_gpu.cu) at 0.1 / 1 / 4 / 16 M soil
# particles in double, then in float where that binary was built. Binaries in BIN (default
# .carry/gpu/bin, built here with -DSPHDEM_BUILD_BENCHMARKS=ON and CUDA on; carry libcudart).
# SWEEP (lists, cells, lean, both or all; default lists) picks stored neighbour lists, the cell
# sweep, or the lean layout (cell sweep, records on the fly),
# BACKEND (cuda, cuda-async or both; default cuda) exec::Cuda or exec::CudaAsync.
#   STEPS=30 SIZES="0.1 1 4 16" SWEEP=both BACKEND=both benchmarks/gpu/run.sh
set -o pipefail
bin=${BIN:-$PWD/.carry/gpu/bin}
export LD_LIBRARY_PATH=${LIB:-$PWD/.carry/gpu/lib}:${LD_LIBRARY_PATH:-}
out=${OUT:-/tmp}
nvidia-smi --query-gpu=name,memory.total,clocks.max.sm --format=csv,noheader
for v in sphdem_gpu_collapse sphdem_gpu_collapse_float; do
  [ -x "$bin/$v" ] || { echo "== $v: not built"; continue; }
  t0=$SECONDS
  # shellcheck disable=SC2086
  timeout "${LIMIT:-240}" "$bin/$v" "${STEPS:-30}" ${SIZES:-0.1 1 4 16} 2>&1 | tee "$out/$v.log"
  echo "== $v: rc $? in $((SECONDS - t0)) s"
done
