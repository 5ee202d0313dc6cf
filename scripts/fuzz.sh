#!/usr/bin/env bash
# Runs the libFuzzer harnesses of fuzz/ (built with -DSPHDEM_BUILD_FUZZERS=ON and clang) for a
# fixed time each, one after another, under ASan + UBSan. The seeds of fuzz/corpus/ are read,
# never written: new inputs go to WORK/<name>/corpus, crashes to WORK/<name>/ (crash-*, leak-*,
# timeout-*, oom-*), the log to WORK/<name>/log.
# Usage: scripts/fuzz.sh BUILD_DIR SECONDS [WORK] [harness ...]   (default: every harness built)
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
status=0
for n in "${names[@]}"; do
  bin=$build/fuzz/fuzz_$n
  mkdir -p "$work/$n/corpus"
  echo "fuzz $n: ${seconds} s"
  # -timeout: one input running 10 s is a hang; -rss_limit_mb: 2 GB is an OOM finding.
  if ! "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$work/$n/" "$work/$n/corpus" "$root/fuzz/corpus/$n" \
      > "$work/$n/log" 2>&1; then
    echo "fuzz $n: FINDING (see $work/$n/log)"
    grep -E "ERROR|SUMMARY|Test unit written|runtime error" "$work/$n/log" | head -5 || true
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "$work/$n/log" | tail -2 || true
done
exit $status
