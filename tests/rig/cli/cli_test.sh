#!/usr/bin/env bash
# lgmd-rig's command line on bad input: a missing scenario lists the paths
# tried; 'run --help' and 'sweep --help' are each command's help; check reads the vehicle file (and
# quotes none of it); two scenario files of one name get two sweep folders.
# usage: cli_test.sh LGMD_RIG FIXTURES_DIR WORKDIR
set -uo pipefail
rig=$1 fixtures=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }

"$rig" run nosuchname --fixtures "$fixtures" > "$work/o" 2> "$work/e"; rc=$?
[ $rc = 1 ] || fail "run nosuchname exited $rc"
grep -q "no scenario 'nosuchname': no file at nosuchname, $fixtures/scenarios/nosuchname.yaml" "$work/e" \
  || fail "run nosuchname: $(cat "$work/e")"

"$rig" run --help > "$work/o" 2>&1 || fail "run --help exited non-zero"
head -1 "$work/o" | grep -q '^usage: lgmd-rig run' || fail "run --help: $(head -1 "$work/o")"
grep -q -- '--seed N' "$work/o" || fail "run --help lacks --seed"
grep -q -- '--seeds N' "$work/o" && fail "run --help shows sweep's --seeds"

grep -q -- '--mavlink-udp PORT' "$work/o" || fail "run --help lacks --mavlink-udp"
grep -q -- '--tap LINK=PATH' "$work/o" || fail "run --help lacks --tap"
# Options of run and sweep ("run/sweep:") and of run --realtime are in run's help.
for opt in '--firmware KIND' '--board-threads N' '--quantum-us N' '--realtime ' '--board detector=DEV'; do
  grep -q -- "$opt" "$work/o" || fail "run --help lacks $opt"
done
"$rig" sweep --help > "$work/o" 2>&1 || fail "sweep --help exited non-zero"
for opt in '--firmware KIND' '--board-image WHO=PATH' '--out DIR' '--seeds N' '-j N'; do
  grep -q -- "$opt" "$work/o" || fail "sweep --help lacks $opt"
done
grep -q -- '--mavlink-udp' "$work/o" && fail "sweep --help shows run's --mavlink-udp"
for bad in 0 65536 x; do
  "$rig" run --mavlink-udp "$bad" > "$work/o" 2> "$work/e"; rc=$?
  [ $rc = 2 ] && grep -q -- "--mavlink-udp '$bad': expected a UDP port in 1..65535" "$work/e" ||
    fail "run --mavlink-udp $bad: exit $rc, $(head -1 "$work/e")"
done
"$rig" sweep hover-push-left --mavlink-udp 14550 > "$work/o" 2> "$work/e"; rc=$?
[ $rc = 2 ] && grep -q "for \`run\` only" "$work/e" || fail "sweep --mavlink-udp: exit $rc, $(cat "$work/e")"

for bad in 0 3 x; do
  "$rig" run hover-push-left --board-threads "$bad" > "$work/o" 2> "$work/e"; rc=$?
  [ $rc = 2 ] && grep -q -- "--board-threads '$bad': expected 1 or 2" "$work/e" ||
    fail "run --board-threads $bad: exit $rc, $(head -1 "$work/e")"
done

mkdir -p "$work/a" "$work/b"
sed "s|^vehicle: .*|vehicle: /etc/passwd|" "$fixtures/scenarios/hover-push-left.yaml" > "$work/a/passwd.yaml"
"$rig" check "$work/a/passwd.yaml" --fixtures "$fixtures" > "$work/o" 2> "$work/e"; rc=$?
[ $rc = 1 ] || fail "check of a scenario whose vehicle is /etc/passwd exited $rc"
grep -q "/etc/passwd:" "$work/e" || fail "check did not read the vehicle: $(cat "$work/e")"
grep -q "root:" "$work/e" && fail "check echoed /etc/passwd: $(cat "$work/e")"

cp "$fixtures/scenarios/hover-push-left.yaml" "$work/a/same.yaml"
cp "$fixtures/scenarios/hover-push-right.yaml" "$work/b/same.yaml"
"$rig" sweep "$work/a/same.yaml" "$work/b/same.yaml" --seeds 1 --duration-s 0.2 --save-camera-every 0 \
  --fixtures "$fixtures" --out "$work/sweep" > "$work/o" 2>&1
# Each trial has its own folder, numbered in plan order (rig/campaign).
for d in t0000-same-s1 t0001-same-s1; do
  [ -s "$work/sweep/trials/$d/verdict.json" ] || fail "sweep wrote no trials/$d/verdict.json: $(ls "$work/sweep/trials")"
done
grep -q hover-push-left "$work/sweep/trials/t0000-same-s1/verdict.json" || fail "t0000 is not the first file's trial"
grep -q hover-push-right "$work/sweep/trials/t0001-same-s1/verdict.json" || fail "t0001 is not the second file's trial"
[ $status = 0 ] && echo "cli: all checks passed"
exit $status
