#!/usr/bin/env bash
# Configures and builds the host tree into build/ (executables in build/bin/).
# Extra arguments go to the CMake configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${RIG_JOBS:-$(nproc)}
generator=()
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S . -B build "${generator[@]}" "$@"
cmake --build build -j "$jobs"
