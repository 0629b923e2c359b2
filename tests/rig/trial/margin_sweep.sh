#!/usr/bin/env bash
# A sweep whose every trial must pass and keep at least MIN_CLEARANCE_M
# metres to everything (scripts/margin-table.py reads the trials' verdicts
# and prints the clearance and warning-time table it judged).
# usage: margin_sweep.sh LGMD_RIG OUT MIN_CLEARANCE_M SEEDS SCENARIO...
set -euo pipefail
rig=$1 out=$2 min=$3 seeds=$4; shift 4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"
status=0
"$rig" sweep "$@" --seeds "$seeds" --save-camera-every 0 --out "$out" || status=1
python3 "$here/../../../scripts/margin-table.py" "$out" --per-seed --min-clearance "$min" || status=1
exit $status
