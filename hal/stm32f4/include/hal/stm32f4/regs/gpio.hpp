#pragma once
// GPIO port registers (RM0090 8.4).
#include <cstdint>

#include "hal/stm32f4/regs/mmio.hpp"

namespace hal::stm32f4::gpio {

constexpr uintptr_t kPortABase = 0x40020000u;
constexpr uint32_t kPortStride = 0x400u;  // GPIOB = A + 0x400, ... GPIOI
constexpr uintptr_t port_base(uint8_t port) { return kPortABase + kPortStride * port; }

enum class Reg : uint32_t {
  MODER = 0x00, OTYPER = 0x04, OSPEEDR = 0x08, PUPDR = 0x0C, IDR = 0x10, ODR = 0x14,
  BSRR = 0x18, LCKR = 0x1C, AFRL = 0x20, AFRH = 0x24,
};
static_assert(offset_of(Reg::AFRH) == 0x24, "GPIO map ends at 0x28");

enum class Mode : uint8_t { input = 0, output = 1, alternate = 2, analog = 3 };
enum class Pull : uint8_t { none = 0, up = 1, down = 2 };
enum class Speed : uint8_t { low = 0, medium = 1, high = 2, very_high = 3 };

}  // namespace hal::stm32f4::gpio
