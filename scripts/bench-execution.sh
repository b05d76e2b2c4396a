#!/usr/bin/env bash
# Execution benchmark (docs/benchmarks.md, Execution): for each suite seed, plan with the geometric
# primitive library and with two sim-calibrated ones (calibrated nominally, one sample a roll; and
# under --perturb default, SAMPLES a roll), then execute each plan open loop in the simulator,
# nominal (one run) and with --perturb default (RUNS runs). Prints a markdown table.
# Files already in OUT_DIR are kept (delete them to measure again). Usage:
#   scripts/bench-execution.sh BUILD_DIR OUT_DIR [RUNS] [SAMPLES] [SUITE:SEED ...]   (RUNS 0: nominal only)
set -euo pipefail
build=${1:?build dir}; out=${2:?output dir}; runs=${3:-3}; samples=${4:-5}; shift 4 || shift $#
cases=("$@"); [ ${#cases[@]} -gt 0 ] || cases=(city:1 city:2 forest:1 forest:2 wall:1 wall:2)
cli="$build/bin/tensegrone"
mkdir -p "$out"
first=${cases[0]}; base0="$out/${first%%:*}-${first##*:}"
[ -f "$base0.yaml" ] || "$cli" generate "${first%%:*}" --seed "${first##*:}" -o "$base0.yaml" >/dev/null
# One gait table and one calibrated library serve every case: the suites share the robot.
[ -f "$out/gait.json" ] || "$cli" gait "$base0.yaml" -o "$out/gait.json" >/dev/null
[ -f "$out/calibrated.json" ] || "$cli" calibrate "$base0.yaml" --gait "$out/gait.json" \
  --samples "$samples" --perturb default -o "$out/calibrated.json" >/dev/null
[ -f "$out/calibrated-nominal.json" ] || "$cli" calibrate "$base0.yaml" --gait "$out/gait.json" \
  --samples 1 -o "$out/calibrated-nominal.json" >/dev/null
for c in "${cases[@]}"; do
  suite=${c%%:*}; seed=${c##*:}; base="$out/$suite-$seed"
  [ -f "$base.yaml" ] || "$cli" generate "$suite" --seed "$seed" -o "$base.yaml" >/dev/null
  # The same scenario planned with each calibrated library (its path is relative to the scenario).
  sed 's/^\(    primitives: \).*/\1"calibrated.json"/' "$base.yaml" >"$base.cal.yaml"
  sed 's/^\(    primitives: \).*/\1"calibrated-nominal.json"/' "$base.yaml" >"$base.nom.yaml"
  for lib in geo nom cal; do
    scen="$base.yaml"; [ "$lib" != geo ] && scen="$base.$lib.yaml"
    [ -f "$base.$lib.plan.json" ] || "$cli" plan "$scen" -o "$base.$lib.plan.json" >/dev/null || true
    [ -f "$base.$lib.plan.json" ] || continue  # no plan: the row says so
    [ -f "$base.$lib.nominal.json" ] || "$cli" simulate "$scen" "$base.$lib.plan.json" \
      --gait "$out/gait.json" -o "$base.$lib.nominal.json" >/dev/null
    [ "$runs" -gt 0 ] || continue  # RUNS=0: nominal runs only
    [ -f "$base.$lib.perturbed.json" ] || "$cli" simulate "$scen" "$base.$lib.plan.json" \
      --gait "$out/gait.json" --runs "$runs" --perturb default -o "$base.$lib.perturbed.json" >/dev/null
  done
done
python3 - "$out" "$runs" "${cases[@]}" <<'PY'
import json, math, os, sys
def q(v, p):
    v = sorted(v)
    if not v: return float("nan")
    r = (len(v) - 1) * p; i = int(r)
    return v[i] + (v[min(i + 1, len(v) - 1)] - v[i]) * (r - i)
def wrap(a): return (a + 180.0) % 360.0 - 180.0
def per_roll(runs):
    """Each roll's own error: its measured move against its planned move turned by the yaw error
    it started with (consecutive steps of one segment), so drift from earlier rolls is left out."""
    de, dy = [], []
    for r in runs:
        rolls = r["rolls"]
        for a, b in zip(rolls, rolls[1:]):
            if b["segment"] != a["segment"] or b["step"] != a["step"] + 1: continue
            if b["measured"]["face"] != b["planned"]["face"]: continue
            pa, pb, ma, mb = a["planned"], b["planned"], a["measured"], b["measured"]
            t = math.radians(ma["yaw_deg"] - pa["yaw_deg"])
            px, py = pb["center"][0] - pa["center"][0], pb["center"][1] - pa["center"][1]
            ex = math.cos(t) * px - math.sin(t) * py - (mb["center"][0] - ma["center"][0])
            ey = math.sin(t) * px + math.cos(t) * py - (mb["center"][1] - ma["center"][1])
            de.append(math.hypot(ex, ey))
            dy.append(abs(wrap((mb["yaw_deg"] - ma["yaw_deg"]) - (pb["yaw_deg"] - pa["yaw_deg"]))))
    return de, dy
def drift(runs):
    """10 x how far the last roll measured ended from where the plan has it, per m rolled: the
    open-loop drift, apart from where the plan ends against the goal and where a run stopped."""
    v = []
    for r in runs:
        if not r["rolls"] or r["rolled_m"] <= 0: continue
        p, m = r["rolls"][-1]["planned"], r["rolls"][-1]["measured"]
        v.append(10 * math.dist(p["center"][:2], m["center"][:2]) / r["rolled_m"])
    return v
out, runs, cases = sys.argv[1], sys.argv[2], sys.argv[3:]
print("| case | library | perturb | success | end error m (median) | error per 10 m rolled m (median) "
      "| drift per 10 m rolled m (median) | centre error m along the plan (median / p95) | yaw error ° along the plan (median / p95) "
      "| per-roll centre error m (median / p95) | per-roll yaw error ° (median / p95) | rolls made / run "
      "| steps / s |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for c in cases:
    base = f"{out}/{c.replace(':', '-')}"
    for lib, name in (("geo", "geometric"), ("nom", "sim-calibrated nominal"),
                      ("cal", "sim-calibrated perturbed")):
        for mode, pert in (("nominal", "none"), ("perturbed", "default")):
            f = f"{base}.{lib}.{mode}.json"
            if not os.path.exists(f):
                why = "not run" if os.path.exists(f"{base}.{lib}.plan.json") else "no plan"
                print(f"| {c} | {name} | {pert} | {why} | | | | | | | | | |")
                continue
            t = json.load(open(f))
            s, rs = t["summary"], t["runs"]
            ok = sum(r["verdict"] == "reached" for r in rs)
            made = sum(len(r["rolls"]) for r in rs) / len(rs)
            de, dy = per_roll(rs)
            print(f"| {c} | {name} | {pert} | {ok}/{len(rs)} | {s['end_error_m']['median']:.2f} | "
                  f"{s['error_per_10m_rolled_m']['median']:.2f} | {q(drift(rs), .5):.3f} | "
                  f"{s['roll_center_error_m']['median']:.3f} / {s['roll_center_error_m']['p95']:.3f} | "
                  f"{s['roll_yaw_error_deg']['median']:.1f} / {s['roll_yaw_error_deg']['p95']:.1f} | "
                  f"{q(de, .5):.3f} / {q(de, .95):.3f} | {q(dy, .5):.1f} / {q(dy, .95):.1f} | "
                  f"{made:.0f} | {t['timing']['steps_per_s']:,.0f} |")
PY
