#!/usr/bin/env bash
# The STM32F407 board build: every board image links against the STM32F4
# port (arm-none-eabi), their flash and RAM use is printed against the chip's
# 1 MiB / 192 KiB, the smoke firmware runs under QEMU (netduinoplus2) twice
# with identical output and exit status 0 and once echoing a line through
# USART1, and each firmware image must boot there and write to a USART; the
# smoke and fault images also run in the STM32F407 emulator (emulators/stm32f4).
# Fails on any build error, non-zero status or wrong output.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${RIG_BOARD_BUILD_DIR:-build-arm}
export RIG_BOARD_BUILD_DIR=$build

echo "-- board images and their size (scripts/board-size.sh)"
scripts/board-size.sh

echo "-- QEMU smoke test (tests/board/run-qemu-smoke.sh)"
tests/board/run-qemu-smoke.sh "$build/bin/board-smoke.elf"

echo "-- board images in the STM32F407 emulator (CTest label board, emulators/stm32f4)"
host_build=${RIG_BUILD_DIR:-build}
[ -f "$host_build/CTestTestfile.cmake" ] || { echo "50-board: no host build in '$host_build' (scripts/test.sh builds it)" >&2; exit 1; }
cmake --build "$host_build" --target emulator_stm32f4_image_tests stm32f4-run -j "${RIG_JOBS:-2}"
RIG_BOARD_IMAGES_DIR="$(cd "$build/bin" && pwd)" ctest --test-dir "$host_build" --output-on-failure --no-tests=error \
  -j "${RIG_JOBS:-2}" -L board
"$host_build/bin/stm32f4-run" "$build/bin/board-smoke.elf" --absent I2C1 --max-sim-s 10 >/dev/null

echo "-- firmware images boot under QEMU (tests/board/run-qemu-boot.sh)"
firmware=()
# QEMU's netduinoplus2 (an STM32F405) maps no CCM RAM at 0x10000000 ("info
# mtree" lists flash and 192 KiB SRAM only), so an image that puts data in
# CCM faults while its start-up code zeroes it, before it can write a byte.
# Such images are linked and sized above but cannot boot here.
uses_ccm() {
  arm-none-eabi-size -A "$1" | awk '$1 ~ /^\.ccm/ && $2 > 0 { found = 1 } END { exit !found }'
}
for image in "$build"/bin/fc-firmware.elf "$build"/bin/lgmd-detector.elf; do
  [ -f "$image" ] || continue
  if uses_ccm "$image"; then
    echo "not booted under QEMU: $(basename "$image") keeps data in CCM, which QEMU's netduinoplus2 does not model"
    continue
  fi
  firmware+=("$image")
done
if [ ${#firmware[@]} -gt 0 ]; then
  tests/board/run-qemu-boot.sh "${firmware[@]}"
else
  echo "no firmware images in $build yet"
fi
