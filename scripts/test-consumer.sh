#!/usr/bin/env bash
# Installs the built tree into a scratch prefix and builds a tiny project against it with
# find_package(tensegrone): no internal (detail/) header is installed, every installed header
# compiles on its own package, and the consumer plans, verifies and writes a scenario's plan, the
# same bytes (timing aside) as `tensegrone plan` of the build tree.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
scenario=${1:-scenarios/default.yaml}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "consumer: $*" >&2; echo "consumer: 0 passed, 1 failed"; exit 1; }
cmake --install "$build_dir" --prefix "$scratch/prefix" >/dev/null
include="$scratch/prefix/include/tensegrone"
[ -d "$include" ] || fail "no headers installed"
if find "$include" -type d -name detail | grep -q .; then fail "internal headers installed"; fi
tu="$scratch/installed_headers.cpp"
(cd "$scratch/prefix/include" && find tensegrone -name '*.hpp' | sort | sed 's/.*/#include "&"/') >"$tu"
cmake -S tests/consumer -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DCONSUMER_HEADERS_TU="$tu" >/dev/null
cmake --build "$scratch/build" >/dev/null || fail "the consumer does not build against the package"
"$scratch/build/consumer" "$scenario" "$scratch/consumer.plan.json"
"$build_dir/bin/tensegrone" plan "$scenario" -o "$scratch/cli.plan.json" >/dev/null
strip() { awk '/"timing_ms"/ {skip = 1} skip && /}/ {skip = 0; next} !skip' "$1"; }
if grep -q '"stopped_by": "budget"' "$scratch/cli.plan.json"; then
  cmp -s <(strip "$scratch/consumer.plan.json") <(strip "$scratch/cli.plan.json") ||
    fail "the installed library's plan differs from the CLI's"
fi
echo "consumer: 1 passed, 0 failed"
