#pragma once
// The exception model of the Cortex-M4 (ARMv7-M ARM B1.5, PM0214 4.3):
// pending, active and enable state of every exception, priorities with
// PRIGROUP grouping, the execution priority under PRIMASK/BASEPRI/FAULTMASK,
// and which pending exception preempts. Pure state: the machine does the
// stacking (exception_entry.hpp) and the register face is system_control.hpp.
#include <array>
#include <cstddef>
#include <cstdint>

namespace emulators::stm32f4 {

constexpr int kIrqCount = 82;                   // STM32F407: IRQ 0..81 (RM0090 table 61)
constexpr int kExceptionCount = 16 + kIrqCount;
constexpr int kPriorityBits = 4;                // STM32F4 implements 4 bits of each priority
constexpr uint8_t kPriorityMask = 0xF0;
constexpr int kNoExceptionPriority = 256;       // thread mode, nothing active

namespace exc {
constexpr int reset = 1, nmi = 2, hard_fault = 3, mem_manage = 4, bus_fault = 5,
              usage_fault = 6, svcall = 11, debug_monitor = 12, pendsv = 14, systick = 15;
constexpr int irq(int n) { return 16 + n; }
}  // namespace exc

class Nvic {
 public:
  Nvic() { reset(); }
  void reset();

  // A peripheral's interrupt request line (level-sensitive, as on the
  // STM32F4): a high line sets pending; a line still high when its handler
  // returns pends the interrupt again.
  void set_irq_line(int irq, bool level);
  bool irq_line(int irq) const { return lines_[static_cast<std::size_t>(exc::irq(irq))]; }

  void set_pending(int exception);
  void clear_pending(int exception);  // a still-high IRQ line re-pends at once
  bool pending(int exception) const { return pending_[static_cast<std::size_t>(exception)]; }
  bool active(int exception) const { return active_[static_cast<std::size_t>(exception)]; }
  void set_enabled(int exception, bool on);
  bool enabled(int exception) const;

  // Stored priority byte (upper 4 bits implemented) for exceptions 4..97.
  void set_priority_byte(int exception, uint8_t value);
  uint8_t priority_byte(int exception) const { return priority_[static_cast<std::size_t>(exception)]; }
  // Priority as the architecture ranks it: -3 reset, -2 NMI, -1 HardFault.
  int priority(int exception) const;

  void set_prigroup(uint32_t prigroup) { prigroup_ = prigroup & 7u; attention_ = true; }
  uint32_t prigroup() const { return prigroup_; }
  int group_priority(int priority) const;

  // PRIMASK/FAULTMASK as 0/1 and BASEPRI as the register holds it.
  int execution_priority(bool primask, uint8_t basepri, bool faultmask) const;
  // The exception that preempts at this execution priority, or 0.
  int preempting(int execution_priority) const;
  // The highest-priority enabled pending exception regardless of masks, or 0.
  int highest_pending() const;
  // True when the active exceptions are exactly `exception` (RETTOBASE).
  bool only_active(int exception) const;

  void activate(int exception);    // pending -> active (exception entry)
  void deactivate(int exception);  // exception return

  // Set on every change that could let an exception preempt; the machine
  // clears it when it has looked.
  bool attention() const { return attention_; }
  void clear_attention() { attention_ = false; }

 private:
  std::array<bool, kExceptionCount> lines_{};
  std::array<bool, kExceptionCount> pending_{};
  std::array<bool, kExceptionCount> active_{};
  std::array<bool, kExceptionCount> enabled_{};
  std::array<uint8_t, kExceptionCount> priority_{};
  uint32_t prigroup_ = 0;
  bool attention_ = false;
};

}  // namespace emulators::stm32f4
