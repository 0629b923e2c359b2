#!/usr/bin/env bash
# The hovering test over a bad detector link (fixtures/scenarios/
# hover-link-faults.yaml: bursts, bit errors, jitter, a 2 % baud mismatch, a
# stall). The trial must pass (the FC escapes the right way, no collision)
# AND the FC must have seen the corruption: its own fault telemetry counts
# CRC errors. A rig that quietly stopped injecting faults would pass the
# first half only.
# usage: link_faults_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"
"$rig" run hover-link-faults --save-camera-every 0 --out "$work"
last=$(grep ',faults,' "$work/ground_station.csv" | tail -1)
crc=$(sed -n 's/.*link_crc=\([0-9]*\).*/\1/p' <<< "$last")
echo "FC fault telemetry at the end: $last"
if [ -z "$crc" ] || [ "$crc" -eq 0 ]; then
  echo "FAIL: the FC counted no CRC errors on the detector link; were the faults injected?"
  exit 1
fi
echo "ok: the FC dropped and counted $crc corrupted frames and still escaped"
