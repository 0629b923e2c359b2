// Board smoke firmware: runs under QEMU (netduinoplus2, -icount shift=0,
// semihosting) and on a real STM32F407. It checks the parts of the port QEMU
// models: the clock tree's bounded bring-up, the SysTick clock, the USART
// interrupt path, the cycle counter and the FPU. It prints SysTick-derived
// readings that must be the same on every run (the CI step runs it twice
// and compares), and exits with the number of failed checks.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "hal/board.hpp"
#include "hal/stm32f4/board.hpp"
#include "hal/stm32f4/regs/core.hpp"
#include "hal/stm32f4/spi_master.hpp"

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "PASS" : "FAIL", what);
  if (!ok) ++failures;
}

// A fixed amount of work, so its duration is a reading worth comparing.
volatile uint32_t work_sink = 0;
void busy_work(uint32_t n) {
  uint32_t x = 0x12345678u;
  for (uint32_t i = 0; i < n; ++i) {
    x = x * 1664525u + 1013904223u;
    asm volatile("" : "+r"(x));  // one multiply-add per iteration, not folded
  }
  work_sink = x;
}

void check_clock(hal::Clock& clock, const hal::stm32f4::Board& board) {
  const hal::stm32f4::ClockTree& tree = board.clock_tree();
  const hal::stm32f4::ClockFaults& f = board.faults().clock;
  std::printf("clock: source %s, hclk %lu Hz, pclk1 %lu Hz, pclk2 %lu Hz\n",
              hal::stm32f4::to_string(tree.source), static_cast<unsigned long>(tree.hclk_hz),
              static_cast<unsigned long>(tree.pclk1_hz), static_cast<unsigned long>(tree.pclk2_hz));
  std::printf("clock faults: hse_timeouts %lu, pll_timeouts %lu, switch_timeouts %lu\n",
              static_cast<unsigned long>(f.hse_timeouts), static_cast<unsigned long>(f.pll_timeouts),
              static_cast<unsigned long>(f.switch_timeouts));
  // Either the PLL runs, or every failed step on the way to the HSI was counted.
  const bool consistent =
      tree.source != hal::stm32f4::ClockSource::hsi ||
      (tree.hclk_hz == 16'000'000u && f.hse_timeouts + f.pll_timeouts + f.switch_timeouts >= 1);
  check(consistent, "clock bring-up ended on a valid source, fallbacks counted");

  const hal::TimeUs t0 = clock.now_us();
  hal::TimeUs last = t0;
  bool monotonic = true;
  for (int i = 0; i < 2000; ++i) {
    const hal::TimeUs t = clock.now_us();
    if (t < last) monotonic = false;
    last = t;
  }
  check(monotonic, "now_us() never goes backwards over 2000 reads");
  const hal::TimeUs target = t0 + 5000;
  clock.sleep_until_us(target);
  const hal::TimeUs woke = clock.now_us();
  check(woke >= target && woke < target + 1000, "sleep_until_us(t0 + 5 ms) wakes within 1 ms after");
  const hal::TimeUs before_work = clock.now_us();
  busy_work(20000);
  const hal::TimeUs work_us = clock.now_us() - before_work;
  check(work_us > 0, "busy work takes time on the SysTick clock");
  // newlib-nano's printf has no %llu; these readings are far below 2^32 us.
  std::printf("reading: t0 %lu us, woke %lu us, busy_work(20000) %lu us\n",
              static_cast<unsigned long>(t0), static_cast<unsigned long>(woke),
              static_cast<unsigned long>(work_us));
}

