#!/usr/bin/env bash
# lgmd-rig run --realtime --board detector=DEV, with a stand-in board: a
# host lgmd-detector free-running behind a PTY relay (scripts/board-standin.py)
# is the device. The trial passes with the detector's heartbeats decoded off
# the device and its lgmd.params acknowledged back through it (both
# directions of the link cross the tty); the verdict names the device. The
# stand-in going away mid-trial is a hang-up the verdict names. --board
# without --realtime, a path that is not a tty, and an FC board without its
# console or with one device for two USARTs are refused.
# usage: board_standin_trial.sh LGMD_RIG LGMD_DETECTOR STANDIN WORKDIR
set -euo pipefail
support=$(cd "$(dirname "$0")/../../support/scripts" && pwd)
source "$support/realtime_trial.sh"
rig=$1 detector=$2 standin=$3 work=$4
rm -rf "$work"; mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }

cat > "$work/hover.yaml" <<'YAML'
name: standin-hover
description: take-off and hover; the detector is a board on a serial device
seed: 1
duration_s: 4
vehicle: quad330
arena: {size_m: [10, 6, 3], floor_texture: noise, wall_texture: checker}
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
camera: {width_px: 99, height_px: 72, horizontal_fov_deg: 60, fps: 30}
lgmd:
  params:
    t_s: 35.5
    n_sp: 5
pass:
  collision: forbidden
YAML

start_standin() {  # DEV LOG: the stand-in in the background (pid in $standin_pid), once DEV exists
  "$standin" "$1" -- "$detector" "--usart1={tty}:115200" --node-id=2 > "$2" 2>&1 &
  standin_pid=$!
  for _ in $(seq 100); do [ -L "$1" ] && return 0; sleep 0.05; done
  fail "the stand-in never made $1: $(cat "$2")"
  return 1
}

# 1. A whole trial against the stand-in.
start_standin "$work/dev" "$work/standin.txt"
rc=0
"$rig" run "$work/hover.yaml" --realtime --max-behind-ms 5000 --board "detector=$work/dev" --save-camera-every 0 \
  --out "$work/run" > "$work/run.txt" 2>&1 || rc=$?
[ "$rc" = 0 ] || fail "trial: exit status $rc: $(tail -8 "$work/run.txt")"
grep -q "link detector_fc: device $work/dev" "$work/run.txt" || fail "the run does not announce the device"
python3 - "$work/run/verdict.json" "$work/dev" <<'PY' || status=1
import json, sys
v = json.load(open(sys.argv[1]))
p = []
if v["result"] != "pass": p.append("result %s: %s" % (v["result"], v["reasons"]))
det = v["firmwares"][1]
if det["kind"] != "device" or det["image"] != sys.argv[2]: p.append("detector firmware record " + str(det))
c = v["counters"]
if c["detector_link_heartbeats_decoded"] < 2: p.append("%d heartbeats off the device" % c["detector_link_heartbeats_decoded"])
if c["link_detector_fc_chars_delivered"] == 0: p.append("nothing relayed to the FC")
lp = v["lgmd_params"]
if not lp or not lp["accepted"] or lp["uploads"][0]["result"] != "accepted":
    p.append("lgmd.params not acknowledged through the device: " + str(lp))
if p: print("FAIL: trial: " + "; ".join(p)); sys.exit(1)
print("ok: trial: passed; %d heartbeats off the device, parameters acknowledged through it" %
      c["detector_link_heartbeats_decoded"])
PY
kill $standin_pid; wait $standin_pid || true
[ -L "$work/dev" ] && fail "the stand-in left its symlink"

# 2. The device hangs up mid-trial.
start_standin "$work/dev2" "$work/standin2.txt"
"$rig" run "$work/hover.yaml" --realtime --max-behind-ms 5000 --board "detector=$work/dev2" --duration-s 60 \
  --save-camera-every 0 --out "$work/hup" > "$work/hup.txt" 2>&1 &
pid=$!
wait_for_timeline "$work/hup" 200
kill $standin_pid; wait $standin_pid || true
rc=0
wait $pid || rc=$?
[ "$rc" = 1 ] || fail "hang-up: exit status $rc, expected 1: $(tail -5 "$work/hup.txt")"
python3 "$support/hang_up_verdict.py" "$work/hup/verdict.json" "$work/dev2" || status=1

# 3. Refusals.
rc=0; "$rig" run "$work/hover.yaml" --board "detector=$work/dev" --out "$work/x" > "$work/r1.txt" 2>&1 || rc=$?
[ "$rc" = 2 ] && grep -q "need --realtime" "$work/r1.txt" || fail "--board without --realtime: $rc $(cat "$work/r1.txt")"
: > "$work/plain-file"
rc=0; "$rig" run "$work/hover.yaml" --realtime --board "detector=$work/plain-file" --out "$work/x" > "$work/r2.txt" 2>&1 || rc=$?
[ "$rc" = 1 ] && grep -q "plain-file" "$work/r2.txt" || fail "a non-tty device: $rc $(cat "$work/r2.txt")"
rc=0; "$rig" run "$work/hover.yaml" --realtime --board "fc=$work/dev" --out "$work/x" > "$work/r3.txt" 2>&1 || rc=$?
[ "$rc" = 2 ] && grep -q "console=DEV2 is missing" "$work/r3.txt" || fail "--board fc= without console=: $rc $(cat "$work/r3.txt")"
rc=0; "$rig" run "$work/hover.yaml" --realtime --board "fc=$work/dev,console=$work/dev,can=vcan0" --out "$work/x" > "$work/r4.txt" 2>&1 || rc=$?
[ "$rc" = 1 ] && grep -q "two USARTs, two devices" "$work/r4.txt" || fail "--board fc= with one device twice: $rc $(cat "$work/r4.txt")"
[ $status = 0 ] && echo "ok: refusals"
exit $status
