#!/usr/bin/env bash
# The radio link's faults reach the radio: whole trials of a hovering
# vehicle whose radio (links.radio.faults) drops every byte, or is silent for
# the whole run, deliver no telemetry at all, and verdict.json counts what
# the faults did; a fault set where it cannot strike (a window after the
# trial's end) is listed in faults_not_applied and printed as a WARNING; the
# radio fields that mean nothing for an nRF24 are refused at check.
# usage: radio_faults_trial.sh LGMD_RIG WORKDIR
set -euo pipefail
rig=$1 work=$2
rm -rf "$work"
mkdir -p "$work"

scenario() {  # NAME FAULTS_YAML
  cat > "$work/$1.yaml" <<YAML
name: $1
duration_s: 3
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
links:
  radio:
    faults: $2
YAML
}
counter() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['counters'][sys.argv[2]])" "$@"; }
fail() { echo "FAIL: $*"; exit 1; }

scenario clean '{}'
scenario drop-all '{byte_drop_rate: 1.0}'
scenario silent-all '{silent_windows: [{from_s: 0, to_s: 10}]}'
scenario late-window '{silent_windows: [{from_s: 100, to_s: 200}]}'

for s in clean drop-all silent-all late-window; do
  "$rig" run "$work/$s.yaml" --save-camera-every 0 --out "$work/$s" > "$work/$s.txt" || true
  cat "$work/$s.txt"
done

[ "$(counter "$work/clean/verdict.json" telemetry_packets)" -gt 100 ] || fail "the clean radio delivered no telemetry"
for s in drop-all silent-all; do
  [ "$(counter "$work/$s/verdict.json" telemetry_packets)" -eq 0 ] || fail "$s: telemetry still arrived"
  [ "$(wc -l < "$work/$s/ground_station.csv")" -eq 1 ] || fail "$s: ground_station.csv has rows"
  spoilt=$(counter "$work/$s/verdict.json" radio_attempts_spoilt_by_link_faults)
  [ "$spoilt" -gt 0 ] && [ "$spoilt" -eq "$(counter "$work/$s/verdict.json" radio_attempts)" ] ||
    fail "$s: not every radio attempt was spoilt"
done
[ "$(counter "$work/drop-all/verdict.json" link_radio_chars_dropped)" -gt 0 ] || fail "drops not counted"
[ "$(counter "$work/silent-all/verdict.json" link_radio_chars_lost_in_outage)" -gt 0 ] || fail "outage not counted"

python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
assert json.load(open(f"{w}/late-window/verdict.json"))["faults_not_applied"] == ["links.radio.faults.silent_windows"]
for s in ("clean", "drop-all", "silent-all"):
    assert json.load(open(f"{w}/{s}/verdict.json"))["faults_not_applied"] == [], s
PY
grep -q "WARNING: fault configured but never applied: links.radio.faults.silent_windows" "$work/late-window.txt" ||
  fail "lgmd-rig run did not warn about the fault that never struck"

cat > "$work/bad.yaml" <<YAML
name: bad
duration_s: 3
mission: {kind: hover}
links: {radio: {baud: 9600, faults: {baud_mismatch_pct: 2}}}
YAML
if "$rig" check "$work/bad.yaml" > "$work/bad.txt" 2>&1; then fail "check accepted links.radio.baud"; fi
grep -q "links.radio.baud: not a property of the radio link" "$work/bad.txt" || fail "no reason for links.radio.baud"
grep -q "baud_mismatch_pct: the radio link has no UART clock" "$work/bad.txt" || fail "no reason for baud_mismatch_pct"
echo "ok: a radio that drops every byte or is silent delivers no telemetry; every fault counted or reported"
