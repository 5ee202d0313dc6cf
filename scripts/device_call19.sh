#!/usr/bin/env bash
# The nineteenth session's card call. Kit .carry/studies: gpu/sphdem_gpu_collapse_float of
# 85823b2's code; tests/ and gpu/*_launch of this session's (sm_90 SASS, the strict build),
# bin/slope_house_cuda_old (a host wait at every DEM sub-step), bin/slope_house_cuda
# (3262a89: speculative sub-steps, the seven-loop DEM step), bin/slope_house_cuda_launch (the
# same with exec::for_each's own kernel launch instead of Thrust's). The lean layout's check after the __fmul_rn fix, the CUDA tests,
# Study 1 (15 %, seed 1) for 1 s on the three, the last one's split by stage and its 10 s,
# then every soil layout at 4 M (float).
set -o pipefail
C=$PWD/.carry/studies
export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}
out=${OUT:-/tmp}
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
# BUDGET (s, default 480): a step that could run past it is left out.
run() {  # name, timeout, command...
  local name=$1 lim=$2; shift 2
  if ((SECONDS + lim > ${BUDGET:-480})); then echo "== $name: left out (${SECONDS} s gone)"; return; fi
  local t0=$SECONDS
  timeout "$lim" "$@" > "$out/$name.log" 2>&1
  echo "== $name: rc $? in $((SECONDS - t0)) s"
  tail -n "${TAIL:-3}" "$out/$name.log" | cut -c1-240
}
keys() { [ -f "$1/summary.json" ] || return 0; grep -E '"(backend|steps|wall_s|settle_wall_s|max_speed_mps|peak_impact_load_n|energy_balance_error|dem_grid_builds|dem_substep_redos|runout_m)"' "$1/summary.json" | head -12 | tr -s ' \n' ' '; echo; }
s1() {  # name, binary, t_end, extra --set...
  local name=$1 bin=$2 tend=$3; shift 3
  run "$name" "${LIM:-200}" "$C/bin/$bin" --set resolution.dx=0.3 --set rocks.content=0.15 --set rocks.seed=1 \
    --set time.end="$tend" --set output.frames=10 "$@" --out "$out/$name"
  keys "$out/$name"
  grep -A14 stage_ms "$out/$name/summary.json" 2>/dev/null | tr -s ' \n' ' '; echo
  rm -rf "$out/$name"/*.vtu "$out/$name"/frames 2>/dev/null
}
run dem_cuda_tests 60 "$C/tests/sphdem_dem_cuda_tests"
LIM=60 s1 s1_old slope_house_cuda_old 1
LIM=60 s1 s1_launch slope_house_cuda_launch 1
LIM=60 s1 s1_launch_split slope_house_cuda_launch 1 --set output.stage_timing=true
run collapse_3d_lean 60 "$C/tests/sphdem_soil_cuda_collapse" 0.01 0.5 0 0 3
LIM=60 s1 s1_new slope_house_cuda 1
run cuda_tests 40 "$C/tests/sphdem_cuda_tests"
LIM=180 s1 s1_launch_10s slope_house_cuda_launch 10
TAIL=4 run float_lists4_launch 60 env SWEEP=lists BACKEND=cuda "$C/gpu/sphdem_gpu_collapse_float_launch" 10 4
TAIL=8 run float_all4 80 env SWEEP=all BACKEND=cuda "$C/gpu/sphdem_gpu_collapse_float" 10 4
