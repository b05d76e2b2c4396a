#!/usr/bin/env bash
# Closed-loop benchmark (docs/benchmarks.md, Closed loop): for each suite seed, plan, then simulate
# open and closed loop with --perturb default, RUNS runs each; then one broken cable and unknown
# obstacles on the planned path. Prints a markdown table per part. The gait table is searched once
# per robot (the scenario's robot block) and reused; files already in OUT_DIR are reused. Usage:
#   scripts/bench-closed-loop.sh BUILD_DIR OUT_DIR [RUNS] [SUITE:SEED ...]
# Environment: MODES = the parts to run (default "open closed cable unknown"; "cable-oracle" also
# exists), CABLE = the broken cable (default 0), SPHERES = the unknown spheres' plan steps (default
# "6 10 14").
# cable-oracle: for each cable of CABLES (default 0..23) the damaged body is calibrated
# (scripts/make-fault-libraries.sh: calibrate --faults cable_break:C, CAL_SAMPLES samples per roll,
# default 3, once per robot, in OUT_DIR/faults-ROBOT/), the oracle plans the mission from the start
# with that library (the scenario's robot.tensegrity.primitives) and its plan runs closed loop in
# the damaged world (cable_break:C@t:0); the executive, not told, runs the intact plan with
# cable_break:C@roll:2 and --fault-libraries OUT_DIR/faults-ROBOT (EXEC_LIBRARIES=0: without, as
# before the executive could switch; its runs are then .exec-nolib.json). One row per cable.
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
  if want cable-oracle; then
    libs="$out/faults-$robot"
    CABLES="${CABLES:-$(seq 0 23)}" "$(dirname "$0")/make-fault-libraries.sh" "$build" \
      "$base.yaml" "$gait" "$libs" "${CAL_SAMPLES:-3}"
    if [ "${EXEC_LIBRARIES:-1}" = 0 ]; then exec_with=(); exec_out=exec-nolib; else
      exec_with=(--fault-libraries "$libs"); exec_out=exec; fi
    for cable in ${CABLES:-$(seq 0 23)}; do
      dmg="$base.cable-$cable"
      sed "s|primitives: \"geometric\"|primitives: \"faults-$robot/cable_break-$cable.json\"|" \
        "$base.yaml" >"$dmg.yaml"
      if [ ! -f "$dmg.oracle-plan.txt" ]; then
        if "$cli" plan "$dmg.yaml" -o "$dmg.oracle.plan.json" >"$dmg.oracle-plan.txt" 2>&1; then
          "$cli" simulate "$dmg.yaml" "$dmg.oracle.plan.json" --gait "$gait" --runs "$runs" \
            --perturb default --closed-loop --faults "cable_break:$cable@t:0" \
            -o "$dmg.oracle.json" >/dev/null 2>"$dmg.oracle.err" || true
        else
          rm -f "$dmg.oracle.plan.json"
        fi
      fi
      [ -f "$dmg.$exec_out.json" ] || "$cli" simulate "${common[@]}" --closed-loop \
        --faults "cable_break:$cable@roll:2" "${exec_with[@]}" -o "$dmg.$exec_out.json" \
        >/dev/null 2>"$dmg.$exec_out.err" || true
    done
  fi
  want unknown || continue
  # Unknown obstacles: spheres on the planned rolling path (python3 picks the points).
  python3 - "$base.plan.json" "$base.unknown.yaml" "${SPHERES:-6 10 14}" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
steps = [s["center"] for g in plan["segments"] if g["mode"] == "roll" for s in g["steps"]]
at = [int(k) for k in sys.argv[3].split()]
# Early on the path (within reach), but not on the body at the start: a sphere within 1 m of the
# start's centre (its radius, the body's bounding radius and a margin) would touch it at once.
picks = [steps[k] for k in at if k < len(steps)
         and ((steps[k][0] - steps[0][0]) ** 2 + (steps[k][1] - steps[0][1]) ** 2) ** 0.5 > 1.0]
