#!/usr/bin/env bash
# Regenerates every figure of the paper's Section 3 (README, "Gallery") into renders/<sweep>/.
# Usage: bash scripts/figures.sh [SWEEP_NAME ...]   (default: all scenes/*.sweep.yaml)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
sweeps=("$@")
[ ${#sweeps[@]} -gt 0 ] || sweeps=($(cd scenes && ls *.sweep.yaml | sed 's/\.sweep\.yaml$//'))
for s in "${sweeps[@]}"; do
  echo "== $s"
  ./build/opendraw sweep "scenes/$s.sweep.yaml"
done
