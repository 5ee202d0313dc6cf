#!/usr/bin/env bash
# On the GPU machine (carry .carry/studies): both studies at the paper's resolution on CUDA,
# side by side on the one GPU, each stopped at LIMIT seconds (default 480) with what it wrote
# kept (the drivers rewrite summary.json as they go). Study 1: slope_house, dx = 0.3 m
# (particle radius 0.15 m), 10 s, contents 0/5/10/15 %, seed 1. Study 2: terrain_landslide,
# paper_resolution.toml (dx = 3.5 m), 30 s, contents 0/5/15 %. Results in $OUT/paper.tgz.
set -o pipefail
C=$PWD/.carry/studies
export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}
lim=${LIMIT:-480}
R="--set rocks.library=data/rocks"
mkdir -p paper
nvidia-smi -L
for c in 0.0 0.05 0.10 0.15; do
  timeout "$lim" "$C/bin/slope_house_cuda" --out "paper/s1_c$c" --set resolution.dx=0.3 --set rocks.content=$c $R \
    > "paper/s1_c$c.log" 2>&1 &
done
for c in 0.0 0.05 0.15; do
  timeout "$lim" "$C/bin/terrain_landslide_cuda" --scene examples/terrain_landslide/paper_resolution.toml \
    --out "paper/s2_c$c" --set rocks.content=$c $R --set terrain.file=examples/terrain_landslide/terrain/avaWog_landslide.asc > "paper/s2_c$c.log" 2>&1 &
done
sleep 20; nvidia-smi --query-gpu=utilization.gpu,memory.used --format=csv
wait
for f in paper/*.log; do echo "== $f"; tail -n 2 "$f" | cut -c1-220; done
# Snapshots (CSV particle frames for the pictures) of one run per study only: they are large.
tar czf "$OUT/paper.tgz" paper/*/summary.json paper/*/*.csv paper/*.log paper/s1_c0.10/snapshots paper/s2_c0.05/snapshots 2> /dev/null
ls -la "$OUT"
echo "done at $SECONDS s"
