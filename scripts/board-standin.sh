#!/usr/bin/env bash
# A stand-in board for rehearsing a bring-up without hardware: a host
# firmware build, free-running, behind PTY relays (scripts/board-standin.py)
# that present the serial devices a board's USB-serial adapters would; or,
# with --image, the board image itself free-running in the STM32F407
# emulator (stm32f4-standin), its USARTs on PTYs and CAN1 on the interface.
#
# usage: scripts/board-standin.sh detector|fc [--can IFACE] [--dir DIR] [--image ELF]
#
# Prints one NAME=DEVICE line per thing it presents, then runs until killed
# (SIGTERM or SIGINT end the firmware and close the devices: a hang-up to
# the rig):
#   detector   detector=/dev/pts/N   the LGMD detector's link (its USART1)
#   fc         fc=/dev/pts/N         the FC's detector link (USART2)
#              console=/dev/pts/M    the FC's console (USART3)
#              can=IFACE             its sensor bus (default vcan0): the host
#                                    FC's I2C, SPI, GPIO and motor reports on
#                                    SocketCAN, as the HIL image puts them on
#                                    bxCAN1
# so that
#   lgmd-rig run hover-push-left --realtime --board detector=/dev/pts/N
#   lgmd-rig run hover-push-left --realtime --board fc=/dev/pts/N,console=/dev/pts/M,can=vcan0
# fly against it. The FC stand-in starts its firmware when the rig first
# writes to it (board-standin.py --start-on-input): the FC probes its
# sensors at boot, and they answer only once the rig serves the bus.
#   --dir DIR    where the device symlinks go (default: a new temporary folder)
#   --image ELF  fc only: this board image (fc-firmware-hil.elf: its sensors
#                and motor reports on CAN1) in the STM32F407 emulator,
#                free-running on the wall clock, instead of the host FC; the
#                same three lines. The detector image needs camera frames on
#                its DCMI, which a free-running stand-in has no source for:
#                refused for the detector
#   RIG_BIN      folder of the host builds (default build/bin)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage() { echo "usage: scripts/board-standin.sh detector|fc [--can IFACE] [--dir DIR] [--image ELF]" >&2; exit 2; }
[ $# -ge 1 ] || usage
who=$1
shift
can=vcan0 dir="" image=""
while [ $# -gt 0 ]; do
  case "$1" in
    --can) [ $# -ge 2 ] || usage; can=$2; shift 2 ;;
    --dir) [ $# -ge 2 ] || usage; dir=$2; shift 2 ;;
    --image) [ $# -ge 2 ] || usage; image=$2; shift 2 ;;
    *) echo "board-standin: unknown option '$1'" >&2; usage ;;
  esac
done
bin=${RIG_BIN:-$here/../build/bin}
case "$who" in
  detector) exe=$bin/lgmd-detector ;;
  fc) exe=$bin/fc-firmware ;;
  *) echo "board-standin: '$who': expected detector or fc" >&2; usage ;;
esac
if [ -n "$image" ]; then
  [ "$who" = fc ] || { echo "board-standin: --image: the detector image needs camera frames on its DCMI, which a free-running stand-in has no source for (lgmd-rig run --firmware detector=board flies it in lockstep)" >&2; exit 2; }
  [ -f "$image" ] || { echo "board-standin: --image $image: no such file (scripts/board-size.sh builds the images)" >&2; exit 2; }
  exe=$bin/stm32f4-standin
fi
[ -x "$exe" ] || { echo "board-standin: $exe is not built (scripts/test.sh builds it, or set RIG_BIN)" >&2; exit 2; }
if [ -z "$dir" ]; then
  dir=$(mktemp -d "${TMPDIR:-/tmp}/board-standin.XXXXXX")
  trap 'rm -rf "$dir"' EXIT
fi
mkdir -p "$dir"

log=$dir/standin.log
if [ -n "$image" ]; then
  # USART2 (detector link) and USART3 (console) on PTYs, CAN1 on the
  # interface; the core starts when the rig first writes (as the relay does).
  "$exe" "$image" --usart 2 --usart 3 --can1 "$can" --start-on-input > "$dir/standin.devices" 2> "$log" &
  relay=$!
  trap 'kill -TERM $relay 2>/dev/null || true' TERM INT
  for _ in $(seq 200); do
    grep -q '^ready$' "$dir/standin.devices" 2>/dev/null && break
    kill -0 $relay 2>/dev/null || { cat "$log" >&2; exit 1; }
    sleep 0.05
  done
  grep -q '^ready$' "$dir/standin.devices" || { echo "board-standin: stm32f4-standin did not start: $(cat "$log")" >&2; kill $relay; exit 1; }
  fc_pty=$(sed -n 's/^usart2=//p' "$dir/standin.devices")
  console_pty=$(sed -n 's/^usart3=//p' "$dir/standin.devices")
  ln -sfn "$fc_pty" "$dir/fc"
  ln -sfn "$console_pty" "$dir/console"
  echo "fc=$fc_pty"
  echo "console=$console_pty"
  echo "can=$can"
  status=0
  wait $relay || status=$?
  if kill -0 $relay 2>/dev/null; then wait $relay || status=$?; fi
  rm -f "$dir/fc" "$dir/console"
  cat "$log" >&2
  exit $status
fi
if [ "$who" = detector ]; then
  devs=("$dir/detector")
  "$here/board-standin.py" "${devs[@]}" -- "$exe" "--usart1={tty1}:115200" --node-id=2 > "$log" 2>&1 &
else
  devs=("$dir/fc" "$dir/console")
  # The host FC's buses as fc_bench gives them in a trial, on SocketCAN.
  "$here/board-standin.py" --start-on-input "${devs[@]}" -- "$exe" "--usart2={tty1}:115200" \
    "--usart3={tty2}:115200" "--can1=$can" --i2c1=can1 --spi1=can1 --gpio=can1 --pwm=can1 --node-id=1 \
    > "$log" 2>&1 &
fi
relay=$!
trap 'kill -TERM $relay 2>/dev/null || true' TERM INT
for _ in $(seq 200); do
  ready=1
  for d in "${devs[@]}"; do [ -L "$d" ] || ready=0; done
  [ $ready = 1 ] && break
  kill -0 $relay 2>/dev/null || { cat "$log" >&2; exit 1; }
  sleep 0.05
done
[ $ready = 1 ] || { echo "board-standin: the relay made no devices: $(cat "$log")" >&2; kill $relay; exit 1; }
if [ "$who" = detector ]; then
  echo "detector=$(readlink "$dir/detector")"
else
  echo "fc=$(readlink "$dir/fc")"
  echo "console=$(readlink "$dir/console")"
  echo "can=$can"
fi
status=0
wait $relay || status=$?
# A signal interrupts the first wait; the relay then ends its firmware.
if kill -0 $relay 2>/dev/null; then wait $relay || status=$?; fi
exit $status
