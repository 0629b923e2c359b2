#!/usr/bin/env bash
# The main job: one whole-system trial of the default scenario
# (arena-static-left: the paper's arena flight with a box on the left of the
# route), both firmware builds in lockstep against the Bullet-flown vehicle.
# Prints the verdict and where the outputs are; exits with the trial's
# status (0 only when it passed). Extra arguments go to `lgmd-rig run`
# (e.g. a scenario name, --seed N, --out DIR).
# Run scripts/build.sh first (executables in build/bin/).
#
# The paper's "video simulation" alone (the model on a generated stimulus,
# no firmware) is scripts/video-simulation.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RIG_BIN_DIR:-build/bin}
for tool in lgmd-rig fc-firmware lgmd-detector; do
  if [ ! -x "$bin/$tool" ]; then
    echo "main-job: $bin/$tool not found; run scripts/build.sh first" >&2
    exit 1
  fi
done
exec "$bin/lgmd-rig" run "$@"
