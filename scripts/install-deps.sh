#!/usr/bin/env bash
# Installs the Debian 12 packages tensegrone builds, tests and benchmarks with.
# Idempotent and non-interactive; run as root (or with sudo available).
#   scripts/install-deps.sh            build + test dependencies
#   scripts/install-deps.sh --viewer   also Chromium (viewer end-to-end test)
# Node.js and npm (to bundle the viewer's three.js at build time) come from Debian only when npm is missing.
#   scripts/install-deps.sh --peers    also OMPL (peer benchmarks)
set -euo pipefail

packages=(build-essential cmake ninja-build pkg-config git
  libeigen3-dev libnanoflann-dev liblbfgspp-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libssl-dev
  libmujoco-dev liboctomap-dev libgtest-dev libgmock-dev libbenchmark-dev clang clang-format libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml python3-matplotlib  # python/: docs/python.md
  parallel)  # benchmark campaigns: docs/campaigns.md
for arg in "$@"; do
  case "$arg" in
    --viewer) packages+=(chromium) ;;
    --peers) packages+=(libompl-dev) ;;
    *) echo "install-deps.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done
if ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
