#!/bin/bash
# One shard of an experiment, as a task of a Slurm job array (docs/records.md): shard
# $SLURM_ARRAY_TASK_ID of N into a SQLite file of its own in the study folder. The test
# (ExperimentSlurm, tests/support/SlurmCluster.h) submits exactly this file.
#
#   sbatch --array=1-16 --cpus-per-task=2 scripts/slurm/shards.sbatch 16 "$SCRATCH/study" \
#       --trainees 32 --trials 3 --tasks all --seed 1
#
# handson-cli from $HANDSON_CLI, else from the PATH.
#SBATCH --job-name=handson-shard
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=1-N shards.sbatch N STUDY_DIR EXPERIMENT_OPTIONS..." >&2
  exit 2
fi
shards=$1
study=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=1-$shards}"
mkdir -p "$study"
exec "${HANDSON_CLI:-handson-cli}" experiment "$@" --quiet \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --db "sqlite:$study/shard-$SLURM_ARRAY_TASK_ID.db"
