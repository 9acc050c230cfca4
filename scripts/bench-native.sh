#!/usr/bin/env bash
# What -march=native (CMake option OPENDRAW_NATIVE, off by default) buys: the same runs from the
# default generic x86-64 build (build/) and from a native one (build-native/), alternated on one
# core so that the VM's drift falls on both alike. Prints each run's wall time (summary.json's
# wall_s) and the median ratio per case.
#   bash scripts/bench-native.sh [ROUNDS]     # default 3 rounds, about a minute after the builds
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-3}"
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DOPENDRAW_NATIVE=OFF >/dev/null
cmake --build build --target opendraw
cmake -S . -B build-native -G Ninja -DCMAKE_BUILD_TYPE=Release -DOPENDRAW_NATIVE=ON >/dev/null
cmake --build build-native --target opendraw
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
# The paper's Sec 3 web (every key at its default) at N nodes, sampled every 0.1 ms.
web_scene() {
  printf 'name: native_%s\nnumerics:\n  nodes: %s\ntime:\n  end_s: %s\n  sample_interval_s: 1.0e-4\n' "$1" "$1" "$2" >"$out/web_$1.yaml"
  echo "$out/web_$1.yaml"
}
web160="$(web_scene 160 0.05)"
web40="$(web_scene 40 0.2)"
# name | scene | overrides
cases=(
  "seulex N=160, 0.05 s from the straight web|$web160|numerics.integrator=seulex"
  "richardson_euler N=160, 10 ms|$web160|numerics.integrator=richardson_euler time.end_s=0.01"
  "gbs N=40, 0.2 s|$web40|numerics.integrator=gbs"
  "seulex N=40, 5 s of Fig 13 at 1600 m/min, rtol 1e-5|scenes/modulus_drop_1600.yaml|numerics.integrator=seulex numerics.rtol=1e-5 time.end_s=5"
)
printf '| case | generic x86-64 s | -march=native s | ratio (median) |\n| --- | --- | --- | --- |\n'
for c in "${cases[@]}"; do
  IFS='|' read -r name scene sets <<<"$c"
  args=()
  for s in $sets; do args+=(--set "$s"); done
  gen=() nat=()
  for ((r = 0; r < rounds; r++)); do
    for b in build build-native; do
      dir="$out/$b-$r"
      taskset -c 1 "$b/opendraw" run "$scene" --out "$dir" --no-render --quiet "${args[@]}"
      w="$(sed -n 's/.*"wall_s": *\([0-9.e+-]*\).*/\1/p' "$dir/summary.json")"
      if [ "$b" = build-native ]; then nat+=("$w"); else gen+=("$w"); fi
    done
  done
  # The median of the per-round ratios, by awk (nothing beyond the build's packages).
  ratio="$(paste -d' ' <(printf '%s\n' "${gen[@]}") <(printf '%s\n' "${nat[@]}") | awk '{print $1 / $2}' | sort -g |
    awk '{r[NR] = $1} END {print (NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2)}')"
  printf '| %s | %s | %s | %.2f |\n' "$name" "$(printf '%.3f ' "${gen[@]}")" "$(printf '%.3f ' "${nat[@]}")" "$ratio"
done
