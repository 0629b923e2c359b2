#!/usr/bin/env bash
# lgmd-rig run --realtime: a short hover on the wall clock completes, passes
# its judgement, flies (the free-running FC's motor outputs reached the
# world) and reports its lateness in verdict.json; a world slowed past the
# bound fails as fallen behind, with that reason alone; SIGINT still ends it
# with a verdict that says so; options that need --realtime, and scenarios
# the wall-clock loop does not drive, are refused. Behaviour only: no
# assertion on how late anything was, so a busy machine cannot fail it
# (the first run's bound is generous for that reason).
# usage: realtime_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"; mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }

cat > "$work/hover.yaml" <<'YAML'
name: realtime-hover
description: take-off and hover with nothing in the way, on the wall clock
seed: 1
duration_s: 6
vehicle: quad330
arena: {size_m: [10, 6, 3], floor_texture: noise, wall_texture: checker}
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
camera: {width_px: 99, height_px: 72, horizontal_fov_deg: 60, fps: 30}
pass:
  collision: forbidden
YAML

no_leftovers() {  # PID LABEL: nothing of that rig left in /dev/shm or as a process
  local left
  left=$(ls /dev/shm | grep "^lgmd-rig-$1-" || true)
  [ -z "$left" ] || fail "$2: /dev/shm still holds $left"
  for c in $3; do
    for _ in $(seq 50); do kill -0 "$c" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$c" 2>/dev/null && { fail "$2: firmware process $c outlived the rig"; kill -9 "$c"; }
  done
  return 0
}

# 1. A hover on the wall clock.
out=$work/hover
rc=0
"$rig" run "$work/hover.yaml" --realtime --max-behind-ms 5000 --save-camera-every 0 --out "$out" \
  > "$work/hover.txt" 2>&1 || rc=$?
