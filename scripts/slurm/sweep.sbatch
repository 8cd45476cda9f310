#!/usr/bin/env bash
# One shard of a survplan sweep per Slurm array task; see scripts/slurm/README.md.
#   sbatch --array=1-N scripts/slurm/sweep.sbatch EXPERIMENT.json OUT_DIR
#SBATCH --job-name=survplan-sweep
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=12:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
experiment=${1:?usage: sbatch --array=1-N sweep.sbatch EXPERIMENT.json OUT_DIR}
out_dir=${2:?usage: sbatch --array=1-N sweep.sbatch EXPERIMENT.json OUT_DIR}
survplan=${SURVPLAN:-build/release/app/survplan}
id=${SLURM_ARRAY_TASK_ID:?run through sbatch --array}
n=${SLURM_ARRAY_TASK_COUNT:?run through sbatch --array}
# Any evenly spaced array ids map onto shards 1..N (--array=0-4, 1-9:2, 7-11): the id's place in the array.
min=${SLURM_ARRAY_TASK_MIN:-1}
step=${SLURM_ARRAY_TASK_STEP:-1}
if (( (id - min) % step != 0 )); then
  echo "sweep.sbatch: array id $id is not min $min plus a multiple of step $step: give --array=A-B[:S]" >&2
  exit 2
fi
k=$(( (id - min) / step + 1 ))
if (( k < 1 || k > n )); then
  echo "sweep.sbatch: array id $id is shard $k of $n: the ids are not one evenly spaced range (--array=A-B[:S])" >&2
  exit 2
fi
mkdir -p "$out_dir"
# --resume: a requeued or restarted task continues its own shard file instead of starting over.
exec "$survplan" sweep "$experiment" --out "$out_dir/shard-$k-of-$n.csv" --shard "$k/$n" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume
