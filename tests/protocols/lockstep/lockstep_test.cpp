// The lockstep messages: exact bytes of a known grant, round trips at the
// limits, and every decode error with the byte offset it names.
#include "protocols/lockstep.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ls = protocols::lockstep;

namespace {

std::vector<uint8_t> encoded(const ls::Grant& g) {
  std::vector<uint8_t> buf(ls::kMaxPacketBytes);
  buf.resize(ls::encode(g, buf.data(), buf.size()));
  return buf;
}

std::vector<uint8_t> encoded(const ls::Done& d) {
  std::vector<uint8_t> buf(ls::kMaxPacketBytes);
  buf.resize(ls::encode(d, buf.data(), buf.size()));
  return buf;
}

ls::Grant sample_grant() {
  ls::Grant g;
  g.sequence = 0x01020304;
  g.end_us = 0x1122334455667788ull;
  g.n_rx_runs = 1;
  g.rx_runs[0] = {2, 3, 86806, 1000};
  g.n_frames = 1;
  g.frames[0] = {7, 1, 33333};
  g.n_pin_events = 1;
  g.pin_events[0] = {1, true, 999};
  g.can_rx_due[0] = 5;
  g.can_rx_due[1] = 0x0102;
  return g;
}

}  // namespace

TEST(Lockstep, GrantBytesAreTheDocumentedLayout) {
  const std::vector<uint8_t> want = {
      2, 1, 68, 0,                                  // header: grant, v1, body 24+16+16+12
      0x04, 0x03, 0x02, 0x01, 0, 0, 0, 0,           // sequence, reserved
      0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11,  // end_us
      1, 1, 1, 0, 5, 0, 0x02, 0x01,                 // counts, can_rx_due
      2, 0, 3, 0, 0x16, 0x53, 0x01, 0x00, 0xE8, 0x03, 0, 0, 0, 0, 0, 0,  // rx run
      7, 0, 0, 0, 1, 0, 0, 0, 0x35, 0x82, 0, 0, 0, 0, 0, 0,             // frame
      1, 1, 0, 0, 0xE7, 0x03, 0, 0, 0, 0, 0, 0,                         // pin
  };
  EXPECT_EQ(encoded(sample_grant()), want);
}

TEST(Lockstep, GrantRoundTripsAtTheLimits) {
  ls::Grant g;
  g.sequence = 9;
  g.end_us = 123456789;
  g.n_rx_runs = ls::kMaxByteRuns;
  for (size_t i = 0; i < ls::kMaxByteRuns; ++i)
    g.rx_runs[i] = {static_cast<uint8_t>(1 + i % 6), static_cast<uint16_t>(i + 1),
                    static_cast<uint32_t>(86806 + i), 1000 + i};
  g.n_frames = ls::kMaxFrameEvents;
  for (size_t i = 0; i < ls::kMaxFrameEvents; ++i)
    g.frames[i] = {static_cast<uint32_t>(i + 1), static_cast<uint8_t>(i), 100 + i};
  g.n_pin_events = ls::kMaxPinEvents;
  for (size_t i = 0; i < ls::kMaxPinEvents; ++i)
    g.pin_events[i] = {static_cast<uint8_t>(i % 4), i % 2 == 0, 10 * i};
  const auto bytes = encoded(g);
  ASSERT_FALSE(bytes.empty());
  ASSERT_LE(bytes.size(), ls::kMaxPacketBytes);
  ls::Grant back;
  ASSERT_TRUE(ls::decode(bytes.data(), bytes.size(), back).ok());
  EXPECT_EQ(back.sequence, 9u);
  EXPECT_EQ(back.end_us, 123456789u);
  ASSERT_EQ(back.n_rx_runs, ls::kMaxByteRuns);
  EXPECT_EQ(back.rx_runs[254].usart, 1 + 254 % 6);
  EXPECT_EQ(back.rx_runs[254].count, 255);
  EXPECT_EQ(back.rx_runs[254].spacing_ns, 86806u + 254);
  EXPECT_EQ(back.rx_runs[254].first_us, 1254u);
  EXPECT_EQ(back.frames[3].slot, 3);
  EXPECT_EQ(back.frames[3].captured_us, 103u);
  EXPECT_EQ(back.pin_events[63].time_us, 630u);
  EXPECT_FALSE(back.pin_events[63].high);
}

