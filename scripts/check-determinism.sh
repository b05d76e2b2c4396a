#!/usr/bin/env bash
# Plans every bundled scenario with two builds (e.g. Release and ASan+UBSan) and checks that the plan
# files are byte-identical, timing fields aside.   scripts/check-determinism.sh BUILD_A BUILD_B
set -euo pipefail
cd "$(dirname "$0")/.."
a=$1 b=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
strip() { awk '/"timing_ms"/ {skip = 1} skip && /}/ {skip = 0; next} !skip' "$1"; }
passed=0 failed=0
for s in scenarios/*.yaml; do
  n=$(basename "$s" .yaml)
  "$a/bin/tensegrone" plan "$s" -o "$out/$n.a.json" --time-limit 60 >/dev/null
  "$b/bin/tensegrone" plan "$s" -o "$out/$n.b.json" --time-limit 60 >/dev/null
  if cmp -s <(strip "$out/$n.a.json") <(strip "$out/$n.b.json"); then
    passed=$((passed + 1))
  else
    echo "determinism: $n differs between $a and $b"
    diff <(strip "$out/$n.a.json") <(strip "$out/$n.b.json") | head -n 10
    failed=$((failed + 1))
  fi
done
echo "determinism: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
