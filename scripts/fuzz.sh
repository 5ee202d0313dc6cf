#!/usr/bin/env bash
# Runs the libFuzzer harnesses of fuzz/ (built with -DSPHDEM_BUILD_FUZZERS=ON and clang) for a
# fixed time each under ASan + UBSan, SPHDEM_FUZZ_PARALLEL (default 1) at a time. The seeds of
# fuzz/corpus/ are read, never written: new inputs go to WORK/<name>/corpus, findings to
# WORK/<name>/ (crash-*, leak-*, timeout-*, oom-*), the log to WORK/<name>/log. Exit 1 on any
# finding. Usage: scripts/fuzz.sh BUILD_DIR SECONDS [WORK] [harness ...]  (default: all built)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$1
seconds=$2
work=${3:-$build/fuzz-work}
shift $(( $# < 3 ? $# : 3 ))
names=("$@")
if ((${#names[@]} == 0)); then
  for b in "$build"/fuzz/fuzz_*; do [ -x "$b" ] && names+=("$(basename "$b" | sed 's/^fuzz_//')"); done
fi
parallel=${SPHDEM_FUZZ_PARALLEL:-1}

run_one() {
  local n=$1
  mkdir -p "$work/$n/corpus"
  # -timeout: one input running 10 s is a hang; -rss_limit_mb: 2 GB is an out-of-memory finding.
  # -seed: the same inputs in the same order on every machine (a slower one stops earlier).
  if "$build/fuzz/fuzz_$n" -seed="${SPHDEM_FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$work/$n/" "$work/$n/corpus" "$root/fuzz/corpus/$n" \
      > "$work/$n/log" 2>&1; then
    echo "fuzz $n: $(grep -E '^#[0-9]+.*DONE' "$work/$n/log" | tail -1)"
  else
    echo "fuzz $n: FINDING (log: $work/$n/log)"
    grep -E "ERROR|SUMMARY|Test unit written|runtime error|unclear error" "$work/$n/log" | head -5 || true
    return 1
  fi
}

echo "fuzzing ${names[*]}: ${seconds} s each, $parallel at a time"
status=0
pids=()
for n in "${names[@]}"; do
  run_one "$n" &
  pids+=($!)
  if ((${#pids[@]} >= parallel)); then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
