#pragma once
// Little-endian field access for wire formats: every multi-byte field on
// every link is written and read byte by byte through these, so the layout
// never depends on the compiler's struct packing or the host's byte order.
// Floats travel as their IEEE-754 binary32 bit pattern (std::bit_cast), so a
// decoded value is bit-identical to the encoded one (NaN payloads included).
#include <bit>
#include <cstddef>
#include <cstdint>

namespace protocols::bytes {

static_assert(sizeof(float) == 4, "binary32 expected");

constexpr void put_u8(uint8_t* p, uint8_t v) { p[0] = v; }
constexpr void put_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
constexpr void put_u32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
constexpr void put_u64(uint8_t* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
constexpr void put_i16(uint8_t* p, int16_t v) { put_u16(p, static_cast<uint16_t>(v)); }
constexpr void put_i32(uint8_t* p, int32_t v) { put_u32(p, static_cast<uint32_t>(v)); }
constexpr void put_f32(uint8_t* p, float v) { put_u32(p, std::bit_cast<uint32_t>(v)); }

constexpr uint8_t get_u8(const uint8_t* p) { return p[0]; }
constexpr uint16_t get_u16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
constexpr uint32_t get_u32(const uint8_t* p) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
constexpr uint64_t get_u64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
constexpr int16_t get_i16(const uint8_t* p) { return static_cast<int16_t>(get_u16(p)); }
constexpr int32_t get_i32(const uint8_t* p) { return static_cast<int32_t>(get_u32(p)); }
constexpr float get_f32(const uint8_t* p) { return std::bit_cast<float>(get_u32(p)); }

}  // namespace protocols::bytes
