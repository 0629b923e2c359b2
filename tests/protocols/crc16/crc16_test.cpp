#include "protocols/crc16.hpp"

#include <gtest/gtest.h>

namespace {

using protocols::crc16;

TEST(Crc16, CheckValueOfTheCatalogue) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16(check, sizeof check), 0x29B1);
}

TEST(Crc16, EmptyInputIsTheInitialValue) { EXPECT_EQ(crc16(nullptr, 0), 0xFFFF); }

TEST(Crc16, IncrementalEqualsWhole) {
  const uint8_t data[] = {0xA5, 0x5A, 0x00, 0xFF, 0x10, 0x21, 0x7E};
  uint16_t crc = protocols::kCrc16Init;
  for (uint8_t b : data) crc = protocols::crc16_update(crc, b);
  EXPECT_EQ(crc, crc16(data, sizeof data));
  EXPECT_EQ(crc16(data + 3, 4, crc16(data, 3)), crc16(data, sizeof data));
}

TEST(Crc16, TableMatchesBitwiseDefinition) {
  for (unsigned i = 0; i < 256; ++i) {
    uint16_t crc = static_cast<uint16_t>(i << 8);
    for (int bit = 0; bit < 8; ++bit)
      crc = static_cast<uint16_t>((crc & 0x8000u) ? ((crc << 1) ^ 0x1021u) : (crc << 1));
    EXPECT_EQ(protocols::detail::kCrc16Table[i], crc) << "table entry " << i;
  }
}

TEST(Crc16, EverySingleBitFlipIsDetected) {
  uint8_t data[16];
  for (int i = 0; i < 16; ++i) data[i] = static_cast<uint8_t>(i * 37 + 11);
  const uint16_t good = crc16(data, sizeof data);
  for (size_t byte = 0; byte < sizeof data; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      data[byte] ^= static_cast<uint8_t>(1u << bit);
      EXPECT_NE(crc16(data, sizeof data), good) << "byte " << byte << " bit " << bit;
      data[byte] ^= static_cast<uint8_t>(1u << bit);
    }
  }
}

}  // namespace
