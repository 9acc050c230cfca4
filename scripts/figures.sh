#!/usr/bin/env bash
# Regenerates the figures of the paper's Section 3 (docs/figures.md) into
# renders/<sweep>/, renders the teaching demo, and copies the gallery pictures to docs/gallery/.
# Usage: bash scripts/figures.sh [SWEEP_NAME ...]   (default: every scenes/*.sweep.yaml)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
sweeps=("$@")
if [ ${#sweeps[@]} -eq 0 ]; then
  for f in scenes/*.sweep.yaml; do sweeps+=("$(basename "$f" .sweep.yaml)"); done
  ./build/opendraw run scenes/teaching_demo.yaml
fi
for s in "${sweeps[@]}"; do
  echo "== $s"
  ./build/opendraw sweep "scenes/$s.sweep.yaml"
done
mkdir -p docs/gallery
for png in renders/fig*/fig*.png renders/runnability_map/runnability_map.png; do
  [ -f "$png" ] && cp "$png" docs/gallery/
done
if [ -f renders/teaching_demo/snapshot_0.3.png ]; then cp renders/teaching_demo/snapshot_0.3.png docs/gallery/teaching_demo.png; fi
echo "gallery: docs/gallery/ (figures.sh took ${SECONDS} s)"
