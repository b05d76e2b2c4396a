#!/usr/bin/env bash
# The sanitizer build CI tests with: AddressSanitizer + UndefinedBehaviorSanitizer, clang at -O1 with line
# tables (reports name file and line; about 2/3 of gcc's CPU at the same level, docs/benchmarks.md). The same
# tree holds the libFuzzer targets (scripts/fuzz.sh runs them from it). Plans must match the Release build's
# (gcc) byte for byte: scripts/check-determinism.sh.
#   BUILD_DIR=build-asan scripts/build-sanitized.sh [TARGET...]   (default BUILD_DIR build-asan; all targets)
# TENSEGRONE_PCH=ON|OFF sets precompiled headers (CI: ON; without ccache only, CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build-asan}
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DTENSEGRONE_SANITIZE=ON -DTENSEGRONE_FUZZ=ON \
  -DTENSEGRONE_BENCH=OFF -DTENSEGRONE_PYTHON=OFF ${TENSEGRONE_PCH:+-DTENSEGRONE_PCH=$TENSEGRONE_PCH} \
  >"$build_dir.configure.log" 2>&1 \
  || { cat "$build_dir.configure.log"; exit 1; }
if [ "$#" -gt 0 ]; then
  cmake --build "$build_dir" -j"${JOBS:-2}" --target "$@"
else
  cmake --build "$build_dir" -j"${JOBS:-2}"
fi
