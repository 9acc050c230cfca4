#!/usr/bin/env bash
# Regenerates the golden frames deliberately (nothing else ever does). Review the pictures
# before committing them: they are what every later build is compared with.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${OPENDRAW:-build/opendraw}
tmp=$(mktemp -d)
for scene in tests/golden/*.yaml; do
  case "$scene" in *.sweep.yaml) continue ;; esac
  case_name=$(basename "$scene" .yaml)
  "$bin" run "$scene" --out "$tmp/$case_name" --quiet
  # A movie's golden is its frame 7; every other case's, its snapshot at 0.06 s.
  if [ -d "$tmp/$case_name/frames" ]; then
    cp "$tmp/$case_name/frames/frame_00007.png" "tests/golden/$case_name.png"
  else
    cp "$tmp/$case_name/snapshot_0.06.png" "tests/golden/$case_name.png"
  fi
  echo "tests/golden/$case_name.png"
done
# A sweep's movie plot: its still, <plot name>.png, the plot named as the file.
for sweep in tests/golden/*.sweep.yaml; do
  case_name=$(basename "$sweep" .sweep.yaml)
  "$bin" sweep "$sweep" --render --out "$tmp/$case_name" --quiet
  cp "$tmp/$case_name/$case_name.png" "tests/golden/$case_name.png"
  echo "tests/golden/$case_name.png"
done
rm -rf "$tmp"
