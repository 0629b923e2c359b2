#pragma once
// Peripheral base addresses of the STM32F405/407 (RM0090 table 1, section 2.3)
// for the instances this port drives.
#include <cstdint>

namespace hal::stm32f4::memory_map {

constexpr uintptr_t kTim1 = 0x40010000u;
constexpr uintptr_t kTim3 = 0x40000400u;
constexpr uintptr_t kUsart1 = 0x40011000u;
constexpr uintptr_t kUsart2 = 0x40004400u;
constexpr uintptr_t kUsart3 = 0x40004800u;
constexpr uintptr_t kUart4 = 0x40004C00u;
constexpr uintptr_t kUart5 = 0x40005000u;
constexpr uintptr_t kUsart6 = 0x40011400u;
constexpr uintptr_t kI2c1 = 0x40005400u;
constexpr uintptr_t kI2c2 = 0x40005800u;
constexpr uintptr_t kI2c3 = 0x40005C00u;
constexpr uintptr_t kSpi1 = 0x40013000u;
constexpr uintptr_t kSpi2 = 0x40003800u;
constexpr uintptr_t kSpi3 = 0x40003C00u;

constexpr uintptr_t kFlashBase = 0x08000000u;
constexpr uint32_t kFlashBytes = 1024u * 1024u;
constexpr uintptr_t kSramBase = 0x20000000u;
constexpr uint32_t kSramBytes = 128u * 1024u;  // SRAM1 112 KiB + SRAM2 16 KiB
constexpr uintptr_t kCcmBase = 0x10000000u;
constexpr uint32_t kCcmBytes = 64u * 1024u;    // CPU only: DMA cannot reach it

}  // namespace hal::stm32f4::memory_map
