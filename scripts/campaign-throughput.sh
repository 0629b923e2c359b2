#!/usr/bin/env bash
# Campaign throughput: runs a plan (default fixtures/campaigns/smoke.yaml)
# with -j 1, -j 2 and -j 4 and prints, per setting, the wall time and the
# aggregate simulated seconds per wall second (from each run's timing.json),
# with the machine's load before each run. A benchmark that prints figures,
# not a test: the figures depend on the machine and on what else runs on it.
#
# usage: scripts/campaign-throughput.sh [PLAN.yaml] [JOBS...]   (default jobs: 1 2 4)
set -euo pipefail
cd "$(dirname "$0")/.."
rig=${LGMD_RIG:-build/bin/lgmd-rig}
plan=${1:-fixtures/campaigns/smoke.yaml}
shift || true
jobs=("$@")
[ ${#jobs[@]} -gt 0 ] || jobs=(1 2 4)
[ -x "$rig" ] || { echo "campaign-throughput: no $rig (scripts/build.sh)" >&2; exit 1; }
work=$(mktemp -d /tmp/lgmd-throughput.XXXXXX)
trap 'rm -rf "$work"' EXIT

echo "plan: $plan on $(nproc) CPUs ($(uname -m)); lgmd-rig default -j: one trial per CPU"
printf '%-4s %10s %12s %14s  %s\n' "-j" "wall_s" "simulated_s" "sim_s/wall_s" "load before (uptime)"
for j in "${jobs[@]}"; do
  load=$(uptime | sed 's/.*load average: //')
  "$rig" campaign "$plan" -j "$j" --out "$work/j$j" > "$work/j$j.log" 2>&1 ||
    { cat "$work/j$j.log" >&2; exit 1; }
  python3 - "$work/j$j/timing.json" "$j" "$load" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]:<4} {t['wall_time_s']:10.1f} {t['sim_time_s']:12.1f} {t['sim_s_per_wall_s']:14.2f}  {sys.argv[3]}")
PY
done
