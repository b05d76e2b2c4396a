#!/usr/bin/env bash
# Builds and runs every test: unit and end-to-end tests (ctest), then the install/consumer test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --viewer
scripts/build.sh -DTENSEGRONE_PEERS=OFF  # OMPL peers are benchmarks, built with --peers
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j2 --timeout 600
scripts/test-consumer.sh
