#include "protocols/can_record.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "golden_vectors.hpp"

namespace {

using namespace protocols;

CanFrame make(uint32_t id, bool extended, bool remote, std::vector<uint8_t> data, uint8_t dlc) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.remote = remote;
  f.dlc = dlc;
  for (size_t i = 0; i < data.size(); ++i) f.data[i] = data[i];
  return f;
}

std::vector<uint8_t> encode(const CanFrame& f) {
  std::vector<uint8_t> out(kCanRecordBytes);
  out.resize(encode_can_record(f, out.data(), out.size()));
  return out;
}

TEST(CanRecord, GoldenVectorsBothWays) {
  const auto golden = golden::load_hex("can_record.hex");
  const std::vector<std::pair<const char*, CanFrame>> cases = {
      {"std_data", make(0x123, false, false, {0xDE, 0xAD, 0xBE, 0xEF}, 4)},
      {"ext_data", make(0x01010700, true, false, {0, 1, 2, 3, 4, 5, 6, 7}, 8)},
      {"std_remote", make(0x7FF, false, true, {}, 4)},
      {"ext_empty", make(0x1FFFFFFF, true, false, {}, 0)},
  };
  for (const auto& [name, frame] : cases) {
    const auto bytes = golden::get(golden, name);
    EXPECT_EQ(encode(frame), bytes) << name;
    CanFrame back;
    ASSERT_EQ(decode_can_record(bytes.data(), bytes.size(), back), CanRecordError::ok) << name;
    EXPECT_TRUE(back == frame) << name;
  }
}

TEST(CanRecord, BytesBeyondDlcAreZeroOnEncodeAndIgnoredOnDecode) {
  CanFrame f = make(0x10, false, false, {1, 2, 3, 4, 5, 6, 7, 8}, 2);
  const auto bytes = encode(f);
  for (size_t i = 10; i < 16; ++i) EXPECT_EQ(bytes[i], 0) << "byte " << i;
  auto dirty = bytes;
  dirty[15] = 0x99;
  CanFrame back;
  ASSERT_EQ(decode_can_record(dirty.data(), dirty.size(), back), CanRecordError::ok);
  EXPECT_EQ(back.dlc, 2);
  EXPECT_EQ(back.data[7], 0);
}

TEST(CanRecord, EachDecodeErrorIsNamed) {
  const auto good = encode(make(0x123, false, false, {1}, 1));
  CanFrame out = make(0x55, false, false, {}, 0);
  EXPECT_EQ(decode_can_record(good.data(), 15, out), CanRecordError::short_buffer);
  auto bad = good;
  bad[3] = 0x20;  // CAN_ERR_FLAG
  EXPECT_EQ(decode_can_record(bad.data(), bad.size(), out), CanRecordError::error_frame);
  bad = good;
  bad[1] = 0x08;  // 0x823 without EFF
  EXPECT_EQ(decode_can_record(bad.data(), bad.size(), out), CanRecordError::bad_std_id);
  bad = good;
  bad[4] = 9;
  EXPECT_EQ(decode_can_record(bad.data(), bad.size(), out), CanRecordError::bad_dlc);
  bad = good;
  bad[7] = 9;  // len8_dlc: not used on this bus
  EXPECT_EQ(decode_can_record(bad.data(), bad.size(), out), CanRecordError::bad_padding);
  EXPECT_EQ(out.id, 0x55u) << "out is unchanged on error";
  EXPECT_STREQ(to_string(CanRecordError::bad_padding), "padding bytes 5..7 not zero");
}

TEST(CanRecord, EncodeRefusesInvalidFramesAndShortBuffers) {
  uint8_t out[16];
  EXPECT_EQ(encode_can_record(make(0x800, false, false, {}, 0), out, 16), 0u);
  EXPECT_EQ(encode_can_record(make(0x1, false, false, {}, 9), out, 16), 0u);
  EXPECT_EQ(encode_can_record(make(0x1, false, false, {}, 0), out, 15), 0u);
}

TEST(CanRecord, EveryDlcAndBothIdWidthsRoundTrip) {
  for (uint8_t dlc = 0; dlc <= 8; ++dlc) {
    for (bool extended : {false, true}) {
      CanFrame f = make(extended ? 0x1ABCDEF0 : 0x5A5, extended, false, {}, dlc);
      for (uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<uint8_t>(0xF0 + i);
      const auto bytes = encode(f);
      CanFrame back;
      ASSERT_EQ(decode_can_record(bytes.data(), bytes.size(), back), CanRecordError::ok);
      EXPECT_TRUE(back == f) << "dlc " << int(dlc) << " extended " << extended;
    }
  }
}

}  // namespace
