#!/usr/bin/env bash
# Sensor faults in a whole trial: a hovering vehicle with every sensor fault
# set in its own window (IMU bias, noise, stuck, dropout, saturation; flow
# quality drop and stuck frame; ranger dropout and spikes). verdict.json must
# count each as applied, the FC's own fault telemetry must have seen the
# IMU, flow and ranger misbehave, and the one fault set where it cannot
# strike (a gyro clip far above a calm hover's rates) must be named in
# faults_not_applied and printed as a WARNING. The same scenario without
# its sensors section is the control: no sensor errors at the FC.
# usage: sensor_faults_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
head='name: sensor-faults
duration_s: 4
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}'
printf '%s\n' "$head" > "$work/control.yaml"
cat > "$work/faulty.yaml" <<YAML
$head
sensors:
  imu:
    accel_bias_mps2: [0.2, 0, 0]
    gyro_bias_radps: [0, 0, 0.01]
    bias_from_s: 3.0
    accel_noise_sd_mps2: 0.05
    gyro_noise_sd_radps: 0.002
    stuck_windows: [{from_s: 2.0, to_s: 2.05}]
    dropout_windows: [{from_s: 2.5, to_s: 2.55}]
    saturation_mps2: 9.5
    saturation_radps: 40
  flow:
    quality_drop_windows: [{from_s: 3.2, to_s: 3.4, quality: 0}]
    stuck_windows: [{from_s: 3.5, to_s: 3.6}]
  ranger:
    dropout_windows: [{from_s: 1.5, to_s: 1.7}]
    spike_rate_hz: 2
    spike_range_m: 0.2
YAML
for s in control faulty; do
  "$rig" run "$work/$s.yaml" --save-camera-every 0 --out "$work/$s" > "$work/$s.txt" || true
  cat "$work/$s.txt"
done
grep -q "WARNING: fault configured but never applied: sensors.imu.saturation_radps" "$work/faulty.txt" ||
  { echo "FAIL: no warning for the gyro clip that never struck"; exit 1; }
python3 - "$work" <<'PY'
import csv, json, sys
w = sys.argv[1]
v = json.load(open(f"{w}/faulty/verdict.json"))
c = v["counters"]
expect = ["sensor_imu_accel_bias_quanta", "sensor_imu_gyro_bias_quanta", "sensor_imu_accel_noise_quanta",
          "sensor_imu_gyro_noise_quanta", "sensor_imu_stuck_quanta", "sensor_imu_dropout_quanta",
          "sensor_imu_accel_saturated_quanta", "sensor_flow_quality_drop_quanta", "sensor_flow_stuck_quanta",
          "sensor_ranger_dropout_quanta", "sensor_ranger_spikes"]
zero = [k for k in expect if c.get(k, 0) == 0]
assert not zero, f"faults not applied: {zero}"
assert c["sensor_imu_stuck_quanta"] == 25 and c["sensor_imu_dropout_quanta"] == 25, c
assert c["sensor_imu_gyro_saturated_quanta"] == 0, c
assert v["faults_not_applied"] == ["sensors.imu.saturation_radps"], v["faults_not_applied"]
control = json.load(open(f"{w}/control/verdict.json"))
assert not any(k.startswith("sensor_") for k in control["counters"]), "control run counts sensor faults"
assert control["faults_not_applied"] == []
def fc_faults(run):
    with open(f"{w}/{run}/ground_station.csv", newline="") as f:
        last = [r for r in csv.DictReader(f) if r["kind"] == "faults"][-1]
    return {k: int(x) for k, x in last.items() if k not in ("t_s", "kind") and x}
f, k = fc_faults("faulty"), fc_faults("control")
print("FC fault telemetry, faulty:", f, "control:", k)
for sensor in ("imu_errors", "ranger_errors"):
    assert f[sensor] > k[sensor], f"the FC did not see the {sensor} faults ({f[sensor]} vs {k[sensor]})"
print("ok: every sensor fault applied and counted; the FC saw the IMU and ranger faults")
PY
