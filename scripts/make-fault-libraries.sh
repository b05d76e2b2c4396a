#!/usr/bin/env bash
# The damaged bodies' libraries the closed-loop executive switches to (docs/execute.md, A damaged
# body's library): one `tensegrone calibrate --faults cable_break:C` per cable C = 0..23 (docs/
# tensegrity.md's numbering), written as DIR/cable_break-C.json. The libraries depend on the robot
# and its gait table only (calibration rolls on flat ground), so one DIR serves every scenario of
# that robot. Files already in DIR are kept. Usage:
#   scripts/make-fault-libraries.sh BUILD_DIR SCENARIO GAIT DIR [SAMPLES]
# Environment: CABLES = the cables (default 0..23), KINDS = cable_break and/or cable_stuck
# (default cable_break). SAMPLES per roll default 3 (a roll is kept only when every sample landed).
set -euo pipefail
build=${1:?build dir}; scenario=${2:?scenario}; gait=${3:?gait table}; dir=${4:?output dir}
samples=${5:-3}
cli="$build/bin/tensegrone"
mkdir -p "$dir"
for kind in ${KINDS:-cable_break}; do
  for cable in ${CABLES:-$(seq 0 23)}; do
    lib="$dir/$kind-$cable.json"
    [ -f "$lib" ] && continue
    "$cli" calibrate "$scenario" --gait "$gait" --faults "$kind:$cable" --samples "$samples" \
      -o "$lib" >/dev/null
  done
done
