#!/usr/bin/env bash
# The include rules (docs/architecture.md, "Include rules"): firmware, emulators,
# protocols and the host port each include only what their layer may.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/check-includes.sh
