#!/usr/bin/env bash
# lgmd-rig sweep --firmware fc=board: every trial of the sweep runs the FC's
# board image given by --board-image (checked before any trial starts), and
# its verdict names it; a missing image is refused by name. The same for a
# campaign plan's firmware field (detector=board).
# usage: board_sweep_trial.sh LGMD_RIG BOARD_IMAGES_DIR WORKDIR
set -euo pipefail
rig=$1 images=${RIG_BOARD_IMAGES_DIR:-$2} work=$3
rm -rf "$work"; mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }

rc=0
"$rig" sweep hover-push-left --seeds 2 -j 2 --duration-s 1.5 --firmware fc=board \
  --board-image "fc=$images/fc-firmware.elf" --out "$work/sweep" > "$work/sweep.txt" 2>&1 || rc=$?
# 1.5 s is too short for the hovering test's escape: the trials run and fail their verdict.
[ "$rc" = 1 ] || fail "sweep: exit status $rc, expected 1 (trials ran, verdicts failed): $(tail -5 "$work/sweep.txt")"
python3 - "$work/sweep" "$images/fc-firmware.elf" <<'PY' || status=1
import glob, json, os, sys
out, image = sys.argv[1], os.path.abspath(sys.argv[2])
found = sorted(glob.glob(os.path.join(out, "trials", "*", "verdict.json")))
p = []
if len(found) != 2: p.append("%d verdicts, expected 2" % len(found))
for f in found:
    v = json.load(open(f))
    fc, det = v["firmwares"]
    if fc["kind"] != "board" or fc["image"] != image or len(fc.get("sha256", "")) != 64:
        p.append("%s: fc %s" % (f, fc))
    if det["kind"] != "host": p.append("%s: detector %s" % (f, det))
    if v["sim_time_s"] < 1.4: p.append("%s: ran %.3f s" % (f, v["sim_time_s"]))
if p: print("FAIL: " + "; ".join(p)); sys.exit(1)
print("ok: sweep: both trials ran the FC's board image %s" % image)
PY

rc=0
"$rig" sweep hover-push-left --seeds 1 --firmware detector=board --board-image "detector=$work/none.elf" \
  --out "$work/missing" > "$work/missing.txt" 2>&1 || rc=$?
[ "$rc" = 2 ] && grep -q "none.elf: no such file" "$work/missing.txt" && [ ! -d "$work/missing/trials" ] ||
  fail "a missing image: exit $rc, $(cat "$work/missing.txt")"
[ $status = 0 ] && echo "ok: a missing image is refused before any trial"

# A campaign plan that flies the detector's board image.
write_plan() {
  printf 'name: board-plan\nscenarios: [hover-push-left]\nseeds: [1]\nduration_s: 1.5\n' > "$work/plan.yaml"
  printf 'firmware: {detector: board, detector_image: %s}\n' "$1" >> "$work/plan.yaml"
}
write_plan "$images/lgmd-detector.elf"
rc=0
"$rig" campaign "$work/plan.yaml" --out "$work/campaign" > "$work/campaign.txt" 2>&1 || rc=$?
[ "$rc" = 0 ] || fail "campaign: exit status $rc: $(tail -5 "$work/campaign.txt")"
python3 - "$work/campaign" "$images/lgmd-detector.elf" <<'PY' || status=1
import glob, json, os, sys
out, image = sys.argv[1], os.path.abspath(sys.argv[2])
found = sorted(glob.glob(os.path.join(out, "trials", "*", "verdict.json")))
if len(found) != 1: print("FAIL: campaign: %d verdicts, expected 1" % len(found)); sys.exit(1)
fc, det = json.load(open(found[0]))["firmwares"]
if det["kind"] != "board" or det["image"] != image or fc["kind"] != "host":
    print("FAIL: campaign: firmwares %s, %s" % (fc, det)); sys.exit(1)
print("ok: campaign: the plan's trial ran the detector's board image %s" % image)
PY
write_plan "$work/none.elf"
rc=0
"$rig" campaign "$work/plan.yaml" --out "$work/campaign-missing" > "$work/campaign-missing.txt" 2>&1 || rc=$?
[ "$rc" = 2 ] && grep -q "plan.yaml:5: firmware.detector_image: $work/none.elf: no such file" "$work/campaign-missing.txt" &&
  [ ! -d "$work/campaign-missing/trials" ] ||
  fail "campaign with a missing image: exit $rc, $(cat "$work/campaign-missing.txt")"
[ $status = 0 ] && echo "ok: a plan naming a missing image is refused by its line"
exit $status
