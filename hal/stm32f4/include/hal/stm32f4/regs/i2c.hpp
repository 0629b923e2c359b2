#pragma once
// I2C registers (RM0090 27.6).
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::i2c {

enum class Reg : uint32_t {
  CR1 = 0x00, CR2 = 0x04, OAR1 = 0x08, OAR2 = 0x0C, DR = 0x10, SR1 = 0x14, SR2 = 0x18,
  CCR = 0x1C, TRISE = 0x20, FLTR = 0x24,
};
static_assert(offset_of(Reg::FLTR) == 0x24, "I2C map ends at 0x28");

namespace cr1 {
constexpr uint32_t PE = bit(0), START = bit(8), STOP = bit(9), ACK = bit(10), POS = bit(11),
                   SWRST = bit(15);
}
namespace cr2 {
constexpr unsigned FREQ_SHIFT = 0;
constexpr uint32_t FREQ_MASK = field_mask(0, 6);
}
namespace sr1 {
constexpr uint32_t SB = bit(0), ADDR = bit(1), BTF = bit(2), STOPF = bit(4), RXNE = bit(6),
                   TXE = bit(7), BERR = bit(8), ARLO = bit(9), AF = bit(10), OVR = bit(11),
                   TIMEOUT = bit(14);
constexpr uint32_t ERRORS = BERR | ARLO | AF | OVR | TIMEOUT;
}
namespace sr2 {
constexpr uint32_t MSL = bit(0), BUSY = bit(1), TRA = bit(2);
}
namespace ccr {
constexpr uint32_t FAST = bit(15), DUTY_16_9 = bit(14);
constexpr uint32_t CCR_MAX = 0xFFFu;
}

}  // namespace hal::stm32f4::i2c
