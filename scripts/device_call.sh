#!/usr/bin/env bash
# One call on the GPU machine (starts are scarce): the CUDA tests, then study runs side by side
# under MPS (scripts/device_study.sh at the paper's resolution, dx = 0.3 m). Carry
# .carry/studies, built here as README.md "GPU" says, with the tests in .carry/studies/tests:
#   cp build/release/tests/core/sphdem_cuda_tests build/release/tests/dem/sphdem_dem_cuda_tests \
#      build/release/tests/soil/sphdem_soil_cuda_collapse .carry/studies/tests/
# env: TESTS (1: run them first), BENCH (sizes in millions for benchmarks/gpu/run.sh after
#      the tests; BENCH_SWEEP, BENCH_BACKEND as run.sh's SWEEP, BACKEND (both, both); binaries in
#      .carry/studies/gpu),
#      PAIRS ("content:seed ..."; none: no study), PAR (runs side by side, 10),
#      LIMIT (s for the study, 500), AB (seconds of Study 1 at 15 % seed 1, dx 0.3, run alone
#      by bin/slope_house_cuda and then bin/slope_house_cuda_async: wall times and summaries)
#   TESTS=1 LIMIT=470 PAR=10 PAIRS="0.05:8 0.15:7" bash scripts/device_call.sh
set -o pipefail
C=$PWD/.carry/studies
export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}
out=${OUT:-/tmp}
# The unit checks through device_tests.sh, without its 1e6-particle run (a short call).
if [ "${TESTS:-1}" = 1 ]; then
  TESTS_DIR=$C/tests TESTS_LIB=$C/lib TESTS_1E6=0 bash scripts/device_tests.sh
else
  nvidia-smi -L
fi
if [ -n "${BENCH:-}" ]; then
  BIN=$C/gpu LIB=$C/lib STEPS=${BENCH_STEPS:-10} SIZES="$BENCH" SWEEP=${BENCH_SWEEP:-both} BACKEND=${BENCH_BACKEND:-both} LIMIT=${BENCH_LIMIT:-150} \
    bash benchmarks/gpu/run.sh
fi
if [ -n "${AB:-}" ] && [ -x "$C/bin/slope_house_cuda_async" ]; then
  for b in slope_house_cuda slope_house_cuda_async; do
    t0=$SECONDS
    timeout 150 "$C/bin/$b" --set resolution.dx=0.3 --set rocks.content=0.15 --set rocks.seed=1 \
      --set time.end="$AB" --out "$out/ab_$b" > "$out/ab_$b.log" 2>&1
    echo "== $b: rc $? in $((SECONDS - t0)) s"
    grep -E '"(backend|steps|wall_s|max_speed_mps|peak_impact_load_n|house_displacement_m|energy_balance_error)"' \
      "$out/ab_$b/summary.json" | head -12
  done
fi
[ -n "${PAIRS:-}" ] || exit 0
# The card's load once a minute, to see whether the runs fill it.
(while sleep 60; do nvidia-smi --query-gpu=utilization.gpu,memory.used --format=csv,noheader; done) &
monitor=$!
STUDY_PAIRS="$PAIRS" STUDY_MPS=1 STUDY_TIME_LIMIT=${LIMIT:-500} STUDY_MIN_LEFT=200 \
  bash scripts/device_study.sh "${PAR:-10}" 1 --set resolution.dx=0.3 2>&1 | tee "$out/study.log"
kill "$monitor" 2> /dev/null
ls -la "$out"
