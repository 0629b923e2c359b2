// Reset and the vector table of the STM32F407 (RM0090 table 61): the FPU is
// switched on before any code that may use it, .data and .ccm_data are copied
// from flash, .bss and .ccm_bss zeroed, static constructors run, then main().
// Handlers not defined elsewhere alias Default_Handler, which disables the
// interrupt that fired and counts it, so a stray enable cannot lock the core
// in an interrupt storm.
#include <array>
#include <cstdint>

#include "hal/stm32f4/cpu.hpp"
#include "hal/stm32f4/regs/core.hpp"
#include "hal/stm32f4/regs/irq.hpp"
#include "hal/stm32f4/runtime.hpp"

extern "C" {
// Linker script symbols (hal/stm32f4/stm32f407vg.ld).
extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[];
extern uint32_t _siccm_data[], _sccm_data[], _eccm_data[], _sccm_bss[], _eccm_bss[];
extern uint32_t _estack[];
extern uint32_t __isr_vector_start[];
using InitFunction = void (*)();
extern InitFunction __preinit_array_start[], __preinit_array_end[];
extern InitFunction __init_array_start[], __init_array_end[];

// main() itself (entry/main.cpp) under another C++ name: ISO C++ forbids
// calling main, but the reset handler is what calls it on a bare core.
int port_main() __asm__("main");
[[noreturn]] void Reset_Handler();
void Default_Handler();
void NMI_Handler() __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler();
void MemManage_Handler();
void BusFault_Handler();
void UsageFault_Handler();
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));
void CAN1_RX0_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void CAN1_SCE_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void USART1_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void USART2_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void USART3_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void UART4_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void UART5_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void USART6_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void DMA2_Stream1_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void DCMI_IRQHandler() __attribute__((weak, alias("Default_Handler")));
}

namespace hal::stm32f4 {
namespace {

using Handler = void (*)();
constexpr unsigned kVectors = kCoreExceptionCount + kIrqCount;

struct VectorTable {
  uint32_t* initial_sp;
  std::array<Handler, kVectors - 1> handlers;  // exception 1 (reset) onwards
};

constexpr std::array<Handler, kVectors - 1> make_handlers() {
  std::array<Handler, kVectors - 1> h{};
  for (Handler& e : h) e = Default_Handler;
  for (unsigned i : {7u, 8u, 9u, 10u, 13u}) h[i - 1] = nullptr;  // reserved
  h[1 - 1] = Reset_Handler;
  h[2 - 1] = NMI_Handler;
  h[3 - 1] = HardFault_Handler;
  h[4 - 1] = MemManage_Handler;
  h[5 - 1] = BusFault_Handler;
  h[6 - 1] = UsageFault_Handler;
  h[11 - 1] = SVC_Handler;
  h[12 - 1] = DebugMon_Handler;
  h[14 - 1] = PendSV_Handler;
  h[15 - 1] = SysTick_Handler;
  const auto at = [&h](Irq irq, Handler f) { h[kCoreExceptionCount + irq_number(irq) - 1] = f; };
  at(Irq::can1_rx0, CAN1_RX0_IRQHandler);
  at(Irq::can1_sce, CAN1_SCE_IRQHandler);
  at(Irq::usart1, USART1_IRQHandler);
  at(Irq::usart2, USART2_IRQHandler);
  at(Irq::usart3, USART3_IRQHandler);
  at(Irq::uart4, UART4_IRQHandler);
  at(Irq::uart5, UART5_IRQHandler);
  at(Irq::usart6, USART6_IRQHandler);
  at(Irq::dma2_stream1, DMA2_Stream1_IRQHandler);
  at(Irq::dcmi, DCMI_IRQHandler);
  return h;
}

// VTOR needs the table aligned to its size rounded up to a power of two
// (98 words -> 512 bytes); at 0x08000000 it is.
__attribute__((section(".isr_vector"), used)) const VectorTable kVectorTable{_estack,
                                                                              make_handlers()};
static_assert(sizeof(VectorTable) == 4 * kVectors);

void copy_words(const uint32_t* from, uint32_t* to, uint32_t* end) {
  while (to < end) *to++ = *from++;
}
void zero_words(uint32_t* to, uint32_t* end) {
  while (to < end) *to++ = 0;
}

}  // namespace

// Counted by Default_Handler; read by the port's fault report.
volatile uint32_t unexpected_interrupts = 0;

}  // namespace hal::stm32f4

extern "C" void Reset_Handler() {
  using namespace hal::stm32f4;
  // CP10/CP11 full access before the first floating-point instruction.
  reg(core::kScbBase, core::ScbReg::CPACR) =
      reg(core::kScbBase, core::ScbReg::CPACR) | core::kCpacrFpuFullAccess;
  cpu::dsb();
  cpu::isb();
  reg(core::kScbBase, core::ScbReg::VTOR) =
      static_cast<uint32_t>(reinterpret_cast<uintptr_t>(&kVectorTable));
  copy_words(_sidata, _sdata, _edata);
  zero_words(_sbss, _ebss);
  copy_words(_siccm_data, _sccm_data, _eccm_data);
  zero_words(_sccm_bss, _eccm_bss);
  for (InitFunction* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  const int status = port_main();
  runtime::fatal("main returned", static_cast<uint32_t>(status));
}

extern "C" void Default_Handler() {
  using namespace hal::stm32f4;
  const uint32_t exception = cpu::active_exception();
  if (exception >= kCoreExceptionCount) {
    cpu::nvic_disable(exception - kCoreExceptionCount);
    unexpected_interrupts = unexpected_interrupts + 1;
    return;
  }
  runtime::fatal("unexpected core exception", exception);
}

namespace {
uint32_t read_cfsr() { return hal::stm32f4::reg(hal::stm32f4::core::kScbBase, hal::stm32f4::core::ScbReg::CFSR); }
}  // namespace

extern "C" void HardFault_Handler() { hal::stm32f4::runtime::fatal("hard fault, CFSR", read_cfsr()); }
extern "C" void MemManage_Handler() { hal::stm32f4::runtime::fatal("memmanage fault, CFSR", read_cfsr()); }
extern "C" void BusFault_Handler() { hal::stm32f4::runtime::fatal("bus fault, CFSR", read_cfsr()); }
extern "C" void UsageFault_Handler() { hal::stm32f4::runtime::fatal("usage fault, CFSR", read_cfsr()); }
