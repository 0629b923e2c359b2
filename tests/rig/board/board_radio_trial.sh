#!/usr/bin/env bash
# The board FC's radio in whole trials (--firmware fc=board): the image's
# nRF24L01 on SPI1 must be found (radio=ok), its telemetry must reach
# ground_station.csv, and the escape judgement, which reads the FC's
# decisions from that telemetry, must see them: in hover-push-left the FC's
# report on the detector's first `right` is "accepted" (it acted), no SPI
# word went unserved. Two short runs must give byte-identical logs,
# ground_station.csv included.
# usage: board_radio_trial.sh LGMD_RIG IMAGES_DIR WORKDIR
set -euo pipefail
rig=$1 images=${RIG_BOARD_IMAGES_DIR:-$2} work=$3
image="$images/fc-firmware.elf"
[ -f "$image" ] || { echo "FAIL: $image: no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)"; exit 1; }
rm -rf "$work"
mkdir -p "$work"
cat > "$work/short.yaml" <<YAML
name: short
duration_s: 1.5
mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}
pass: {collision: ignored}
YAML
board=(--save-camera-every 0 --firmware fc=board --board-image "fc=$image")
"$rig" run hover-push-left --out "$work/hover" "${board[@]}" > "$work/hover.txt" 2>&1 || true
for s in short short2; do
  "$rig" run "$work/short.yaml" --out "$work/$s" "${board[@]}" > "$work/$s.txt" 2>&1 || true
done
status=0
python3 - "$work" <<'PY' || status=1
import csv, json, sys
work = sys.argv[1]
ok = True
def check(cond, what):
    global ok
    print(("ok: " if cond else "FAIL: ") + what)
    ok = ok and cond
for s in ("hover", "short"):
    v = json.load(open(f"{work}/{s}/verdict.json"))
    c = v["counters"]
    check(v["firmwares"][0]["kind"] == "board", f"{s}: the FC is the board image")
    boot = [l for l in open(f"{work}/{s}/console_fc.log") if "fc: boot" in l]
    check(len(boot) == 1 and "radio=ok" in boot[0], f"{s}: the image found its radio: {boot}")
    rows = list(csv.reader(open(f"{work}/{s}/ground_station.csv")))
    check(len(rows) > 1 and c["telemetry_packets"] == len(rows) - 1 and c["telemetry_undecodable"] == 0,
          f"{s}: ground_station.csv has the {c['telemetry_packets']} decoded packets ({len(rows) - 1} rows)")
    check(c["fc_board_spi_transactions"] > 0 and c["fc_board_spi_words_unserved"] == 0,
          f"{s}: {c['fc_board_spi_transactions']} SPI transactions, {c['fc_board_spi_words_unserved']} words unserved")
v = json.load(open(f"{work}/hover/verdict.json"))
rights = [e for e in v["escapes"] if e["command"] == "right"]
check(len(rights) > 0 and rights[0]["acted"] is True and rights[0]["fc_decision"] == "accepted",
      "hover: the FC's decision on the first right arrived by radio: " + json.dumps(rights[:1]))
check(all(e["fc_decision"] is not None for e in v["escapes"]), "hover: every escape has the FC's report")
check(not any("acted on none" in r for r in v["reasons"]), "hover: no 'acted on none' " + json.dumps(v["reasons"]))
check(v["result"] == "pass", "hover: hover-push-left passes with the board FC " + json.dumps(v["reasons"]))
sys.exit(0 if ok else 1)
PY
for f in ground_station.csv timeline.csv link_detector_fc.log console_fc.log; do
  if cmp -s "$work/short/$f" "$work/short2/$f"; then echo "same in two runs: $f"
  else echo "FAIL: $f differs between two runs with a board FC"; status=1; fi
done
strip() { grep -v -e '"wall_time_s"' -e '"real_time_factor"' "$1"; }
diff <(strip "$work/short/verdict.json") <(strip "$work/short2/verdict.json") > /dev/null ||
  { echo "FAIL: verdict.json differs between two runs with a board FC"; status=1; }
exit $status
