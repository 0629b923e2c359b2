#!/usr/bin/env bash
# SIGINT or SIGTERM in the middle of a trial: the rig ends it at the next
# quantum and exits 128+signal, leaving a verdict.json that says it did not
# complete and why, every log flushed, nothing of an earlier trial in the
# folder, no shared memory and no firmware process.
# usage: interrupt_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
status=0
fail() { echo "FAIL: $*"; status=1; }

for sig in INT TERM; do
  out=$work/$sig
  rm -rf "$out"; mkdir -p "$out/camera"
  # What an earlier trial of another scenario left in the folder.
  printf '{"result": "pass", "scenario": "arena-static-left"}\n' > "$out/verdict.json"
  : > "$out/trajectory.png"
  : > "$out/camera/frame_09999.png"
  "$rig" run hover-push-left --duration-s 60 --save-camera-every 0 --out "$out" > "$work/$sig.txt" 2>&1 &
  pid=$!
  # Bounded wait until the flight is under way (timeline rows are written
  # every 10 ms of simulated time; the file holds a header at first).
  for _ in $(seq 600); do
    [ -f "$out/timeline.csv" ] && [ "$(stat -c %s "$out/timeline.csv")" -gt 200000 ] && break
    sleep 0.1
  done
  children=$(pgrep -P $pid || true)
  kill -$sig $pid
  rc=0
  wait $pid || rc=$?
  expected=$((128 + $(kill -l $sig)))
  [ "$rc" = "$expected" ] || fail "SIG$sig: exit status $rc, expected $expected: $(tail -5 "$work/$sig.txt")"
  python3 - "$out/verdict.json" "SIG$sig" <<'PY' || status=1
import json, sys
v = json.load(open(sys.argv[1]), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
sig = sys.argv[2]
problems = []
if v.get("scenario") != "hover-push-left": problems.append("verdict is of " + str(v.get("scenario")))
if v.get("completed") is not False: problems.append("completed is " + str(v.get("completed")))
if v.get("interrupted_by") != sig: problems.append("interrupted_by is " + str(v.get("interrupted_by")))
if v.get("result") != "fail": problems.append("result is " + str(v.get("result")))
if not any(sig in r for r in v.get("reasons", [])): problems.append("no reason names " + sig)
if problems: print("FAIL: " + sig + ": " + "; ".join(problems)); sys.exit(1)
print("ok: " + sig + ": verdict says interrupted, not completed")
PY
  for log in timeline.csv console_fc.log sensor_bus_fc.candump sensor_bus_detector.candump ground_station.csv \
             link_detector_fc.log fc-firmware.stderr lgmd-detector.stderr; do
    [ -f "$out/$log" ] || fail "SIG$sig: no $log"
  done
  for log in console_fc.log sensor_bus_detector.candump ground_station.csv; do
    [ -s "$out/$log" ] || fail "SIG$sig: $log is empty (not flushed)"
  done
  [ -e "$out/camera/frame_09999.png" ] && fail "SIG$sig: an earlier trial's camera frame is still there"
  [ -s "$out/trajectory.png" ] || fail "SIG$sig: no plot of this trial"
  left=$(ls /dev/shm | grep "^lgmd-rig-$pid-" || true)
  [ -z "$left" ] || fail "SIG$sig: /dev/shm still holds $left"
  for c in $children; do
    for _ in $(seq 50); do kill -0 "$c" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$c" 2>/dev/null && { fail "SIG$sig: firmware process $c outlived the rig"; kill -9 "$c"; }
  done
  [ $status = 0 ] && echo "ok: SIG$sig: logs flushed, nothing stale, nothing left"
done
exit $status
