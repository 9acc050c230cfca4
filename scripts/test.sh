#!/usr/bin/env bash
# The test command (README, .ci/run): install what is missing, build, run every ctest label:
# "fast" (each commit, about a minute), "long" (the N = 160 steady state, several minutes) and
# "stress" (the stability grid, seconds).
# `ctest --test-dir build -L fast` runs the fast label alone.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j 2 --timeout 1800