with open(sys.argv[2], "w") as f:
    f.write("obstacles:\n" if picks else "obstacles: []\n")
    for p in picks:
        f.write(f"  - {{type: sphere, center: [{p[0]:.3f}, {p[1]:.3f}, 0.3], radius: 0.3}}\n")
PY
  "$cli" simulate "${common[@]}" --closed-loop --unknown-obstacles "$base.unknown.yaml" \
    -o "$base.unknown.json" >/dev/null
done
if want cable-oracle; then
  python3 - "$out" "${CABLES:-$(seq 0 23)}" "$( [ "${EXEC_LIBRARIES:-1}" = 0 ] && echo exec-nolib || echo exec)" "${cases[@]}" <<'PY'
import json, os, sys
out, cables, ex, cases = sys.argv[1], sys.argv[2].split(), sys.argv[3], sys.argv[4:]
print("| case | cable | lost rolls | oracle plan | oracle run | executive (not told) | rolls made | switch (suspects named; plan found) | executive's reasons |")
print("|---|---|---|---|---|---|---|---|---|")
told = reached = 0
for c in cases:
    base = f"{out}/{c.replace(':', '-')}"
    for cable in cables:
        dmg = f"{base}.cable-{cable}"
        if not os.path.exists(f"{dmg}.{ex}.json"): continue  # not run (yet)
        lib = [f"{d}/cable_break-{cable}.json" for d in os.listdir(out) if d.startswith("faults-")]
        lost = len(json.load(open(f"{out}/{lib[0]}")).get("lost", [])) if lib else -1
        found = os.path.exists(f"{dmg}.oracle.plan.json")
        if found:
            plan = json.load(open(f"{dmg}.oracle.plan.json"))
            lost_set = {(tuple(sorted(r["from"])), tuple(sorted(r["to"])))
                        for r in json.load(open(f"{out}/{lib[0]}")).get("lost", [])}
            used = 0
            for g in plan["segments"]:
                if g["mode"] != "roll": continue
                st = g["steps"]
                used += sum((tuple(sorted(a["face"])), tuple(sorted(b["face"]))) in lost_set
                            for a, b in zip(st, st[1:]))
            if os.path.exists(f"{dmg}.oracle.json"):
                o = json.load(open(f"{dmg}.oracle.json"))["runs"]
                orun = f'{sum(r["verdict"] == "reached" for r in o)}/{len(o)} reached'
            else:
                orun = "failed: " + open(f"{dmg}.oracle.err").read().strip()[:80]
            oplan = f'{sum(len(g["steps"]) - 1 for g in plan["segments"] if g["mode"] == "roll")} rolls' + (f", {used} lost used" if used else "")
        else:
            why = open(f"{dmg}.oracle-plan.txt").read().strip().splitlines()
            oplan, orun = "none: " + (why[-1][:80] if why else "?"), "–"
        e = json.load(open(f"{dmg}.{ex}.json"))["runs"]
        ok = sum(r["verdict"] == "reached" for r in e)
        if found:
            told += len(e); reached += ok
        reasons = "; ".join(sorted({r["verdict"] + (": " + r.get("reason", "")[:70] if r["verdict"] != "reached" else "") for r in e}))
        sw = []
        for r in e:
            for p in r.get("replans", []):
                if "single out" in p["why"]:
                    n = p["why"].split("single out ")[1].count(",") + 1
                    sw.append(f'after roll {p["why"].split("after roll ")[1].split(":")[0]}, {n} suspect{"s" if n > 1 else ""}, {"yes" if p["ok"] else "no"}')
        made = "/".join(str(len(r["rolls"])) for r in e)
        print(f"| {c} | {cable} | {lost} | {oplan} | {orun} | {ok}/{len(e)} reached | {made} | {'; '.join(sw) or '–'} | {reasons} |")
print(f"\nexecutive reached in {reached} of the {told} runs whose oracle found a plan")
PY
  modes=(${modes[@]/cable-oracle})
  [ ${#modes[@]} -gt 0 ] || exit 0
fi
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
