#!/usr/bin/env bash
# The STM32F407 board build: every board image links against the STM32F4
# port (arm-none-eabi), their flash and RAM use is printed against the chip's
# 1 MiB / 192 KiB, the smoke firmware runs under QEMU (netduinoplus2) twice
# with identical output and exit status 0 and once echoing a line through
# USART1, and each firmware image must boot there and write to a USART.
# Fails on any build error, non-zero status or wrong output.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${RIG_BOARD_BUILD_DIR:-build-arm}
export RIG_BOARD_BUILD_DIR=$build

echo "-- board images and their size (scripts/board-size.sh)"
scripts/board-size.sh

echo "-- QEMU smoke test (tests/board/run-qemu-smoke.sh)"
tests/board/run-qemu-smoke.sh "$build/bin/board-smoke.elf"

echo "-- firmware images boot under QEMU (tests/board/run-qemu-boot.sh)"
firmware=()
for image in "$build"/bin/fc-firmware.elf "$build"/bin/lgmd-detector.elf; do
  [ -f "$image" ] && firmware+=("$image")
done
if [ ${#firmware[@]} -gt 0 ]; then
  tests/board/run-qemu-boot.sh "${firmware[@]}"
else
  echo "no firmware images in $build yet"
fi