TEST(Lockstep, DoneRoundTripsAtTheLimits) {
  ls::Done d;
  d.sequence = 77;
  d.flags = ls::kDoneStopping;
  d.now_us = 5000;
  d.n_tx_runs = 2;
  d.tx_runs[0] = {1, 10, 86806, 4000};
  d.tx_runs[1] = {6, 1, 0, 4999};
  d.n_pin_events = 1;
  d.pin_events[0] = {0, true, 4500};
  d.n_pwm_events = ls::kMaxPwmEvents;
  for (size_t i = 0; i < ls::kMaxPwmEvents; ++i)
    d.pwm_events[i] = {static_cast<uint8_t>(i % 4), static_cast<uint16_t>(1000 + i), 4000 + i};
  d.can_tx[1] = 3;
  const auto bytes = encoded(d);
  ASSERT_FALSE(bytes.empty());
  ASSERT_LE(bytes.size(), ls::kMaxPacketBytes);
  ls::Done back;
  ASSERT_TRUE(ls::decode(bytes.data(), bytes.size(), back).ok());
  EXPECT_EQ(back.sequence, 77u);
  EXPECT_EQ(back.flags, ls::kDoneStopping);
  EXPECT_EQ(back.now_us, 5000u);
  EXPECT_EQ(back.tx_runs[1].usart, 6);
  EXPECT_EQ(back.pin_events[0].time_us, 4500u);
  ASSERT_EQ(back.n_pwm_events, ls::kMaxPwmEvents);
  EXPECT_EQ(back.pwm_events[127].pulse_us, 1127);
  EXPECT_EQ(back.pwm_events[127].channel, 3);
  EXPECT_EQ(back.can_tx[0], 0);
  EXPECT_EQ(back.can_tx[1], 3);
}

TEST(Lockstep, HelloShutdownFaultRoundTrip) {
  uint8_t buf[ls::kMaxPacketBytes];
  size_t n = ls::encode(ls::Hello{42, 31337}, buf, sizeof buf);
  ls::Hello h;
  ASSERT_TRUE(ls::decode(buf, n, h).ok());
  EXPECT_EQ(h.node_id, 42);
  EXPECT_EQ(h.pid, 31337u);
  ls::MessageType t{};
  ASSERT_TRUE(ls::peek_type(buf, n, t));
  EXPECT_EQ(t, ls::MessageType::hello);

  n = ls::encode_shutdown(buf, sizeof buf);
  EXPECT_EQ(n, ls::kHeaderBytes);
  EXPECT_TRUE(ls::decode_shutdown(buf, n).ok());

  n = ls::encode(ls::BusTime{0x0102030405060708ull}, buf, sizeof buf);
  ASSERT_EQ(n, ls::kHeaderBytes + ls::kBusTimeBodyBytes);
  EXPECT_EQ(buf[0], 6);
  EXPECT_EQ(buf[4], 0x08);
  ls::BusTime bt;
  ASSERT_TRUE(ls::decode(buf, n, bt).ok());
  EXPECT_EQ(bt.now_us, 0x0102030405060708ull);

  n = ls::encode(ls::BusReplyDue{ls::kBusReplyNever}, buf, sizeof buf);
  ASSERT_EQ(n, ls::kHeaderBytes + ls::kBusReplyBodyBytes);
  EXPECT_EQ(buf[0], 7);
  ls::BusReplyDue due;
  ASSERT_TRUE(ls::decode(buf, n, due).ok());
  EXPECT_EQ(due.due_us, ls::kBusReplyNever);
  EXPECT_EQ(ls::decode(buf, n, bt).error, ls::DecodeError::bad_type);

  const ls::Fault f = ls::make_fault(ls::FaultCode::rx_timeout, "usart2: 3 of 5 bytes");
  n = ls::encode(f, buf, sizeof buf);
  ls::Fault back;
  ASSERT_TRUE(ls::decode(buf, n, back).ok());
  EXPECT_EQ(back.code, ls::FaultCode::rx_timeout);
  EXPECT_EQ(std::string(back.text, back.text_bytes), "usart2: 3 of 5 bytes");
}

TEST(Lockstep, EveryTruncationIsRejected) {
  const auto bytes = encoded(sample_grant());
  for (size_t n = 0; n < bytes.size(); ++n) {
    ls::Grant g;
    EXPECT_FALSE(ls::decode(bytes.data(), n, g).ok()) << "accepted " << n << " bytes";
  }
}

