#!/usr/bin/env bash
# The seed paper's "video simulation" (the main job before the rig existed).
# lgmd-stimgen renders an object approaching from the left (a textured
# background, sensor noise), lgmd-replay runs the C-LGMD on it at the board's
# 99x72, and the per-frame CSV and the figure land in out/.
# Run scripts/build.sh first (executables in build/bin/). Extra arguments go to
# lgmd-replay (e.g. --params my.yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RIG_BIN_DIR:-build/bin}
for tool in lgmd-stimgen lgmd-replay; do
  if [ ! -x "$bin/$tool" ]; then
    echo "video-simulation: $bin/$tool not found; run scripts/build.sh first" >&2
    exit 1
  fi
done
mkdir -p out
video=out/approach-left.avi
"$bin/lgmd-stimgen" --out "$video" --kind approach --where left --shape disc --polarity dark \
  --texture blobs --noise 2 --size 320x240 --lead-in 10 --frames 40 --hold 5 \
  --size-start 0.05 --size-end 0.5 --seed 1
"$bin/lgmd-replay" "$video" --csv out/approach-left.csv --plot out/approach-left.png "$@" | tee out/approach-left.txt
echo "video-simulation: stimulus $video, per-frame CSV out/approach-left.csv, figure out/approach-left.png"
summary=$(awk -F, 'NR > 1 && $10 == 1 { print "first collision at frame " $1 " (t = " $2 " s), command " $11; found = 1; exit }
                   END { if (!found) print "no collision" }' out/approach-left.csv)
echo "video-simulation: summary: object approaching from the left: $summary (expected: right)"
