#!/usr/bin/env bash
# The paper's three rock contents (0, 5, 15 %) at the coarse default resolution, one after
# the other, into out/terrain_landslide_c{0,5,15}. Usage: contents.sh [driver] [extra --set ...]
set -euo pipefail
driver=${1:-build/examples/terrain_landslide/terrain_landslide}
shift || true
for c in 0 5 15; do
  "$driver" --set rocks.content=$(python3 -c "print($c/100)") --out out/terrain_landslide_c$c "$@"
done
