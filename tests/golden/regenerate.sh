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
  cp "$tmp/$case_name/snapshot_0.06.png" "tests/golden/$case_name.png"
  echo "tests/golden/$case_name.png"
done
rm -rf "$tmp"
