#!/usr/bin/env bash
# Runs the slope_house study (contents x seeds) on the GPU machine, several runs side
# by side (CUDA runs side by side need MPS: without it the card time-slices between the
# processes and six launch-bound runs did a fifth of one alone; docs/performance.md),
# with prebuilt binaries and their shared libraries carried in .carry/studies/
# (STUDY_CARRY):
#   bin/slope_house_cuda (or slope_house, TBB), lib/ (libtomlplusplus, libcudart,
#   libtbb: whatever `ldd` lists that the device image lacks).
# Packs each finished run's summary, force and time series into $OUT/study_runs.tgz;
# unpack it into out/slope_house_study/ here and run slope_house_study there, which
# reuses finished runs and draws the figures. A run stopped by STUDY_TIME_LIMIT checkpoints
# (SIGTERM) and continues from its checkpoint when the study is run again on the same runs
# folder; such runs are packed into $OUT/study_partial.tgz when small enough to carry.
#   usage: scripts/device_study.sh [parallel_runs] [threads_per_run] [extra --set args...]
#   env:   STUDY_BIN (default .carry/bin/slope_house_cuda), STUDY_SEEDS (10),
#          STUDY_CONTENTS ("0.0 0.05 0.10 0.15"), STUDY_TIME_LIMIT (s, none),
#          STUDY_RUNS (run folder, study/runs), STUDY_FIRST_SEED (1),
#          STUDY_MIN_LEFT (s: no run starts with less time left; 5), STUDY_MPS (0; 1: MPS),
#          STUDY_PAIRS ("content:seed ...": exactly these runs, instead of contents x seeds)
set -euo pipefail
par=${1:-4}
threads=${2:-2}
shift 2 || true
carry=${STUDY_CARRY:-$PWD/.carry/studies}
export LD_LIBRARY_PATH=$carry/lib:${LD_LIBRARY_PATH:-}
export SPHDEM_THREADS=$threads  # TBB binary only
bin=${STUDY_BIN:-$carry/bin/slope_house_cuda}
runs=${STUDY_RUNS:-study/runs}
mkdir -p "$runs"
extra=("$@")
# A finished run has its final observables in its summary (a stopped run's summary has not).
finished() { grep -q peak_impact_force_n "$1/summary.json" 2> /dev/null; }
job() {
  c=$1 s=$2
  name=$(printf 'c%02d_s%02d' "$(awk -v c="$c" 'BEGIN{printf "%d", c*100+0.5}')" "$s")
  finished "$runs/$name" && return
  # Past STUDY_DEADLINE (from STUDY_TIME_LIMIT) no run starts, and a running one is stopped.
  local lim=()
  if [ -n "${STUDY_DEADLINE:-}" ]; then
    left=$((STUDY_DEADLINE - $(date +%s)))
    # A run that cannot finish in the time left is not started (STUDY_MIN_LEFT, s).
    [ "$left" -le "${STUDY_MIN_LEFT:-5}" ] && return
    lim=(timeout "$left")
  fi
  # A run stopped by the deadline wrote a checkpoint (SIGTERM): it continues from there.
  if [ -f "$runs/$name/checkpoint.bin" ]; then
    "${lim[@]}" "$bin" --restart "$runs/$name" >> "$runs/$name.log" 2>&1 || echo "run $name (restarted) failed"
  else
    "${lim[@]}" "$bin" --out "$runs/$name" --set rocks.content="$c" --set rocks.seed="$s" --set rocks.library=data/rocks \
      $extra_str > "$runs/$name.log" 2>&1 || echo "run $name failed"
  fi
  if finished "$runs/$name"; then
    echo "done $name $(date +%T) $(grep -o '"wall_s": [0-9.]*' "$runs/$name/summary.json")"
  else
    echo "stopped $name $(date +%T)"
  fi
}
export -f job finished
export bin runs
export extra_str="${extra[*]:-}"
# STUDY_MPS=1: CUDA runs side by side share the card through MPS (its daemon started here
# and stopped at the end; no other setting of the card changes). Without it, or when the
# daemon does not start, several CUDA runs time-slice the card (docs/performance.md: ten
# runs under MPS on an H200 did about 5x one run alone).
mps=0
if [ "${STUDY_MPS:-0}" = 1 ] && [ "$par" -gt 1 ] && command -v nvidia-cuda-mps-control > /dev/null; then
  export CUDA_MPS_PIPE_DIRECTORY=${CUDA_MPS_PIPE_DIRECTORY:-/tmp/sphdem_mps} CUDA_MPS_LOG_DIRECTORY=${CUDA_MPS_LOG_DIRECTORY:-/tmp/sphdem_mps_log}
  mkdir -p "$CUDA_MPS_PIPE_DIRECTORY" "$CUDA_MPS_LOG_DIRECTORY"
  if nvidia-cuda-mps-control -d; then mps=1; else echo "MPS did not start: runs time-slice the card"; fi
