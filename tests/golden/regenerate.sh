#!/usr/bin/env bash
# Regenerates the golden frames deliberately (nothing else ever does). Review the pictures
# before committing them: they are what every later build is compared with.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${OPENDRAW:-build/opendraw}
tmp=$(mktemp -d)
for scene in tests/golden/*.yaml; do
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
rm -rf "$tmp"
