#!/bin/bash
# After the shards (docs/records.md): merges their files into one and writes the report, the
# plan's command again, which finds every trial stored and runs none.
#
#   sbatch --dependency=afterok:$jobid scripts/slurm/report.sbatch "$SCRATCH/study" report/ \
#       --trainees 32 --trials 3 --tasks all --seed 1
#SBATCH --job-name=handson-report
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%j.out
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch report.sbatch STUDY_DIR REPORT_DIR EXPERIMENT_OPTIONS..." >&2
  exit 2
fi
study=$1
report=$2
shift 2
cli=${HANDSON_CLI:-handson-cli}
shopt -s nullglob
shards=("$study"/shard-*.db)
if [ ${#shards[@]} -eq 0 ]; then
  echo "report.sbatch: no shard-*.db in $study" >&2
  exit 1
fi
"$cli" merge --into "sqlite:$study/study.db" "${shards[@]}"
exec "$cli" experiment "$@" --quiet --db "sqlite:$study/study.db" --report "$report"
