#!/usr/bin/env bash
# The main job: installs what it needs, builds, plans the bundled default scenario, verifies the plan,
# and writes the plan, its roadmap, its viewer page and a top-down SVG into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh >/dev/null
mkdir -p out
cli=build/bin/tensegrone
scenario=${1:-scenarios/default.yaml}
name=$(basename "$scenario" .yaml)
"$cli" plan "$scenario" -o "out/$name.plan.json" --roadmap "out/$name.roadmap.json"
"$cli" verify "$scenario" "out/$name.plan.json"
"$cli" view "$scenario" "out/$name.plan.json" --roadmap "out/$name.roadmap.json" -o "out/$name.html" --svg "out/$name.svg"
echo "open out/$name.html in a browser to see the plan"
