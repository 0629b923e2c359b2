#!/usr/bin/env bash
# Campaigns through Slurm: starts a one-node cluster on this machine
# (scripts/slurm/start-local-cluster.sh; slurm-wlm and munge come from
# scripts/install-deps.sh), runs fixtures/campaigns/smoke.yaml as a job array
# of 2 shards plus the merge job (scripts/slurm/submit-campaign.sh), runs the
# same plan on this machine alone, and fails unless the merged summary.json
# equals the single run's byte for byte and the merged junit.xml parses. The
# cluster is stopped on every exit path.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${RIG_BUILD_DIR:-build}
rig=$(pwd)/$build/bin/lgmd-rig
[ -x "$rig" ] || { echo "60-slurm: no $rig (scripts/test.sh builds it)" >&2; exit 1; }
for exe in slurmctld slurmd munged sbatch; do
  command -v "$exe" >/dev/null || { echo "60-slurm: $exe missing (scripts/install-deps.sh installs slurm-wlm, munge)" >&2; exit 1; }
done

work=$(mktemp -d /tmp/lgmd-slurm-ci.XXXXXX)
state=$work/cluster
ok=0
trap 'scripts/slurm/stop-local-cluster.sh "$state"; [ "$ok" -eq 1 ] && rm -rf "$work"' EXIT
scripts/slurm/start-local-cluster.sh "$state"
export SLURM_CONF=$state/slurm.conf
export LGMD_RIG=$rig

plan=fixtures/campaigns/smoke.yaml
start=$(date +%s)
SLURM_WAIT_TIMEOUT_S=900 scripts/slurm/submit-campaign.sh --wait "$plan" "$work/slurm" 2
echo "60-slurm: the Slurm campaign took $(( $(date +%s) - start )) s"
timeout 30 scontrol show node localhost | grep -E "State=|CPUTot" || true

"$rig" campaign "$plan" --out "$work/single"
if ! cmp "$work/single/summary.json" "$work/slurm/merged/summary.json"; then
  diff "$work/single/summary.json" "$work/slurm/merged/summary.json" | head -20 || true
  echo "60-slurm: FAIL: the merged Slurm shards differ from the single-machine run" >&2
  exit 1
fi
python3 - "$work/slurm/merged" <<'PY'
import json, sys, xml.etree.ElementTree as ET
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
cases = ET.parse(f"{d}/junit.xml").getroot().findall("./testsuite/testcase")
assert len(cases) == s["trials_total"] == len(s["results"]) > 0, (len(cases), s["trials_total"])
assert s["errors"] == 0, s["errors"]
print(f"60-slurm: merged summary of {len(cases)} trials equals the single run; junit.xml parses")
PY
ok=1
