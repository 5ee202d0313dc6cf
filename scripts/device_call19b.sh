#!/usr/bin/env bash
# The nineteenth session's second card call (kit .carry/s2): Study 2 at the paper's
# resolution (dx 3.5 m, 5 % seed 1, 30 s) on terrain_landslide_cuda (3262a89 with
# exec::for_each's own launch), its split by stage over 2 s first.
set -o pipefail
C=$PWD/.carry/s2
export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}
out=${OUT:-/tmp}
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
s2() {  # name, binary, t_end, limit, extra --set...
  local name=$1 bin=$2 tend=$3 lim=$4; shift 4
  local t0=$SECONDS
  timeout "$lim" "$C/bin/$bin" --scene examples/terrain_landslide/paper_resolution.toml --set time.end="$tend" \
    --set output.frames=5 "$@" --out "$out/$name" > "$out/$name.log" 2>&1
  echo "== $name: rc $? in $((SECONDS - t0)) s"; tail -n 2 "$out/$name.log" | cut -c1-240
  grep -E '"(steps|wall_s|settle_wall_s|max_speed_mps|peak_impact_force_n|energy_balance_error|dem_grid_builds|dem_substep_redos|particles)"' \
    "$out/$name/summary.json" | head -12 | tr -s ' \n' ' '; echo
  grep -A14 stage_ms "$out/$name/summary.json" 2>/dev/null | tr -s ' \n' ' '; echo
  rm -rf "$out/$name"/*.vtu 2>/dev/null
}
s2 s2_split terrain_landslide_cuda 2 150 --set output.stage_timing=true
s2 s2_30s terrain_landslide_cuda 30 400