TEST(Lockstep, ErrorsNameTheOffendingByte) {
  ls::Grant g;
  auto bytes = encoded(sample_grant());

  auto wrong_version = bytes;
  wrong_version[1] = 2;
  auto r = ls::decode(wrong_version.data(), wrong_version.size(), g);
  EXPECT_EQ(r.error, ls::DecodeError::bad_version);
  EXPECT_EQ(r.offset, 1u);

  ls::Done d;
  r = ls::decode(bytes.data(), bytes.size(), d);
  EXPECT_EQ(r.error, ls::DecodeError::bad_type);
  EXPECT_EQ(r.offset, 0u);

  auto trailing = bytes;
  trailing.push_back(0);
  r = ls::decode(trailing.data(), trailing.size(), g);
  EXPECT_EQ(r.error, ls::DecodeError::bad_length);

  auto bad_usart = bytes;
  bad_usart[28] = 7;  // first rx run's usart
  r = ls::decode(bad_usart.data(), bad_usart.size(), g);
  EXPECT_EQ(r.error, ls::DecodeError::bad_field);
  EXPECT_EQ(r.offset, 28u);

  auto zero_count = bytes;
  zero_count[30] = 0;
  r = ls::decode(zero_count.data(), zero_count.size(), g);
  EXPECT_EQ(r.error, ls::DecodeError::bad_field);
  EXPECT_EQ(r.offset, 30u);

  auto reserved = bytes;
  reserved[8] = 1;
  r = ls::decode(reserved.data(), reserved.size(), g);
  EXPECT_EQ(r.error, ls::DecodeError::reserved_nonzero);
  EXPECT_EQ(r.offset, 8u);

  auto too_many = bytes;
  too_many[21] = ls::kMaxFrameEvents + 1;
  r = ls::decode(too_many.data(), too_many.size(), g);
  EXPECT_EQ(r.error, ls::DecodeError::too_many);
  EXPECT_EQ(r.offset, 21u);

  auto bad_level = bytes;
  bad_level[61] = 2;  // pin event level
  r = ls::decode(bad_level.data(), bad_level.size(), g);
  EXPECT_EQ(r.error, ls::DecodeError::bad_field);
  EXPECT_EQ(r.offset, 61u);
}

TEST(Lockstep, EncoderRefusesOverfullMessagesAndSmallBuffers) {
  ls::Grant g = sample_grant();
  uint8_t small[20];
  EXPECT_EQ(ls::encode(g, small, sizeof small), 0u);
  g.n_frames = ls::kMaxFrameEvents + 1;
  uint8_t buf[ls::kMaxPacketBytes];
  EXPECT_EQ(ls::encode(g, buf, sizeof buf), 0u);
}

TEST(Lockstep, RxRunLineFlagsAreTheByteAfterTheUsart) {
  ls::Grant g = sample_grant();
  g.rx_runs[0].line_flags = ls::kLineFramingError | ls::kLineNoise;
  const auto bytes = encoded(g);
  ASSERT_EQ(bytes.size(), 72u);
  EXPECT_EQ(bytes[28], 2);     // usart
  EXPECT_EQ(bytes[29], 0x03);  // line_flags: FE | NF
  ls::Grant back;
  ASSERT_TRUE(ls::decode(bytes.data(), bytes.size(), back).ok());
  EXPECT_EQ(back.rx_runs[0].line_flags, ls::kLineFramingError | ls::kLineNoise);
  EXPECT_EQ(back.rx_runs[0].count, 3);

  g.rx_runs[0].line_flags = ls::kLineParityError;
  ASSERT_TRUE(ls::decode(encoded(g).data(), encoded(g).size(), back).ok());
  EXPECT_EQ(back.rx_runs[0].line_flags, ls::kLineParityError);
}

TEST(Lockstep, LineFlagsOutsideTheirPlaceAreRejected) {
  auto unknown = encoded(sample_grant());
  unknown[29] = 0x08;  // no such line-status flag
  ls::Grant g;
  auto r = ls::decode(unknown.data(), unknown.size(), g);
  EXPECT_EQ(r.error, ls::DecodeError::bad_field);
  EXPECT_EQ(r.offset, 29u);

  ls::Grant bad_grant = sample_grant();
  bad_grant.rx_runs[0].line_flags = 0x80;
  EXPECT_EQ(encoded(bad_grant).size(), 0u) << "the encoder refuses what the decoder would reject";

  ls::Done d;
  d.sequence = 1;
  d.now_us = 10;
  d.n_tx_runs = 1;
  d.tx_runs[0] = {1, 1, 86806, 5};
  auto done_bytes = encoded(d);
  ASSERT_FALSE(done_bytes.empty());
  done_bytes[29] = ls::kLineFramingError;  // the tx run's line_flags byte (after 4 + 24 fixed + usart)
  ls::Done back;
  r = ls::decode(done_bytes.data(), done_bytes.size(), back);
  EXPECT_EQ(r.error, ls::DecodeError::reserved_nonzero) << "a transmitter has no line status";
  EXPECT_EQ(r.offset, 29u);
  d.tx_runs[0].line_flags = ls::kLineNoise;
  EXPECT_EQ(encoded(d).size(), 0u);
}

TEST(Lockstep, ByteTimesFollowTheRun) {
  const ls::ByteRun run{1, 4, 86806, 1000};  // 115200 baud
  EXPECT_EQ(ls::byte_time_us(run, 0), 1000u);
  EXPECT_EQ(ls::byte_time_us(run, 1), 1086u);
  EXPECT_EQ(ls::byte_time_us(run, 3), 1260u);
}
