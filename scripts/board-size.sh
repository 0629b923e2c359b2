#!/usr/bin/env bash
# Builds every STM32F407 board image in build-arm/ and prints their flash and
# RAM use against the chip's 1 MiB flash and 192 KiB RAM (128 KiB SRAM +
# 64 KiB CCM). An image is any target made with rig_board_image()
# (hal/stm32f4/CMakeLists.txt): board-smoke.elf always, fc-firmware.elf and
# lgmd-detector.elf once their folders define them. Columns:
#   flash      code, constants and the flash copy of initialised data
#   data+bss   static RAM the image uses (SRAM and CCM); "CCM part" of it in CCM
#   reserved   stack, heap and DCMI frame buffers the image sets aside
#   RAM total  data+bss + reserved
# Extra arguments go to the CMake configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${RIG_BOARD_BUILD_DIR:-build-arm}
jobs=${RIG_JOBS:-2}
generator=()
if [ ! -f "$build/CMakeCache.txt" ]; then generator=(-G Ninja); fi
cmake -S . -B "$build" "${generator[@]}" \
  -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-arm-none-eabi.cmake "$@" >"$build.configure.log" 2>&1 || {
  cat "$build.configure.log" >&2
  echo "board-size: configuring $build failed" >&2
  exit 1
}
rm -f "$build.configure.log"

shopt -s nullglob
lists=("$build"/board-images/*.txt)
if [ ${#lists[@]} -eq 0 ]; then
  echo "board-size: no board images defined in $build (is hal/stm32f4 in the tree?)" >&2
  exit 1
fi
targets=()
images=()
for list in "${lists[@]}"; do
  targets+=("$(basename "$list" .txt)")
  images+=("$(head -n 1 "$list")")
done
# A file left by a target that no longer exists would name a stale image:
# only targets the build still knows are built and reported.
known=$(cmake --build "$build" --target help | sed -n 's/^\([^:]*\): .*/\1/p')
build_targets=()
report=()
for i in "${!targets[@]}"; do
  if grep -qxF -- "${targets[$i]}" <<<"$known"; then
    build_targets+=("${targets[$i]}")
    report+=("${images[$i]}")
  fi
done
# One image at a time: an image that fails to build is named, and the
# others are still measured; the script fails at the end.
built=()
failed=()
for i in "${!build_targets[@]}"; do
  if cmake --build "$build" -j "$jobs" --target "${build_targets[$i]}" >"$build.build.log" 2>&1; then
    built+=("${report[$i]}")
  else
    grep -E 'error|FAILED|overflowed|undefined reference' "$build.build.log" | head -n 20 >&2 || true
    echo "board-size: building ${build_targets[$i]} failed (full log: cmake --build $build --target ${build_targets[$i]})" >&2
    failed+=("${build_targets[$i]}")
  fi
done
rm -f "$build.build.log"
echo "board images in $build (STM32F407VG: flash 1 MiB, RAM 192 KiB = 128 KiB SRAM + 64 KiB CCM)"
sh hal/stm32f4/tools/image-usage.sh --objdump arm-none-eabi-objdump --header ${built[@]+"${built[@]}"}
for name in fc-firmware.elf lgmd-detector.elf; do
  found=0
  for image in "${report[@]}"; do
    [ "$(basename "$image")" = "$name" ] && found=1
  done
  [ "$found" = 1 ] || echo "board-size: $name: not defined in this tree yet (no rig_board_image call)"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "board-size: FAILED to build: ${failed[*]}" >&2
  exit 1
fi
