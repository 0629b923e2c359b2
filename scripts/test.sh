#!/usr/bin/env bash
# Builds the host tree and runs the self-contained test suite: every CTest
# test except those that read the public stimuli outside the repository
# (label "stimuli"), those that need a SocketCAN kernel (label "socketcan";
# scripts/in-uml.sh runs those) and those that run the arm-none-eabi board
# images (label "board"; .ci/steps/50-board.sh runs them after building the
# images). Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j "${RIG_JOBS:-$(nproc)}" -LE 'stimuli|socketcan|board' "$@"
