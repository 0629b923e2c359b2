#pragma once
// The STM32F405/407 memory map by name (RM0090 table 1 and 2.3.1), so that
// an access the machine cannot serve names the block it fell in.
#include <cstdint>
#include <string_view>

namespace emulators::stm32f4 {

namespace memory {
constexpr uint32_t kFlashBase = 0x08000000u;
constexpr uint32_t kFlashBytes = 1024u * 1024u;
constexpr uint32_t kSramBase = 0x20000000u;
constexpr uint32_t kSramBytes = 128u * 1024u;  // SRAM1 112 KiB + SRAM2 16 KiB
constexpr uint32_t kCcmBase = 0x10000000u;
constexpr uint32_t kCcmBytes = 64u * 1024u;
constexpr uint32_t kPeripheralBase = 0x40000000u;  // APB1 .. AHB2 (0x40000000 - 0x5FFFFFFF)
constexpr uint32_t kPeripheralBytes = 0x20000000u;
constexpr uint32_t kPpbBase = 0xE0000000u;         // private peripheral bus
constexpr uint32_t kPpbBytes = 0x00100000u;
}  // namespace memory

// The RM0090 name of the block holding `address` ("TIM2", "SRAM1", ...),
// or an empty view when the address is reserved.
std::string_view block_name(uint32_t address);

}  // namespace emulators::stm32f4
