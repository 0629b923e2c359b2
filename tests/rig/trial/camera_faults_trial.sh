#!/usr/bin/env bash
# Camera image faults in whole trials of the hovering test (the object
# pushed from the right). With every fault in its own window (dropped
# frames, a frozen stretch, a blackout, a gain step, noise) each is counted
# in verdict.json, and dropped frames never reach the detector firmware. With
# the lens blacked out from before the push to the end the detector sees
# nothing coming: it issues no escape command from then on and the object
# hits the vehicle. With VSYNC jitter every frame's capture time moves off
# the 30 fps grid within its bound, in order; the detector stamps its
# results with those moved times (the FC's escape decisions carry them), and
# the same seed gives the same frames at the same times and the same logs.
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
scenario jittered '{vsync_jitter_us: 8000}'
for s in every-fault blind; do
  "$rig" run "$work/$s.yaml" --save-camera-every 0 --out "$work/$s" > "$work/$s.txt" || true
  cat "$work/$s.txt"
done
for out in jittered jittered-again; do
  "$rig" run "$work/jittered.yaml" --save-camera-every 1 --out "$work/$out" > "$work/$out.txt" || true
  cat "$work/$out.txt"
done
for f in camera/frames.csv ground_station.csv link_detector_fc.log timeline.csv; do
  cmp "$work/jittered/$f" "$work/jittered-again/$f" || { echo "FAIL: $f differs between two runs of one seed"; exit 1; }
done
python3 - "$work" <<'PY'
import csv, json, sys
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
j = json.load(open(f"{w}/jittered/verdict.json"))
assert j["faults_not_applied"] == [], j["faults_not_applied"]
rows = [l.split(",") for l in open(f"{w}/jittered/camera/frames.csv").read().splitlines()[1:]]
vsync_us = [round(float(r[1]) * 1e6) for r in rows]
assert len(vsync_us) == j["counters"]["detector_frames_rendered"] > 400, len(vsync_us)
gaps = [b - a for a, b in zip(vsync_us, vsync_us[1:])]
assert all(g > 0 for g in gaps), "a frame came before its predecessor"
assert min(gaps) < 33333 - 8000 and max(gaps) > 33333 + 8000, (min(gaps), max(gaps))  # the grid is gone
assert all(33333 - 2 * 8000 - 2 <= g <= 33334 + 2 * 8000 + 2 for g in gaps), (min(gaps), max(gaps))
# An offset of exactly 0 has a chance of 1 in 16001 per frame.
assert j["counters"]["camera_frames_jittered"] >= len(vsync_us) - 3, j["counters"]["camera_frames_jittered"]
# The detector stamped its results with the moved capture times: every
# escape decision's capture time is one of them.
captures = set()
with open(f"{w}/jittered/ground_station.csv", newline="") as gs:
    for r in csv.DictReader(gs):
        if r["kind"] == "escape_decision":
            captures.add(int(r["capture_time_us"]))
assert captures, "no escape decision to read a capture time from"
missing = [c for c in captures if c not in set(v & 0xFFFFFFFF for v in vsync_us)]
assert not missing, missing[:5]
print("ok: every camera fault applied and counted; a blacked-out camera sees no threat;"
      " jittered VSYNCs reach the detector in order, the same for the same seed")
PY
