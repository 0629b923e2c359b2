#!/usr/bin/env bash
# The detector's board image in whole trials (--firmware detector=board):
# its DCMI fed the rendered camera frames, its results on USART1 to the host
# FC. hover-push-left's first 3.6 s (the take-off, where the detector already
# asks for escapes, which the FC reports ignoring: not flying yet): frames
# captured through DCMI, results decoded on the link, the FC's own telemetry
# carrying the detector's potentials and its decisions on the detector's
# escape commands; verdict.json naming the board image with its SHA-256 and
# the C-LGMD's cycles per frame; two runs byte-identical. Then 0.6 s with both
# firmwares on the board (--firmware board).
# usage: board_detector_trial.sh LGMD_RIG IMAGES_DIR WORKDIR
set -euo pipefail
rig=$1 images=${RIG_BOARD_IMAGES_DIR:-$2} work=$3
det="$images/lgmd-detector.elf" fc="$images/fc-firmware.elf"
for f in "$det" "$fc"; do
  [ -f "$f" ] || { echo "FAIL: $f: no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)"; exit 1; }
done
rm -rf "$work"
mkdir -p "$work"
for s in a b; do
  "$rig" run hover-push-left --duration-s 3.6 --out "$work/$s" --save-camera-every 0 \
    --firmware detector=board --board-image "detector=$det" > "$work/$s.txt" 2>&1 || true
done
"$rig" run hover-push-left --duration-s 0.6 --out "$work/both" --save-camera-every 0 \
  --firmware board --board-image "detector=$det" --board-image "fc=$fc" > "$work/both.txt" 2>&1 || true
status=0
python3 - "$work" "$det" "$(sha256sum "$det" | cut -d' ' -f1)" <<'PY' || status=1
import csv, json, sys
work, det, sha = sys.argv[1:4]
ok = True
def check(cond, what):
    global ok
    print(("ok: " if cond else "FAIL: ") + what)
    ok = ok and cond

v = json.load(open(f"{work}/a/verdict.json"))
c = v["counters"]
fw = v["firmwares"][1]
check(fw["name"] == "lgmd-detector" and fw["kind"] == "board" and fw["image"] == det and fw["sha256"] == sha,
      "verdict names the board detector image and its SHA-256: " + str({k: fw[k] for k in ("kind", "image", "sha256")}))
check(v["completed"] and v["firmware_failure"] == "", "the trial ran to its end: " + v["firmware_failure"])
# VSYNCs every 33.3 ms once the image has set the camera up (~0.1 s): about 104.
check(c["detector_dcmi_frames_sent"] == c["detector_frames_rendered"] and c["detector_frames_rendered"] >= 100,
      "every rendered frame went to the DCMI (%d of %d)" % (c["detector_dcmi_frames_sent"], c["detector_frames_rendered"]))
check(c["detector_dcmi_frames_captured"] >= c["detector_dcmi_frames_sent"] - 2 and "detector_dcmi_frames_missed" in c,
      "frames captured through DCMI + DMA2: %d, missed %d" % (c["detector_dcmi_frames_captured"], c["detector_dcmi_frames_missed"]))
check(c["detector_sccb_transactions"] > 20 and c["detector_sccb_mismatches"] == 0,
      "the OV7670 set up over SCCB on I2C2 (%d transactions)" % c["detector_sccb_transactions"])
check(c["detector_link_results_decoded"] >= c["detector_dcmi_frames_captured"] - 2,
      "a result on the link per captured frame (%d)" % c["detector_link_results_decoded"])
cc = fw.get("lgmd_compute_cycles", {})
check(cc.get("frames", 0) >= c["detector_dcmi_frames_captured"] - 2 and 1e5 < cc.get("mean_per_frame", 0) <= cc.get("max_per_frame", 0),
      "the C-LGMD's cycles per frame read from the board's RAM: " + str(cc))
lgmd = [r for r in csv.DictReader(open(f"{work}/a/ground_station.csv")) if r["kind"] == "lgmd"]
check(any(float(r["u_potential"]) != 0 or float(r["l_potential"]) != 0 for r in lgmd),
      "the FC's telemetry carries the detector's potentials (%d lgmd packets)" % len(lgmd))
esc = v["escapes"]
check(len(esc) >= 1 and all(e["fc_decision"] == "ignored_not_flying" for e in esc),
      "the FC decided on the board detector's escape commands (not flying yet): " + str(esc))

em = fw.get("emulation", {})
check(em.get("powered_s") == v["sim_time_s"] and em.get("instructions", 0) > 0 and
      em["cycles"] > em["sleep_cycles"] > 0 and em["core_hz"] == 168000000 and
      abs(em["cycles_per_sim_s"] - 168e6) < 1e6 and
      abs(em["instructions_per_sim_s"] - em["instructions"] / em["powered_s"]) <= 1 and
      abs(em["awake_fraction"] - (em["cycles"] - em["sleep_cycles"]) / em["cycles"]) < 1e-4 and
      0 < em["stack_high_water_bytes"] < em["stack_bytes"] == 8192,
      "the board's emulation figures (instructions, cycles asleep and awake, stack high-water): " + str(em))
check("emulation" not in v["firmwares"][0], "no emulation figures for the host FC")

v = json.load(open(f"{work}/both/verdict.json"))
kinds = [f["kind"] for f in v["firmwares"]]
check(kinds == ["board", "board"] and v["firmware_failure"] == "" and v["counters"]["detector_dcmi_frames_captured"] >= 10,
      "--firmware board: both images, frames captured (%d)" % v["counters"]["detector_dcmi_frames_captured"])
fc_em = v["firmwares"][0].get("emulation", {})
check(0 < fc_em.get("awake_fraction", 0) < 1 and 0 < fc_em.get("stack_high_water_bytes", 0) < fc_em.get("stack_bytes", 0),
      "the board FC's emulation figures: " + str(fc_em))
sys.exit(0 if ok else 1)
PY
for f in timeline.csv link_detector_fc.log console_fc.log ground_station.csv sensor_bus_fc.candump; do
  if cmp -s "$work/a/$f" "$work/b/$f"; then echo "same in two runs: $f"
  else echo "FAIL: $f differs between two runs with a board detector"; status=1; fi
done
strip() { grep -v -e '"wall_time_s"' -e '"real_time_factor"' "$1"; }
diff <(strip "$work/a/verdict.json") <(strip "$work/b/verdict.json") > /dev/null ||
  { echo "FAIL: verdict.json differs between two runs with a board detector"; status=1; }
grep -h "real time" "$work/a.txt" "$work/both.txt" || true
exit $status
