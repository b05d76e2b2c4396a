#!/usr/bin/env bash
# ThreadSanitizer on what threads share: builds the threaded Termination test with core's
# termination.cpp only (-fsanitize=thread) into BUILD_DIR (default build-tsan/) and runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${BUILD_DIR:-build-tsan}
mkdir -p "$out"
"${CXX:-c++}" -std=c++17 -O1 -g -fsanitize=thread -fno-omit-frame-pointer -Wall -Wextra -Wpedantic -Werror \
  -Isrc tests/core/termination_threads_test.cpp src/tensegrone/core/termination.cpp \
  -lgtest_main -lgtest -pthread -o "$out/termination_threads"
TSAN_OPTIONS="halt_on_error=1:exitcode=66:${TSAN_OPTIONS:-}" "$out/termination_threads"
