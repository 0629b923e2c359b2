#!/usr/bin/env bash
# Camera image faults in whole trials of the hovering test (the object
# pushed from the right). With every fault in its own window (dropped
# frames, a frozen stretch, a blackout, a gain step, noise) each is counted
# in verdict.json, and dropped frames never reach the detector firmware. With
# the lens blacked out from before the push to the end the detector sees
# nothing coming: it issues no escape command from then on and the object
# hits the vehicle.
# usage: camera_faults_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
scenario() {  # NAME CAMERA_FAULTS_YAML
  cat > "$work/$1.yaml" <<YAML
name: $1
duration_s: 14
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
intruders:
  - name: pushed-object
    size_m: [0.3, 0.3, 0.3]
    path:
      - {t_s: 0.0, position_m: [1.0, -0.2, 1.0]}
      - {t_s: 6.0, position_m: [1.0, -0.2, 1.0]}
      - {t_s: 12.0, position_m: [-2.6, -0.2, 1.0]}
camera: {faults: $2}
pass: {collision: forbidden, escape_required: true, escape_allowed: [left]}
YAML
}
scenario every-fault '{drop_rate: 0.05, noise_sd: 3, gain_steps: [{from_s: 4, gain: 1.5}], frozen_windows: [{from_s: 2, to_s: 2.5}], blackout_windows: [{from_s: 3, to_s: 3.2}]}'
scenario blind '{blackout_windows: [{from_s: 5, to_s: 14}]}'
for s in every-fault blind; do
  "$rig" run "$work/$s.yaml" --save-camera-every 0 --out "$work/$s" > "$work/$s.txt" || true
  cat "$work/$s.txt"
done
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
v = json.load(open(f"{w}/every-fault/verdict.json"))
c = v["counters"]
names = ["camera_frames_dropped", "camera_frames_frozen", "camera_frames_blacked_out",
         "camera_frames_gain_changed", "camera_frames_noisy"]
assert all(c[n] > 0 for n in names), {n: c[n] for n in names}
assert v["faults_not_applied"] == [], v["faults_not_applied"]
# Frames delivered plus frames dropped is the frame schedule (30 fps).
delivered, dropped = c["detector_frames_rendered"], c["camera_frames_dropped"]
assert c["camera_frames_noisy"] == delivered - c["camera_frames_frozen"], c
assert abs(delivered + dropped - 419) <= 2, (delivered, dropped)
b = json.load(open(f"{w}/blind/verdict.json"))
assert b["result"] == "fail" and b["collided"], (b["result"], b["reasons"])
assert [e for e in b["escapes"] if e["t_s"] >= 5.0] == [], b["escapes"]  # nothing seen once blind
# 5 s until the collision stops the trial, at 30 fps
assert b["counters"]["camera_frames_blacked_out"] > 150, b["counters"]["camera_frames_blacked_out"]
print("ok: every camera fault applied and counted; a blacked-out camera sees no threat")
PY
