#!/usr/bin/env bash
# The verdict's escapes come from the FC's own reports (escape_decision
# telemetry), in a whole trial: with a clean radio every escape command has
# the FC's decision and at least one is "accepted" (acted on); with a radio
# that drops every byte no report arrives, so every escape is "unknown (no
# report received)" with "acted": null, and the required escape fails saying
# so rather than blaming the FC.
# usage: escape_report_trial.sh LGMD_RIG SCENARIOS_DIR WORKDIR
set -euo pipefail
rig=$1 scenarios=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

sed 's/^name: hover-push-left$/name: push-left-radio-dead/' "$scenarios/hover-push-left.yaml" > "$work/dead.yaml"
printf 'links:\n  radio:\n    faults: {byte_drop_rate: 1.0}\n' >> "$work/dead.yaml"

"$rig" run hover-push-left --seed 1 --save-camera-every 0 --out "$work/clean" > "$work/clean.txt" || true
"$rig" run "$work/dead.yaml" --seed 1 --save-camera-every 0 --out "$work/dead" > "$work/dead.txt" || true
cat "$work/clean.txt" "$work/dead.txt"

grep -q '^[0-9.]*,escape_decision,' "$work/clean/ground_station.csv" || fail "no escape_decision in ground_station.csv"
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
clean = json.load(open(f"{w}/clean/verdict.json"))
assert clean["escapes"], "the clean run had no escape command"
for e in clean["escapes"]:
    assert e["fc_decision"] != "unknown (no report received)", e
    assert e["acted"] == (e["fc_decision"] == "accepted"), e
    assert isinstance(e["fc_decided_ms"], int), e
assert any(e["acted"] is True for e in clean["escapes"]), clean["escapes"]
dead = json.load(open(f"{w}/dead/verdict.json"))
assert dead["counters"]["telemetry_packets"] == 0, dead["counters"]
assert dead["escapes"], "the dead-radio run had no escape command"
for e in dead["escapes"]:
    assert e["acted"] is None and e["fc_decision"] == "unknown (no report received)", e
    assert e["fc_decided_ms"] is None, e
assert dead["result"] == "fail", dead["result"]
assert any("unknown: no report received" in r for r in dead["reasons"]), dead["reasons"]
PY
grep -q "(unknown: no report received)" "$work/dead.txt" || fail "the console summary does not say unknown"
echo "escape report trial: ok"
