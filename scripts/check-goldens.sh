#!/usr/bin/env bash
# The same plans, byte for byte: plans every bundled scenario and five generated seeds per suite, and the
# generated scenarios themselves, and compares the SHA-256 of each output (timing fields removed) with
# tests/golden/goldens.sha256. Plans stopped by a wall clock are machine-dependent and left out.
#   scripts/check-goldens.sh [BUILD_DIR]          compare (exit 1 on any difference)
#   scripts/check-goldens.sh --save [BUILD_DIR]   write the golden file anew (a commit of its own, saying why)
set -euo pipefail
cd "$(dirname "$0")/.."
save=0
if [ "${1:-}" = "--save" ]; then save=1; shift; fi
build=${1:-build}
cli="$build/bin/tensegrone"
golden=tests/golden/goldens.sha256
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
strip() { awk '/"timing_ms"/ {skip = 1} skip && /}/ {skip = 0; next} !skip' "$1"; }
digest() { sha256sum | cut -d' ' -f1; }

results="$out/results"
: >"$results"
plan_one() {  # name scenario
  local name=$1 scenario=$2
  "$cli" plan "$scenario" -o "$out/$name.plan.json" --time-limit 60 >/dev/null 2>&1 || true
  if [ ! -f "$out/$name.plan.json" ]; then
    echo "plan:$name no-plan" >>"$results"
  elif grep -q '"stopped_by": "budget"' "$out/$name.plan.json"; then
    echo "plan:$name $(strip "$out/$name.plan.json" | digest)" >>"$results"
  fi
}
for s in scenarios/*.yaml; do plan_one "$(basename "$s" .yaml)" "$s"; done
for family in forest city wall plateau maze scale-10 scale-100 scale-1000; do
  for seed in 1 2 3 4 5; do
    name="$family-$seed"
    "$cli" generate "$family" --seed "$seed" -o "$out/$name.yaml" >/dev/null
    echo "generate:$name $(digest <"$out/$name.yaml")" >>"$results"
    plan_one "$name" "$out/$name.yaml"
  done
done
# The kilometre worlds: their generated files only (seeds 1-2). Their plans at the default limits stop
# on the roadmap's clock (`stopped_by: deadline`), so they would not be compared.
for family in scale-10000 site; do
  for seed in 1 2; do
    name="$family-$seed"
    "$cli" generate "$family" --seed "$seed" -o "$out/$name.yaml" >/dev/null
    echo "generate:$name $(digest <"$out/$name.yaml")" >>"$results"
  done
done

if [ "$save" -eq 1 ]; then
  mkdir -p "$(dirname "$golden")"
  cp "$results" "$golden"
  echo "goldens: wrote $(wc -l <"$golden") digests to $golden"
  exit 0
fi
passed=0 failed=0
while read -r key want; do
  got=$(awk -v k="$key" '$1 == k {print $2}' "$results")
  if [ -z "$got" ]; then
    # A plan once stopped by its budget now stopped by a clock (or the other way round) is not compared.
    case "$key" in plan:*) continue ;; esac
  fi
  if [ "$got" = "$want" ]; then passed=$((passed + 1)); else
    echo "goldens: $key differs (want $want, got ${got:-nothing})"
    failed=$((failed + 1))
  fi
done <"$golden"
echo "goldens: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
