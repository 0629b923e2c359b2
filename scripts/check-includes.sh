#!/usr/bin/env bash
# The include rules (docs/architecture.md, "Include rules"), checked on every
# C/C++ source under a tree (default: this repository):
#   firmware  (fc_firmware/, detector_firmware/, lgmd/ but its host-only yaml/,
#              hal/include/, hal/sensor_bus_can/, hal/stm32f4/) includes no rig, tools, emulator,
#              host-port or test header and no host OS or host library header;
#   emulators/ include no firmware, HAL, rig or tools header;
#   protocols/ include nothing but protocols/ and I/O-free standard headers;
#   hal/host/  includes no rig, tools or emulator header;
#   rig/       includes no tools header.
# Prints every violation as FILE:LINE: rule: the include, and exits 1 if any.
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"

violations=0
# check RULE PATTERN DIR... : every include matching PATTERN in DIR is a violation.
check() {
  local rule=$1 pattern=$2; shift 2
  local dirs=()
  for d in "$@"; do [ -d "$d" ] && dirs+=("$d"); done
  [ ${#dirs[@]} -gt 0 ] || return 0
  local hits
  hits=$(grep -rnE --include='*.c' --include='*.h' --include='*.cpp' --include='*.hpp' \
           --exclude-dir=yaml "^[[:space:]]*#[[:space:]]*include[[:space:]]*${pattern}" "${dirs[@]}" || true)
  if [ -n "$hits" ]; then
    while IFS= read -r h; do
      local where=${h%%:[[:space:]#]*} what
      what=$(printf '%s' "${h#"$where":}" | sed -E 's/^[[:space:]]+//')
      printf '%s: %s: %s\n' "$where" "$rule" "$what"
    done <<< "$hits"
    violations=$((violations + $(printf '%s\n' "$hits" | wc -l)))
  fi
}

firmware=(fc_firmware detector_firmware lgmd hal/include hal/sensor_bus_can hal/stm32f4)
check "firmware includes a rig, tools, emulator, host-port or test header" \
  '"(rig|tools|emulators|hal/host|test_support)/' "${firmware[@]}"
check "firmware includes a host OS or host library header" \
  '<(unistd\.h|fcntl\.h|termios\.h|poll\.h|pthread\.h|sys/|fstream|iostream|thread|mutex|filesystem|opencv2/|Eigen/|yaml-cpp/|bullet/|btBulletDynamicsCommon\.h)' \
  "${firmware[@]}"
check "an emulator includes a firmware, HAL, rig or tools header" \
  '"(fc|detector|lgmd|hal|rig|tools)/' emulators
check "protocols/ includes a header from another layer" '"(hal|rig|tools|emulators|fc|detector|lgmd)/' protocols
check "protocols/ includes an I/O header" \
  '<(unistd\.h|fcntl\.h|termios\.h|poll\.h|stdio\.h|cstdio|sys/|fstream|iostream|ostream|istream|sstream|filesystem|thread|linux/)' \
  protocols
check "hal/host includes a rig, tools or emulator header" '"(rig|tools|emulators)/' hal/host
check "rig/ includes a tools header" '"tools/' rig

if [ "$violations" -gt 0 ]; then
  echo "check-includes: $violations violation(s) of the include rules" >&2
  exit 1
fi
echo "check-includes: no violations in $root"
