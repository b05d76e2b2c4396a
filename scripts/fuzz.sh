#!/usr/bin/env bash
# Bounded libFuzzer run of the scenario, primitive library, plan, gait, trace and map readers (ASan + UBSan + libFuzzer, clang).
#   [BUILD_DIR=DIR] scripts/fuzz.sh [SECONDS]   total budget, split between the targets (default 60)
# Seeds come from tests/data and scenarios/; a crash, leak or sanitizer report fails the run and leaves
# the reproducer in fuzz-out/ (add it to tests/data/fuzz/ as a regression file).
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:-60}
# The sanitizer build (scripts/build-sanitized.sh) holds the targets when it was made; otherwise a clang build of
# the readers' libraries only (instrumented for coverage: fuzz/CMakeLists.txt) goes into build-fuzz.
build=${BUILD_DIR:-}
if [ -z "$build" ]; then
  if grep -qs 'TENSEGRONE_FUZZ:BOOL=ON' build-asan/CMakeCache.txt; then build=build-asan; else build=build-fuzz; fi
fi
if ! grep -qs 'TENSEGRONE_FUZZ:BOOL=ON' "$build/CMakeCache.txt"; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DTENSEGRONE_FUZZ=ON -DTENSEGRONE_SANITIZE=ON \
    -DTENSEGRONE_TESTS=OFF -DTENSEGRONE_BENCH=OFF -DTENSEGRONE_PYTHON=OFF >"$build.configure.log" 2>&1 \
    || { cat "$build.configure.log"; exit 1; }
fi
cmake --build "$build" -j"${JOBS:-2}" --target fuzz_scenario_reader fuzz_primitives_reader fuzz_plan_reader \
  fuzz_sim_readers fuzz_map_readers
mkdir -p fuzz-out
run() {
  local target=$1 seconds=$2; shift 2
  local corpus; corpus=$(mktemp -d)
  for src in "$@"; do [ -e "$src" ] && find "$src" -type f -size -64k -exec cp -t "$corpus" {} + 2>/dev/null || true; done
  echo "fuzz: $target for ${seconds}s from $(ls "$corpus" | wc -l) seeds"
  ASAN_OPTIONS=detect_leaks=1 "$build/bin/$target" "$corpus" -max_total_time="$seconds" -max_len=65536 \
    -rss_limit_mb=4096 -timeout=10 -artifact_prefix=fuzz-out/"$target"- -print_final_stats=1 2>fuzz-out/"$target".log \
    || { tail -n 60 fuzz-out/"$target".log; echo "fuzz: $target FAILED (reproducer in fuzz-out/)"; rm -rf "$corpus"; return 1; }
  grep -E "stat::number_of_executed_units|Done" fuzz-out/"$target".log | tail -n 2 || true
  rm -rf "$corpus"
}
fifth=$(( budget / 5 ))
run fuzz_scenario_reader "$fifth" tests/data/good tests/data/bad tests/data/fuzz scenarios
run fuzz_primitives_reader "$fifth" tests/data/primitives tests/data/fuzz
run fuzz_plan_reader "$fifth" tests/data/viz tests/data/plans tests/data/fuzz
run fuzz_sim_readers "$fifth" tests/data/sim tests/data/fuzz
run fuzz_map_readers "$(( budget - 4 * fifth ))" tests/data/maps tests/data/fuzz
echo "fuzz: 5 passed, 0 failed"
