#!/usr/bin/env bash
# Plans in scanned maps against the analytic worlds they were scanned from (docs/benchmarks.md, Maps).
# Usage: scripts/bench-maps.sh BUILD_DIR OUT_DIR [FAMILIES] [SEEDS] [RESOLUTIONS]
#   defaults: "city forest wall plateau", "1 2 3", "0.1 0.2"
#   BENCH_MAPS_LARGE=1 adds the large map (optional, not run by CI): scale-1000 seed 1 raised to 20 m
#   (231 x 231 x 20 m), written as a .bt at 0.2 m by `scan --rasterize`, planned in the map alone.
# Per seed: generate the scenario, scan it (five views 1.5 m above the ground at the corners and the
# middle, and five a drone would take at three quarters of the bounds' height; 0.5 deg, 2 cm noise),
# then per resolution plan in the cloud alone (no obstacles listed; start and goal tops named
# `on: map`) and check the plan against the analytic truth with `verify --truth`. The analytic
# scenario's own plan gives the reference energy and planning time. Both plan with --time-limit 30
# (the map's world, built within the limit, takes seconds). Prints a Markdown table; the
# files stay in OUT_DIR.
set -euo pipefail
build=${1:?usage: bench-maps.sh BUILD_DIR OUT_DIR [FAMILIES] [SEEDS] [RESOLUTIONS]}
out=${2:?usage: bench-maps.sh BUILD_DIR OUT_DIR [FAMILIES] [SEEDS] [RESOLUTIONS]}
families=${3-city forest wall plateau}  # "" for none (the large map alone)
seeds=${4:-1 2 3}
resolutions=${5:-0.1 0.2}
bin=$build/bin/tensegrone
[ -x "$bin" ] || { echo "no $bin: build tensegrone_cli first" >&2; exit 2; }
mkdir -p "$out"

# Peak resident memory (MiB) and CPU seconds of a command, from GNU time.
timed() {
  local log=$1
  shift
  /usr/bin/time -f '%M %U %S' -o "$log.time" "$@" >"$log" 2>&1 || true
}

# A JSON field of a plan, by a Python expression on `p`.
field() { python3 -c "import json,sys; p=json.load(open(sys.argv[1])); print($2)" "$1" 2>/dev/null || echo "-"; }

