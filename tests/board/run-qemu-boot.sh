#!/usr/bin/env bash
# Boots real firmware images (bare runtime, no semihosting) under QEMU's
# netduinoplus2 and requires each to write to one of its USARTs within a
# wall-time limit: proof that the image starts on the port (vector table,
# reset, clock fallback, static constructors, firmware_main) without a fault.
# QEMU has no I2C, CAN, DMA or DCMI models, so the firmware sees its sensors
# and camera as absent; what it writes is shown, not judged.
# Usage: tests/board/run-qemu-boot.sh IMAGE.elf...
set -euo pipefail
[ $# -gt 0 ] || { echo "usage: run-qemu-boot.sh IMAGE.elf..." >&2; exit 2; }
limit_s=${RIG_QEMU_BOOT_LIMIT_S:-30}
tmp=$(mktemp -d)
qemu_pid=
cleanup() {
  if [ -n "$qemu_pid" ]; then kill "$qemu_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT

status=0
for elf in "$@"; do
  name=$(basename "$elf")
  [ -f "$elf" ] || { echo "run-qemu-boot: $elf: no such file" >&2; status=1; continue; }
  serials=()
  for n in 1 2 3 4 5 6; do serials+=(-serial "file:$tmp/$name.usart$n"); done
  qemu-system-arm -M netduinoplus2 -icount shift=0 -display none -monitor none \
    "${serials[@]}" -kernel "$elf" 2>"$tmp/$name.qemu" &
  qemu_pid=$!
  wrote=""
  for ((tick = 0; tick < limit_s * 4; tick++)); do
    for n in 1 2 3 4 5 6; do
      if [ -s "$tmp/$name.usart$n" ]; then wrote=$n; break 2; fi
    done
    kill -0 "$qemu_pid" 2>/dev/null || break
    sleep 0.25
  done
  sleep 0.5  # let a line finish
  kill "$qemu_pid" 2>/dev/null || true
  wait "$qemu_pid" 2>/dev/null || true
  qemu_pid=
  if [ -z "$wrote" ]; then
    cat "$tmp/$name.qemu" >&2
    echo "run-qemu-boot: FAIL: $name wrote nothing to any USART within ${limit_s} s" >&2
    status=1
    continue
  fi
  file="$tmp/$name.usart$wrote"
  if LC_ALL=C grep -qaxE '[[:print:][:space:]]*' "$file"; then
    echo "run-qemu-boot: $name boots; USART$wrote: $(head -n 1 "$file" | tr -d '\r')"
  else
    echo "run-qemu-boot: $name boots; USART$wrote: $(head -c 16 "$file" | od -An -tx1 | tr -s ' ')..."
  fi
done
exit "$status"
