#!/usr/bin/env bash
# lgmd-rig run --realtime --board fc=DEV,console=DEV2,can=vcan0 against a
# stand-in HIL board: the host FC, free-running, its USART2 and USART3
# behind PTY relays and its I2C, SPI, GPIO and motor reports on vcan0
# (scripts/board-standin.sh fc). The trial passes with the vehicle flown
# from the motor reports off the interface, its sensors found at boot and
# served on it, and its telemetry radio heard through it; the verdict names
# the device. The stand-in going away mid-trial is a hang-up the verdict
# names. Label socketcan: needs vcan0 (.ci/steps/30-socketcan.sh: UML).
# Inside UML every CAN frame and context switch is slow: the host FC's
# sensor transactions (about 2500 a second at its 500 Hz loop) do not keep
# up with the wall clock there, so the bound on lateness is wide and the
# flight is checked to boot with every sensor and take off, not to hover.
# With IMAGE (fc-firmware-hil.elf) the stand-in is that board image
# free-running in the STM32F407 emulator (board-standin.sh --image), which
# sends the frames and bytes the real HIL board would. Inside UML each
# sensor-bus round trip through the rig takes about 20 ms of wall time, so
# the image's own clock runs at a few per cent of the wall clock (the
# stand-in waits for each answer, stm32f4-standin --reply-wait-ms): in the
# trial's 6 s it boots, finds every sensor and its radio over vcan0, takes
# the typed mission and arms on its console, and sends telemetry and motor
# reports, but does not get as far as taking off.
# usage: fc_board_standin_trial.sh LGMD_RIG STANDIN_SH BIN_DIR WORKDIR [IMAGE]
set -euo pipefail
support=$(cd "$(dirname "$0")/../../support/scripts" && pwd)
source "$support/realtime_trial.sh"
rig=$1 standin=$2 bin=$3 work=$4 image=${5:-}
image_args=()
[ -n "$image" ] && image_args=(--image "$image")
rm -rf "$work"; mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }

cat > "$work/hover.yaml" <<'YAML'
name: fc-standin-hover
description: take-off and hover; the FC is a HIL board on two serial devices and vcan0
seed: 1
duration_s: 6
vehicle: quad330
arena: {size_m: [10, 6, 3], floor_texture: noise, wall_texture: checker}
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
camera: {width_px: 99, height_px: 72, horizontal_fov_deg: 60, fps: 30}
pass:
  collision: forbidden
YAML

start_standin() {  # DIR: the stand-in in the background ($standin_pid); its NAME=DEVICE lines in DIR/devices
  RIG_BIN=$bin "$standin" fc --can vcan0 --dir "$1" "${image_args[@]}" > "$1.devices" 2> "$1.err" &
  standin_pid=$!
  for _ in $(seq 200); do [ "$(grep -c = "$1.devices" 2>/dev/null)" = 3 ] && return 0; sleep 0.05; done
  fail "the stand-in printed no devices: $(cat "$1.devices" "$1.err")"
  return 1
}
board_arg() {  # DIR -> fc=...,console=...,can=...
  tr '\n' ',' < "$1.devices" | sed 's/,$//'
}

# 1. A whole trial against the stand-in.
start_standin "$work/s1"
head -1 "$work/s1.devices" | grep -q '^fc=/dev/pts/' || fail "first line is not fc=/dev/pts/N: $(cat "$work/s1.devices")"
rc=0
"$rig" run "$work/hover.yaml" --realtime --max-behind-ms 60000 --board "$(board_arg "$work/s1")" \
  --save-camera-every 0 --out "$work/run" > "$work/run.txt" 2>&1 || rc=$?
[ "$rc" = 0 ] || fail "trial: exit status $rc: $(tail -8 "$work/run.txt")"
fc_dev=$(sed -n 's/^fc=//p' "$work/s1.devices")
grep -q "fc: device $fc_dev (USART2" "$work/run.txt" || fail "the run does not announce the FC's devices: $(head -5 "$work/run.txt")"
grep -q "fc: boot imu=ok flow=ok ranger=ok radio=ok pwm=ok" "$work/run/console_fc.log" ||
  fail "the FC did not find every sensor on the interface at boot: $(grep boot "$work/run/console_fc.log")"
if [ -n "$image" ]; then
  grep -q "ok arm" "$work/run/console_fc.log" || fail "the image did not take the typed arm command: $(tail -3 "$work/run/console_fc.log")"
fi
python3 - "$work/run/verdict.json" "$fc_dev" "$image" <<'PY' || status=1
import json, sys
v = json.load(open(sys.argv[1]))
image = sys.argv[3]
p = []
if v["result"] != "pass": p.append("result %s: %s" % (v["result"], v["reasons"]))
fc = v["firmwares"][0]
if fc["kind"] != "device" or not fc["image"].startswith(sys.argv[2]) or "vcan0" not in fc["image"]:
    p.append("fc firmware record " + str(fc))
modes = [m["mode"] for m in v.get("fc_modes", [])]
if not image and "takeoff" not in modes: p.append("the FC never took off: modes %s" % modes)
c = v["counters"]
least_frames, least_reports = (300, 1) if image else (1000, 100)
for k, least in [("fc_device_can_frames_received", least_frames), ("fc_device_can_frames_sent", least_frames),
                 ("fc_device_motor_reports", least_reports), ("telemetry_packets", 5)]:
    if c.get(k, 0) < least: p.append("%s %s < %d" % (k, c.get(k), least))
if c.get("fc_device_can_frames_rejected", 0) != 0: p.append("rejected frames %d" % c["fc_device_can_frames_rejected"])
if p: print("FAIL: trial: " + "; ".join(p)); sys.exit(1)
rt = v["realtime"]
print("ok: trial: passed; %d frames in, %d out, %d motor reports off vcan0, %d telemetry packets; "
      "%d of %d world steps late, worst %.1f ms" %
      (c["fc_device_can_frames_received"], c["fc_device_can_frames_sent"], c["fc_device_motor_reports"],
       c["telemetry_packets"], rt["late_steps"], rt["world_steps"], rt["worst_late_ms"]))
PY
kill $standin_pid; wait $standin_pid || true
[ -L "$work/s1/fc" ] && fail "the stand-in left its symlink"
[ -z "$image" ] || sed -n 's/^stm32f4-standin: /stand-in: /p' "$work/s1.err"

# 2. The stand-in goes away mid-trial (the rig's hang-up detection; not
# again for the image, whose PTYs close the same way, inside UML's time).
[ -z "$image" ] || exit $status
start_standin "$work/s2"
"$rig" run "$work/hover.yaml" --realtime --max-behind-ms 60000 --board "$(board_arg "$work/s2")" --duration-s 60 \
  --save-camera-every 0 --out "$work/hup" > "$work/hup.txt" 2>&1 &
pid=$!
wait_for_timeline "$work/hup" 300
kill $standin_pid; wait $standin_pid || true
rc=0
wait $pid || rc=$?
[ "$rc" = 1 ] || fail "hang-up: exit status $rc, expected 1: $(tail -5 "$work/hup.txt")"
python3 "$support/hang_up_verdict.py" "$work/hup/verdict.json" fc-firmware || status=1
exit $status
