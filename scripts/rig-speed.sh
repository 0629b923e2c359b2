#!/usr/bin/env bash
# How fast a whole-system trial runs, and where its wall time goes. Not a
# test: it prints figures (docs/lockstep.md, "Performance log").
#
#   scripts/rig-speed.sh [RUNS] [lgmd-rig run options...]
#   RIG_BIN=build-speed/bin scripts/rig-speed.sh 5 --quantum-us 1000
#
# Runs `lgmd-rig run` (default scenario arena-static-left, seed 1) RUNS times
# (default 5), prints each run's own summary line, then the median run's
# real-time factor and its wall time per simulated second split into
# physics, rendering, firmware quanta (granting, serving the sensor buses,
# waiting for the Dones) and links+logs, with the firmware processes' own
# CPU time beside. Then the renderer's cost per 160x120 frame (rig-render-bench)
# and the lockstep quantum costs (rig_process_bench), when they are built.
# The machine's load moves these figures: compare runs taken together.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RIG_BIN:-build/bin}
runs=${1:-5}
shift || true
if ! [[ "$runs" =~ ^[1-9][0-9]*$ ]]; then
  echo "rig-speed.sh: RUNS must be a positive number, got '$runs'" >&2
  exit 2
fi
if [ ! -x "$bin/lgmd-rig" ]; then
  echo "rig-speed.sh: no $bin/lgmd-rig (build first, or set RIG_BIN)" >&2
  exit 2
fi
args=("$@")
have_scenario=0
for a in "${args[@]+"${args[@]}"}"; do [[ "$a" != -* ]] && have_scenario=1; done
[ "$have_scenario" = 1 ] || args=(arena-static-left "${args[@]+"${args[@]}"}")
out=$(mktemp -d /tmp/rig-speed.XXXXXX)
trap 'rm -rf "$out"' EXIT

lines=()
for i in $(seq 1 "$runs"); do
  # The verdict does not matter here (a failing trial is timed the same).
  line=$("$bin/lgmd-rig" run "${args[@]}" --seed 1 --out "$out/run$i" 2>&1 | grep ' simulated in ' || true)
  if [ -z "$line" ]; then
    echo "rig-speed.sh: run $i printed no timing line (see $bin/lgmd-rig run ${args[*]})" >&2
    exit 1
  fi
  echo "run $i:$line"
  lines+=("$line")
done

printf '%s\n' "${lines[@]}" | awk '
  {
    # "16.0 s simulated in 1.6 s (9.9x real time; physics 0.05 s, render 0.45 s,
    #  firmware quanta 0.96 s [fc cpu 0.32 s, detector cpu 0.17 s], links+logs 0.05 s)"
    line = $0
    sim = wall = 0
    if (match(line, /[0-9.]+ s simulated in [0-9.]+ s/)) {
      split(substr(line, RSTART, RLENGTH), w, " "); sim = w[1]; wall = w[5]
    }
    n++
    S[n] = sim; W[n] = wall
    F[n] = match(line, /[0-9.]+x real time/) ? substr(line, RSTART, RLENGTH - 11) + 0 : sim / wall
    P[n] = field(line, "physics "); R[n] = field(line, "render ")
    Q[n] = field(line, "firmware quanta "); C[n] = field(line, "fc cpu ")
    D[n] = field(line, "detector cpu "); L[n] = field(line, "links\\+logs ")
  }
  function field(s, name,   m) {
    if (match(s, name "[0-9.]+")) { m = substr(s, RSTART, RLENGTH); sub(name, "", m); return m + 0 }
    return 0
  }
  END {
    # The median run by real-time factor.
    for (i = 1; i <= n; i++) idx[i] = i
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (F[idx[j]] < F[idx[i]]) { t = idx[i]; idx[i] = idx[j]; idx[j] = t }
    m = idx[int((n + 1) / 2)]
    best = idx[n]
    ms = 1000 / S[m]
    printf "\nmedian of %d: %.1fx real time (best %.1fx); %.1f s simulated in %.2f s\n", n, F[m], F[best], S[m], W[m]
    printf "wall ms per simulated second (median run):\n"
    printf "  physics           %6.1f\n", P[m] * ms
    printf "  render            %6.1f\n", R[m] * ms
    printf "  firmware quanta   %6.1f  (the rig granting, serving the sensor buses, waiting on Dones)\n", Q[m] * ms
    printf "  links+logs        %6.1f  (and granting the detector ahead)\n", L[m] * ms
    printf "  firmware CPU: fc %.1f, detector %.1f (compute, system calls and spin-waits, in any phase)\n", C[m] * ms, D[m] * ms
    printf "  outside the loop  %6.1f  (start-up, plots, shutdown)\n", (W[m] - P[m] - R[m] - Q[m] - L[m]) * ms
  }'

if [ -x "$bin/rig-render-bench" ]; then
  echo
  echo "render, one 160x120 frame at 2x2 supersampling (rig-render-bench):"
  "$bin/rig-render-bench" --benchmark_filter='w:160/h:120/ss:2' 2>/dev/null | grep BM_ || true
fi
if [ -x "$bin/rig_process_bench" ]; then
  echo
  echo "one 1 ms lockstep quantum of the echo firmware (rig_process_bench):"
  "$bin/rig_process_bench" 2>/dev/null | grep BM_ || true
fi
