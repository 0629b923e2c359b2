#!/usr/bin/env bash
# The SocketCAN tests (CTest label "socketcan"): directly when this kernel
# has vcan, otherwise inside User-Mode Linux (scripts/in-uml.sh). Never
# skipped: no vcan and no UML, or no socketcan tests registered, fails.
# trial.fc_board_standin_image flies fc-firmware-hil.elf, so the board
# images are built first (scripts/board-size.sh; 50-board finds them built).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${RIG_BUILD_DIR:-build}

if [ ! -f "$build/CTestTestfile.cmake" ]; then
  echo "30-socketcan: no build in '$build' (scripts/test.sh builds it)" >&2
  exit 1
fi
count=$(ctest --test-dir "$build" -N -L socketcan | sed -n 's/^Total Tests: *//p')
if [ "${count:-0}" -eq 0 ]; then
  echo "30-socketcan: no tests carry the label socketcan; refusing to pass without them" >&2
  exit 1
fi

kernel_has_vcan() {
  ip link show vcan0 >/dev/null 2>&1 && return 0
  modprobe vcan >/dev/null 2>&1 || true
  ip link add dev vcan0 type vcan >/dev/null 2>&1 && ip link set up vcan0
}

echo "30-socketcan: building the board images (scripts/board-size.sh)"
scripts/board-size.sh > "$build/board-size.log" 2>&1 || { cat "$build/board-size.log" >&2; exit 1; }

start=$(date +%s)
if kernel_has_vcan; then
  echo "30-socketcan: this kernel has vcan; running $count tests directly"
  ctest --test-dir "$build" --output-on-failure -L socketcan
else
  echo "30-socketcan: no vcan in this kernel ($(uname -r)); running $count tests inside User-Mode Linux"
  scripts/in-uml.sh ctest --test-dir "$build" --output-on-failure -L socketcan
fi
echo "30-socketcan: $count tests passed in $(( $(date +%s) - start )) s"