echo "| seed | R m | points | map ms (load + occupancy + surfaces) | plan | truth | energy map / analytic | planning ms map / analytic (wall) | CPU s map / analytic | peak MiB map / analytic |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for fam in $families; do
  for seed in $seeds; do
    d=$out/$fam-$seed
    mkdir -p "$d"
    "$bin" generate "$fam" --seed "$seed" -o "$d/truth.yaml" >/dev/null
    read -r x0 y0 z0 x1 y1 z1 < <(python3 -c "
import re,sys
t=open(sys.argv[1]).read()
m=re.search(r'bounds: \{min: \[([^]]*)\], max: \[([^]]*)\]\}', t)
print(*(m.group(1).split(',') + m.group(2).split(',')))" "$d/truth.yaml")
    views=$(python3 -c "
import sys
x0,y0,z0,x1,y1,z1=map(float,sys.argv[1:])
g=z0+1.5; a=z0+0.75*(z1-z0)
pts=[(x0+2,y0+2,g),(x1-2,y0+2,g),(x0+2,y1-2,g),(x1-2,y1-2,g),((x0+x1)/2,(y0+y1)/2,g)]
pts+=[(x0+(x1-x0)*fx,y0+(y1-y0)*fy,a) for fx,fy in ((.25,.25),(.75,.25),(.25,.75),(.75,.75),(.5,.5))]
print(' '.join('--view %g,%g,%g'%p for p in pts))" "$x0" "$y0" "$z0" "$x1" "$y1" "$z1")
    if [ ! -s "$d/scan.pcd" ]; then  # a cloud already there is reused (the scan is seeded)
      # shellcheck disable=SC2086
      "$bin" scan "$d/truth.yaml" $views --step-deg 0.5 --noise 0.02 --cloud "$d/scan.pcd" \
        >"$d/scan.log" 2>&1
    fi
    points=$(sed -n 's/^scan: \([0-9]*\) points.*/\1/p' "$d/scan.log")
    origins=$(sed -n 's/^sensor_origins: \[\(.*\)\]$/\1/p' "$d/scan.log")  # the views that saw
    timed "$d/analytic.log" "$bin" plan "$d/truth.yaml" -o "$d/analytic.plan.json" --time-limit 30
    for res in $resolutions; do
      m=$d/map-$res
      python3 - "$d/truth.yaml" "$m.yaml" "$res" "$origins" <<'EOF'
import re, sys
src, dst, res, origins = sys.argv[1:]
lines = open(src).read().split('\n')
out, skip = [], False
for ln in lines:
    if skip and ln.startswith('    - '):
        continue
    skip = False
    if ln.startswith('  obstacles:'):
        out += ['  map:', '    file: scan.pcd', f'    resolution_m: {res}',
                f'    sensor_origins: [{origins}]', '    sensor_step_deg: 0.5',
                '    max_range_m: 60', '    no_return: free']
        skip = True
        continue
    ln = re.sub(r'^(start|goal): \{(.*?)on: [0-9]+', r'\1: {\2on: map', ln)
    out.append(ln)
open(dst, 'w').write('\n'.join(out))
EOF
      rm -f "$m.plan.json"
      timed "$m.plan.log" "$bin" plan "$m.yaml" -o "$m.plan.json" --time-limit 30
      if [ -s "$m.plan.json" ]; then
        plan="solved"
        "$bin" verify "$d/truth.yaml" "$m.plan.json" --truth --map-resolution "$res" \
          >"$m.truth.log" 2>&1 && truth="valid" || truth="INVALID"
      else
        plan="none: $(tail -n 2 "$m.plan.log" | head -n 1 | cut -c1-70 || true)"
        truth="-"
      fi
      e_map=$(field "$m.plan.json" "'%.2f' % p['cost']['energy']")
      e_ana=$(field "$d/analytic.plan.json" "'%.2f' % p['cost']['energy']")
      w_map=$(field "$m.plan.json" "'%.0f' % p['timing_ms']['world']")
      t_map=$(field "$m.plan.json" "'%.0f' % (p['timing_ms']['total'] - p['timing_ms']['world'])")
      t_ana=$(field "$d/analytic.plan.json" "'%.0f' % (p['timing_ms']['total'] - p['timing_ms']['world'])")
      # GNU time says "Command exited with non-zero status" first when the plan fails.
      read -r rss_m u_m s_m < <(tail -n 1 "$m.plan.log.time")
      read -r rss_a u_a s_a < <(tail -n 1 "$d/analytic.log.time")
      echo "| $fam $seed | $res | $points | $w_map | $plan | $truth | $e_map / $e_ana | $t_map / $t_ana | $(echo "$u_m + $s_m" | bc) / $(echo "$u_a + $s_a" | bc) | $((rss_m / 1024)) / $((rss_a / 1024)) |"
    done
  done
done

if [ "${BENCH_MAPS_LARGE:-0}" = 1 ]; then
  d=$out/large
  mkdir -p "$d"
  "$bin" generate scale-1000 --seed 1 -o "$d/truth.yaml" >/dev/null
  sed -i -E 's/(bounds: \{min: \[[^]]*\], max: \[[^,]*, [^,]*, )[0-9.]+\]/\120]/' "$d/truth.yaml"
  /usr/bin/time -f '%e %U %S %M' -o "$d/bt.time" \
    "$bin" scan "$d/truth.yaml" --rasterize --resolution 0.2 --octomap "$d/city.bt" >/dev/null
  python3 - "$d/truth.yaml" "$d/map.yaml" <<'EOF'
import sys
out, skip = [], False
for ln in open(sys.argv[1]).read().split('\n'):
    if skip and ln.startswith('    - '):
        continue
    skip = False
    if ln.startswith('  obstacles:'):
        out += ['  map:', '    file: city.bt']
        skip = True
        continue
    out.append(ln)
open(sys.argv[2], 'w').write('\n'.join(out))
EOF
  /usr/bin/time -f '%e %U %S %M' -o "$d/plan.time" \
    "$bin" plan "$d/map.yaml" -o "$d/plan.json" --time-limit 60 >"$d/plan.log" 2>&1 || true
  read -r bw bu bs bm <"$d/bt.time"
  read -r pw pu ps pm < <(tail -n 1 "$d/plan.time")
  echo
  echo "| large map | .bt bytes | write wall / CPU s / MiB | plan | world ms (wall) | plan wall / CPU s | peak MiB |"
  echo "|---|---|---|---|---|---|---|"
  echo "| scale-1000 1 at 20 m, 0.2 m | $(stat -c %s "$d/city.bt") | $bw / $(echo "$bu + $bs" | bc) / $((bm / 1024)) | $([ -s "$d/plan.json" ] && echo solved || echo none) | $(field "$d/plan.json" "'%.0f' % p['timing_ms']['world']") | $pw / $(echo "$pu + $ps" | bc) | $((pm / 1024)) |"
fi
