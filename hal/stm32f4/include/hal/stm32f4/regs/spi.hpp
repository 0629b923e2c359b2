#pragma once
// SPI registers (RM0090 28.5).
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::spi {

enum class Reg : uint32_t {
  CR1 = 0x00, CR2 = 0x04, SR = 0x08, DR = 0x0C, CRCPR = 0x10, RXCRCR = 0x14, TXCRCR = 0x18,
  I2SCFGR = 0x1C, I2SPR = 0x20,
};
static_assert(offset_of(Reg::I2SPR) == 0x20, "SPI map ends at 0x24");

namespace cr1 {
constexpr uint32_t CPHA = bit(0), CPOL = bit(1), MSTR = bit(2), SPE = bit(6), LSBFIRST = bit(7),
                   SSI = bit(8), SSM = bit(9), DFF = bit(11);
constexpr unsigned BR_SHIFT = 3;
}
namespace sr {
constexpr uint32_t RXNE = bit(0), TXE = bit(1), MODF = bit(5), OVR = bit(6), BSY = bit(7);
}

}  // namespace hal::stm32f4::spi
