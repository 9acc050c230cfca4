#!/usr/bin/env bash
# Builds everything with ASan and UBSan (clang, build-fuzz/) and runs a test label there:
#   bash scripts/sanitize.sh          the fast label (what .ci/run does)
#   bash scripts/sanitize.sh medium   another label
# A sanitizer report fails its test. Leak checking is off for the suite: the OpenGL driver
# (llvmpipe) keeps allocations until exit; the fuzz targets, which load no driver, check leaks.
# The new/free mismatch check is off too: llvmpipe's LLVM 15 frees a JIT'd shader's memory buffer
# (allocated with operator new) with free() when it evicts the shader (llvm::MCJIT::~MCJIT, seen
# under a movie of many frames), a report inside the driver that no code here can change.
set -euo pipefail
cd "$(dirname "$0")/.."
label=${1:-fast}
bash scripts/install-deps.sh --fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOPENDRAW_FUZZ=ON >/dev/null
cmake --build build-fuzz -j "$(nproc)"
ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-fuzz --output-on-failure -j 2 --timeout 1800 -L "$label"
