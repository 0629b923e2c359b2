#!/usr/bin/env bash
# Cross-compiles lgmd/ for the STM32F4 (arm-none-eabi, Cortex-M4F) and prints
# the flash and RAM a 99x72 lgmd::Model costs: a size probe links one model,
# allocated statically, with --gc-sections (newlib-nano + nosys stubs).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${RIG_ARM_BUILD_DIR:-build-arm}
cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-arm-none-eabi.cmake >/dev/null
cmake --build "$build" --target lgmd lgmd-size-probe -j "${RIG_JOBS:-2}"
probe="$build/bin/lgmd-size-probe"
[ -f "$probe" ] || probe="$build/lgmd/lgmd-size-probe"
echo "lgmd library objects (arm-none-eabi-size, per object):"
arm-none-eabi-size -t "$build/lgmd/liblgmd.a"
echo "size probe (one lgmd::Model at 99x72 runtime size, 160x120 maximum):"
arm-none-eabi-size "$probe"
read -r text data bss _ < <(arm-none-eabi-size "$probe" | awk 'NR==2{print $1, $2, $3}')
model_hex=$(arm-none-eabi-nm -S -C "$probe" | awk '/g_lgmd_model/{print $2; exit}')
model_bytes=$((16#${model_hex:-0}))
echo "lgmd-board-size: flash $((text + data)) B (text $text + data $data), RAM $((data + bss)) B (data $data + bss $bss), of which lgmd::Model ${model_bytes:-?} B"