[ "$rc" = 0 ] || fail "hover: exit status $rc: $(tail -8 "$work/hover.txt")"
grep -q "realtime (not deterministic)" "$work/hover.txt" || fail "hover: the run does not say it is not deterministic"
python3 - "$out" <<'PY' || status=1
import csv, json, sys
out = sys.argv[1]
v = json.load(open(out + "/verdict.json"), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
p = []
if v["result"] != "pass": p.append("result " + v["result"] + ": " + "; ".join(v["reasons"]))
if v["completed"] is not True: p.append("not completed")
if v["clock"] != "realtime": p.append("clock is " + str(v["clock"]))
if v["deterministic"] is not False: p.append("deterministic is " + str(v["deterministic"]))
rt = v["realtime"]
if not isinstance(rt, dict): p.append("no realtime record")
else:
    for k in ("world_steps", "late_steps"):
        if not isinstance(rt.get(k), int): p.append(k + " is not a count")
    for k in ("worst_late_ms", "total_late_ms", "max_behind_ms"):
        if not isinstance(rt.get(k), (int, float)) or rt[k] < 0: p.append(k + " missing or negative")
    if rt.get("world_steps") != 6000: p.append("world_steps %s, expected 6000 (6 s of 1 ms steps)" % rt.get("world_steps"))
    if isinstance(rt.get("late_steps"), int) and rt["late_steps"] > rt.get("world_steps", 0): p.append("more late steps than steps")
    if rt.get("max_behind_ms") != 5000: p.append("max_behind_ms %s, expected 5000" % rt.get("max_behind_ms"))
    if rt.get("fell_behind") is not None: p.append("fell_behind " + str(rt["fell_behind"]))
c = v["counters"]
if c["detector_link_results_decoded"] == 0: p.append("no detector results crossed the link")
if c["link_detector_fc_chars_delivered"] == 0: p.append("the link delivered nothing to the FC")
if c["fc_sensor_bus_requests"] == 0: p.append("the FC's sensor bus was never served")
if c["telemetry_packets"] == 0: p.append("no telemetry reached the ground station")
z = [float(r["z_m"]) for r in csv.DictReader(open(out + "/timeline.csv"))]
if max(z) < 0.5: p.append("the vehicle never climbed past 0.5 m (max %.3f): the FC's motor outputs did not fly it" % max(z))
if p: print("FAIL: hover: " + "; ".join(p)); sys.exit(1)
print("ok: hover: passed, flew to %.2f m, %d of %d steps late, worst %.3f ms" %
      (max(z), rt["late_steps"], rt["world_steps"], rt["worst_late_ms"]))
PY
for log in timeline.csv console_fc.log link_detector_fc.log sensor_bus_fc.candump ground_station.csv \
           fc-firmware.stderr lgmd-detector.stderr; do
  [ -f "$out/$log" ] || fail "hover: no $log"
done
grep -q "did not end cleanly" "$out/verdict.json" && fail "hover: a firmware did not end cleanly at shutdown"

# 2. A world that cannot keep up: 3 ms of work in every 1 ms step against a
# 50 ms bound falls behind within a few dozen steps, however fast the host.
out=$work/behind
rc=0
"$rig" run "$work/hover.yaml" --realtime --realtime-step-load-us 3000 --max-behind-ms 50 --save-camera-every 0 \
  --out "$out" > "$work/behind.txt" 2>&1 || rc=$?
[ "$rc" = 1 ] || fail "behind: exit status $rc, expected 1: $(tail -5 "$work/behind.txt")"
python3 - "$out/verdict.json" <<'PY' || status=1
import json, sys
v = json.load(open(sys.argv[1]))
p = []
if v["result"] != "fail": p.append("result " + v["result"])
if v["completed"] is not False: p.append("completed")
if len(v["reasons"]) != 1 or "fell behind the wall clock" not in v["reasons"][0]:
    p.append("reasons are not the one fell-behind reason: " + str(v["reasons"]))
rt = v["realtime"]
if not rt or not rt.get("fell_behind"): p.append("realtime.fell_behind is empty")
elif rt["worst_late_ms"] <= 50: p.append("worst_late_ms %s is not over the bound" % rt["worst_late_ms"])
if v["firmware_failure"]: p.append("firmware failure " + v["firmware_failure"])
if p: print("FAIL: behind: " + "; ".join(p)); sys.exit(1)
print("ok: behind: " + v["reasons"][0])
PY

# 3. SIGINT in the middle of a wall-clock trial.
out=$work/sigint
"$rig" run "$work/hover.yaml" --realtime --duration-s 60 --save-camera-every 0 --out "$out" > "$work/sigint.txt" 2>&1 &
pid=$!
for _ in $(seq 300); do
  [ -f "$out/timeline.csv" ] && [ "$(stat -c %s "$out/timeline.csv")" -gt 20000 ] && break
  sleep 0.1
done
children=$(pgrep -P $pid || true)
kill -INT $pid
rc=0
wait $pid || rc=$?
[ "$rc" = 130 ] || fail "sigint: exit status $rc, expected 130: $(tail -5 "$work/sigint.txt")"
python3 - "$out/verdict.json" <<'PY' || status=1
import json, sys
v = json.load(open(sys.argv[1]))
p = []
if v["interrupted_by"] != "SIGINT": p.append("interrupted_by " + str(v["interrupted_by"]))
if v["completed"] is not False: p.append("completed")
if v["clock"] != "realtime": p.append("clock " + str(v["clock"]))
if "did not end cleanly" in v["firmware_failure"]: p.append(v["firmware_failure"])
if p: print("FAIL: sigint: " + "; ".join(p)); sys.exit(1)
print("ok: sigint: verdict says interrupted")
PY
[ -s "$out/console_fc.log" ] || fail "sigint: console_fc.log empty (not flushed)"
no_leftovers $pid sigint "$children"

# 4. Refusals, each naming what.
rc=0; "$rig" run "$work/hover.yaml" --max-behind-ms 50 --out "$work/x" > "$work/r1.txt" 2>&1 || rc=$?
[ "$rc" = 2 ] && grep -q "need --realtime" "$work/r1.txt" || fail "--max-behind-ms without --realtime: $rc $(cat "$work/r1.txt")"
rc=0; "$rig" run "$work/hover.yaml" --realtime --max-behind-ms 0 --out "$work/x" > "$work/r2.txt" 2>&1 || rc=$?
[ "$rc" = 2 ] && grep -q "max-behind-ms '0'" "$work/r2.txt" || fail "--max-behind-ms 0: $rc $(cat "$work/r2.txt")"
sed 's/^pass:/processes: {at_s: 2.0, detector: crash}\npass:/' "$work/hover.yaml" > "$work/crash.yaml"
rc=0; "$rig" run "$work/crash.yaml" --realtime --out "$work/x" > "$work/r3.txt" 2>&1 || rc=$?
[ "$rc" = 1 ] && grep -q "processes" "$work/r3.txt" || fail "--realtime with processes.*: $rc $(cat "$work/r3.txt")"
rc=0; "$rig" sweep "$work/hover.yaml" --realtime > "$work/r4.txt" 2>&1 || rc=$?
[ "$rc" = 2 ] && grep -q "for \`run\` only" "$work/r4.txt" || fail "sweep --realtime: $rc $(cat "$work/r4.txt")"
for who in fc detector; do  # refused before the image is read, so any file stands in for it
  rc=0; "$rig" run "$work/hover.yaml" --realtime --firmware "$who=board" --board-image "$who=$rig" --out "$work/x" \
    > "$work/r5.txt" 2>&1 || rc=$?
  [ "$rc" = 1 ] && grep -q "firmware $who=board" "$work/r5.txt" || fail "--realtime with $who=board: $rc $(cat "$work/r5.txt")"
done
[ $status = 0 ] && echo "ok: refusals"
exit $status
