#!/usr/bin/env bash
# Every JSON file the rig writes parses with a strict parser
# (tests/support/scripts/strict_json.py), for every shipped scenario: each
# runs for a simulated second and its verdict.json is parsed. A scenario on
# SocketCAN runs on the rig-internal bus when there is no vcan0 (what it
# writes into verdict.json does not depend on the transport).
# usage: json_strict.sh LGMD_RIG FIXTURES_DIR WORKDIR
set -euo pipefail
rig=$1 fixtures=$2 work=$3
strict=$(dirname "$0")/../../support/scripts/strict_json.py
rm -rf "$work"; mkdir -p "$work"
have_vcan=0
ip link show vcan0 >/dev/null 2>&1 && have_vcan=1
status=0
for file in "$fixtures"/scenarios/*.yaml; do
  name=$(basename "$file" .yaml)
  scenario=$file
  if grep -q 'transport: socketcan' "$file" && [ $have_vcan = 0 ]; then
    scenario=$work/$name.yaml
    sed 's/transport: socketcan/transport: internal/' "$file" > "$scenario"
  fi
  # The verdict is what is checked, pass or fail.
  "$rig" run "$scenario" --fixtures "$fixtures" --duration-s 1 --save-camera-every 0 \
    --out "$work/$name" > "$work/$name.txt" 2>&1 || true
  if [ ! -s "$work/$name/verdict.json" ]; then
    echo "FAIL: $name wrote no verdict.json:"; tail -5 "$work/$name.txt"; status=1; continue
  fi
  python3 "$strict" "$work/$name/verdict.json" || status=1
done
exit $status
