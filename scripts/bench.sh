#!/usr/bin/env bash
# Benchmarks (not part of the tests): installs their extra packages, builds them into
# build-bench/ with the library peers, and runs them. Tables go to stdout, plots to bench-results/.
#   bash scripts/bench.sh            # render pipeline + work-precision (a) and (b)
#   bash scripts/bench.sh abc        # ... and scenario (c), the 30 s transient (minutes)
#   bash scripts/bench.sh s          # the numerical stability report alone (about 11 minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --bench
cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DOPENDRAW_PEERS=ON >/dev/null
cmake --build build-bench --target bench
mkdir -p bench-results
cd bench-results
if [[ "${1:-ab}" == s ]]; then
  ../build-bench/bench_stability
  exit 0
fi
../build-bench/bench_render_pipeline
../build-bench/bench_work_precision "${1:-ab}"
