#!/usr/bin/env bash
# The main job: install what is missing, build, run a scene (default: the paper's Fig 8 steady
# state) into renders/<scene name>/. Extra arguments go to `opendraw run`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
scene="${1:-scenes/steady_state.yaml}"
shift || true
./build/opendraw run "$scene" "$@"
