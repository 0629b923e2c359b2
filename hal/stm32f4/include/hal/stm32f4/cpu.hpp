#pragma once
// Cortex-M4 instructions the drivers need: interrupt masking around short
// read-modify-write sequences, barriers, sleep, and NVIC enable/disable.
#include <cstdint>

#include "hal/stm32f4/regs/core.hpp"
#include "hal/stm32f4/regs/irq.hpp"

namespace hal::stm32f4::cpu {

inline uint32_t irq_save() {
  uint32_t primask;
  asm volatile("mrs %0, primask\n\tcpsid i" : "=r"(primask) : : "memory");
  return primask;
}
inline void irq_restore(uint32_t primask) {
  asm volatile("msr primask, %0" : : "r"(primask) : "memory");
}
inline void dsb() { asm volatile("dsb" : : : "memory"); }
inline void isb() { asm volatile("isb" : : : "memory"); }
inline void nop() { asm volatile("nop"); }
// Sleeps until an interrupt is pending (one that would preempt, were
// PRIMASK clear); its handler runs before this returns.
inline void wfi() { asm volatile("wfi" : : : "memory"); }

// Masks interrupts for its lifetime (nested use keeps the outer state).
class IrqLock {
 public:
  IrqLock() : primask_(irq_save()) {}
  ~IrqLock() { irq_restore(primask_); }
  IrqLock(const IrqLock&) = delete;
  IrqLock& operator=(const IrqLock&) = delete;

 private:
  uint32_t primask_;
};

// priority: 0 (highest) .. 15.
inline void nvic_enable(Irq irq, uint8_t priority) {
  const unsigned n = irq_number(irq);
  reinterpret_cast<volatile uint8_t*>(core::kNvicIpr)[n] =
      static_cast<uint8_t>(priority << (8 - core::kNvicPriorityBits));
  reg_at(core::kNvicIcpr + 4 * (n / 32)) = bit(n % 32);
  reg_at(core::kNvicIser + 4 * (n / 32)) = bit(n % 32);
}
inline void nvic_disable(unsigned irq) {
  reg_at(core::kNvicIcer + 4 * (irq / 32)) = bit(irq % 32);
  dsb();
  isb();
}

// Number of the exception being handled (IPSR), 0 in thread mode.
inline uint32_t active_exception() {
  uint32_t ipsr;
  asm volatile("mrs %0, ipsr" : "=r"(ipsr));
  return ipsr;
}

}  // namespace hal::stm32f4::cpu
