#!/usr/bin/env bash
# How early would these model parameters confirm a collision in recorded
# trials? For researchers tuning the C-LGMD against closed-loop flights.
#
#   build/bin/lgmd-rig run hover-push-left --save-camera-every 1 --out out/rec/left
#   scripts/lgmd-lead-time.sh my-params.yaml out/rec/left [out/rec/...]
#
# For each trial folder it replays the detector's camera frames (camera/,
# every frame, with their VSYNC times in camera/frames.csv) through
# lgmd-replay with PARAMS, and prints the first confirmed collisions with
# their commands and how long before the trial's first contact they came
# (verdict.json). Offline: the firmware runs compiled-in parameters, so the
# trial itself is not re-flown (the vehicle would have reacted differently).
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,14p' "$0" >&2; exit 2; }
params=$1; shift
bin=${RIG_BIN_DIR:-build/bin}
[ -x "$bin/lgmd-replay" ] || { echo "lgmd-lead-time: $bin/lgmd-replay not found (scripts/build.sh)" >&2; exit 1; }
[ -f "$params" ] || { echo "lgmd-lead-time: no parameter file $params" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for trial in "$@"; do
  index="$trial/camera/frames.csv"
  if [ ! -f "$index" ]; then echo "$trial: no camera/frames.csv (record with --save-camera-every 1)" >&2; continue; fi
  if [ "$(awk -F, 'NR > 2 && $1 != prev + 1 { bad = 1 } { prev = $1 } END { print bad + 0 }' "$index")" != 0 ]; then
    echo "$trial: camera frames are not consecutive (record with --save-camera-every 1)" >&2; continue
  fi
  contact=$(grep -o '"collisions": \[{"t_s": [0-9.]*' "$trial/verdict.json" | grep -o '[0-9.]*$' || true)
  "$bin/lgmd-replay" "$trial/camera/frame_%05d.png" --csv "$tmp/r.csv" --params "$params" --resample camera > /dev/null
  # Join replay rows (frame k = k-th saved frame) with the VSYNC times.
  awk -F, -v contact="${contact:-}" -v name="$(basename "$trial")" '
    FNR == NR { if (FNR > 1) t[$1] = $2; next }
    FNR > 1 && $10 == 1 && n < 3 {
      lead = contact == "" ? "no contact" : sprintf("%.2f s before contact", contact - t[$1]);
      out = out sprintf(" t=%.2f %s (%s);", t[$1], $11, lead); n++ }
    END { printf "%-28s contact %s |%s\n", name, contact == "" ? "none" : contact " s", n ? out : " no collision confirmed" }
  ' "$index" "$tmp/r.csv"
done
