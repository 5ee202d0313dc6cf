#!/usr/bin/env bash
# The nineteenth session's first card call (kit .carry/studies, 85823b2's code): the lean
# layout's check after the __fmul_rn fix, the CUDA tests, every layout at 4 M with the cell
# sweep reading records by reference, then the kernels of Study 1's coupled step (ncu, kernel
# durations only, a window of launches while settling).
set -o pipefail
C=$PWD/.carry/studies
export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}
out=${OUT:-/tmp}
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
run() {  # name, timeout, command...
  local name=$1 lim=$2; shift 2
  local t0=$SECONDS
  timeout "$lim" "$@" > "$out/$name.log" 2>&1
  echo "== $name: rc $? in $((SECONDS - t0)) s"
  tail -n "${TAIL:-3}" "$out/$name.log" | cut -c1-220
}
run collapse_3d_lean 120 "$C/tests/sphdem_soil_cuda_collapse" 0.01 0.5 0 0 3
run cuda_tests 120 "$C/tests/sphdem_cuda_tests"
run dem_cuda_tests 120 "$C/tests/sphdem_dem_cuda_tests"
TAIL=8 run float_all4 150 env SWEEP=all BACKEND=cuda "$C/gpu/sphdem_gpu_collapse_float" 10 4
TAIL=8 run double_all4 150 env SWEEP=all BACKEND=cuda "$C/gpu/sphdem_gpu_collapse" 10 4
t0=$SECONDS
timeout 200 ncu --metrics gpu__time_duration.sum --csv --print-units base --launch-skip 30000 --launch-count 1200 \
  --log-file "$out/ncu_s1.csv" "$C/bin/slope_house_cuda" --set resolution.dx=0.3 --set rocks.content=0.15 \
  --set rocks.seed=1 --set time.end=0.01 --out /tmp/s1 > "$out/ncu_s1.log" 2>&1
echo "== ncu_s1: rc $? in $((SECONDS - t0)) s"; tail -n 2 "$out/ncu_s1.log" | cut -c1-200
