#pragma once
// Digital camera interface registers (RM0090 15.8).
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::dcmi {

constexpr uintptr_t kBase = 0x50050000u;
enum class Reg : uint32_t {
  CR = 0x00, SR = 0x04, RIS = 0x08, IER = 0x0C, MIS = 0x10, ICR = 0x14, ESCR = 0x18,
  ESUR = 0x1C, CWSTRT = 0x20, CWSIZE = 0x24, DR = 0x28,
};
static_assert(offset_of(Reg::DR) == 0x28, "DCMI map ends at 0x2C");

namespace cr {
constexpr uint32_t CAPTURE = bit(0), CM_SNAPSHOT = bit(1), CROP = bit(2), JPEG = bit(3),
                   ESS = bit(4), PCKPOL = bit(5), HSPOL = bit(6), VSPOL = bit(7), ENABLE = bit(14);
}
namespace irq {  // RIS / IER / MIS / ICR share the layout
constexpr uint32_t FRAME = bit(0), OVR = bit(1), ERR = bit(2), VSYNC = bit(3), LINE = bit(4);
}

}  // namespace hal::stm32f4::dcmi
