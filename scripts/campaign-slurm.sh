#!/usr/bin/env bash
# A bench campaign as a Slurm array job (docs/campaigns.md). On a login node:
#   scripts/campaign-slurm.sh SUITE SEEDS N OUT [-- BENCH_ARGS...]
# submits `sbatch --array=1-N` (task I runs shard I/N with --jobs = its --cpus-per-task) and a merge
# job that starts after every task succeeded (--dependency=afterok) and writes OUT/SUITE.csv and
# OUT/SUITE.md. OUT must be on a file system the compute nodes share. SBATCH_ARGS (e.g.
# "--partition=short --time=01:00:00 --cpus-per-task=2") go to both sbatch calls; TENSEGRONE names
# the binary (default: tensegrone on PATH).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)/$(basename "$0")
tensegrone=${TENSEGRONE:-tensegrone}

if [ "${1:-}" = "--task" ]; then  # inside one array task: SLURM_ARRAY_TASK_ID -> --shard
  shift
  suite=$1 seeds=$2 shards=$3 out=$4
  shift 4
  : "${SLURM_ARRAY_TASK_ID:?--task runs inside a Slurm array job}"
  exec "$tensegrone" bench "$suite" --seeds "$seeds" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
    --jobs "${SLURM_CPUS_PER_TASK:-1}" -o "$out/shards" "$@"
fi
if [ "${1:-}" = "--merge" ]; then  # after every task: the shards combined as one run
  suite=$2 shards=$3 out=$4
  exec "$tensegrone" bench merge "$out/shards/$suite".shard-*-of-"$shards".csv -o "$out"
fi

[ $# -ge 4 ] || { sed -n 2,8p "$0" >&2; exit 2; }
suite=$1 seeds=$2 shards=$3 out=$4
shift 4
[ "${1:-}" = "--" ] && shift
case "$shards" in '' | *[!0-9]* | 0) echo "campaign-slurm.sh: N must be a positive integer" >&2; exit 2 ;; esac
command -v sbatch >/dev/null || { echo "campaign-slurm.sh: sbatch is missing (run on a Slurm login node)" >&2; exit 2; }
mkdir -p "$out/shards" "$out/logs"
read -r -a extra <<<"${SBATCH_ARGS:-}"
export TENSEGRONE="$tensegrone"
array=$(sbatch --parsable --array="1-$shards" --job-name="bench-$suite" ${extra[@]+"${extra[@]}"} \
  --output="$out/logs/%A_%a.out" "$here" --task "$suite" "$seeds" "$shards" "$out" "$@")
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterok:$array" --job-name="merge-$suite" ${extra[@]+"${extra[@]}"} \
  --output="$out/logs/merge-%j.out" "$here" --merge "$suite" "$shards" "$out")
echo "campaign-slurm.sh: array job $array (shards 1-$shards); merge job ${merge%%;*} writes $out/$suite.md"
