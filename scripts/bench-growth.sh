#!/usr/bin/env bash
# Growth benchmark (docs/benchmarks.md, Growth): how planning time after the world build grows
#  (1) with the straight-line trip length on one fixed world (scale-10000 seed 1, city density), and
#  (2) with the world's size at a fixed trip length (~50 m: scale-100, scale-1000, scale-10000, site).
# Start and goal are redrawn (seeded) on free ground in copies of the generated scenarios; the wall-clock
# nets are raised so that the draw budgets end every stage (plans do not depend on the load).
# Per plan: the plan file's timing_ms (wall; world apart) and the process's CPU (user + sys); the CPU
# after the world is the process CPU minus that of a ~1 m trip on the same world (parse + world build).
# Prints a table and the least-squares log-log slopes.
# Usage: scripts/bench-growth.sh BUILD OUT [PAIRS]   (PAIRS start/goal pairs per point, default 2)
set -euo pipefail
BUILD=${1:?usage: bench-growth.sh BUILD OUT [PAIRS]}
OUT=${2:?usage: bench-growth.sh BUILD OUT [PAIRS]}
PAIRS=${3:-2}
BIN="$BUILD/bin/tensegrone"
[[ -x "$BIN" ]] || { echo "bench-growth.sh: no $BIN" >&2; exit 2; }
mkdir -p "$OUT"
LENGTHS="25 50 100 200 400"
WORLDS="scale-100 scale-1000 scale-10000 site"
FIXED=50

for w in $WORLDS; do
  [[ -f "$OUT/$w.yaml" ]] || nice -n 10 "$BIN" generate "$w" --seed 1 -o "$OUT/$w.yaml" >/dev/null
done

# Writes OUT/cases.txt: "series world length pair scenario" and the scenario copies.
python3 - "$OUT" "$PAIRS" "$LENGTHS" "$WORLDS" "$FIXED" <<'PY'
import math, random, re, sys
out, pairs, lengths, worlds, fixed = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(), sys.argv[4].split(), float(sys.argv[5])
num = r"-?[0-9.]+(?:e-?[0-9]+)?"
CLEAR = 2.0   # free ground: this far (m) beyond every obstacle's bounding circle
CELL = 10.0

