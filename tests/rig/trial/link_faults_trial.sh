#!/usr/bin/env bash
# The hovering test over a bad detector link (fixtures/scenarios/
# hover-link-faults.yaml: bursts, bit errors, jitter, a 2 % baud mismatch, a
# stall). The trial must pass (the FC escapes the right way, no collision)
# AND the FC must have seen the corruption: its own fault telemetry counts
# CRC errors. A rig that quietly stopped injecting faults would pass the
# first half only.
# Then a receiver 6 % slow (a baud mismatch beyond 8N1's tolerance): its
# framing errors must reach the FC's USART as FE flags, the FC's driver
# counts each, and the FC's own fault telemetry reports them
# (link_framing_errors) as the verdict's fc_reported_link_framing_errors,
# within what the link delivered flagged. A rig that passed the garbled
# bytes on unflagged would leave the FC with no framing count to report
# (its decoder never finds a frame to call bad).
# usage: link_faults_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"
"$rig" run hover-link-faults --save-camera-every 0 --out "$work"
last=$(grep '^[0-9.]*,faults,' "$work/ground_station.csv" | tail -1)
crc=$(python3 -c 'import csv, sys
print([r for r in csv.DictReader(open(sys.argv[1], newline="")) if r["kind"] == "faults"][-1]["link_crc_errors"])' \
      "$work/ground_station.csv")
echo "FC fault telemetry at the end: $last"
if [ -z "$crc" ] || [ "$crc" -eq 0 ]; then
  echo "FAIL: the FC counted no CRC errors on the detector link; were the faults injected?"
  exit 1
fi
echo "ok: the FC dropped and counted $crc corrupted frames and still escaped"

cat > "$work/mismatch.yaml" <<'YAML'
name: baud-mismatch
duration_s: 4
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
links:
  detector_fc:
    faults: {baud_mismatch_pct: -6.0}
YAML
"$rig" run "$work/mismatch.yaml" --save-camera-every 0 --out "$work/mismatch" || true
python3 - "$work/mismatch/verdict.json" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))
c = v["counters"]
injected, seen = c["link_detector_fc_framing_errors"], c["fc_reported_link_framing_errors"]
assert injected > 1000, injected
# The FC's last fault report is at most 0.1 s before the end (10 Hz).
# (it may add framing errors its decoder found in what got through)
assert seen >= 0.9 * injected, (injected, seen)
assert v["faults_not_applied"] == [], v["faults_not_applied"]
print(f"ok: the link gave {injected} framing errors, the FC reported {seen}")
PY
