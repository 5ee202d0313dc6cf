#!/usr/bin/env bash
# Bui et al. 2008 column (a = 0.5) against the experiment at dx = 10, 5 and 2.5 mm
# (docs/validation.md, "Bui et al. 2008 column collapse"): a table of the sourced checks and
# docs-style plot of the surfaces. The 2.5 mm run takes ~1 min on 2 idle cores.
# Usage (repository root): examples/column_collapse/bui_convergence.sh [build dir] [threads]
set -euo pipefail
bin=${1:-build}/examples/column_collapse/column_collapse
threads=${2:-2}
root=out/bui2008_convergence
mkdir -p "$root"
for dx in 0.01 0.005 0.0025; do
  "$bin" --scene "$(dirname "$0")/bui2008_a05.toml" --set resolution.dx=$dx --set time.frames=2 \
    --set numerics.threads=$threads --out "$root/dx_$dx" > /dev/null
done
/usr/bin/python3 "$(dirname "$0")/plot_bui_convergence.py" "$root" "$root"/dx_*
