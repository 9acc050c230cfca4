#!/usr/bin/env bash
# The test command (README, .ci/run): install what is missing, build, run the default suite, the
# ctest labels "fast" (each commit, about a minute), "medium" (figure checks of about a minute
# each), "stress" (the stability grid) and "fuzz" (random valid parameter sets): a few minutes on
# 2 cores.
#   bash scripts/test.sh --long   every label but slurm, "long" too (the paper's scheme over the
#                                 Fig 13-16 transients and at N = 160: about 31 minutes of CPU)
#   bash scripts/test.sh --slurm  the slurm label alone: the job scripts on a real one-node Slurm
#                                 that the test installs, starts and stops (as root; about 4 minutes)
# `ctest --test-dir build -L fast` runs the fast label alone.
set -euo pipefail
cd "$(dirname "$0")/.."
labels=(-LE 'long|slurm')
case "${1:-}" in
  "") ;;
  --long) labels=(-LE slurm) ;;
  --slurm) labels=(-L slurm) ;;
  *) echo "usage: bash scripts/test.sh [--long | --slurm]" >&2; exit 2 ;;
esac
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j 2 --timeout 1800 "${labels[@]}"
