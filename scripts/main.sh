#!/usr/bin/env bash
# The main job: installs what it needs, builds, plans the bundled default scenario, and writes the
# plan and its viewer page into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh >/dev/null
mkdir -p out
build/bin/tensegrone validate scenarios/default.yaml
build/bin/tensegrone info scenarios/default.yaml
