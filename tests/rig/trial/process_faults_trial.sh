#!/usr/bin/env bash
# Process faults in whole trials, on the hovering vehicle (hovering from
# about t = 4.9 s): the detector crashing, hanging and rebooting at t = 5 s,
# the FC rebooting at t = 5 s, and a fault set after the trial's end. Each
# verdict must report the fault (when it struck, what came of it, its
# counters) and the FC's reaction: failsafe hover within a second of losing
# the detector, hover again once a rebooted detector is back, disarmed
# (motors off, the vehicle falls) after its own reboot. The hang must be
# named by the rig's hang detector, not hang the trial. The detector reboot
# runs twice: its logs must be byte-identical across the reboot.
# usage: process_faults_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
scenario() {  # NAME PROCESSES PASS
  cat > "$work/$1.yaml" <<YAML
name: $1
duration_s: 7
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
processes: $2
pass: $3
YAML
}
scenario crash '{at_s: 5.0, detector: crash}' '{failsafe_within_s: 1.0, mode_after_fault: failsafe}'
scenario hang '{at_s: 5.0, detector: hang}' '{failsafe_within_s: 1.0, mode_after_fault: failsafe}'
scenario reboot '{at_s: 5.0, detector: reboot, reboot_down_s: 1.0}' '{failsafe_within_s: 1.0, mode_after_fault: hover}'
scenario fcreboot '{at_s: 5.0, fc: reboot}' '{collision: ignored, mode_after_fault: disarmed}'
scenario late '{at_s: 100, detector: crash}' '{failsafe_within_s: 1.0}'
# A wrong expectation must fail: the detector crash judged as if the FC kept hovering.
scenario wrong '{at_s: 5.0, detector: crash}' '{mode_after_fault: hover, failsafe_within_s: 0.1}'
status=0
for s in crash hang reboot reboot2 fcreboot late wrong; do
  f=$s; [ "$s" = reboot2 ] && f=reboot
  "$rig" run "$work/$f.yaml" --out "$work/$s" --save-camera-every 0 > "$work/$s.txt" 2>&1 || true
done
python3 - "$work" <<'PY' || status=1
import json, sys
work = sys.argv[1]
ok = True
def check(cond, what):
    global ok
    print(("ok: " if cond else "FAIL: ") + what)
    ok = ok and cond
def verdict(s): return json.load(open(f"{work}/{s}/verdict.json"))
def modes(v): return [m["mode"] for m in v["fc_modes"]]

v = verdict("crash")
pf = v["process_faults"]
check(v["result"] == "pass", "detector crash: passes " + str(v["reasons"]))
check(len(pf) == 1 and pf[0]["firmware"] == "detector" and pf[0]["fault"] == "crash" and pf[0]["applied_s"] == 5.0,
      "detector crash: reported as struck at 5.0 s " + str(pf))
check("signal 9" in pf[0]["what"], "detector crash: how it ended is reported")
check(v["counters"]["process_faults_applied"] == 1, "detector crash: counted")
check(0.5 <= v["fc_failsafe_after_fault_s"] <= 0.7, "detector crash: FC failsafe after the 500 ms link timeout (%s s)" % v["fc_failsafe_after_fault_s"])
check(modes(v)[-1] == "failsafe" and v["completed"] and not v["collided"], "detector crash: the FC holds failsafe hover to the end")
check(v["firmware_failure"] == "", "detector crash: an injected crash is no firmware failure")

v = verdict("hang")
pf = v["process_faults"][0]
check(v["result"] == "pass", "detector hang: passes " + str(v["reasons"]))
check("hang detector named it" in pf["what"], "detector hang: named by the hang detector: " + pf["what"])
check(v["counters"]["process_hangs_named"] == 1 and v["completed"], "detector hang: counted, and the trial ran to its end")
check(modes(v)[-1] == "failsafe", "detector hang: the FC is in failsafe")

a, b = verdict("reboot"), verdict("reboot2")
pf = a["process_faults"][0]
check(a["result"] == "pass", "detector reboot: passes " + str(a["reasons"]))
check(pf["restarted_s"] == 6.0 and a["counters"]["process_restarts"] == 1, "detector reboot: restarted at 6.0 s " + str(pf))
m = modes(a)
check("failsafe" in m and m[-1] == "hover", "detector reboot: FC failsafe while it was off, hover once it was back " + str(m))
crashed = verdict("crash")["counters"]
check(a["counters"]["detector_link_results_decoded"] > crashed["detector_link_results_decoded"] + 20,
      "detector reboot: the rebooted detector sends its results again (%d decoded, %d with the crash)" %
      (a["counters"]["detector_link_results_decoded"], crashed["detector_link_results_decoded"]))

v = verdict("fcreboot")
pf = v["process_faults"][0]
check(v["result"] == "pass", "FC reboot: passes " + str(v["reasons"]))
check(pf["firmware"] == "fc" and pf["restarted_s"] == 5.0, "FC reboot: restarted " + str(pf))
check(modes(v)[-1] == "disarmed" and v["collided"], "FC reboot: the FC comes back disarmed and the vehicle falls " + str(modes(v)))

v = verdict("late")
check(v["faults_not_applied"] == ["processes.detector"], "a fault after the end: named in faults_not_applied " + str(v["faults_not_applied"]))
check(v["process_faults"][0]["applied_s"] is None, "a fault after the end: never struck")
check(v["result"] == "fail" and any("no process fault struck" in r for r in v["reasons"]),
      "a fault after the end: pass.failsafe_within_s cannot pass " + str(v["reasons"]))

v = verdict("wrong")
r = " ".join(v["reasons"])
check(v["result"] == "fail" and "pass.mode_after_fault" in r and "pass.failsafe_within_s" in r,
      "a wrong expectation fails on both criteria: " + r)
sys.exit(0 if ok else 1)
PY
grep -q "PROCESS FAULT detector crash" "$work/crash.txt" || { echo "FAIL: lgmd-rig run does not print the process fault"; status=1; }
grep -q "WARNING: fault configured but never applied: processes.detector" "$work/late.txt" ||
  { echo "FAIL: the fault that never struck is not printed as a WARNING"; status=1; }
# Determinism across a reboot: every log the same, byte for byte.
for f in timeline.csv link_detector_fc.log sensor_bus_fc.candump sensor_bus_detector.candump ground_station.csv \
         console_fc.log lgmd-detector.stderr; do
  if cmp -s "$work/reboot/$f" "$work/reboot2/$f"; then echo "same across the reboot: $f"
  else echo "FAIL: $f differs between two runs with a detector reboot"; status=1; fi
done
strip() { grep -v -e '"wall_time_s"' -e '"real_time_factor"' "$1"; }
diff <(strip "$work/reboot/verdict.json") <(strip "$work/reboot2/verdict.json") > /dev/null ||
  { echo "FAIL: verdict.json differs across the reboot"; status=1; }
exit $status
