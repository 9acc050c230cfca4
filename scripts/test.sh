#!/usr/bin/env bash
# The test command (README, .ci/run): install what is missing, build, run the default suite, the
# ctest labels "fast" (each commit, about a minute), "medium" (figure checks of about a minute
# each), "stress" (the stability grid) and "fuzz" (random valid parameter sets): a few minutes on
# 2 cores.
#   bash scripts/test.sh --long   every label, "long" too (the paper's scheme over the Fig 13-16
#                                 transients and at N = 160: about 31 minutes of CPU)
# `ctest --test-dir build -L fast` runs the fast label alone.
set -euo pipefail
cd "$(dirname "$0")/.."
labels=(-LE long)
case "${1:-}" in
  "") ;;
  --long) labels=() ;;
  *) echo "usage: bash scripts/test.sh [--long]" >&2; exit 2 ;;
esac
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j 2 --timeout 1800 "${labels[@]}"
