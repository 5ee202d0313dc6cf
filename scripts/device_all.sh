#!/usr/bin/env bash
# One GPU call for everything (starts are scarce): the CUDA checks (device_tests.sh), CUDA
# against TBB for both study drivers at a tiny resolution (examples/slope_house/device_check.sh,
# one short end time), then both studies at the paper's resolution (device_paper.sh) for the
# time left before BUDGET seconds (default 560). Carry .carry/soil and .carry/studies.
set -o pipefail
budget=${BUDGET:-560}
bash scripts/device_tests.sh
CHECK_ENDS=0.5 bash examples/slope_house/device_check.sh
LIMIT=$((budget - SECONDS - 25)) bash scripts/device_paper.sh
