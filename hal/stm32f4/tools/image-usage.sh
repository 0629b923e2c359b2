#!/bin/sh
# Flash and RAM use of STM32F407VG images, from their section headers:
#   flash = every section with contents that is loaded (code, constants and
#           the flash copy of .data/.ccm_data)
#   RAM   = every allocated section in SRAM (0x2000_0000, 128 KiB) or CCM
#           (0x1000_0000, 64 KiB): data + bss, plus what the image reserves
#           (frame buffers, heap, stack), against 192 KiB in all.
# Usage: image-usage.sh [--objdump TOOL] [--header] IMAGE.elf...
set -eu
objdump=arm-none-eabi-objdump
header=0
while [ $# -gt 0 ]; do
  case "$1" in
    --objdump) objdump=$2; shift 2 ;;
    --header) header=1; shift ;;
    --) shift; break ;;
    -*) echo "image-usage.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
if [ "$header" = 1 ]; then
  printf '%-22s %22s %22s %11s %11s %22s\n' image "flash / 1 MiB" "data+bss / 192 KiB" \
    "CCM part" "reserved" "RAM total / 192 KiB"
fi
[ $# -gt 0 ] || exit 0
for elf in "$@"; do
  if [ ! -f "$elf" ]; then
    echo "image-usage.sh: $elf: no such file" >&2
    exit 1
  fi
  "$objdump" -h "$elf" | awk -v image="$(basename "$elf")" '
    function hex(s,   i, c, v) {
      v = 0; s = tolower(s)
      for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; v = v * 16 + c }
      return v
    }
    /^ *[0-9]+ / { name = $2; size = hex($3); vma = hex($4); getline; flags = $0
      if (flags !~ /ALLOC/) next
      if (flags ~ /LOAD/ && flags ~ /CONTENTS/) flash += size
      reserved_section = (name == ".stack" || name == ".heap" || name == ".frame_buffers")
      if (vma >= 536870912 && vma < 536870912 + 131072) { if (reserved_section) reserved += size; else sram += size }
      else if (vma >= 268435456 && vma < 268435456 + 65536) { if (reserved_section) reserved += size; else ccm += size }
    }
    END {
      ram = sram + ccm; total = ram + reserved
      printf "%-22s %10d B %7.2f %% %10d B %7.2f %% %9d B %9d B %10d B %7.2f %%\n", image,
        flash, 100 * flash / 1048576, ram, 100 * ram / 196608, ccm, reserved,
        total, 100 * total / 196608
    }'
done
