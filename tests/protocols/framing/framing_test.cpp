#include "protocols/framing.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "protocols/crc16.hpp"

namespace {

using namespace protocols;

// A test link: id 1 carries 4 bytes, id 2 carries 0, id 3 carries 10.
int test_length(uint8_t id) {
  switch (id) {
    case 1: return 4;
    case 2: return 0;
    case 3: return 10;
    default: return -1;
  }
}
constexpr FramingSpec kSpec{0xA5, 0x5A, 1, 10, &test_length};

std::vector<uint8_t> make(uint8_t id, std::vector<uint8_t> payload) {
  std::vector<uint8_t> out(kFrameMaxBytes);
  const size_t n = encode_frame(kSpec, id, payload.data(), payload.size(), out.data(), out.size());
  out.resize(n);
  return out;
}

struct Collected {
  std::vector<std::vector<uint8_t>> payloads;
};

Collected feed(FrameDecoder& d, const std::vector<uint8_t>& bytes) {
  Collected c;
  auto take = [&] {
    const RawFrame& f = d.frame();
    c.payloads.emplace_back(f.payload, f.payload + f.length);
  };
  for (uint8_t b : bytes) {
    if (d.push(b)) {
      take();
      while (d.poll()) take();
    }
  }
  return c;
}

TEST(Framing, EncodeLayout) {
  const auto f = make(1, {0x11, 0x22, 0x33, 0x44});
  ASSERT_EQ(f.size(), 11u);
  EXPECT_EQ(f[0], 0xA5);
  EXPECT_EQ(f[1], 0x5A);
  EXPECT_EQ(f[2], 4);
  EXPECT_EQ(f[3], 1);
  EXPECT_EQ(f[4], 1);
  EXPECT_EQ(f[5], 0x11);
  EXPECT_EQ(f[8], 0x44);
  const uint16_t crc = crc16(f.data() + 2, 7);
  EXPECT_EQ(f[9], crc & 0xFF);
  EXPECT_EQ(f[10], crc >> 8);
}

TEST(Framing, EncodeRefusesShortBufferWrongLengthUnknownId) {
  uint8_t out[16];
  const uint8_t p[4] = {1, 2, 3, 4};
  EXPECT_EQ(encode_frame(kSpec, 1, p, 4, out, 10), 0u);  // needs 11
  EXPECT_EQ(encode_frame(kSpec, 1, p, 4, out, 11), 11u);
  EXPECT_EQ(encode_frame(kSpec, 1, p, 3, out, 16), 0u);
  EXPECT_EQ(encode_frame(kSpec, 9, p, 4, out, 16), 0u);
  EXPECT_EQ(encode_frame(kSpec, 2, nullptr, 0, out, 16), 7u);
}

TEST(Framing, DecodeFrameNamesEachError) {
  const auto good = make(1, {1, 2, 3, 4});
  RawFrame f;
  EXPECT_EQ(decode_frame(kSpec, good.data(), good.size(), f), FrameError::ok);
  EXPECT_EQ(f.id, 1);
  EXPECT_EQ(f.length, 4);
  EXPECT_EQ(f.payload[3], 4);

  EXPECT_EQ(decode_frame(kSpec, good.data(), good.size() - 1, f), FrameError::truncated);
  EXPECT_EQ(decode_frame(kSpec, good.data(), 3, f), FrameError::truncated);
  EXPECT_EQ(decode_frame(kSpec, good.data(), 0, f), FrameError::truncated);

  auto bad = good;
  bad[1] = 0x00;
  EXPECT_EQ(decode_frame(kSpec, bad.data(), bad.size(), f), FrameError::bad_sync);
  bad = good;
  bad[2] = 11;  // above max_payload
  EXPECT_EQ(decode_frame(kSpec, bad.data(), bad.size(), f), FrameError::bad_length);
  bad = good;
  bad[2] = 3;  // not id 1's length
  EXPECT_EQ(decode_frame(kSpec, bad.data(), bad.size(), f), FrameError::bad_length);
  bad = good;
  bad[3] = 7;
  EXPECT_EQ(decode_frame(kSpec, bad.data(), bad.size(), f), FrameError::unknown_id);
  bad = good;
  bad[4] = 2;
  EXPECT_EQ(decode_frame(kSpec, bad.data(), bad.size(), f), FrameError::bad_version);
  bad = good;
  bad[6] ^= 0x01;
  EXPECT_EQ(decode_frame(kSpec, bad.data(), bad.size(), f), FrameError::bad_crc);
  bad = good;
  bad.push_back(0);
  EXPECT_EQ(decode_frame(kSpec, bad.data(), bad.size(), f), FrameError::trailing_bytes);
  EXPECT_EQ(decode_frame(kSpec, bad.data(), bad.size(), f, true), FrameError::ok);
}

TEST(FrameDecoder, DecodesBackToBackFrames) {
  FrameDecoder d(kSpec);
  std::vector<uint8_t> stream;
  for (int i = 0; i < 5; ++i) {
    const auto f = make(1, {static_cast<uint8_t>(i), 0, 0, 0});
    stream.insert(stream.end(), f.begin(), f.end());
  }
  const auto empty = make(2, {});
  stream.insert(stream.end(), empty.begin(), empty.end());
  const auto c = feed(d, stream);
  ASSERT_EQ(c.payloads.size(), 6u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(c.payloads[i][0], i);
  EXPECT_TRUE(c.payloads[5].empty());
  EXPECT_EQ(d.stats().frames_ok, 6u);
  EXPECT_EQ(d.stats().garbage_bytes, 0u);
  EXPECT_EQ(d.pending_bytes(), 0u);
}

TEST(FrameDecoder, GarbageBeforeIsSkippedAndCounted) {
  FrameDecoder d(kSpec);
  std::vector<uint8_t> stream = {0x00, 0xA5, 0x13, 0x5A, 0xFF};  // includes a lone sync0
  const auto f = make(1, {9, 8, 7, 6});
  stream.insert(stream.end(), f.begin(), f.end());
  const auto c = feed(d, stream);
  ASSERT_EQ(c.payloads.size(), 1u);
  EXPECT_EQ(c.payloads[0], (std::vector<uint8_t>{9, 8, 7, 6}));
  EXPECT_EQ(d.stats().garbage_bytes, 5u);
}

TEST(FrameDecoder, EachHeaderErrorIsCountedOnce) {
  FrameDecoder d(kSpec);
  auto good = make(1, {1, 2, 3, 4});
  std::vector<uint8_t> stream;
  auto bad = good;
  bad[2] = 200;  // length above max
  stream.insert(stream.end(), bad.begin(), bad.begin() + 5);
  bad = good;
  bad[4] = 9;  // version
  stream.insert(stream.end(), bad.begin(), bad.begin() + 5);
  bad = good;
  bad[3] = 0x77;  // id
  stream.insert(stream.end(), bad.begin(), bad.begin() + 5);
  bad = good;
  bad[2] = 0;  // wrong length for id 1
  stream.insert(stream.end(), bad.begin(), bad.begin() + 5);
  stream.insert(stream.end(), good.begin(), good.end());
  const auto c = feed(d, stream);
  EXPECT_EQ(c.payloads.size(), 1u);
  EXPECT_EQ(d.stats().bad_length, 2u);
  EXPECT_EQ(d.stats().bad_version, 1u);
  EXPECT_EQ(d.stats().unknown_id, 1u);
  EXPECT_EQ(d.stats().bad_crc, 0u);
  EXPECT_EQ(d.stats().garbage_bytes, 20u);
}

TEST(FrameDecoder, ALostByteIsATruncationAFlippedBitIsABadCrc) {
  FrameDecoder d(kSpec);
  auto lost = make(1, {1, 2, 3, 4});
  lost.erase(lost.begin() + 6);  // UART overrun: one byte gone
  auto flipped = make(1, {1, 2, 3, 4});
  flipped[6] ^= 0x01;
  const auto good = make(1, {5, 6, 7, 8});
  std::vector<uint8_t> stream = lost;
  stream.insert(stream.end(), good.begin(), good.end());
  stream.insert(stream.end(), flipped.begin(), flipped.end());
  stream.insert(stream.end(), good.begin(), good.end());
  const auto c = feed(d, stream);
  EXPECT_EQ(c.payloads.size(), 2u);
  EXPECT_EQ(d.stats().truncated, 1u);
  EXPECT_EQ(d.stats().bad_crc, 1u);
  EXPECT_EQ(d.stats().garbage_bytes, lost.size() + flipped.size());
}

TEST(FrameDecoder, BadCrcIsCountedAndTheNextFrameDecodes) {
  FrameDecoder d(kSpec);
  auto bad = make(1, {1, 2, 3, 4});
  bad[7] ^= 0x80;
  const auto good = make(1, {5, 6, 7, 8});
  std::vector<uint8_t> stream = bad;
  stream.insert(stream.end(), good.begin(), good.end());
  const auto c = feed(d, stream);
  ASSERT_EQ(c.payloads.size(), 1u);
  EXPECT_EQ(c.payloads[0], (std::vector<uint8_t>{5, 6, 7, 8}));
  EXPECT_EQ(d.stats().bad_crc, 1u);
  EXPECT_EQ(d.stats().frames_ok, 1u);
}

TEST(FrameDecoder, TruncatedFrameFollowedByAGoodOneLosesOnlyTheTruncated) {
  // The good frame's bytes are first taken as the truncated frame's payload;
  // the CRC fails and the rescan finds the good frame inside.
  FrameDecoder d(kSpec);
  const auto cut = make(3, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  const auto good = make(1, {0xAA, 0xBB, 0xCC, 0xDD});
  std::vector<uint8_t> stream(cut.begin(), cut.begin() + 8);
  stream.insert(stream.end(), good.begin(), good.end());
  stream.insert(stream.end(), good.begin(), good.end());
  const auto c = feed(d, stream);
  ASSERT_EQ(c.payloads.size(), 2u);
  EXPECT_EQ(c.payloads[0], (std::vector<uint8_t>{0xAA, 0xBB, 0xCC, 0xDD}));
  EXPECT_EQ(c.payloads[1], (std::vector<uint8_t>{0xAA, 0xBB, 0xCC, 0xDD}));
  EXPECT_EQ(d.stats().truncated, 1u);
  EXPECT_EQ(d.stats().bad_crc, 0u);
  EXPECT_EQ(d.stats().garbage_bytes, 8u);
}

TEST(FrameDecoder, FalseSyncInsidePayloadDoesNotHideTheFrame) {
  // Garbage "A5 5A 0A 03 01" announces a 10-byte frame; a real 4-byte frame
  // sits inside its extent and must be found when the false one fails.
  FrameDecoder d(kSpec);
  std::vector<uint8_t> stream = {0xA5, 0x5A, 0x0A, 0x03, 0x01};
  const auto inner = make(1, {0xA5, 0x5A, 0xA5, 0x5A});  // sync pattern in the payload too
  stream.insert(stream.end(), inner.begin(), inner.end());
  const auto after = make(2, {});
  stream.insert(stream.end(), after.begin(), after.end());
  const auto c = feed(d, stream);
  ASSERT_EQ(c.payloads.size(), 2u);
  EXPECT_EQ(c.payloads[0], (std::vector<uint8_t>{0xA5, 0x5A, 0xA5, 0x5A}));
  EXPECT_TRUE(c.payloads[1].empty());
  // On the wire a false header is indistinguishable from a frame cut after 5 bytes.
  EXPECT_EQ(d.stats().truncated, 1u);
  EXPECT_EQ(d.stats().bad_crc, 0u);
  EXPECT_EQ(d.stats().garbage_bytes, 5u);
}

TEST(FrameDecoder, NestedFramesAreDrainedByPoll) {
  // Two complete empty frames inside a failed 10-byte candidate: push()
  // reports the first, poll() the second, and nothing is left behind.
  FrameDecoder d(kSpec);
  std::vector<uint8_t> stream = {0xA5, 0x5A, 0x0A, 0x03, 0x01};
  const auto e = make(2, {});
  stream.insert(stream.end(), e.begin(), e.end());
  stream.insert(stream.end(), e.begin(), e.end());
  const auto c = feed(d, stream);
  EXPECT_EQ(c.payloads.size(), 2u);
  EXPECT_EQ(d.pending_bytes(), 0u);
}

TEST(FrameDecoder, AbortCountsAPartialFrameAsTruncated) {
  FrameDecoder d(kSpec);
  const auto f = make(1, {1, 2, 3, 4});
  for (size_t i = 0; i < 6; ++i) EXPECT_FALSE(d.push(f[i]));
  EXPECT_EQ(d.pending_bytes(), 6u);
  d.abort();
  EXPECT_EQ(d.stats().truncated, 1u);
  EXPECT_EQ(d.stats().garbage_bytes, 6u);
  EXPECT_EQ(d.pending_bytes(), 0u);
  d.abort();  // nothing held: nothing counted
  EXPECT_EQ(d.stats().truncated, 1u);
  const auto c = feed(d, f);
  EXPECT_EQ(c.payloads.size(), 1u);
}

}  // namespace
