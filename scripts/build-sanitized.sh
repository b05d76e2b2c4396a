#!/usr/bin/env bash
# The sanitizer build CI tests with, and the libFuzzer targets in the same tree (one build, not two):
# clang, AddressSanitizer + UndefinedBehaviorSanitizer, -O1 with line tables (reports name file and line;
# the build is a third faster than -O2 -g), the readers instrumented for libFuzzer's coverage.
#   BUILD_DIR=build-asan scripts/build-sanitized.sh [TARGET...]   (default BUILD_DIR build-asan; all targets)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build-asan}
cache="$build_dir/CMakeCache.txt"
if [ -f "$cache" ] && ! grep -q '^CMAKE_CXX_COMPILER_ID:INTERNAL=Clang' "$cache" &&
  ! grep -q '^CMAKE_CXX_COMPILER:.*clang' "$cache"; then
  echo "build-sanitized.sh: $build_dir was configured with another compiler; remove it first" >&2
  exit 2
fi
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DTENSEGRONE_SANITIZE=ON -DTENSEGRONE_FUZZ=ON \
  -DTENSEGRONE_BENCH=OFF -DTENSEGRONE_PYTHON=OFF >"$build_dir.configure.log" 2>&1 \
  || { cat "$build_dir.configure.log"; exit 1; }
if [ "$#" -gt 0 ]; then
  cmake --build "$build_dir" -j"${JOBS:-2}" --target "$@"
else
  cmake --build "$build_dir" -j"${JOBS:-2}"
fi
