#!/usr/bin/env bash
# The sanitizer build CI tests with: AddressSanitizer + UndefinedBehaviorSanitizer at -O1 with line tables
# (reports name file and line; the build takes under half the CPU of -O2 -g). The compiler is the
# Release build's (gcc): plans must match the Release build byte for byte (scripts/check-determinism.sh), and
# a clang build draws some seeded values in another order today (arguments evaluated in another order).
#   BUILD_DIR=build-asan scripts/build-sanitized.sh [TARGET...]   (default BUILD_DIR build-asan; all targets)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build-asan}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DTENSEGRONE_SANITIZE=ON -DTENSEGRONE_BENCH=OFF -DTENSEGRONE_PYTHON=OFF >"$build_dir.configure.log" 2>&1 \
  || { cat "$build_dir.configure.log"; exit 1; }
if [ "$#" -gt 0 ]; then
  cmake --build "$build_dir" -j"${JOBS:-2}" --target "$@"
else
  cmake --build "$build_dir" -j"${JOBS:-2}"
fi
