#!/usr/bin/env bash
# Runs the board smoke firmware under QEMU's netduinoplus2 (an STM32F405:
# same Cortex-M4F core and flash/SRAM map as the F407, no RCC, I2C, DMA, CAN
# or DCMI models) and fails on a non-zero exit status or a wrong output:
#   1. twice with -serial null, exactly as docs/board.md gives the command;
#      both runs must pass every check and print identical output, SysTick
#      readings included (-icount shift=0 makes virtual time instruction-exact);
#      QEMU has no RCC, I2C or CAN models, so the clock bring-up must have
#      fallen back to the HSI with its timeouts counted, an I2C read must time
#      out within its bound, and CAN1 must report closed after its bounded
#      initialisation wait;
#   2. once with serial0 on stdio: when the firmware says it listens, a line
#      goes into USART1, and its RXNE interrupt path must echo it back;
#   3. board-fault.elf (beside it) executes an undefined instruction: the run
#      must end with status 70 and the fault named.
# Usage: tests/board/run-qemu-smoke.sh build-arm/bin/board-smoke.elf
set -euo pipefail
elf=${1:?usage: run-qemu-smoke.sh path/to/board-smoke.elf}
[ -f "$elf" ] || { echo "run-qemu-smoke: $elf: no such file (build the board-smoke target)" >&2; exit 2; }
command -v qemu-system-arm >/dev/null || { echo "run-qemu-smoke: qemu-system-arm not installed" >&2; exit 2; }

qemu=(qemu-system-arm -M netduinoplus2 -icount shift=0
      -semihosting-config enable=on,target=native -display none -monitor none -kernel "$elf")
wall_limit_s=120  # a hung firmware ends the step instead of the CI job
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "run-qemu-smoke: FAIL: $*" >&2; exit 1; }

expect_line() {  # file, fixed string
  grep -aqF -- "$2" "$1" || { cat "$1" >&2; fail "$(basename "$1"): missing '$2'"; }
}

for n in 1 2; do
  set +e
  timeout "$wall_limit_s" "${qemu[@]}" -serial null >"$tmp/run$n.txt" 2>&1
  rc=$?
  set -e
  if [ "$rc" -ne 0 ]; then
    cat "$tmp/run$n.txt" >&2
    fail "run $n exited with status $rc (124: wall-time limit; 70: fatal fault; else the failed checks)"
  fi
  if grep -aq '^FAIL' "$tmp/run$n.txt"; then cat "$tmp/run$n.txt" >&2; fail "run $n has failed checks"; fi
  expect_line "$tmp/run$n.txt" "board-smoke: 0 failure(s)"
  expect_line "$tmp/run$n.txt" "clock: source hsi, hclk 16000000 Hz"
  expect_line "$tmp/run$n.txt" "clock faults: hse_timeouts 1, pll_timeouts 1"
  expect_line "$tmp/run$n.txt" "uart rx: 0 byte(s)"
  expect_line "$tmp/run$n.txt" "reading: "
  expect_line "$tmp/run$n.txt" "i2c: read without a peripheral model -> timeout"
  expect_line "$tmp/run$n.txt" "can: init failures 1, send -> closed"
done
if ! diff -u "$tmp/run1.txt" "$tmp/run2.txt" >&2; then
  fail "the two runs printed different output (SysTick readings must be identical)"
fi
echo "run-qemu-smoke: two runs, identical output, exit status 0:"
grep -aE '^(clock|reading|cycles|fpu|uart|spi|i2c|can)' "$tmp/run1.txt" | sed 's/^/  /'

# USART1 receive path: type a line once the firmware listens.
coproc QEMU_RUN { timeout "$wall_limit_s" "${qemu[@]}" -serial stdio 2>&1; }
# Bash drops the coprocess variables when it ends: keep its pid and pipes.
qemu_pid=$QEMU_RUN_PID
exec {from_qemu}<&"${QEMU_RUN[0]}" {to_qemu}>&"${QEMU_RUN[1]}"
typed=0
: >"$tmp/echo.txt"
while IFS= read -r -t "$wall_limit_s" line <&"$from_qemu"; do
  printf '%s\n' "$line" >>"$tmp/echo.txt"
  if [ "$typed" = 0 ] && [[ "$line" == "uart rx: listening"* ]]; then
    printf 'ping\n' >&"$to_qemu"
    typed=1
  fi
done
wait "$qemu_pid" && rc=0 || rc=$?
exec {from_qemu}<&- {to_qemu}>&-
[ "$rc" -eq 0 ] || { cat "$tmp/echo.txt" >&2; fail "echo run exited with status $rc"; }
[ "$typed" = 1 ] || { cat "$tmp/echo.txt" >&2; fail "echo run never printed its listening marker"; }
expect_line "$tmp/echo.txt" "board-smoke: hello from USART1"
expect_line "$tmp/echo.txt" "uart rx: 4 byte(s): 'ping'"
expect_line "$tmp/echo.txt" "board-smoke: echo ping"
echo "run-qemu-smoke: USART1 sent its line and echoed 'ping' received through RXNE interrupts"

# A fault ends the run with the fatal status and names the fault.
fault_elf="$(dirname "$elf")/board-fault.elf"
[ -f "$fault_elf" ] || fail "$fault_elf: no such file (build the board-fault target)"
set +e
timeout "$wall_limit_s" qemu-system-arm -M netduinoplus2 -icount shift=0 \
  -semihosting-config enable=on,target=native -display none -monitor none -serial null \
  -kernel "$fault_elf" >"$tmp/fault.txt" 2>&1
rc=$?
set -e
[ "$rc" -eq 70 ] || { cat "$tmp/fault.txt" >&2; fail "board-fault exited with $rc, not the fatal status 70"; }
expect_line "$tmp/fault.txt" "board: fatal: hard fault, CFSR"
if grep -aqF "still running" "$tmp/fault.txt"; then fail "board-fault ran on after its fault"; fi
echo "run-qemu-smoke: an undefined instruction ends in the fault handler: $(grep -a 'board: fatal' "$tmp/fault.txt")"
