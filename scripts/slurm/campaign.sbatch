#!/usr/bin/env bash
# One shard of a campaign per task of a Slurm job array:
#
#   sbatch --array=1-N scripts/slurm/campaign.sbatch PLAN.yaml OUT_DIR
#
# runs `lgmd-rig campaign PLAN.yaml --shard I/N --out OUT_DIR/shard-I` in
# task I (1-based, so the task id is the shard). With --merge instead of a
# plan it is the merge job, run after the array:
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/campaign.sbatch --merge OUT_DIR N
#
# which writes OUT_DIR/merged/summary.json, the summary one run of the whole
# plan writes. scripts/slurm/submit-campaign.sh submits both. Every task
# needs the same build at the same path (a shared file system, or the same
# image on every node): LGMD_RIG (default: SUBMIT_DIR/build/bin/lgmd-rig).
#
# Each task asks for --cpus-per-task CPUs (default 1 here) and runs that
# many trials at once (lgmd-rig reads SLURM_CPUS_PER_TASK).
#SBATCH --job-name=lgmd-campaign
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
rig=${LGMD_RIG:-${SLURM_SUBMIT_DIR:-.}/build/bin/lgmd-rig}
[ -x "$rig" ] || { echo "campaign.sbatch: no lgmd-rig at $rig (set LGMD_RIG)" >&2; exit 2; }

if [ "${1:-}" = "--merge" ]; then
  out=${2:?--merge OUT_DIR N} n=${3:?--merge OUT_DIR N}
  shards=()
  for i in $(seq 1 "$n"); do shards+=("$out/shard-$i"); done
  exec "$rig" campaign merge "${shards[@]}" --out "$out/merged"
fi

plan=${1:?usage: sbatch --array=1-N campaign.sbatch PLAN.yaml OUT_DIR}
out=${2:?usage: sbatch --array=1-N campaign.sbatch PLAN.yaml OUT_DIR}
: "${SLURM_ARRAY_TASK_ID:?campaign.sbatch runs as a job array (sbatch --array=1-N)}"
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
if [ "${SLURM_ARRAY_TASK_MIN:-1}" -ne 1 ] || [ "$SLURM_ARRAY_TASK_ID" -gt "$count" ]; then
  echo "campaign.sbatch: the array must be 1-N (got task $SLURM_ARRAY_TASK_ID of ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?})" >&2
  exit 2
fi
echo "campaign.sbatch: shard $SLURM_ARRAY_TASK_ID/$count of $plan on $(hostname), $(nproc) CPUs"
exec "$rig" campaign "$plan" --shard "$SLURM_ARRAY_TASK_ID/$count" --out "$out/shard-$SLURM_ARRAY_TASK_ID"
