#!/usr/bin/env bash
# Fuzzes the scene loader, the sweep loader, the --set parser and the PNG reader with libFuzzer
# under ASan and UBSan (docs/robustness.md). A crash, a sanitizer report, a leak, an input slower
# than 10 s or above 2 GB fails the script; the input that did it is left as build-fuzz/crash-*.
#   bash scripts/fuzz.sh              15 s per target (what .ci/run does)
#   bash scripts/fuzz.sh 600          10 minutes per target
#   bash scripts/fuzz.sh --runs 20000 a fixed number of executions per target
set -euo pipefail
cd "$(dirname "$0")/.."
limit=(-max_total_time=15)
case "${1:-}" in
  "") ;;
  --runs) limit=(-runs="${2:?--runs N}") ;;
  *[!0-9]*) echo "usage: bash scripts/fuzz.sh [SECONDS | --runs N]" >&2; exit 2 ;;
  *) limit=(-max_total_time="$1") ;;
esac
bash scripts/install-deps.sh --fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOPENDRAW_FUZZ=ON >/dev/null
targets=(scene_loader sweep_loader set_parser png_reader)
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
# Seeds from the repository: the shipped scenes and sweeps, the goldens' scenes, fuzz/seeds/ and
# fuzz/regressions/ (inputs that found a bug, kept so that every run tries them again).
declare -A seeds=([scene_loader]="scenes tests/golden fuzz/regressions" [sweep_loader]="scenes fuzz/regressions" [set_parser]="fuzz/seeds/set"
                  [png_reader]="fuzz/seeds/png")
status=0
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus"
  read -r -a dirs <<<"${seeds[$t]}"
  log=build-fuzz/fuzz_$t.log
  # The seed folders are read, not written: new inputs go to the corpus of build-fuzz/.
  if (cd build-fuzz && ASAN_OPTIONS=detect_leaks=1 ./fuzz_"$t" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 \
        -max_len=65536 -print_final_stats=1 -artifact_prefix="crash-$t-" "corpus/$t" "${dirs[@]/#/../}") >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz_$t: $runs executions, nothing found"
  else
    echo "fuzz_$t: FAILED (log: $log)"; tail -30 "$log"; status=1
  fi
done
exit $status
