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
k=${SLURM_ARRAY_TASK_ID:?run through sbatch --array}
n=${SLURM_ARRAY_TASK_COUNT:?run through sbatch --array}
mkdir -p "$out_dir"
# --resume: a requeued or restarted task continues its own shard file instead of starting over.
exec "$survplan" sweep "$experiment" --out "$out_dir/shard-$k-of-$n.csv" --shard "$k/$n" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume
