#!/usr/bin/env bash
# One GPU call for the merged tree (carry .carry/integ): CUDA unit checks, CUDA against TBB for
# both study drivers at a tiny resolution, the soil-step benchmark at 0.1 / 1 / 4 M particles.
# Stage it here first: bin/ = tests/core/sphdem_cuda_tests, tests/dem/sphdem_dem_cuda_tests,
# tests/soil/sphdem_soil_cuda_collapse, slope_house{,_cuda}, terrain_landslide{,_cuda},
# benchmarks/gpu/sphdem_gpu_collapse{,_float}; lib/ = libcudart.so.13, libtomlplusplus.so.3,
# libtbb.so.12; and examples/slope_house/compare_backends.py beside bin/.
set -o pipefail
C=$PWD/.carry/integ; export LD_LIBRARY_PATH=$C/lib:${LD_LIBRARY_PATH:-}; out=${OUT:-/tmp}
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
run() { local name=$1 lim=$2; shift 2; local t0=$SECONDS; timeout "$lim" "$@" > "$out/$name.log" 2>&1; echo "== $name: rc $? in $((SECONDS - t0)) s"; tail -n 5 "$out/$name.log" | cut -c1-200; }
run core_cuda_tests 60 $C/bin/sphdem_cuda_tests
run dem_cuda_tests 90 $C/bin/sphdem_dem_cuda_tests
run collapse_3d 90 $C/bin/sphdem_soil_cuda_collapse 0.01 0.5 1 0
run collapse_3d_gc 70 $C/bin/sphdem_soil_cuda_collapse 0.01 0.5 1 1
R="--set rocks.library=data/rocks"; mkdir -p chk
T="--set resolution.dx=1.2 --set time.settle=0.1 --set rocks.content=0.05 --set time.end=0.3 $R"
SPHDEM_THREADS=8 timeout 150 $C/bin/slope_house --out chk/tbb $T > chk/tbb.log 2>&1 &
timeout 150 $C/bin/slope_house_cuda --out chk/cuda $T > chk/cuda.log 2>&1; wait
python3 $C/compare_backends.py chk/tbb chk/cuda --tol 1e-6 2>&1 | tail -n 15
TT="--set resolution.dx=20 --set time.end=0.3 --set time.settle=0.05 --set rocks.content=0.05 --set slide.thickness=90 $R --set terrain.file=examples/terrain_landslide/terrain/avaWog_landslide.asc"
SPHDEM_THREADS=8 timeout 150 $C/bin/terrain_landslide --out chk/ttbb $TT > chk/ttbb.log 2>&1 &
timeout 150 $C/bin/terrain_landslide_cuda --out chk/tcuda $TT > chk/tcuda.log 2>&1; wait
python3 $C/compare_backends.py chk/ttbb chk/tcuda --tol 1e-6 2>&1 | tail -n 15
tail -n 2 chk/*.log | cut -c1-160
tar czf $out/chk.tgz chk/*/summary.json chk/*/*.csv chk/*.log 2>/dev/null
echo "checks done at $SECONDS s"
for v in sphdem_gpu_collapse sphdem_gpu_collapse_float; do
  t0=$SECONDS; timeout 60 $C/bin/$v 15 0.1 1 4 2>&1 | tee $out/$v.log | tail -n 12; echo "== $v: rc $? in $((SECONDS - t0)) s"
done
echo "all done at $SECONDS s"
