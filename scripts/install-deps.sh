#!/usr/bin/env bash
# Installs opendraw's build and test dependencies from Debian packages (idempotent).
# Used by the README's commands and by .ci/run, so a fresh Debian 12 machine needs nothing else.
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libyaml-cpp-dev
          libgtest-dev libgmock-dev libpng-dev libosmesa6-dev libglm-dev libavcodec-dev
          libavformat-dev libavutil-dev libswscale-dev libfreetype-dev libcairo2-dev fonts-dejavu-core ffmpeg)
for option in "$@"; do
  case "$option" in
    # What the benchmarks need beyond the main build: Boost odeint and SUNDIALS CVODE for the peers.
    --bench) packages+=(libboost-dev libsundials-dev) ;;
    # clang and its libFuzzer and sanitizer runtimes (scripts/fuzz.sh, scripts/sanitize.sh).
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    # A one-node Slurm for the slurm label (tests/slurm/), and python3 for its free ports.
    --slurm) packages+=(slurm-wlm munge python3) ;;
    *) echo "usage: bash scripts/install-deps.sh [--bench] [--fuzz] [--slurm]" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "opendraw: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
