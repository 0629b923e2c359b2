#!/usr/bin/env bash
# Process faults on an FC board image (--firmware fc=board) in whole trials,
# on the ground before take-off (short, since the image runs at about 0.2x
# real time): the FC crashing (a power loss), hanging (a stuck CPU, named at
# the next grant) and rebooting (a power-on reset, off 0.1 s) at t = 0.5 s.
# Each verdict must report the fault with the board's words and counters;
# the rebooted image must boot again on the trial clock (its boot line as
# long after the power-on as the first one after t = 0), and two runs with
# the reboot must give byte-identical logs.
# usage: board_process_faults_trial.sh LGMD_RIG IMAGES_DIR WORKDIR
set -euo pipefail
rig=$1 images=${RIG_BOARD_IMAGES_DIR:-$2} work=$3
image="$images/fc-firmware.elf"
[ -f "$image" ] || { echo "FAIL: $image: no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)"; exit 1; }
rm -rf "$work"
mkdir -p "$work"
scenario() {  # NAME PROCESSES
  cat > "$work/$1.yaml" <<YAML
name: $1
duration_s: 1.2
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
processes: $2
pass: {collision: ignored}
YAML
}
scenario crash '{at_s: 0.5, fc: crash}'
scenario hang '{at_s: 0.5, fc: hang}'
scenario reboot '{at_s: 0.5, fc: reboot, reboot_down_s: 0.1}'
status=0
for s in crash hang reboot reboot2; do
  f=$s; [ "$s" = reboot2 ] && f=reboot
  "$rig" run "$work/$f.yaml" --out "$work/$s" --save-camera-every 0 --firmware fc=board --board-image "fc=$image" \
    > "$work/$s.txt" 2>&1 || true
done
python3 - "$work" <<'PY' || status=1
import json, re, sys
work = sys.argv[1]
ok = True
def check(cond, what):
    global ok
    print(("ok: " if cond else "FAIL: ") + what)
    ok = ok and cond
def verdict(s): return json.load(open(f"{work}/{s}/verdict.json"))

v = verdict("crash")
pf = v["process_faults"]
check(v["firmwares"][0]["kind"] == "board", "the FC is the board image " + str(v["firmwares"][0]))
check(len(pf) == 1 and pf[0]["firmware"] == "fc" and pf[0]["fault"] == "crash" and pf[0]["applied_s"] == 0.5,
      "FC crash: reported as struck at 0.5 s " + str(pf))
check("board power removed at 500000 us" in pf[0]["what"], "FC crash: a power loss: " + pf[0]["what"])
check(v["counters"]["process_faults_applied"] == 1 and v["completed"] and v["firmware_failure"] == "",
      "FC crash: counted, no firmware failure, the trial ran to its end")

v = verdict("hang")
pf = v["process_faults"][0]
check("hang detector named it" in pf["what"] and "board CPU stuck since 500000 us" in pf["what"],
      "FC hang: named at the next grant: " + pf["what"])
check(v["counters"]["process_hangs_named"] == 1 and v["completed"] and v["firmware_failure"] == "",
      "FC hang: counted, no firmware failure, the trial ran to its end")
check(v["wall_time_s"] < 60, "FC hang: no wall-clock wait (%.1f s)" % v["wall_time_s"])

v = verdict("reboot")
pf = v["process_faults"][0]
check(pf["restarted_s"] == 0.6 and v["counters"]["process_restarts"] == 1 and v["firmware_failure"] == "",
      "FC reboot: restarted at 0.6 s " + str(pf))
boots = [float(m.group(1)) for m in re.finditer(r"^([0-9.]+)\S*\s.*fc: boot imu=ok", open(f"{work}/reboot/console_fc.log").read(), re.M)]
check(len(boots) == 2, "FC reboot: booted twice " + str(boots))
if len(boots) == 2:
    check(abs((boots[1] - 0.6) - boots[0]) < 1e-3, "FC reboot: the boot line as long after the power-on (%s)" % boots)
# The image's own clock (its console's t=...ms) starts again from 0 at the power-on.
own = re.findall(r"^([0-9.]+) fc: t=(\d+)ms mode disarmed", open(f"{work}/reboot/console_fc.log").read(), re.M)
check(len(own) == 2 and own[0][1] == own[1][1] and abs(float(own[1][0]) - float(own[0][0]) - 0.6) < 1e-6,
      "FC reboot: the image's own clock restarts from 0 at the power-on " + str(own))
sys.exit(0 if ok else 1)
PY
for f in timeline.csv link_detector_fc.log console_fc.log lgmd-detector.stderr; do
  if cmp -s "$work/reboot/$f" "$work/reboot2/$f"; then echo "same across the reboot: $f"
  else echo "FAIL: $f differs between two runs with an FC board reboot"; status=1; fi
done
strip() { grep -v -e '"wall_time_s"' -e '"real_time_factor"' "$1"; }
diff <(strip "$work/reboot/verdict.json") <(strip "$work/reboot2/verdict.json") > /dev/null ||
  { echo "FAIL: verdict.json differs across the FC board reboot"; status=1; }
exit $status
