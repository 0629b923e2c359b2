#pragma once
// Memory-mapped register access for the register maps in this folder.
// A peripheral is a base address plus an `enum class` of byte offsets taken
// from RM0090 (STM32F405/407 reference manual, rev. 19); every map asserts its
// last offset so that a typo in the table fails the build, not the board.
#include <cstdint>

namespace hal::stm32f4 {

template <typename Reg>
constexpr uint32_t offset_of(Reg r) {
  return static_cast<uint32_t>(r);
}

// `extra` selects the n-th instance of a repeated block (DMA streams, CAN
// mailboxes, filter banks): the caller passes n * stride.
template <typename Reg>
inline volatile uint32_t& reg(uintptr_t base, Reg r, uint32_t extra = 0) {
  return *reinterpret_cast<volatile uint32_t*>(base + offset_of(r) + extra);
}

inline volatile uint32_t& reg_at(uintptr_t address) {
  return *reinterpret_cast<volatile uint32_t*>(address);
}

constexpr uint32_t bit(unsigned n) { return 1u << n; }

// A field of `width` bits at `shift`, with value v (masked to the width).
constexpr uint32_t field(uint32_t v, unsigned shift, unsigned width) {
  return (v & ((1u << width) - 1u)) << shift;
}
constexpr uint32_t field_mask(unsigned shift, unsigned width) {
  return ((1u << width) - 1u) << shift;
}

inline void modify(volatile uint32_t& r, uint32_t clear_mask, uint32_t set_bits) {
  r = (r & ~clear_mask) | set_bits;
}

}  // namespace hal::stm32f4
