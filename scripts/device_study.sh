#!/usr/bin/env bash
# Runs the slope_house study (contents x seeds) on a many-core machine, several
# runs side by side, with a prebuilt slope_house binary and its libtbb carried in
# .carry/ (bin/slope_house, lib/libtbb.so.12). Packs each run's summary and time
# series into $OUT/study_runs.tgz; unpack it into out/slope_house_study/ and run
# slope_house_study there, which reuses finished runs and draws the figures.
#   usage: scripts/device_study.sh [parallel_runs] [threads_per_run] [extra --set args...]
set -euo pipefail
par=${1:-8}
threads=${2:-2}
shift 2 || true
export LD_LIBRARY_PATH=$PWD/.carry/lib:${LD_LIBRARY_PATH:-}
export SPHDEM_THREADS=$threads
bin=$PWD/.carry/bin/slope_house
runs=study/runs
mkdir -p "$runs"
extra=("$@")
job() {
  c=$1 s=$2
  name=$(printf 'c%02d_s%02d' "$(awk -v c="$c" 'BEGIN{printf "%d", c*100+0.5}')" "$s")
  "$bin" --out "$runs/$name" --set rocks.content="$c" --set rocks.seed="$s" --set rocks.library=data/rocks \
    $extra_str > "$runs/$name.log" 2>&1 || echo "run $name failed"
  echo "done $name $(date +%T)"
}
export -f job
export bin runs
export extra_str="${extra[*]:-}"
start=$(date +%s)
# Seeds outer, contents inner: a run stopped by STUDY_TIME_LIMIT (s) still covers every content.
limit=()
[ -n "${STUDY_TIME_LIMIT:-}" ] && limit=(timeout "$STUDY_TIME_LIMIT")
for s in $(seq 1 "${STUDY_SEEDS:-10}"); do for c in ${STUDY_CONTENTS:-0.0 0.05 0.10 0.15}; do echo "$c $s"; done; done |
  "${limit[@]}" xargs -P "$par" -L 1 bash -c 'job $0 $1' || echo "stopped at the time limit"
echo "study wall time: $(( $(date +%s) - start )) s on $(nproc) cores"
tar czf "${OUT:-.}/study_runs.tgz" $runs/*/summary.json $runs/*/impact_force.csv $runs/*/time_series.csv $runs/*.log \
  2> /dev/null || true
