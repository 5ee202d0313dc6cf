#!/usr/bin/env bash
# Set up, build one example driver and run it (default: slope_house, the main
# example, with its built-in coarse scene). Extra arguments go to the driver:
#   ./scripts/run_example.sh column_collapse --set resolution.dx=0.004 --out out/cc
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
build=${SPHDEM_BUILD_DIR:-$root/build/release}
example=${1:-slope_house}
shift || true
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSPHDEM_BUILD_TESTS=OFF -DSPHDEM_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$build" --target "$example" -j "$(nproc)"
cd "$root"
"$build/examples/$example/$example" "$@"
