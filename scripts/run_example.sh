#!/usr/bin/env bash
# Set up, build the example drivers and run the main example (default scene).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
build=${SPHDEM_BUILD_DIR:-$root/build/release}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSPHDEM_BUILD_TESTS=OFF -DSPHDEM_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j "$(nproc)"
example=${1:-column_collapse}
shift || true
cd "$root"
"$build/examples/$example/$example" "$@"