fi
start=$(date +%s)
# Seeds outer, contents inner: a study stopped by STUDY_TIME_LIMIT still covers every content.
[ -n "${STUDY_TIME_LIMIT:-}" ] && export STUDY_DEADLINE=$((start + STUDY_TIME_LIMIT))
first=${STUDY_FIRST_SEED:-1}
run_list() {
  if [ -n "${STUDY_PAIRS:-}" ]; then
    for p in $STUDY_PAIRS; do echo "${p%%:*} ${p##*:}"; done
    return
  fi
  for s in $(seq "$first" $((first + ${STUDY_SEEDS:-10} - 1))); do
    for c in ${STUDY_CONTENTS:-0.0 0.05 0.10 0.15}; do
      # No rocks: the seed changes nothing (it only places rocks), so one run.
      if [ "$(awk -v c="$c" 'BEGIN{print (c == 0)}')" = 1 ] && [ "$s" != "$first" ]; then continue; fi
      echo "$c $s"
    done
  done
}
run_list | xargs -P "$par" -L 1 bash -c 'job $0 $1' || echo "some runs stopped at the time limit"
echo "study wall time: $(($(date +%s) - start)) s, $par runs side by side (MPS: $mps)"
[ "$mps" = 1 ] && echo quit | nvidia-cuda-mps-control
# Only finished runs travel back (a killed run's partial summary would be taken as done).
files=()
done_runs=0
for d in "$runs"/*/; do
  d=${d%/}
  n=$(basename "$d")
  finished "$d" || continue
  done_runs=$((done_runs + 1))
  for f in summary.json impact_force.csv time_series.csv; do [ -f "$d/$f" ] && files+=("$d/$f"); done
  [ -f "$runs/$n.log" ] && files+=("$runs/$n.log")
done
echo "finished runs: $done_runs"
[ ${#files[@]} -gt 0 ] && tar czf "${OUT:-.}/study_runs.tgz" "${files[@]}"
# Runs stopped at the deadline travel back whole (checkpoint and outputs so far) while the
# pack stays under STUDY_PARTIAL_MB (15: the device tool returns files up to 16 MiB), so a
# later call can carry them in and continue them.
partial=()
for d in "$runs"/*/; do
  d=${d%/}
  [ -f "$d/checkpoint.bin" ] && partial+=("$d" "$runs/$(basename "$d").log")
done
if [ ${#partial[@]} -gt 0 ]; then
  tar czf "${OUT:-.}/study_partial.tgz" "${partial[@]}"
  if [ "$(stat -c %s "${OUT:-.}/study_partial.tgz")" -gt $((${STUDY_PARTIAL_MB:-15} * 1048576)) ]; then
    echo "stopped runs too large to pack ($(du -h "${OUT:-.}/study_partial.tgz" | cut -f1)): they start again next time"
    rm -f "${OUT:-.}/study_partial.tgz"
  else
    echo "stopped runs packed to continue: $((${#partial[@]} / 2))"
  fi
fi
true
