#!/usr/bin/env bash
# A whole trial with the FC's sensor bus on vcan0 (SocketCAN), watched by
# candump: the trial must pass, and candump must have recorded the FC's
# sensor transactions (requests from node 1 and the emulators' responses)
# as the rig's own candump log did. Needs vcan0 up (scripts/in-uml.sh).
# usage: socketcan_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"; mkdir -p "$work"
command -v candump >/dev/null || { echo "FAIL: candump not found (can-utils)"; exit 1; }
ip link show vcan0 >/dev/null 2>&1 || { echo "FAIL: no vcan0 (run inside scripts/in-uml.sh)"; exit 1; }

candump -L -r 8388608 vcan0 > "$work/candump.log" &
dump=$!
trap 'kill $dump 2>/dev/null || true' EXIT
sleep 0.2   # candump binds before the first frame (wall time, not simulated time)
status=0
"$rig" run hover-socketcan --duration-s 2 --out "$work/out" || status=$?
sleep 0.2
kill $dump; wait $dump 2>/dev/null || true
trap - EXIT

[ $status -eq 0 ] || { echo "FAIL: the trial on vcan0 did not pass (exit $status)"; cat "$work/out/verdict.json" 2>/dev/null; exit 1; }
seen=$(grep -c ' vcan0 ' "$work/candump.log" || true)
requests=$(grep -c ' vcan0 0101' "$work/candump.log" || true)
responses=$(grep -c ' vcan0 0201' "$work/candump.log" || true)
logged=$(wc -l < "$work/out/sensor_bus_fc.candump")
echo "candump saw $seen frames on vcan0 ($requests FC request frames, $responses response frames); the rig logged $logged"
[ "$requests" -gt 100 ] || { echo "FAIL: candump saw too few FC request frames"; exit 1; }
[ "$responses" -gt 100 ] || { echo "FAIL: candump saw too few response frames"; exit 1; }
# Every frame the rig logged crossed vcan0, so candump saw at least as many.
[ "$seen" -ge "$logged" ] || { echo "FAIL: candump saw fewer frames ($seen) than the rig logged ($logged)"; exit 1; }
echo "ok"
