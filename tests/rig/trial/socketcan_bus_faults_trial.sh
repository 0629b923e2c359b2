#!/usr/bin/env bash
# A sensor-bus fault on the SocketCAN path: the hovering trial on vcan0
# with CAN frame loss and a bus-off window. The rig's counters must show
# both struck, the FC's fault telemetry must show the timeouts, and the
# vehicle must still fly (the FC's master gives up in simulated time on a
# lost frame: BusReplyDue{kBusReplyNever} on the lockstep socket, no wall
# wait). Needs vcan0 up (scripts/in-uml.sh).
# usage: socketcan_bus_faults_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"; mkdir -p "$work"
ip link show vcan0 >/dev/null 2>&1 || { echo "FAIL: no vcan0 (run inside scripts/in-uml.sh)"; exit 1; }
cat > "$work/s.yaml" <<'YAML'
name: socketcan-bus-faults
duration_s: 4
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
sensor_bus:
  transport: socketcan
  interface: vcan0
  faults:
    frame_loss_rate: 0.002
    bus_off_windows: [{from_s: 1.5, to_s: 1.51}]
YAML
"$rig" run "$work/s.yaml" --save-camera-every 0 --out "$work/out" | tee "$work/run.txt" ||
  { echo "FAIL: the trial on vcan0 did not pass"; exit 1; }
python3 - "$work/out" <<'PY'
import csv, json, sys
out = sys.argv[1]
v = json.load(open(f"{out}/verdict.json"))
c = v["counters"]
assert c.get("sensor_bus_frames_lost", 0) > 0 and c.get("sensor_bus_bus_off_frames", 0) > 0, c
assert v["faults_not_applied"] == [], v["faults_not_applied"]
with open(f"{out}/ground_station.csv", newline="") as gs:
    last = [r for r in csv.DictReader(gs) if r["kind"] == "faults"][-1]
f = {k: int(x) for k, x in last.items() if k not in ("t_s", "kind") and x}
assert f["bus_timeouts"] > 0 and f["imu_errors"] > 0, f"the FC saw no bus timeouts: {f}"
print("ok: frame loss and a bus-off window on vcan0, counted by the rig and timed out by the FC:", f)
PY
