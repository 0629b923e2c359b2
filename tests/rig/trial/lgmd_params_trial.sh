#!/usr/bin/env bash
# lgmd.params in whole trials: the rig sends the set to the detector over the
# link before the flight and the verdict names what the detector acknowledged.
#   1. inline keys: the trial passes, verdict.json's lgmd_params says accepted,
#      one upload (seq 1, one send, the ack well before take-off), and lists
#      t_s as sent;
#      the link log holds the set (fc>detector) and the ack (detector>fc);
#   2. a parameter file: the same, with the file named as the source;
#   3. acks lost (a silent window on the detector -> FC line over the first
#      second): the rig resends, then fails the trial naming the set;
#   4. a value out of range: `lgmd-rig check` refuses it, naming file and line;
#   5. the detector rebooted in flight: its boot heartbeat makes the rig upload
#      the set again (seq 2); the verdict lists both uploads, the second sent
#      after the restart and acknowledged with the set's own CRC and seq 2
#      (the parameters the detector runs from then on), and how long the
#      detector ran on its compiled-in set.
# usage: lgmd_params_trial.sh LGMD_RIG FIXTURES_DIR WORKDIR
set -euo pipefail
rig=$1 fixtures=$2 work=$3
rm -rf "$work"
mkdir -p "$work"

scenario() {  # NAME LGMD_BLOCK [LINKS_BLOCK]
  cat <<YAML
name: $1
duration_s: 3
vehicle: quad330
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
${3:-}
lgmd:
$2
YAML
}

verdict_field() {  # DIR PYTHON_EXPR
  python3 -c "import json,sys; v=json.load(open(sys.argv[1] + '/verdict.json')); print($2)" "$1"
}

# 1. inline keys
scenario params-inline "  params:
    t_s: 35.5
    n_sp: 5" > "$work/inline.yaml"
"$rig" run "$work/inline.yaml" --save-camera-every 0 --out "$work/inline" > "$work/inline.out"
[ "$(verdict_field "$work/inline" "v['result']")" = pass ] || { echo "FAIL: inline trial did not pass"; cat "$work/inline.out"; exit 1; }
got=$(verdict_field "$work/inline" "(v['lgmd_params']['accepted'], len(v['lgmd_params']['uploads']), v['lgmd_params']['uploads'][0]['result'], v['lgmd_params']['uploads'][0]['seq'], v['lgmd_params']['uploads'][0]['sends'], v['lgmd_params']['parameters']['t_s'], v['lgmd_params']['parameters']['n_sp'], v['lgmd_params']['uploads'][0]['acked_t_s'] < 0.1)")
[ "$got" = "(True, 1, 'accepted', 1, 1, '35.5', '5', True)" ] || { echo "FAIL: inline lgmd_params: $got"; exit 1; }
grep -q ' fc>detector sent=a55a4603' "$work/inline/link_detector_fc.log" || { echo "FAIL: no LgmdParamSet in the link log"; exit 1; }
grep -q ' detector>fc sent=.*a55a0c04' "$work/inline/link_detector_fc.log" || { echo "FAIL: no LgmdParamAck in the link log"; exit 1; }
echo "ok: inline parameters acknowledged: $got"

# 2. a parameter file (the detector's own flight set, by absolute path)
scenario params-file "  params: $fixtures/lgmd/detector-flight.yaml" > "$work/file.yaml"
"$rig" run "$work/file.yaml" --save-camera-every 0 --out "$work/file" > "$work/file.out"
got=$(verdict_field "$work/file" "(v['result'], v['lgmd_params']['accepted'], v['lgmd_params']['source'])")
[ "$got" = "('pass', True, '$fixtures/lgmd/detector-flight.yaml')" ] || { echo "FAIL: file lgmd_params: $got"; exit 1; }
echo "ok: parameter file acknowledged: $got"

# 3. every ack lost
scenario params-lost "  params: {t_s: 35.5}" "links:
  detector_fc:
    faults: {silent_windows: [{from_s: 0, to_s: 1}]}" > "$work/lost.yaml"
if "$rig" run "$work/lost.yaml" --save-camera-every 0 --out "$work/lost" > "$work/lost.out"; then
  echo "FAIL: a trial whose parameters were never acknowledged passed"; exit 1
fi
got=$(verdict_field "$work/lost" "(v['result'], v['lgmd_params']['uploads'][0]['acked'], v['lgmd_params']['uploads'][0]['sends'])")
[ "$got" = "('fail', False, 5)" ] || { echo "FAIL: lost lgmd_params: $got"; exit 1; }
grep -q 'never acknowledged' "$work/lost/verdict.json" || { echo "FAIL: the reason does not say so"; exit 1; }
echo "ok: unacknowledged parameters fail the trial: $got"

# 4. out of range
scenario params-bad "  params:
    c2: 0" > "$work/bad.yaml"
if "$rig" check "$work/bad.yaml" > "$work/bad.out" 2>&1; then echo "FAIL: c2: 0 was accepted"; exit 1; fi
grep -q "bad.yaml:8: lgmd.params: key 'c2': 0 out of range" "$work/bad.out" || { echo "FAIL: unclear error:"; cat "$work/bad.out"; exit 1; }
echo "ok: $(head -1 "$work/bad.out")"

# 5. a detector reboot in flight (processes.*, as in fixtures/campaigns/process-faults)
scenario params-reboot "  params:
    t_s: 35.5
    n_sp: 5" "processes: {at_s: 2.0, detector: reboot, reboot_down_s: 0.5}" > "$work/reboot.yaml"
"$rig" run "$work/reboot.yaml" --save-camera-every 0 --out "$work/reboot" > "$work/reboot.out"
got=$(verdict_field "$work/reboot" "(v['result'], v['lgmd_params']['accepted'], [(u['reason'], u['seq'], u['acked'], u['result'], u['acked_crc'] == v['lgmd_params']['crc'], u['applied_seq']) for u in v['lgmd_params']['uploads']])")
[ "$got" = "('pass', True, [('start', 1, True, 'accepted', True, 1), ('detector reboot', 2, True, 'accepted', True, 2)])" ] ||
  { echo "FAIL: reboot lgmd_params: $got"; cat "$work/reboot.out"; exit 1; }
# The second upload: after the restart (2.5 s), acknowledged within 50 ms of the detector's boot.
got=$(verdict_field "$work/reboot" "(lambda u, r: (u['sent_t_s'] >= r and u['reboot_seen_t_s'] <= u['sent_t_s'] < u['acked_t_s'], abs(u['detector_boot_t_s'] - r) < 0.01, 0 < u['without_set_s'] < 0.05))(v['lgmd_params']['uploads'][1], v['process_faults'][0]['restarted_s'])")
[ "$got" = "(True, True, True)" ] || { echo "FAIL: reboot upload times: $got"; python3 -m json.tool "$work/reboot/verdict.json" | grep -A16 '"uploads"'; exit 1; }
# Both sets went down the line and both acks came back (the second after the restart).
[ "$(grep -c ' fc>detector sent=a55a4603' "$work/reboot/link_detector_fc.log")" = 2 ] || { echo "FAIL: not two LgmdParamSets in the link log"; exit 1; }
echo "ok: parameters uploaded again after the detector reboot: $(verdict_field "$work/reboot" "[(u['seq'], u['sent_t_s'], u['acked_t_s'], u['without_set_s']) for u in v['lgmd_params']['uploads']]")"
