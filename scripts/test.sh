#!/usr/bin/env bash
# Set up, build and run every test: the strict build (warnings as errors, with
# the CUDA component compiled by nvcc where it is found), the install +
# downstream-project check, the unit tests once more under ASan + UBSan, and 20 s of each reader
# fuzz harness (SPHDEM_FUZZ_SECONDS; 0 skips). The strict run includes the bad_input label.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
jobs=${SPHDEM_JOBS:-$(nproc)}
build=${SPHDEM_BUILD_DIR:-$root/build/ci}
# Each stage's end, in seconds since the start: where CI's time goes.
stage() { echo "sphdem: $1 done at ${SECONDS} s"; }
stage setup

# The CUDA targets are compiled, not run, here: SASS for sm_90 only (the default also embeds
# compute_90 PTX, for newer cards; a quarter of nvcc's time).
cmake -S "$root" -B "$build/strict" -DCMAKE_BUILD_TYPE=Release -DSPHDEM_WARNINGS_AS_ERRORS=ON \
  -DSPHDEM_BUILD_BENCHMARKS=ON -DCMAKE_INSTALL_PREFIX="$build/install" -DCMAKE_CUDA_ARCHITECTURES=90-real
cmake --build "$build/strict" -j "$jobs"
stage "strict build"
(cd "$build/strict" && ctest --output-on-failure -j "$jobs")
stage "strict tests"

# Downstream project against the installed package.
cmake --install "$build/strict" > /dev/null
cmake -S "$root/tests/downstream" -B "$build/downstream" -DCMAKE_PREFIX_PATH="$build/install"
cmake --build "$build/downstream" -j "$jobs"
"$build/downstream/downstream_demo"
stage downstream

# Unit tests under the sanitizers.
cmake -S "$root" -B "$build/asan" -DCMAKE_BUILD_TYPE=Debug -DSPHDEM_SANITIZE=ON -DSPHDEM_ENABLE_CUDA=OFF \
  -DSPHDEM_BUILD_EXAMPLES=OFF -DSPHDEM_BUILD_BENCHMARKS=OFF
cmake --build "$build/asan" -j "$jobs"
stage "sanitizer build"
(cd "$build/asan" && ctest --output-on-failure -L unit -j "$jobs")
stage "sanitizer tests"
# Reader fuzzing: a short run of each libFuzzer harness (clang, ASan + UBSan), two at a time.
fuzz_seconds=${SPHDEM_FUZZ_SECONDS:-20}
if ((fuzz_seconds > 0)); then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build/fuzz" -DCMAKE_BUILD_TYPE=Debug -DSPHDEM_BUILD_FUZZERS=ON \
    -DSPHDEM_BUILD_TESTS=OFF -DSPHDEM_BUILD_EXAMPLES=OFF -DSPHDEM_BUILD_BENCHMARKS=OFF -DSPHDEM_ENABLE_CUDA=OFF
  cmake --build "$build/fuzz" -j "$jobs"
  stage "fuzz build"
  SPHDEM_FUZZ_PARALLEL=$jobs "$root/scripts/fuzz.sh" "$build/fuzz" "$fuzz_seconds" "$build/fuzz-work"
  stage fuzzing
fi
echo "sphdem: all tests passed"
