#!/usr/bin/env bash
# A bench campaign with GNU parallel (docs/campaigns.md): N shards of SUITE over SEEDS, run on this
# machine or on the hosts of an --sshloginfile, each shard's file brought back, then merged into
# OUT/SUITE.csv and OUT/SUITE.md as one run writes them.
#   scripts/campaign-parallel.sh SUITE SEEDS N OUT [--sshloginfile FILE] [--jobs K] [-- BENCH_ARGS...]
# TENSEGRONE names the binary (default: tensegrone on PATH; on remote hosts it must be on PATH there).
# Shards of one campaign must come from the same build: bench merge refuses mixed builds.
set -euo pipefail
usage() { sed -n 2,7p "$0" >&2; exit 2; }
[ $# -ge 4 ] || usage
suite=$1 seeds=$2 shards=$3 out=$4
shift 4
login=() jobs=1
while [ $# -gt 0 ]; do
  case "$1" in
    --sshloginfile) [ $# -ge 2 ] || usage; login=(--sshloginfile "$2"); shift 2 ;;
    --jobs) [ $# -ge 2 ] || usage; jobs=$2; shift 2 ;;
    --) shift; break ;;
    *) usage ;;
  esac
done
case "$shards" in '' | *[!0-9]* | 0) echo "campaign-parallel.sh: N must be a positive integer" >&2; exit 2 ;; esac
tensegrone=${TENSEGRONE:-tensegrone}
command -v parallel >/dev/null || { echo "campaign-parallel.sh: GNU parallel is missing (scripts/install-deps.sh)" >&2; exit 2; }

# Shard files go to a relative folder so that --return brings them to the same path here.
parts=$(mktemp -d campaign-parts.XXXXXX)
trap 'rm -rf "$parts"' EXIT
file="$parts/$suite.shard-{}-of-$shards.csv"
# Each host runs as many shards at once as it has cores / K (parallel counts each host's cores).
slots=(-j "$(( 100 / jobs > 0 ? 100 / jobs : 1 ))%")
remote=()
if [ ${#login[@]} -gt 0 ]; then
  # The shard's file comes back to the same relative path here; the remote copy is removed.
  remote=("${login[@]}" --return "$file" --cleanup)
fi
parallel --halt now,fail=1 --joblog "$parts/joblog" "${slots[@]}" ${remote[@]+"${remote[@]}"} \
  "$tensegrone" bench "$suite" --seeds "$seeds" --shard "{}/$shards" --jobs "$jobs" -o "$parts" "$@" \
  '>/dev/null' ::: $(seq 1 "$shards")
"$tensegrone" bench merge "$parts/$suite".shard-*-of-"$shards".csv -o "$out"
