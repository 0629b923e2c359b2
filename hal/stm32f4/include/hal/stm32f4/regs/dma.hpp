#pragma once
// DMA controller registers (RM0090 10.5). Streams repeat every 0x18 bytes.
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::dma {

constexpr uintptr_t kDma1Base = 0x40026000u;
constexpr uintptr_t kDma2Base = 0x40026400u;
enum class Reg : uint32_t { LISR = 0x00, HISR = 0x04, LIFCR = 0x08, HIFCR = 0x0C };
enum class StreamReg : uint32_t { CR = 0x10, NDTR = 0x14, PAR = 0x18, M0AR = 0x1C, M1AR = 0x20, FCR = 0x24 };
constexpr uint32_t kStreamStride = 0x18u;
static_assert(offset_of(StreamReg::FCR) + 4 - offset_of(StreamReg::CR) == kStreamStride);
static_assert(offset_of(StreamReg::FCR) + 7 * kStreamStride == 0xCC, "stream 7 FCR at 0xCC");

namespace cr {
constexpr uint32_t EN = bit(0), DMEIE = bit(1), TEIE = bit(2), HTIE = bit(3), TCIE = bit(4),
                   CIRC = bit(8), PINC = bit(9), MINC = bit(10), DBM = bit(18), CT = bit(19);
constexpr unsigned DIR_SHIFT = 6, PSIZE_SHIFT = 11, MSIZE_SHIFT = 13, PL_SHIFT = 16,
                   CHSEL_SHIFT = 25;
constexpr uint32_t SIZE_WORD = 2, PL_VERY_HIGH = 3, DIR_PERIPH_TO_MEM = 0;
}  // namespace cr
namespace fcr {
constexpr uint32_t FTH_FULL = 3, DMDIS = bit(2), FEIE = bit(7);
}
// Flags of one stream in LISR/HISR: stream 0 at bit 0, 1 at 6, 2 at 16, 3 at 22 (4..7 the same in HISR).
constexpr unsigned flag_shift(uint8_t stream) {
  constexpr unsigned shifts[4] = {0, 6, 16, 22};
  return shifts[stream % 4u];
}
namespace flag {
constexpr uint32_t FEIF = bit(0), DMEIF = bit(2), TEIF = bit(3), HTIF = bit(4), TCIF = bit(5);
constexpr uint32_t ALL = FEIF | DMEIF | TEIF | HTIF | TCIF;
}

}  // namespace hal::stm32f4::dma
