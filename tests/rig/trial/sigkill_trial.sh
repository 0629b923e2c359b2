#!/usr/bin/env bash
# A rig killed with SIGKILL in the middle of a trial leaves no camera shared
# memory in /dev/shm (the name is unlinked once both sides have it mapped)
# and no firmware process behind (PDEATHSIG and the group reaper).
# usage: sigkill_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"; mkdir -p "$work"
"$rig" run hover-push-left --duration-s 60 --save-camera-every 0 --out "$work/out" > "$work/run.txt" 2>&1 &
pid=$!
# Wait (bounded) until the trial is under way: both firmwares (and the
# group reaper) are starting, then a second more.
for _ in $(seq 600); do
  [ "$(pgrep -c -P $pid || true)" -ge 2 ] && [ -f "$work/out/timeline.csv" ] && break
  sleep 0.1
done
sleep 1  # into the flight, past the firmwares' start-up
children=$(pgrep -P $pid || true)
if [ -z "$children" ]; then echo "FAIL: the rig never started its firmware"; cat "$work/run.txt"; kill -9 $pid; exit 1; fi
kill -9 $pid
wait $pid 2>/dev/null || true
status=0
left=$(ls /dev/shm | grep "^lgmd-rig-$pid-" || true)
if [ -n "$left" ]; then echo "FAIL: /dev/shm still holds: $left"; status=1
else echo "ok: nothing of rig $pid in /dev/shm"; fi
for _ in $(seq 50); do
  alive=""
  for c in $children; do kill -0 "$c" 2>/dev/null && alive="$alive $c"; done
  [ -z "$alive" ] && break
  sleep 0.1
done
if [ -n "$alive" ]; then echo "FAIL: firmware process(es)$alive outlived the rig"; kill -9 $alive; status=1
else echo "ok: its firmware processes ($children) are gone"; fi
exit $status
