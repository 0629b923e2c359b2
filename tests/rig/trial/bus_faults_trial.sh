#!/usr/bin/env bash
# Sensor-bus faults in whole trials, a hovering vehicle each time:
#   rates    frame loss, response delay past the driver's timeout, I2C NACKs
#            all run long: each counted, and the FC's own sensor error and
#            bus-timeout telemetry above the control's; run twice, the logs
#            the same byte for byte.
#   windows  a bus-off window, a babbler that takes the whole bus, a stuck
#            I2C bus and a clock stretch past the timeout, each 10 ms in its
#            own place: each counted, and the FC's IMU errors rise across
#            each window and nowhere else.
#   corrupt  bit errors: CRC error + retransmission, so the data never
#            reaches the FC wrong and it counts (almost) nothing; a babbler
#            whose identifier beats no sensor-bus frame is named in
#            faults_not_applied and printed as a WARNING.
#   stuck    the IMU's I2C bus stuck for 200 ms: the FC loses the IMU and
#            reports failsafe within pass.failsafe_within_s of it.
# The same scenario without faults is the control.
# usage: bus_faults_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
head='duration_s: 4
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}'
printf 'name: control\n%s\n' "$head" > "$work/control.yaml"
cat > "$work/rates.yaml" <<YAML
name: rates
$head
sensor_bus:
  faults:
    frame_loss_rate: 0.002
    frame_delay_rate: 0.005
    frame_delay_us: 2000
    i2c: {nack_rate: 0.002}
YAML
cat > "$work/windows.yaml" <<YAML
name: windows
$head
sensor_bus:
  faults:
    bus_off_windows: [{from_s: 1.45, to_s: 1.46}]
    babbling: {id: 0x020, rate_hz: 10000, windows: [{from_s: 1.95, to_s: 1.96}]}
    i2c:
      stuck_windows: [{from_s: 2.45, to_s: 2.46}]
      clock_stretch_windows: [{from_s: 2.95, to_s: 2.96}]
      clock_stretch_us: 5000
YAML
cat > "$work/corrupt.yaml" <<YAML
name: corrupt
$head
sensor_bus:
  faults:
    corruption_rate: 0.1
    babbling: {id: 0x7FF, rate_hz: 10000, windows: [{from_s: 1, to_s: 3}]}
YAML
cat > "$work/stuck.yaml" <<YAML
name: stuck
duration_s: 5
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
sensor_bus:
  faults:
    i2c: {address: 0x68, stuck_windows: [{from_s: 3.5, to_s: 3.7}]}
pass: {collision: ignored, failsafe_within_s: 0.2, mode_after_fault: failsafe}
YAML
for s in control rates windows corrupt stuck; do
  "$rig" run "$work/$s.yaml" --save-camera-every 0 --out "$work/$s" > "$work/$s.txt" || true
  cat "$work/$s.txt"
done
"$rig" run "$work/rates.yaml" --save-camera-every 0 --out "$work/rates-again" > /dev/null || true
for f in sensor_bus_fc.candump ground_station.csv timeline.csv console_fc.log; do
  cmp "$work/rates/$f" "$work/rates-again/$f" || { echo "FAIL: $f differs between two runs of one seed"; exit 1; }
done
grep -q "WARNING: fault configured but never applied: sensor_bus.faults.babbling" "$work/corrupt.txt" ||
  { echo "FAIL: no warning for the babbler that beats nothing"; exit 1; }
grep -q "stuck (seed 1): PASS" "$work/stuck.txt" || { echo "FAIL: the stuck-IMU trial did not pass"; exit 1; }
python3 - "$work" <<'PY'
import csv, json, sys
w = sys.argv[1]
def verdict(run): return json.load(open(f"{w}/{run}/verdict.json"))
def fc_faults(run):
    """The FC's fault telemetry: [(t_s, {imu_errors: n, ...}), ...]"""
    out = []
    with open(f"{w}/{run}/ground_station.csv", newline="") as f:
        for r in csv.DictReader(f):
            if r["kind"] == "faults":
                out.append((float(r["t_s"]), {k: int(x) for k, x in r.items() if k not in ("t_s", "kind") and x}))
    return out
def at(rows, t_s):  # the last report at or before t_s
    return [f for t, f in rows if t <= t_s][-1]

control = verdict("control")
assert not any(k.startswith("sensor_bus_") for k in control["counters"]), "control run counts bus faults"
assert control["faults_not_applied"] == []
k = fc_faults("control")[-1][1]

v = verdict("rates")
c = v["counters"]
for name in ("sensor_bus_frames_lost", "sensor_bus_responses_delayed", "sensor_bus_i2c_nacks"):
    assert c.get(name, 0) > 0, f"{name} not applied: {c}"
assert v["faults_not_applied"] == [], v["faults_not_applied"]
f = fc_faults("rates")[-1][1]
print("FC fault telemetry, rates:", f, "control:", k)
for key in ("imu_errors", "flow_errors", "bus_timeouts"):
    assert f[key] > k[key], f"the FC did not see the bus faults in {key} ({f[key]} vs {k[key]})"

v = verdict("windows")
c = v["counters"]
for name in ("sensor_bus_bus_off_frames", "sensor_bus_babble_frames_hit", "sensor_bus_babble_blocked_frames",
             "sensor_bus_i2c_stuck_transfers", "sensor_bus_i2c_stretched_transfers"):
    assert c.get(name, 0) > 0, f"{name} not applied: {c}"
assert v["faults_not_applied"] == [], v["faults_not_applied"]
rows = fc_faults("windows")
for name, start in (("bus_off", 1.45), ("babbling", 1.95), ("i2c stuck", 2.45), ("clock stretch", 2.95)):
    before, after = at(rows, start), at(rows, start + 0.1)
    rise = after["imu_errors"] - before["imu_errors"]
    print(f"{name}: FC imu errors {before['imu_errors']} -> {after['imu_errors']}")
    assert rise >= 3, f"{name}: the FC's IMU errors rose by {rise} across its window"
assert rows[-1][1]["imu_errors"] - at(rows, 3.06)["imu_errors"] == 0, "IMU errors after the last window"
assert at(rows, 1.4)["imu_errors"] == 0, "IMU errors before the first window"

v = verdict("corrupt")
c = v["counters"]
assert c["sensor_bus_frames_corrupted"] > 0 and c["sensor_bus_retransmissions"] >= c["sensor_bus_frames_corrupted"], c
assert c["sensor_bus_babble_frames_hit"] == 0, c
assert v["faults_not_applied"] == ["sensor_bus.faults.babbling"], v["faults_not_applied"]
f = fc_faults("corrupt")[-1][1]
print("FC fault telemetry, corrupt:", f)
assert f["imu_errors"] + f["flow_errors"] + f["ranger_errors"] <= 2, f"bit errors reached the FC as errors: {f}"

v = verdict("stuck")
assert v["counters"]["sensor_bus_i2c_stuck_transfers"] > 0, v["counters"]
assert v["fc_failsafe_after_fault_s"] is not None and v["fc_failsafe_after_fault_s"] <= 0.2, v
print("ok: every sensor-bus fault applied, counted and seen by the FC; bit errors hidden by CAN; the lost IMU is a failsafe")
PY
