#include "emulators/stm32f4/poll_skipper.hpp"

namespace emulators::stm32f4 {

namespace {

// RM0090 table 1: the blocks whose status a driver waits on, and the
// registers it polls (I2C: CR1 for STOP to clear, SR1, SR2 for BUSY;
// SPI: SR; USART: SR).
constexpr uint32_t kI2cBases[] = {0x40005400u, 0x40005800u, 0x40005C00u};
constexpr uint32_t kI2cStatusOffsets[] = {0x00u, 0x14u, 0x18u};
constexpr uint32_t kSpiBases[] = {0x40013000u, 0x40003800u, 0x40003C00u};
constexpr uint32_t kSpiSr = 0x08u;
constexpr uint32_t kUsartBases[] = {0x40011000u, 0x40004400u, 0x40004800u, 0x40004C00u, 0x40005000u, 0x40011400u};
constexpr uint32_t kUsartSr = 0x00u;

constexpr uint32_t kSysTickCsr = 0xE000E010u, kSysTickCvr = 0xE000E018u, kDwtCyccnt = 0xE0001004u;
constexpr uint32_t kScbIcsr = 0xE000ED04u;

}  // namespace

PollSkipper::Access PollSkipper::classify_read(uint32_t address) {
  if (address == kSysTickCvr || address == kSysTickCsr || address == kDwtCyccnt) return Access::clock;
  if (address == kScbIcsr) return Access::benign;
  for (const uint32_t base : kI2cBases)
    for (const uint32_t off : kI2cStatusOffsets)
      if (address == base + off) return Access::status;
  for (const uint32_t base : kSpiBases)
    if (address == base + kSpiSr) return Access::status;
  for (const uint32_t base : kUsartBases)
    if (address == base + kUsartSr) return Access::status;
  return Access::other;
}

uint64_t PollSkipper::on_status_read(uint32_t address, uint32_t value, uint32_t block, uint64_t cycle,
                                     uint64_t exceptions, uint64_t limit_cycle) {
  const bool same_loop = armed_ && address == address_ && value == value_ && block == block_ &&
                         exceptions == exceptions_ && clock_reads_ > 0 && cycle > cycle_;
  if (!same_loop) {
    armed_ = true;
    address_ = address;
    value_ = value;
    block_ = block;
    exceptions_ = exceptions;
    cycle_ = cycle;
    period_ = 0;
    clock_reads_ = 0;
    return 0;
  }
  const uint64_t period = cycle - cycle_;
  const bool steady = period == period_;
  period_ = period;
  cycle_ = cycle;
  clock_reads_ = 0;
  if (!steady || limit_cycle <= cycle) return 0;
  // Reads at cycle + k * period for k = 1 .. whole come at or before the
  // limit; skip to just before the last of them, which the loop then makes.
  const uint64_t whole = (limit_cycle - cycle) / period;
  if (whole < 2) return 0;
  const uint64_t skip = (whole - 1) * period;
  cycle_ = cycle + skip;  // this read, as if made on the last skipped iteration
  ++skips_;
  skipped_cycles_ += skip;
  return skip;
}

}  // namespace emulators::stm32f4
