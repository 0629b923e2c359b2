#pragma once
// Fast-forwarding a wait loop that polls a peripheral's status register
// (the I2C driver's wait for SB, ADDR, TXE, BTF, RXNE; SPI's and the
// USART's waits): plain logic, fed by the machine's MMIO reads.
//
// A loop is recognised when the same block reads the same status register
// and gets the same value as on its previous iteration, with no other MMIO
// access and no exception in between, at least one read of the clock
// (SysTick VAL or CTRL, DWT CYCCNT) in between, and the same number of
// cycles per iteration twice running. Reading the clock makes it a loop
// bounded by time, not by a count of iterations: a loop that counts its
// iterations is never skipped, so it times out as it would on the chip.
// The status register changes only at a model's event (or by a write,
// which ends the loop's recognition), so every read before the next event
// would return the same value: the skipper moves the clock on by whole
// iterations, to the last read at or before the limit it is given (the
// next event of any model, the next SysTick tick, the end of the run),
// and the loop's reads keep landing on the cycles they would have had.
//
// What the loop does besides reading (a counter kept in RAM) is not seen:
// the port's wait loops (hal/stm32f4) keep nothing. A loop whose deadline
// falls inside a skipped stretch sees the event instead of its timeout;
// it can only happen when the deadline comes before the event it waits
// for, less than one skipped stretch (at most to the next SysTick tick)
// ahead.
#include <cstdint>

namespace emulators::stm32f4 {

class PollSkipper {
 public:
  enum class Access : uint8_t {
    status,  // a status register a wait loop may poll (is_status_register)
    clock,   // SysTick VAL/CTRL, DWT CYCCNT: time, read by a deadline check
    benign,  // read without effect on the loop's recognition (SCB ICSR)
    other,   // anything else, or any write: the loop is not a pure wait
  };
  static Access classify_read(uint32_t address);

  // A read of a status register that returned `value`, from the block at
  // `block`, at `cycle` (the block's start), with `exceptions` taken so far;
  // `limit_cycle` is the first cycle at which anything may change. Returns
  // the cycles to move the clock on now (0: none).
  uint64_t on_status_read(uint32_t address, uint32_t value, uint32_t block, uint64_t cycle, uint64_t exceptions,
                          uint64_t limit_cycle);
  void on_clock_read() { ++clock_reads_; }
  void on_other_access() { armed_ = false; }

  uint64_t skips() const { return skips_; }
  uint64_t skipped_cycles() const { return skipped_cycles_; }

 private:
  bool armed_ = false;
  uint32_t address_ = 0, value_ = 0, block_ = 0;
  uint64_t cycle_ = 0, exceptions_ = 0, period_ = 0;
  uint32_t clock_reads_ = 0;
  uint64_t skips_ = 0, skipped_cycles_ = 0;
};

}  // namespace emulators::stm32f4
