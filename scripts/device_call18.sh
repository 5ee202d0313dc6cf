#!/usr/bin/env bash
# The eighteenth session's second card call: the CUDA checks (with the lean layout's, mode 3, and
# the 16-byte record loads), then old against new side by side on the same card: the float soil
# step with lists (wide record loads), every layout at 1 / 4 / 16 M, and 1 s of Study 1 at 15 %.
# Carry .carry/studies with gpu_old/ and bin/slope_house_cuda_old (the 5a231dd kit).
set -o pipefail
C=$PWD/.carry/studies
export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}
out=${OUT:-/tmp}
TESTS_DIR=$C/tests TESTS_LIB=$C/lib TESTS_1E6=0 bash scripts/device_tests.sh
for k in 1 2; do
  for b in gpu_old gpu; do
    echo "== $b float lists, round $k"
    SWEEP=lists BACKEND=cuda timeout 100 "$C/$b/sphdem_gpu_collapse_float" 10 1 4 2>&1 | grep -v "arrays, B" | tee -a "$out/ab_float_$b.log"
  done
done
SWEEP=all BACKEND=cuda timeout 200 "$C/gpu/sphdem_gpu_collapse_float" 10 1 4 16 2>&1 | tee "$out/float_all.log"
SWEEP=all BACKEND=cuda timeout 120 "$C/gpu/sphdem_gpu_collapse" 10 4 2>&1 | tee "$out/double_all.log"
SWEEP=lean BACKEND=cuda timeout 120 "$C/gpu/sphdem_gpu_collapse" 10 16 2>&1 | tee "$out/double_lean16.log"
for b in slope_house_cuda; do
  t0=$SECONDS
  timeout 150 "$C/bin/$b" --set resolution.dx=0.3 --set rocks.content=0.15 --set rocks.seed=1 \
    --set time.end=1 --out "$out/ab_$b" > "$out/ab_$b.log" 2>&1
  echo "== $b: rc $? in $((SECONDS - t0)) s"
  grep -E '"(backend|steps|wall_s|max_speed_mps|peak_impact_load_n|energy_balance_error)"' "$out/ab_$b/summary.json" | head -8
  rm -rf "$out/ab_$b"
done
