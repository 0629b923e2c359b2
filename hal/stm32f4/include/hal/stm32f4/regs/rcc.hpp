#pragma once
// RCC, FLASH interface and PWR registers (RM0090 sections 7.3, 3.9, 5.4).
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::rcc {

constexpr uintptr_t kBase = 0x40023800u;
enum class Reg : uint32_t {
  CR = 0x00, PLLCFGR = 0x04, CFGR = 0x08, CIR = 0x0C,
  AHB1RSTR = 0x10, AHB2RSTR = 0x14, AHB3RSTR = 0x18, APB1RSTR = 0x20, APB2RSTR = 0x24,
  AHB1ENR = 0x30, AHB2ENR = 0x34, AHB3ENR = 0x38, APB1ENR = 0x40, APB2ENR = 0x44,
  BDCR = 0x70, CSR = 0x74, SSCGR = 0x80, PLLI2SCFGR = 0x84,
};
static_assert(offset_of(Reg::PLLI2SCFGR) == 0x84, "RCC map ends at 0x88 (RM0090 7.3.24)");

namespace cr {
constexpr uint32_t HSION = bit(0);
constexpr uint32_t HSIRDY = bit(1);
constexpr uint32_t HSEON = bit(16);
constexpr uint32_t HSERDY = bit(17);
constexpr uint32_t HSEBYP = bit(18);
constexpr uint32_t PLLON = bit(24);
constexpr uint32_t PLLRDY = bit(25);
}  // namespace cr
namespace pllcfgr {
constexpr unsigned M_SHIFT = 0, N_SHIFT = 6, P_SHIFT = 16, Q_SHIFT = 24;
constexpr uint32_t SRC_HSE = bit(22);
}  // namespace pllcfgr
namespace cfgr {
constexpr unsigned SW_SHIFT = 0, SWS_SHIFT = 2, HPRE_SHIFT = 4, PPRE1_SHIFT = 10,
                   PPRE2_SHIFT = 13, MCO1_SHIFT = 21, MCO1PRE_SHIFT = 24;
constexpr uint32_t SW_HSI = 0, SW_HSE = 1, SW_PLL = 2;
}  // namespace cfgr

// Enable bits (RM0090 7.3.10 - 7.3.14).
namespace ahb1enr {
constexpr uint32_t GPIOA = bit(0);  // GPIOx = bit(x), x = 0 (A) .. 8 (I)
constexpr uint32_t CCMDATARAM = bit(20);
constexpr uint32_t DMA1 = bit(21);
constexpr uint32_t DMA2 = bit(22);
}  // namespace ahb1enr
namespace ahb2enr {
constexpr uint32_t DCMI = bit(0);
}
namespace apb1enr {
constexpr uint32_t TIM2 = bit(0), TIM3 = bit(1), SPI2 = bit(14), SPI3 = bit(15),
                   USART2 = bit(17), USART3 = bit(18), UART4 = bit(19), UART5 = bit(20),
                   I2C1 = bit(21), I2C2 = bit(22), I2C3 = bit(23), CAN1 = bit(25),
                   CAN2 = bit(26), PWR = bit(28);
}
namespace apb2enr {
constexpr uint32_t TIM1 = bit(0), TIM8 = bit(1), USART1 = bit(4), USART6 = bit(5),
                   SPI1 = bit(12), SYSCFG = bit(14);
}

}  // namespace hal::stm32f4::rcc

namespace hal::stm32f4::flash {
constexpr uintptr_t kBase = 0x40023C00u;
enum class Reg : uint32_t { ACR = 0x00, KEYR = 0x04, OPTKEYR = 0x08, SR = 0x0C, CR = 0x10, OPTCR = 0x14 };
static_assert(offset_of(Reg::OPTCR) == 0x14);
namespace acr {
constexpr unsigned LATENCY_SHIFT = 0;
constexpr uint32_t LATENCY_MASK = field_mask(0, 3);
constexpr uint32_t PRFTEN = bit(8), ICEN = bit(9), DCEN = bit(10);
}  // namespace acr
}  // namespace hal::stm32f4::flash

namespace hal::stm32f4::pwr {
constexpr uintptr_t kBase = 0x40007000u;
enum class Reg : uint32_t { CR = 0x00, CSR = 0x04 };
static_assert(offset_of(Reg::CSR) == 0x04);
constexpr uint32_t CR_VOS = bit(14);  // regulator scale 1: needed for 168 MHz
}  // namespace hal::stm32f4::pwr
