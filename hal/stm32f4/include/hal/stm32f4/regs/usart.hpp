#pragma once
// USART registers (RM0090 30.6).
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::usart {

enum class Reg : uint32_t { SR = 0x00, DR = 0x04, BRR = 0x08, CR1 = 0x0C, CR2 = 0x10, CR3 = 0x14, GTPR = 0x18 };
static_assert(offset_of(Reg::GTPR) == 0x18, "USART map ends at 0x1C");

namespace sr {
constexpr uint32_t PE = bit(0), FE = bit(1), NF = bit(2), ORE = bit(3), IDLE = bit(4),
                   RXNE = bit(5), TC = bit(6), TXE = bit(7);
}
namespace cr1 {
constexpr uint32_t RE = bit(2), TE = bit(3), RXNEIE = bit(5), TCIE = bit(6), TXEIE = bit(7),
                   UE = bit(13), OVER8 = bit(15);
}
namespace cr3 {
constexpr uint32_t EIE = bit(0);
}

}  // namespace hal::stm32f4::usart
