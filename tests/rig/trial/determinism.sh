#!/usr/bin/env bash
# The same scenario and seed twice give byte-identical logs: the timeline,
# the detector->FC link log, both sensor-bus candump logs, the ground-station
# telemetry and the FC console. (verdict.json holds the wall time and is
# compared without it.) Then a different seed must change the logs: a rig
# that ignored its seed would pass the first half.
# usage: determinism.sh LGMD_RIG SCENARIO WORKDIR
set -euo pipefail
rig=$1 scenario=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
run() { "$rig" run "$scenario" --seed "$1" --duration-s 4 --out "$work/$2" > "$work/$2.txt" || true; }
run 7 a; run 7 b; run 8 c
logs=(timeline.csv link_detector_fc.log sensor_bus_fc.candump sensor_bus_detector.candump
      ground_station.csv console_fc.log)
status=0
for f in "${logs[@]}"; do
  if [ ! -s "$work/a/$f" ]; then echo "FAIL: $f is missing or empty"; status=1; continue; fi
  if cmp -s "$work/a/$f" "$work/b/$f"; then echo "same: $f ($(wc -c < "$work/a/$f") bytes)"
  else echo "FAIL: $f differs between two runs of seed 7"; cmp "$work/a/$f" "$work/b/$f" | head -1; status=1; fi
done
strip() { grep -v -e '"wall_time_s"' -e '"real_time_factor"' "$1"; }
if diff <(strip "$work/a/verdict.json") <(strip "$work/b/verdict.json") > /dev/null; then echo "same: verdict.json (without wall time)"
else echo "FAIL: verdict.json differs"; status=1; fi
if cmp -s "$work/a/timeline.csv" "$work/c/timeline.csv" && cmp -s "$work/a/sensor_bus_fc.candump" "$work/c/sensor_bus_fc.candump"; then
  echo "FAIL: seed 8 gave the same timeline and sensor traffic as seed 7 (the seed is not used)"; status=1
else echo "differs: seed 8 vs seed 7"; fi
exit $status
