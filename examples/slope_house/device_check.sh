#!/usr/bin/env bash
# On the GPU machine (carry .carry/studies, built as README.md says): slope_house and
# terrain_landslide on CUDA against TBB at a tiny resolution (compare_backends.py), slope_house
# to each end time in CHECK_ENDS (s, default "0.3 2.0"). Logs and series in $OUT/chk.tgz.
# First run on a card: fourth session, H100 (docs/results.md, "The studies on the GPU").
set -o pipefail; nvidia-smi -L
C=$PWD/.carry/studies; export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}; R="--set rocks.library=data/rocks"; mkdir -p chk
T="--set resolution.dx=1.2 --set time.settle=0.1 --set rocks.content=0.05 $R"
for e in ${CHECK_ENDS:-0.3 2.0}; do
 SPHDEM_THREADS=8 timeout 150 $C/bin/slope_house --out chk/tbb_$e $T --set time.end=$e > chk/tbb_$e.log 2>&1 &
 timeout 150 $C/bin/slope_house_cuda --out chk/cuda_$e $T --set time.end=$e > chk/cuda_$e.log 2>&1; wait
 python3 examples/slope_house/compare_backends.py chk/tbb_$e chk/cuda_$e --tol 1e-6
done
TT="--set resolution.dx=20 --set time.end=0.3 --set time.settle=0.05 --set rocks.content=0.05 --set slide.thickness=90 $R --set terrain.file=examples/terrain_landslide/terrain/avaWog_landslide.asc"
SPHDEM_THREADS=8 timeout 150 $C/bin/terrain_landslide --out chk/ttbb $TT > chk/ttbb.log 2>&1 &
timeout 150 $C/bin/terrain_landslide_cuda --out chk/tcuda $TT > chk/tcuda.log 2>&1; wait
python3 examples/slope_house/compare_backends.py chk/ttbb chk/tcuda --tol 1e-6
tail -n 2 chk/*.log | cut -c1-160
tar czf $OUT/chk.tgz chk/*/summary.json chk/*/*.csv chk/*.log
echo "check done at $SECONDS s"
