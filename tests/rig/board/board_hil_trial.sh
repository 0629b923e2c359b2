#!/usr/bin/env bash
# fc-firmware-hil.elf (the FC's sensor buses on bxCAN1) flying a whole trial
# in the STM32F407 emulator, its CAN far side the trial's sensor-bus server:
# it must boot with its sensors found over CAN (and its radio: the nRF24L01
# sits on the server too), take off and hover, report its motor widths on
# the bus, and two runs must give byte-identical logs.
# usage: board_hil_trial.sh LGMD_RIG IMAGES_DIR WORKDIR
set -euo pipefail
rig=$1 images=${RIG_BOARD_IMAGES_DIR:-$2} work=$3
image="$images/fc-firmware-hil.elf"
[ -f "$image" ] || { echo "FAIL: $image: no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)"; exit 1; }
rm -rf "$work"
mkdir -p "$work"
for run in a b; do
  "$rig" run hover-push-left --out "$work/$run" --save-camera-every 0 --firmware fc=board \
    --board-image "fc=$image" > "$work/$run.txt" 2>&1 || true
done
status=0
python3 - "$work/a" <<'PY' || status=1
import csv, json, re, sys
d = sys.argv[1]
ok = True
def check(cond, what):
    global ok
    print(("ok: " if cond else "FAIL: ") + what)
    ok = ok and cond
v = json.load(open(f"{d}/verdict.json"))
check(v["firmwares"][0]["kind"] == "board" and v["firmwares"][0]["image"].endswith("fc-firmware-hil.elf"),
      "the FC is the HIL board image " + str(v["firmwares"][0]))
check(v["completed"] and v["firmware_failure"] == "", "the trial ran to its end: " + v["firmware_failure"])
console = open(f"{d}/console_fc.log").read()
check(re.search(r"fc: boot imu=ok flow=ok ranger=ok radio=ok", console) is not None,
      "boot line: sensors and radio found over CAN")
rows = list(csv.DictReader(open(f"{d}/timeline.csv")))
hover = [r for r in rows if 6.0 <= float(r["t_s"]) <= 8.0]
check(hover and all(0.8 < float(r["z_m"]) < 1.2 for r in hover), "hovers at about 1 m from 6 s to 8 s")
frames = open(f"{d}/sensor_bus_fc.candump").read()
requests = len(re.findall(r" 0101[0-9A-F]{4}#", frames))
reports = len(re.findall(r" 0301[0-9A-F]{2}00#", frames))
check(requests > 10000 and reports > 100, f"on the bus: {requests} request frames, {reports} motor reports")
telemetry = sum(1 for _ in open(f"{d}/ground_station.csv"))
check(telemetry > 100, f"radio telemetry received: {telemetry} lines")
sys.exit(0 if ok else 1)
PY
for f in timeline.csv link_detector_fc.log console_fc.log sensor_bus_fc.candump ground_station.csv; do
  if cmp -s "$work/a/$f" "$work/b/$f"; then echo "same in both runs: $f"
  else echo "FAIL: $f differs between two runs"; status=1; fi
done
strip() { grep -v -e '"wall_time_s"' -e '"real_time_factor"' "$1"; }
diff <(strip "$work/a/verdict.json") <(strip "$work/b/verdict.json") > /dev/null ||
  { echo "FAIL: verdict.json differs between two runs"; status=1; }
exit $status
