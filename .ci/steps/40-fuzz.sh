#!/usr/bin/env bash
# Every protocols/ decoder under libFuzzer (ASan + UBSan) for a bounded time,
# seeded from fixtures/golden/; any crash or violated property fails CI.
set -euo pipefail
cd "$(dirname "$0")/../.."
FUZZ_SECONDS=${FUZZ_SECONDS:-30} scripts/fuzz.sh