void check_uart(hal::Board& board, hal::Clock& clock) {
  check(board.usart(6) == nullptr, "usart(6) is not wired (DCMI pins) and returns nullptr");
  check(board.usart(0) == nullptr && board.usart(7) == nullptr, "usart(0), usart(7) are nullptr");
  hal::Uart* uart = board.usart(1);
  check(uart != nullptr && uart->state() == hal::Status::ok, "usart(1) is up");
  if (uart == nullptr) return;
  check(uart->baud() == 115200u, "usart(1) runs at 115200 baud");
  static const char kLine[] = "board-smoke: hello from USART1 (interrupt-driven TX)\r\n";
  const size_t n = std::strlen(kLine);
  const size_t accepted = uart->write(reinterpret_cast<const uint8_t*>(kLine), n);
  check(accepted == n, "usart(1) queued the whole line");
  const hal::TimeUs deadline = clock.now_us() + 100'000;
  auto* port = static_cast<hal::stm32f4::Usart*>(uart);
  while (port->tx_pending() != 0 && clock.now_us() < deadline) {
  }
  const hal::UartStats s = uart->stats();
  check(port->tx_pending() == 0 && s.tx_bytes == n,
        "the USART1 handler moved every byte to the data register within 100 ms");
  std::printf("uart: tx_bytes %lu, tx_free %lu\n", static_cast<unsigned long>(s.tx_bytes),
              static_cast<unsigned long>(uart->tx_free()));

  // Receive through the RXNE interrupt: a line typed (or piped) into QEMU's
  // serial0 arrives here and is echoed; with -serial null nothing does, and
  // the output stays the same from run to run.
  // The marker is flushed so that a script driving QEMU's stdin knows when
  // to type (QEMU drops serial input while the USART is still disabled).
  constexpr uint32_t kListenUs = 1'500'000;
  std::printf("uart rx: listening for %lu ms\n", static_cast<unsigned long>(kListenUs / 1000));
  std::fflush(stdout);
  char line[32] = {};
  size_t got = 0;
  const hal::TimeUs rx_deadline = clock.now_us() + kListenUs;
  while (clock.now_us() < rx_deadline && got < sizeof(line) - 1) {
    uint8_t byte;
    if (uart->read(&byte, 1) == 1) {
      if (byte == '\n' || byte == '\r') break;
      line[got++] = static_cast<char>(byte);
    }
  }
  const hal::UartStats r = uart->stats();
  check(r.rx_bytes >= got, "rx_bytes counts every byte read");
  std::printf("uart rx: %lu byte(s): '%s'\n", static_cast<unsigned long>(got), line);
  if (got > 0) {
    static const char kEcho[] = "board-smoke: echo ";
    uart->write(reinterpret_cast<const uint8_t*>(kEcho), sizeof(kEcho) - 1);
    uart->write(reinterpret_cast<const uint8_t*>(line), got);
    uart->write(reinterpret_cast<const uint8_t*>("\r\n"), 2);
  }
}

void check_cycles(hal::Board& board, const hal::stm32f4::Board& port) {
  hal::CycleCounter& cc = board.cycles();
  check(cc.cycles_per_second() == port.clock_tree().hclk_hz, "cycles_per_second() is HCLK");
  // Twice the work must take about twice the cycles (+-10 %), on DWT CYCCNT
  // and on the SysTick fallback alike.
  uint32_t c0 = cc.cycles();
  busy_work(20000);
  const uint32_t spent = cc.cycles() - c0;
  c0 = cc.cycles();
  busy_work(40000);
  const uint32_t spent_double = cc.cycles() - c0;
  check(spent > 0, "busy_work(20000) takes cycles");
  check(spent_double > spent * 18 / 10 && spent_double < spent * 22 / 10,
        "busy_work(40000) takes twice the cycles of busy_work(20000), +-10 %");
  std::printf("cycles: counter %s, busy_work(20000) %lu cycles, busy_work(40000) %lu cycles\n",
              port.faults().dwt_absent ? "systick-fallback" : "dwt",
              static_cast<unsigned long>(spent), static_cast<unsigned long>(spent_double));
}

void check_fpu() {
  const uint32_t cpacr =
      hal::stm32f4::reg(hal::stm32f4::core::kScbBase, hal::stm32f4::core::ScbReg::CPACR);
  check((cpacr & hal::stm32f4::core::kCpacrFpuFullAccess) == hal::stm32f4::core::kCpacrFpuFullAccess,
        "CPACR grants CP10/CP11 full access");
  // volatile: computed at run time by the FPU, not folded by the compiler.
  volatile float two = 2.0f;
  const float root = std::sqrt(two);
  float series = 0.0f;
  for (int k = 1; k <= 1000; ++k) series += 1.0f / (static_cast<float>(k) * static_cast<float>(k));
  check(std::fabs(root - 1.41421356f) < 1e-6f, "sqrtf(2) on the FPU");
  check(std::fabs(series - 1.64393457f) < 1e-4f, "sum 1/k^2 to 1000 on the FPU");
  std::printf("fpu: sqrt(2) * 1e6 = %ld, sum * 1e6 = %ld\n", std::lround(root * 1e6f),
              std::lround(series * 1e6f));
}


