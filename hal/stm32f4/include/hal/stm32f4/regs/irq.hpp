#pragma once
// Interrupt numbers of the STM32F405/407 used by this port (RM0090 table 61;
// exception number = IRQ + 16). kIrqCount sizes the vector table.
#include <cstdint>

namespace hal::stm32f4 {

enum class Irq : uint8_t {
  can1_tx = 19, can1_rx0 = 20, can1_rx1 = 21, can1_sce = 22,
  i2c1_ev = 31, i2c1_er = 32, i2c2_ev = 33, i2c2_er = 34,
  spi1 = 35, spi2 = 36,
  usart1 = 37, usart2 = 38, usart3 = 39,
  uart4 = 52, uart5 = 53,
  dma2_stream1 = 57,
  usart6 = 71,
  dcmi = 78,
  fpu = 81,
};
constexpr unsigned kIrqCount = 82;
constexpr unsigned kCoreExceptionCount = 16;
static_assert(static_cast<unsigned>(Irq::fpu) == kIrqCount - 1, "FPU is the last F407 IRQ");

constexpr unsigned irq_number(Irq irq) { return static_cast<unsigned>(irq); }

}  // namespace hal::stm32f4
