#!/usr/bin/env bash
# On the GPU machine (carry .carry/gpu): the DEM CUDA tests and Study 2 at the paper's
# resolution (paper_resolution.toml, 5 % rocks, settle 0.1 s, END s of flow, default 0.5)
# with two builds side by side in one call: bin/*_base (before) and bin/*_new (after).
# Prints each run's SPH steps, loop wall time and steps/s; summaries in $OUT/dem.tgz.
set -o pipefail
C=$PWD/.carry/gpu
export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}
out=${OUT:-/tmp}
nvidia-smi -L
for v in base new; do
  t0=$SECONDS
  timeout 120 "$C/bin/sphdem_dem_cuda_tests_$v" > "$out/dem_cuda_tests_$v.log" 2>&1
  echo "== dem_cuda_tests_$v: rc $? in $((SECONDS - t0)) s: $(grep -E 'test cases' "$out/dem_cuda_tests_$v.log")"
done
R="--set rocks.library=data/rocks --set terrain.file=examples/terrain_landslide/terrain/avaWog_landslide.asc"
mkdir -p s2
for v in base new; do
  t0=$SECONDS
  timeout "${LIMIT:-200}" "$C/bin/terrain_landslide_cuda_$v" --scene examples/terrain_landslide/paper_resolution.toml \
    --out "s2/$v" $R --set time.settle=0.1 --set time.end="${END:-0.5}" --set time.frames=1 > "s2/$v.log" 2>&1
  echo "== study2_$v: rc $? in $((SECONDS - t0)) s"
  python3 - "s2/$v/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print({k: s.get(k) for k in ("steps", "settle_steps", "wall_s", "total_wall_s", "particles", "dem_particles",
                            "particle_steps_per_s", "runout_m", "max_speed_mps", "device")})
print("SPH steps/s %.2f" % (s["steps"] / s["wall_s"]))
PY
done
python3 - s2/base/summary.json s2/new/summary.json <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for k in sorted(a):
    if isinstance(a[k], (int, float)) and not isinstance(a[k], bool) and k in b and "wall" not in k and "per_s" not in k:
        d = abs(a[k] - b[k]) / max(abs(a[k]), abs(b[k]), 1e-300)
        if d > 0: print("differs %-40s %.17g %.17g rel %.2e" % (k, a[k], b[k], d))
print("summary keys compared:", len(a))
PY
tar czf "$out/dem.tgz" s2/*.log s2/*/summary.json s2/*/*.csv 2> /dev/null
echo "dem done at $SECONDS s"
