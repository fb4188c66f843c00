#!/usr/bin/env bash
# A Slurm job array over a model collection: task K of N renders shard K/N.
#   IN=models OUT=drawings sbatch --array=1-16 scripts/slurm-batch.sbatch
#SBATCH --job-name=hatch
#SBATCH --cpus-per-task=4
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=hatch-%A_%a.log
set -euo pipefail
: "${IN:?IN: the model folder}" "${OUT:?OUT: the output folder}"
k="${SLURM_ARRAY_TASK_ID:?run as a job array}"
n="${SLURM_ARRAY_TASK_COUNT:?run as a job array}"
# --skip-existing: a requeued or resubmitted task redoes only what is missing or stale.
srun hatch "$IN" -o "$OUT/" --shard "$k/$n" -j "${SLURM_CPUS_PER_TASK:-1}" --skip-existing --quiet \
  --report "$OUT/report-$k.json" ${HATCH_OPTIONS:-}
