#!/usr/bin/env bash
# Closed-loop benchmark (docs/benchmarks.md, Closed loop): for each suite seed, plan, then simulate
# open and closed loop with --perturb default, RUNS runs each; then one broken cable and unknown
# obstacles on the planned path. Prints a markdown table per part. The gait table is searched once
# per robot (the scenario's robot block) and reused; files already in OUT_DIR are reused. Usage:
#   scripts/bench-closed-loop.sh BUILD_DIR OUT_DIR [RUNS] [SUITE:SEED ...]
# Environment: MODES = the parts to run (default "open closed cable unknown"), CABLE = the broken
# cable (default 0).
set -euo pipefail
build=${1:?build dir}; out=${2:?output dir}; runs=${3:-3}; shift 3 || shift $#
cases=("$@"); [ ${#cases[@]} -gt 0 ] || cases=(forest:1 city:1)
cli="$build/bin/tensegrone"
modes=(${MODES:-open closed cable unknown})
mkdir -p "$out"
want() { [[ " ${modes[*]} " == *" $1 "* ]]; }
for c in "${cases[@]}"; do
  suite=${c%%:*}; seed=${c##*:}; base="$out/$suite-$seed"
  [ -f "$base.yaml" ] || "$cli" generate "$suite" --seed "$seed" -o "$base.yaml" >/dev/null
  [ -f "$base.plan.json" ] || "$cli" plan "$base.yaml" -o "$base.plan.json" >/dev/null
  robot=$(sed -n '/^robot:/,/^[a-z]/p' "$base.yaml" | sha256sum | cut -c1-12)
  gait="$out/gait-$robot.json"
  [ -f "$gait" ] || "$cli" gait "$base.yaml" -o "$gait" >/dev/null
  common=("$base.yaml" "$base.plan.json" --gait "$gait" --runs "$runs" --perturb default)
  if want open; then "$cli" simulate "${common[@]}" -o "$base.open.json" >/dev/null; fi
  if want closed; then "$cli" simulate "${common[@]}" --closed-loop -o "$base.closed.json" >/dev/null; fi
  if want cable; then
    "$cli" simulate "${common[@]}" --closed-loop --faults "cable_break:${CABLE:-0}@roll:2" \
      -o "$base.cable.json" >/dev/null
  fi
  want unknown || continue
  # Unknown obstacles: spheres on the planned rolling path (python3 picks the points).
  python3 - "$base.plan.json" "$base.unknown.yaml" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
steps = [s["center"] for g in plan["segments"] if g["mode"] == "roll" for s in g["steps"]]
picks = [steps[k] for k in (6, 10, 14) if k < len(steps)]  # early on the path: within reach
with open(sys.argv[2], "w") as f:
    f.write("obstacles:\n" if picks else "obstacles: []\n")
    for p in picks:
        f.write(f"  - {{type: sphere, center: [{p[0]:.3f}, {p[1]:.3f}, 0.3], radius: 0.3}}\n")
PY
  "$cli" simulate "${common[@]}" --closed-loop --unknown-obstacles "$base.unknown.yaml" \
    -o "$base.unknown.json" >/dev/null
done
python3 - "$out" "${modes[*]}" "${cases[@]}" <<'PY'
import json, os, statistics, sys
out, modes, cases = sys.argv[1], sys.argv[2].split(), sys.argv[3:]
def q(v, p):
    v = sorted(v)
    if not v: return 0.0
    r = (len(v) - 1) * p; i = int(r)
    return v[i] + (v[min(i + 1, len(v) - 1)] - v[i]) * (r - i)
print("| case | mode | success | rolls made / run | replans / run | planning ms median / p95 / max | end error median / max m | verdicts |")
print("|---|---|---|---|---|---|---|---|")
for c in cases:
    base = f"{out}/{c.replace(':', '-')}"
    for mode in modes:
        if not os.path.exists(f"{base}.{mode}.json"): continue
        t = json.load(open(f"{base}.{mode}.json"))
        runs = t["runs"]
        ok = sum(r["verdict"] == "reached" for r in runs)
        reps = [len(r.get("replans", [])) for r in runs]
        ms = [x for run in t["timing"].get("replan_ms", []) for x in run]  # measured: in timing
        err = [r["end_error_m"] for r in runs]
        made = statistics.mean(len(r["rolls"]) for r in runs)
        verdicts = ", ".join(sorted({f'{r["verdict"]} {sum(x["verdict"] == r["verdict"] for x in runs)}' for r in runs}))
        print(f"| {c} | {mode} | {ok}/{len(runs)} | {made:.1f} | {statistics.mean(reps):.1f} | "
              f"{q(ms, .5):.1f} / {q(ms, .95):.1f} / {max(ms) if ms else 0:.1f} | "
              f"{q(err, .5):.2f} / {max(err):.2f} | {verdicts} |")
PY