// QEMU models SPI1 (no device on it: every byte reads back 0) but not I2C or
// bxCAN: there the drivers must give up within their bounds and say so.
void check_buses(hal::Board& board, hal::Clock& clock, const hal::stm32f4::Board& port) {
  hal::SpiMaster* spi = board.spi(1);
  check(spi != nullptr && board.spi(3) == nullptr, "spi(1) wired, spi(3) not");
  if (spi != nullptr) {
    const uint8_t tx[4] = {0x01, 0x02, 0x03, 0x04};
    uint8_t rx[4] = {0xAA, 0xAA, 0xAA, 0xAA};
    check(spi->transfer(0, tx, rx, sizeof tx) == hal::Status::ok, "spi(1) transfer of 4 bytes");
    check(spi->transfer(2, tx, rx, 1) == hal::Status::bad_arg, "spi(1) chip select 2 is bad_arg");
    const auto st = static_cast<hal::stm32f4::SpiMasterPort*>(spi)->stats();
    std::printf("spi: clock %lu Hz, bytes %lu, rx %02x %02x %02x %02x\n",
                static_cast<unsigned long>(spi->clock_hz()), static_cast<unsigned long>(st.bytes),
                rx[0], rx[1], rx[2], rx[3]);
  }

  hal::I2cMaster* i2c = board.i2c(1);
  check(i2c != nullptr && board.i2c(3) == nullptr, "i2c(1) wired, i2c(3) not");
  if (i2c != nullptr) {
    uint8_t who = 0;
    check(i2c->read_regs(0x80, 0x75, &who, 1, 1000) == hal::Status::bad_arg,
          "i2c address 0x80 is bad_arg");
    const hal::TimeUs t0 = clock.now_us();
    const hal::Status st = i2c->read_regs(0x68, 0x75, &who, 1, 2000);
    const hal::TimeUs spent = clock.now_us() - t0;
    std::printf("i2c: read without a peripheral model -> %s after %lu us\n", hal::to_string(st),
                static_cast<unsigned long>(spent));
    check(st == hal::Status::timeout, "i2c(1) with no peripheral model times out");
    check(spent >= 2000 && spent < 10'000, "i2c(1) gives up within its 2 ms timeout plus bus recovery");
  }

  check(board.can(2) == nullptr, "can(2) is not wired");
  hal::CanBus* can = board.can(1);
  check(can != nullptr, "can(1) is returned even when it cannot start");
  if (can != nullptr) {
    hal::CanFrame f;
    f.id = 0x123;
    f.dlc = 1;
    const bool no_model = port.faults().can_init_failures == 1;
    std::printf("can: init failures %lu, send -> %s\n",
                static_cast<unsigned long>(port.faults().can_init_failures),
                hal::to_string(can->send(f)));
    check(!no_model || can->send(f) == hal::Status::closed,
          "can(1) that failed to start reports closed, after a bounded INAK wait");
  }

  hal::PwmOut* pwm = board.pwm();
  check(pwm != nullptr && pwm->channels() == 4, "pwm() has 4 ESC channels");
  if (pwm != nullptr) {
    check(pwm->configure(400) == hal::Status::ok, "pwm at 400 Hz");
    check(pwm->pulse_us(0) == 1000, "ESC outputs start at the 1000 us idle pulse");
    pwm->set_pulse_us(1, 1500);
    pwm->set_pulse_us(2, 3000);
    check(pwm->pulse_us(1) == 1500 && pwm->pulse_us(2) == 2499,
          "pulses are kept, and cut to the 2500 us frame");
    check(pwm->configure(5) == hal::Status::bad_arg, "5 Hz does not fit the 16-bit counter");
  }

  hal::Camera* camera = board.camera();
  if (camera != nullptr) {
    check(camera->start({160, 120, hal::PixelFormat::yuv422}) == hal::Status::bad_arg,
          "camera: two QQVGA frames do not fit this image's frame-buffer pool");
    check(camera->start({32, 24, hal::PixelFormat::yuv422}) == hal::Status::ok,
          "camera: 32x24 frames fit the pool");
    hal::FrameView v;
    check(!camera->acquire(v) && camera->stats().frames == 0,
          "camera: no frame without a DCMI (QEMU has none)");
    camera->stop();
  }
}

}  // namespace

int firmware_main(hal::Board& board) {
  // This firmware tests the STM32F4 port itself, so it may look behind hal::Board.
  auto& port = static_cast<hal::stm32f4::Board&>(board);
  std::printf("board-smoke: STM32F4 port\n");
  // Readings identical run to run under QEMU -icount: no WFI (systick_clock.hpp).
  port.set_clock_idle(hal::stm32f4::SysTickClock::Idle::spin);
  check_clock(board.clock(), port);
  check_uart(board, board.clock());
  check_cycles(board, port);
  check_fpu();
  check_buses(board, board.clock(), port);
  check(board.gpio() != nullptr, "gpio() is available");
  check(port.unexpected_interrupts() == 0, "no interrupt fired without a handler");
  // An interrupt without a handler (IRQ 0, the window watchdog) is counted and
  // disabled by Default_Handler, and the firmware carries on.
  namespace core = hal::stm32f4::core;
  hal::stm32f4::reg_at(core::kNvicIser) = 1u;
  hal::stm32f4::reg_at(core::kNvicIspr) = 1u;
  asm volatile("dsb\n\tisb" ::: "memory");
  check(port.unexpected_interrupts() == 1, "a stray interrupt is counted once, then disabled");
  check((hal::stm32f4::reg_at(core::kNvicIser) & 1u) == 0, "the stray interrupt is disabled");
  std::printf("board-smoke: %d failure(s)\n", failures);
  return failures;
}
