#pragma once
// bxCAN registers (RM0090 32.9). Mailboxes repeat every 0x10 bytes, filter
// banks every 8 bytes.
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::bxcan {

constexpr uintptr_t kCan1Base = 0x40006400u;
constexpr uintptr_t kCan2Base = 0x40006800u;
enum class Reg : uint32_t {
  MCR = 0x000, MSR = 0x004, TSR = 0x008, RF0R = 0x00C, RF1R = 0x010, IER = 0x014,
  ESR = 0x018, BTR = 0x01C,
  TIR = 0x180, TDTR = 0x184, TDLR = 0x188, TDHR = 0x18C,  // mailbox 0; + 0x10 * n
  RIR = 0x1B0, RDTR = 0x1B4, RDLR = 0x1B8, RDHR = 0x1BC,  // FIFO 0; + 0x10 for FIFO 1
  FMR = 0x200, FM1R = 0x204, FS1R = 0x20C, FFA1R = 0x214, FA1R = 0x21C,
  FR1 = 0x240, FR2 = 0x244,  // filter bank 0; + 8 * n, n < 28
};
constexpr uint32_t kMailboxStride = 0x10u;
constexpr uint32_t kFilterBankStride = 0x08u;
constexpr uint8_t kFilterBanks = 28;
static_assert(offset_of(Reg::FR2) + (kFilterBanks - 1) * kFilterBankStride == 0x31C,
              "filter bank 27 ends the bxCAN map at 0x320");
static_assert(offset_of(Reg::TIR) + 3 * kMailboxStride == offset_of(Reg::RIR));

namespace mcr {
constexpr uint32_t INRQ = bit(0), SLEEP = bit(1), TXFP = bit(2), RFLM = bit(3), NART = bit(4),
                   AWUM = bit(5), ABOM = bit(6), RESET = bit(15), DBF = bit(16);
}
namespace msr {
constexpr uint32_t INAK = bit(0), SLAK = bit(1);
}
namespace tsr {
constexpr uint32_t TME0 = bit(26);  // TMEn = bit(26 + n)
}
namespace rfr {
constexpr uint32_t FMP_MASK = field_mask(0, 2), FULL = bit(3), FOVR = bit(4), RFOM = bit(5);
}
namespace ier {
constexpr uint32_t FMPIE0 = bit(1), FOVIE0 = bit(3), EWGIE = bit(8), EPVIE = bit(9),
                   BOFIE = bit(10), LECIE = bit(11), ERRIE = bit(15);
}
namespace esr {
constexpr uint32_t EWGF = bit(0), EPVF = bit(1), BOFF = bit(2);
constexpr unsigned LEC_SHIFT = 4;
constexpr uint32_t LEC_MASK = field_mask(4, 3);
}
namespace tir {  // same layout as RIR
constexpr uint32_t TXRQ = bit(0), RTR = bit(1), IDE = bit(2);
constexpr unsigned STID_SHIFT = 21, EXID_SHIFT = 3;
}
namespace fmr {
constexpr uint32_t FINIT = bit(0);
}

}  // namespace hal::stm32f4::bxcan
