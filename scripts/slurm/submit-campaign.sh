#!/usr/bin/env bash
# Submits a campaign to Slurm: a job array of N shards, then the merge job,
# which runs only if every shard's task succeeded (afterok). With --wait it
# blocks until the merge ends and exits with its status.
#
# usage: scripts/slurm/submit-campaign.sh [--wait] PLAN.yaml OUT_DIR N [SBATCH_OPTION...]
# e.g.   scripts/slurm/submit-campaign.sh fixtures/campaigns/link-ber.yaml out/ber 8 --cpus-per-task=2
# Result: OUT_DIR/merged/summary.json (and junit.xml, levels.png); the
# shards' trial folders stay in OUT_DIR/shard-I/.
set -euo pipefail
wait=()
if [ "${1:-}" = "--wait" ]; then wait=(--wait); shift; fi
plan=${1:?usage: submit-campaign.sh [--wait] PLAN.yaml OUT_DIR N [SBATCH_OPTION...]}
out=${2:?OUT_DIR} n=${3:?N}
shift 3
here=$(cd "$(dirname "$0")" && pwd)
client_timeout=${SLURM_CLIENT_TIMEOUT_S:-60}
mkdir -p "$out"
out=$(cd "$out" && pwd)
plan=$(cd "$(dirname "$plan")" && pwd)/$(basename "$plan")
export LGMD_RIG=${LGMD_RIG:-$(cd "$here/../.." && pwd)/build/bin/lgmd-rig}

array=$(timeout "$client_timeout" sbatch --parsable --array=1-"$n" --output="$out/slurm-shard-%a.out" \
          "$@" "$here/campaign.sbatch" "$plan" "$out")
array=${array%%;*}
echo "submit-campaign: shards are job array $array (1-$n)"
# The merge waits on the array; --wait is a blocking client call, so its
# timeout is the campaign's (SLURM_WAIT_TIMEOUT_S, default 1 h).
merge_cmd=(sbatch --parsable --dependency=afterok:"$array" --kill-on-invalid-dep=yes
           --output="$out/slurm-merge.out" "${wait[@]}" "$here/campaign.sbatch" --merge "$out" "$n")
if [ ${#wait[@]} -gt 0 ]; then
  if timeout "${SLURM_WAIT_TIMEOUT_S:-3600}" "${merge_cmd[@]}" > /dev/null; then
    echo "submit-campaign: merged into $out/merged/summary.json"
  else
    status=$?
    echo "submit-campaign: the merge job failed or did not run (status $status); see $out/slurm-*.out" >&2
    exit "$status"
  fi
else
  merge=$(timeout "$client_timeout" "${merge_cmd[@]}")
  echo "submit-campaign: merge is job ${merge%%;*} (after $array); result: $out/merged/summary.json"
fi
