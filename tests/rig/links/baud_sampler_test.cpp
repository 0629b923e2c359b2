// The receiver that samples at its own baud: hand-worked cases.
#include <gtest/gtest.h>

#include <vector>

#include "rig/links/baud_sampler.hpp"

namespace rig::links {
namespace {

std::vector<uint8_t> waveform(const std::vector<uint8_t>& bytes, const UartFraming& f = {}) {
  std::vector<uint8_t> bits;
  for (uint8_t b : bytes) {
    const std::vector<uint8_t> c = wire_bits(b, f);
    bits.insert(bits.end(), c.begin(), c.end());
  }
  return bits;
}

TEST(WireBits, EightN1IsStartDataLsbFirstStop) {
  EXPECT_EQ(wire_bits(0x55, {}), (std::vector<uint8_t>{0, 1, 0, 1, 0, 1, 0, 1, 0, 1}));
  EXPECT_EQ(wire_bits(0x03, {7, Parity::odd, 2}),
            (std::vector<uint8_t>{0, 1, 1, 0, 0, 0, 0, 0, 1, 1, 1}));
}

TEST(BaudSampler, AMatchedReceiverReadsEveryByteBackToBack) {
  std::vector<uint8_t> bytes;
  for (int i = 0; i < 256; ++i) bytes.push_back(static_cast<uint8_t>(i));
  const std::vector<SampledChar> got = sample_waveform(waveform(bytes), 1.0, {});
  ASSERT_EQ(got.size(), bytes.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].value, bytes[i]);
    EXPECT_FALSE(got[i].framing_error);
    EXPECT_NEAR(got[i].end_bits, 10.0 * (i + 1), 1e-9);
  }
}

TEST(BaudSampler, AReceiverEightPercentSlowReadsTheStopBitAsDataMsb) {
  // r = 1 / 0.92: data bit k is sampled at (k + 1.5) r sender bits; bit 7 at
  // 9.24, the stop bit. 0x00 reads 0x80; 0x55 reads 1,0,1,0,1,1,0,1 = 0xB5.
  const double r = 1.0 / 0.92;
  const std::vector<SampledChar> zero = sample_waveform(waveform({0x00}), r, {});
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_EQ(zero[0].value, 0x80);
  EXPECT_FALSE(zero[0].framing_error) << "idle after the character: the stop sample sees 1";
  const std::vector<SampledChar> odd = sample_waveform(waveform({0x55}), r, {});
  ASSERT_EQ(odd.size(), 1u);
  EXPECT_EQ(odd[0].value, 0xB5);
}

TEST(BaudSampler, BackToBackASlowReceiverFindsTheNextStartBitAsItsStopBit) {
  const double r = 1.0 / 0.92;  // stop sample at 10.33 sender bits: the next start bit
  const std::vector<SampledChar> got = sample_waveform(waveform({0xFF, 0xFF}), r, {});
  ASSERT_GE(got.size(), 1u);
  EXPECT_TRUE(got[0].framing_error);
}

TEST(BaudSampler, WithinTheToleranceBothWaysNothingChanges) {
  std::vector<uint8_t> bytes;
  for (int i = 0; i < 256; ++i) bytes.push_back(static_cast<uint8_t>(i * 37));
  for (double pct : {-4.0, -2.0, 2.0, 4.0}) {
    const std::vector<SampledChar> got =
        sample_waveform(waveform(bytes), 1.0 / (1.0 + pct / 100.0), {});
    ASSERT_EQ(got.size(), bytes.size()) << pct;
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].value, bytes[i]) << pct << "% at " << i;
      EXPECT_FALSE(got[i].framing_error) << pct << "% at " << i;
    }
  }
}

TEST(BaudSampler, ADoubleSpeedReceiverSeesEachSenderBitTwice) {
  // r = 0.5: samples at 0.75, 1.25, ... bit k reads sender bit floor((k + 1.5) / 2).
  // 0xF0 -> sender bits 0,0,0,0,0,1,1,1,1,1 (start, d0..d7, stop); data samples
  // read bits 0,1,1,2,2,3,3,4 -> 0,0,0,0,0,0,0,0; stop sample (9.5 * 0.5 = 4.75) reads
  // sender bit 4 = 0: a framing error.
  const std::vector<SampledChar> got = sample_waveform(waveform({0xF0}), 0.5, {});
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got[0].value, 0x00);
  EXPECT_TRUE(got[0].framing_error);
}

}  // namespace
}  // namespace rig::links
