#!/usr/bin/env bash
# Regenerates the figures of the paper's Section 3 (docs/figures.md) into
# renders/<sweep>/, renders the teaching demo, and copies the gallery pictures to docs/gallery/.
# Usage: bash scripts/figures.sh [SWEEP_NAME ...]   (default: the figure sweeps, scenes/fig*.sweep.yaml and
# the runnability map; the movie and lesson sweeps are made with --render, docs/figures.md)
# The ensemble sweeps run one at a time on every core; the sweeps of single runs (and the
# teaching demo), which could use one core only, run two at a time, one core each.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
sweeps=("$@")
if [ ${#sweeps[@]} -eq 0 ]; then
  for f in scenes/fig*.sweep.yaml scenes/runnability_map.sweep.yaml; do sweeps+=("$(basename "$f" .sweep.yaml)"); done
fi
ensembles=() singles=()
for s in "${sweeps[@]}"; do
  if grep -q '^ *ensemble\.members:' "scenes/$s.sweep.yaml"; then ensembles+=("$s"); else singles+=("$s"); fi
done
for s in "${ensembles[@]}"; do
  echo "== $s"
  ./build/opendraw sweep "scenes/$s.sweep.yaml"
done
jobs_list=()
for s in "${singles[@]}"; do jobs_list+=("sweep scenes/$s.sweep.yaml --jobs 1"); done
[ $# -eq 0 ] && jobs_list+=("run scenes/teaching_demo.yaml")
if [ ${#jobs_list[@]} -gt 0 ]; then
  printf '%s\n' "${jobs_list[@]}" |
    xargs -P 2 -I{} sh -c 'echo "== {}"; ./build/opendraw {} --quiet' 
fi
mkdir -p docs/gallery
for png in renders/fig*/fig*.png renders/runnability_map/runnability_map.png; do
  [ -f "$png" ] && cp "$png" docs/gallery/
done
if [ -f renders/teaching_demo/snapshot_0.3.png ]; then cp renders/teaching_demo/snapshot_0.3.png docs/gallery/teaching_demo.png; fi
echo "gallery: docs/gallery/ (figures.sh took ${SECONDS} s)"