def load(name):
    text = open(f"{out}/{name}.yaml").read()
    b = re.search(rf"bounds: \{{min: \[({num}), ({num}), {num}\], max: \[({num}), ({num}), {num}\]\}}", text)
    lo, hi = (float(b.group(1)), float(b.group(2))), (float(b.group(3)), float(b.group(4)))
    circles = []
    for line in text.splitlines():
        m = re.search(rf"center: \[({num}), ({num}), {num}\], size: \[({num}), ({num}), {num}\]", line)
        if m:
            x, y, sx, sy = map(float, m.groups())
            circles.append((x, y, 0.5 * math.hypot(sx, sy)))
            continue
        m = re.search(r"polygon: \[(.*?)\]\], z", line)
        if m:
            pts = [tuple(map(float, p.split(","))) for p in re.findall(rf"\[({num}, {num})\]", m.group(1) + "]")]
            cx = sum(p[0] for p in pts) / len(pts); cy = sum(p[1] for p in pts) / len(pts)
            circles.append((cx, cy, max(math.hypot(p[0] - cx, p[1] - cy) for p in pts)))
            continue
        m = re.search(rf"type: cylinder.*center: \[({num}), ({num})", line)
        if m:
            r = re.search(rf"radius: ({num})", line)
            circles.append((float(m.group(1)), float(m.group(2)), float(r.group(1)) if r else 1.0))
    grid = {}
    for c in circles:
        r = c[2] + CLEAR
        for i in range(int((c[0] - r) // CELL), int((c[0] + r) // CELL) + 1):
            for j in range(int((c[1] - r) // CELL), int((c[1] + r) // CELL) + 1):
                grid.setdefault((i, j), []).append(c)
    return text, lo, hi, grid

def free(p, lo, hi, grid):
    if not (lo[0] + 3 <= p[0] <= hi[0] - 3 and lo[1] + 3 <= p[1] <= hi[1] - 3):
        return False
    for c in grid.get((int(p[0] // CELL), int(p[1] // CELL)), []):
        if math.hypot(p[0] - c[0], p[1] - c[1]) < c[2] + CLEAR:
            return False
    return True

def trip(rng, lo, hi, grid, length):
    while True:
        s = (rng.uniform(lo[0], hi[0]), rng.uniform(lo[1], hi[1]))
        if not free(s, lo, hi, grid):
            continue
        for _ in range(50):
            a = rng.uniform(0, 2 * math.pi)
            g = (s[0] + length * math.cos(a), s[1] + length * math.sin(a))
            if free(g, lo, hi, grid):
                return s, g

def write(text, name, s, g, path):
    t = re.sub(rf"^start: \{{position: \[{num}, {num}\]", f"start: {{position: [{s[0]:.2f}, {s[1]:.2f}]", text, count=1, flags=re.M)
    t = re.sub(rf"^goal: \{{position: \[{num}, {num}\]", f"goal: {{position: [{g[0]:.2f}, {g[1]:.2f}]", t, count=1, flags=re.M)
    t = re.sub(r"^  time_limit_s: .*$", "  time_limit_s: 120", t, count=1, flags=re.M)
    t = re.sub(r"max_time_s: [0-9.]+", "max_time_s: 60", t, count=1)
    t = re.sub(r"^name: (.*)$", rf"name: \1-growth", t, count=1, flags=re.M)
    assert t.count(f"[{s[0]:.2f}, {s[1]:.2f}]") >= 1 and "time_limit_s: 120" in t
    open(path, "w").write("# bench-growth.sh: start and goal redrawn on free ground\n" + t)

cases = []
worlds_needed = set(worlds)
data = {w: load(w) for w in worlds_needed}
for series, items in (("length", [("scale-10000", float(L)) for L in lengths]),
                      ("size", [(w, fixed) for w in worlds])):
    for w, L in items:
        text, lo, hi, grid = data[w]
        rng = random.Random(f"{series}-{w}-{L}")
        for k in range(1, pairs + 1):
            s, g = trip(rng, lo, hi, grid, L)
            path = f"{out}/{series}-{w}-{int(L)}-{k}.yaml"
            write(text, w, s, g, path)
            cases.append(f"{series} {w} {int(L)} {k} {path}")
for w in worlds:  # the baseline: parse + world build + a ~1 m trip
    text, lo, hi, grid = data[w]
    s, g = trip(random.Random(f"base-{w}"), lo, hi, grid, 1.0)
    path = f"{out}/base-{w}-1-1.yaml"
    write(text, w, s, g, path)
    cases.append(f"base {w} 1 1 {path}")
open(f"{out}/cases.txt", "w").write("\n".join(cases) + "\n")
PY

RESULTS="$OUT/results.txt"
: >"$RESULTS"
while read -r series world length pair scen; do
  plan="${scen%.yaml}.plan.json"
  # %U %S: the process's user and system CPU seconds.
  if /usr/bin/time -f '%U %S %M' -o "$plan.time" nice -n 10 "$BIN" plan "$scen" -o "$plan" --seed "$pair" \
      >"$plan.log" 2>&1; then
    status=ok
  else
    status=failed
  fi
  echo "$series $world $length $pair $status $plan" >>"$RESULTS"
  echo "$series $world L=$length pair $pair: $status" >&2
done <"$OUT/cases.txt"

python3 - "$RESULTS" <<'PY' | tee "$OUT/growth.md"
import json, math, statistics, sys
rows = []
for line in open(sys.argv[1]):
    series, world, length, pair, status, plan = line.split()
    cpu = sum(float(x) for x in open(plan + ".time").read().split()[-3:-1]) * 1000
    rss = int(open(plan + ".time").read().split()[-1]) / 1024
    t, stop, rolls, flights = {}, "-", 0, 0
    if status == "ok":
        d = json.load(open(plan))
        t, stop = d["timing_ms"], d.get("stopped_by", "-")
        rolls = sum(len(s.get("steps", [])) for s in d["segments"] if s.get("mode") == "roll")
        flights = sum(s.get("mode") == "fly" for s in d["segments"])
    rows.append(dict(series=series, world=world, L=float(length), pair=pair, ok=status == "ok", cpu=cpu, rss=rss,
                     world_ms=t.get("world", float("nan")), plan_ms=t.get("total", float("nan")) - t.get("world", 0.0),
                     stop=stop, roadmap=t.get("roadmap", float("nan")), rolling=t.get("rolling", float("nan")),
                     aerial=t.get("aerial", float("nan")), rolls=rolls, flights=flights))
base = {r["world"]: r["cpu"] for r in rows if r["series"] == "base"}
nobs = {"scale-100": 100, "scale-1000": 1000, "scale-10000": 10000, "site": 50000}
area = {"scale-100": 73.03**2, "scale-1000": 230.9**2, "scale-10000": 730.3**2, "site": 2000.0**2}
print("| series | world | obstacles | trip m | pair | solved | stopped_by | rolls / flights | world ms (wall) | plan ms after world (wall) | roadmap / rolling / aerial ms (wall) | process CPU ms | CPU ms after world (process - base) | peak RSS MiB |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    r["cpu_after"] = r["cpu"] - base.get(r["world"], 0.0) if r["series"] != "base" else float("nan")
    print(f"| {r['series']} | {r['world']} | {nobs[r['world']]} | {r['L']:.0f} | {r['pair']} | {'yes' if r['ok'] else 'no'} | {r['stop']} | {r['rolls']} / {r['flights']} | "
          f"{r['world_ms']:.1f} | {r['plan_ms']:.1f} | {r['roadmap']:.1f} / {r['rolling']:.1f} / {r['aerial']:.1f} | {r['cpu']:.0f} | {r['cpu_after']:.0f} | {r['rss']:.0f} |")

def fit(xs, ys):
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0 and math.isfinite(y)]
    if len(pts) < 2:
        return float("nan")
    mx = statistics.fmean(p[0] for p in pts); my = statistics.fmean(p[1] for p in pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else float("nan")

print()
for series, key, xname in (("length", "L", "trip length"), ("size", "world", "world size")):
    sel = [r for r in rows if r["series"] == series and r["ok"]]
    xs = [r["L"] if key == "L" else nobs[r["world"]] for r in sel]
    xa = [r["L"] if key == "L" else area[r["world"]] for r in sel]
    line = f"- {xname}: log-log slope of plan ms after world (wall) {fit(xs, [r['plan_ms'] for r in sel]):.3f}, " \
           f"of CPU ms after world {fit(xs, [r['cpu_after'] for r in sel]):.3f}"
    if key != "L":
        line += f" (x = obstacle count; against the area: wall {fit(xa, [r['plan_ms'] for r in sel]):.3f}, CPU {fit(xa, [r['cpu_after'] for r in sel]):.3f})"
    med = {}
    for r in sel:
        med.setdefault(r[key], []).append((r["plan_ms"], r["cpu_after"]))
    mx = [k if key == "L" else nobs[k] for k in med]
    line += f"; on the medians per point: wall {fit(mx, [statistics.median(a for a, _ in v) for v in med.values()]):.3f}, " \
            f"CPU {fit(mx, [statistics.median(b for _, b in v) for v in med.values()]):.3f}"
    print(line + f"; {len(sel)} of {sum(r['series'] == series for r in rows)} plans solved")
    for k, v in med.items():
        print(f"  - {k}: median plan ms (wall) {statistics.median(a for a, _ in v):.1f}, CPU after world {statistics.median(b for _, b in v):.0f}")
PY
