#!/usr/bin/env bash
# Builds and runs every test: unit and end-to-end tests (ctest), then the install/consumer test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --viewer
# OMPL peers are benchmarks, built with --peers; TENSEGRONE_PCH=ON|OFF sets precompiled headers (CI: ON).
scripts/build.sh -DTENSEGRONE_PEERS=OFF ${TENSEGRONE_PCH:+-DTENSEGRONE_PCH=$TENSEGRONE_PCH}
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j2 --timeout 600
# The Python package's pytest run is one of those tests (python/CMakeLists.txt): never silently absent.
ctest --test-dir "${BUILD_DIR:-build}" -N -L python | grep -q "Total Tests: [1-9]" \
  || { echo "test.sh: the Python tests (label python) are not registered" >&2; exit 1; }
scripts/test-consumer.sh
