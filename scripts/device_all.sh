#!/usr/bin/env bash
# One GPU call for everything (starts are scarce): the CUDA checks (device_tests.sh), CUDA
# against TBB for both study drivers at a tiny resolution, then both studies at the paper's
# resolution (device_paper.sh) for the time left before BUDGET seconds (default 560).
# Carry .carry/soil and .carry/studies.
set -o pipefail
budget=${BUDGET:-560}
bash scripts/device_tests.sh
C=$PWD/.carry/studies
export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}
R="--set rocks.library=data/rocks"
mkdir -p chk
T="--set resolution.dx=1.2 --set time.settle=0.1 --set rocks.content=0.05 --set time.end=0.5 $R"
SPHDEM_THREADS=4 timeout 120 $C/bin/slope_house --out chk/tbb $T > chk/tbb.log 2>&1 &
timeout 120 $C/bin/slope_house_cuda --out chk/cuda $T > chk/cuda.log 2>&1
wait
python3 examples/slope_house/compare_backends.py chk/tbb chk/cuda --tol 1e-6
TT="--set resolution.dx=20 --set time.end=0.3 --set time.settle=0.05 --set rocks.content=0.05 --set slide.thickness=90 $R --set terrain.file=examples/terrain_landslide/terrain/avaWog_landslide.asc"
SPHDEM_THREADS=4 timeout 120 $C/bin/terrain_landslide --out chk/ttbb $TT > chk/ttbb.log 2>&1 &
timeout 120 $C/bin/terrain_landslide_cuda --out chk/tcuda $TT > chk/tcuda.log 2>&1
wait
python3 examples/slope_house/compare_backends.py chk/ttbb chk/tcuda --tol 1e-6
tail -n 2 chk/*.log | cut -c1-200
tar czf "$OUT/chk.tgz" chk/*/summary.json chk/*/*.csv chk/*.log
echo "checks done at $SECONDS s"
LIMIT=$((budget - SECONDS - 25)) bash scripts/device_paper.sh
