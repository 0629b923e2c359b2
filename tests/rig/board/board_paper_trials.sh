#!/usr/bin/env bash
# The paper's experiments flown by both board images in the STM32F407
# emulator: the hovering test from the four sides (seeds 1-2) and the six
# arena flights (seed 1), every trial must pass its verdict. A subset of the
# host builds' trial.hovering_sweep and trial.arena_margin, for time: the
# board images run at about 0.85x real time. The per-trial table is printed.
# usage: board_paper_trials.sh LGMD_RIG BOARD_IMAGES_DIR WORKDIR MARGIN_TABLE_PY
set -euo pipefail
rig=$1 images=${RIG_BOARD_IMAGES_DIR:-$2} work=$3 table=$4
rm -rf "$work"; mkdir -p "$work"
boards=(--firmware board --board-image "fc=$images/fc-firmware.elf" --board-image "detector=$images/lgmd-detector.elf")
status=0
"$rig" sweep hover-push-left hover-push-right hover-push-up hover-push-down --seeds 2 -j 2 \
  --save-camera-every 0 "${boards[@]}" --out "$work/hover" > "$work/hover.txt" 2>&1 || status=1
"$rig" sweep arena-static-left arena-static-right arena-static-above arena-static-below \
  arena-intruder-headon arena-intruder-side --seeds 1 -j 2 \
  --save-camera-every 0 "${boards[@]}" --out "$work/arena" > "$work/arena.txt" 2>&1 || status=1
python3 "$table" --per-seed "$work/hover" "$work/arena"
python3 - "$work" <<'PY' || status=1
import glob, json, os, sys
work = sys.argv[1]
found = sorted(glob.glob(os.path.join(work, "*", "trials", "*", "verdict.json")))
bad = [f for f in found if [fw["kind"] for fw in json.load(open(f))["firmwares"]] != ["board", "board"]]
if len(found) != 14 or bad:
    print("FAIL: %d verdicts (expected 14), not flown by both board images: %s" % (len(found), bad)); sys.exit(1)
print("ok: 14 trials flown by both board images")
PY
[ $status = 0 ] || { echo "FAIL: a trial did not pass:"; tail -n 4 "$work/hover.txt" "$work/arena.txt"; }
exit $status
