#!/usr/bin/env bash
# stm32f4-standin with fc-firmware.elf, its console (USART3) on a PTY:
# it prints its device line and "ready", holds the core until the first
# byte (--start-on-input), then boots (the boot line arrives on the PTY),
# answers "arm" typed into the PTY, and at --max-s ends with exit status 0
# and its summary; bad options are named. The image's I2C has nothing on
# it here, so its sensors are absent (the HIL image over CAN is
# trial.fc_board_standin_image).
# usage: console_test.sh STM32F4_STANDIN IMAGES_DIR WORKDIR
set -uo pipefail
standin=$1 images=${RIG_BOARD_IMAGES_DIR:-$2} work=$3
rm -rf "$work"; mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }
image=$images/fc-firmware.elf
[ -f "$image" ] || { echo "FAIL: $image: no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)"; exit 1; }

"$standin" "$image" --usart 3 --start-on-input --max-s 2 > "$work/out" 2> "$work/err" &
pid=$!
for _ in $(seq 100); do grep -q '^ready$' "$work/out" 2>/dev/null && break; sleep 0.05; done
grep -q '^ready$' "$work/out" || fail "no ready line: $(cat "$work/out" "$work/err")"
pty=$(sed -n 's/^usart3=//p' "$work/out")
[ -c "$pty" ] || fail "usart3 is not a character device: '$pty'"
exec 3<> "$pty"
cat <&3 > "$work/console" &
reader=$!
printf '\n' >&3  # starts the core; lost: its receiver is not on yet
# Typed once its console is up (its boot line is out), as an operator would.
for _ in $(seq 200); do grep -q 'fc: boot' "$work/console" 2>/dev/null && break; sleep 0.01; done
printf 'arm\n' >&3
rc=0
wait $pid || rc=$?
kill $reader 2>/dev/null; wait $reader 2>/dev/null
exec 3>&-
[ $rc = 0 ] || fail "exit status $rc at --max-s: $(cat "$work/err")"
tr -d '\r' < "$work/console" > "$work/console.txt"
grep -q '^fc: boot imu=absent' "$work/console.txt" || fail "no boot line on the PTY: $(head -3 "$work/console.txt")"
grep -q '^ok arm' "$work/console.txt" || fail "'arm' typed into the PTY got no answer: $(cat "$work/console.txt")"
grep -q '^stm32f4-standin: 2.000 s simulated in ' "$work/err" || fail "no summary: $(cat "$work/err")"
grep -q 'usart3 .*: 5 bytes in' "$work/err" || fail "the summary does not count the 5 bytes typed: $(cat "$work/err")"

"$standin" "$image" --usart 7 > /dev/null 2> "$work/bad"; rc=$?
[ $rc = 2 ] && grep -q -- "--usart '7': expected 1..6" "$work/bad" || fail "--usart 7: exit $rc, $(head -1 "$work/bad")"
"$standin" "$image" > /dev/null 2> "$work/bad"; rc=$?
[ $rc = 2 ] && grep -q "give at least one --usart or --can1" "$work/bad" || fail "no devices: exit $rc, $(head -1 "$work/bad")"
"$standin" "$work/nosuch.elf" --usart 3 > /dev/null 2> "$work/bad"; rc=$?
[ $rc = 1 ] && grep -q "nosuch.elf" "$work/bad" || fail "missing image: exit $rc, $(head -1 "$work/bad")"
[ $status = 0 ] && echo "board_standin: all checks passed"
exit $status
