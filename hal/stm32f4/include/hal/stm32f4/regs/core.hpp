#pragma once
// Cortex-M4 system registers used by the port (ARMv7-M ARM, PM0214):
// SysTick, SCB (CPACR, VTOR, ICSR, SHPR3), NVIC, DWT and CoreDebug DEMCR.
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::core {

constexpr uintptr_t kSysTickBase = 0xE000E010u;
enum class SysTickReg : uint32_t { CTRL = 0x00, LOAD = 0x04, VAL = 0x08, CALIB = 0x0C };
static_assert(offset_of(SysTickReg::CALIB) == 0x0C);
namespace systick_ctrl {
constexpr uint32_t ENABLE = bit(0);
constexpr uint32_t TICKINT = bit(1);
constexpr uint32_t CLKSOURCE_CPU = bit(2);
constexpr uint32_t COUNTFLAG = bit(16);
}  // namespace systick_ctrl
constexpr uint32_t kSysTickMaxReload = 0x00FFFFFFu;

constexpr uintptr_t kScbBase = 0xE000ED00u;
enum class ScbReg : uint32_t {
  CPUID = 0x00, ICSR = 0x04, VTOR = 0x08, AIRCR = 0x0C, SCR = 0x10, CCR = 0x14,
  SHPR1 = 0x18, SHPR2 = 0x1C, SHPR3 = 0x20, SHCSR = 0x24, CFSR = 0x28, HFSR = 0x2C,
  DFSR = 0x30, MMFAR = 0x34, BFAR = 0x38, AFSR = 0x3C, CPACR = 0x88,
};
static_assert(offset_of(ScbReg::CPACR) == 0x88);
// CPACR: CP10 and CP11 (the FPU) full access, bits 23:20.
constexpr uint32_t kCpacrFpuFullAccess = field(0xF, 20, 4);

constexpr uintptr_t kNvicIser = 0xE000E100u;  // + 4 * (irq / 32)
constexpr uintptr_t kNvicIcer = 0xE000E180u;
constexpr uintptr_t kNvicIspr = 0xE000E200u;
constexpr uintptr_t kNvicIcpr = 0xE000E280u;
constexpr uintptr_t kNvicIpr = 0xE000E400u;   // one byte per IRQ
constexpr unsigned kNvicPriorityBits = 4;     // STM32F4 implements 4 bits

constexpr uintptr_t kDwtBase = 0xE0001000u;
enum class DwtReg : uint32_t { CTRL = 0x000, CYCCNT = 0x004, LAR = 0xFB0 };
static_assert(offset_of(DwtReg::LAR) == 0xFB0);
namespace dwt_ctrl {
constexpr uint32_t CYCCNTENA = bit(0);
constexpr uint32_t NOCYCCNT = bit(25);
}  // namespace dwt_ctrl
constexpr uint32_t kDwtLarUnlock = 0xC5ACCE55u;

constexpr uintptr_t kDemcr = 0xE000EDFCu;
constexpr uint32_t kDemcrTrcena = bit(24);

}  // namespace hal::stm32f4::core
