#!/usr/bin/env bash
# scripts/check-includes.sh: passes on this repository, and fails naming the
# rule and the file:line for one planted violation of each rule.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
check=$repo/scripts/check-includes.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$check" "$repo" >/dev/null || { echo "FAIL: the repository itself violates the include rules"; "$check" "$repo"; exit 1; }

failures=0
# plant FILE LINE EXPECTED: a tree holding only FILE with LINE must fail with EXPECTED.
plant() {
  local file=$1 line=$2 expected=$3
  rm -rf "$work/tree"; mkdir -p "$work/tree/$(dirname "$file")"
  printf '// planted\n%s\n' "$line" > "$work/tree/$file"
  local out rc=0
  out=$("$check" "$work/tree" 2>&1) || rc=$?
  if [ "$rc" -ne 1 ] || ! grep -qF "$file:2: $expected" <<< "$out"; then
    echo "FAIL: $file with '$line' gave rc=$rc: $out"; failures=$((failures + 1))
  else
    echo "ok: $file with '$line' is refused"
  fi
}
plant fc_firmware/src/x.cpp '#include "rig/world/world.hpp"' "firmware includes a rig"
plant detector_firmware/src/x.cpp '#include "emulators/camera/ov7670.hpp"' "firmware includes a rig"
plant lgmd/src/x.cpp '#include "hal/host/channel.hpp"' "firmware includes a rig"
plant hal/stm32f4/src/x.cpp '#include <unistd.h>' "firmware includes a host OS"
plant fc_firmware/include/fc/x.hpp '  #  include <fstream>' "firmware includes a host OS"
plant emulators/mpu6050/src/x.cpp '#include "fc/drivers/mpu6050.hpp"' "an emulator includes a firmware"
plant protocols/src/x.cpp '#include <cstdio>' "protocols/ includes an I/O header"
plant protocols/include/protocols/x.hpp '#include "hal/uart.hpp"' "protocols/ includes a header from another layer"
plant hal/host/src/x.cpp '#include "rig/process/pty_pair.hpp"' "hal/host includes a rig"
plant rig/trial/src/x.cpp '#include "tools/replay/result_csv.hpp"' "rig/ includes a tools header"
# The host-only YAML loader may read files.
rm -rf "$work/tree"; mkdir -p "$work/tree/lgmd/yaml/src"
echo '#include <fstream>' > "$work/tree/lgmd/yaml/src/x.cpp"
"$check" "$work/tree" >/dev/null || { echo "FAIL: lgmd/yaml may include <fstream>"; failures=$((failures + 1)); }

[ "$failures" -eq 0 ] || exit 1
echo "check_includes_test: all planted violations refused"
