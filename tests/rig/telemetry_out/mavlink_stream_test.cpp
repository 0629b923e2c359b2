// The MAVLink encoder and stream in C++: frame layout, sequence numbers,
// truncation, CRC_EXTRA, and the ENU/FLU -> NED/FRD conversion checked
// against rotation matrices built from first principles.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "protocols/mavlink.hpp"
#include "rig/telemetry_out/enu_to_ned.hpp"
#include "rig/telemetry_out/mavlink_stream.hpp"

namespace rig::telemetry_out {
namespace {

namespace mav = protocols::mavlink;
using Mat = std::array<std::array<double, 3>, 3>;

Mat mul(const Mat& a, const Mat& b) {
  Mat c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

// Body-to-world rotation from ZYX Euler angles (yaw, then pitch, then roll).
Mat from_euler(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
               cy = std::cos(yaw), sy = std::sin(yaw);
  return {{{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
           {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
           {-sp, cp * sr, cp * cr}}};
}

TEST(EnuToNed, EulerAnglesAgreeWithTheRotationMatrices) {
  const Mat ned_from_enu = {{{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}};
  const Mat flu_from_frd = {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}};
  for (const auto& [roll, pitch, yaw] : std::vector<std::array<int16_t, 3>>{
           {0, 0, 0}, {1500, -2200, 9000}, {-3000, 1000, -17000}, {500, 500, 17999}, {0, 0, -9000}}) {
    protocols::AttitudeTelemetry a;
    a.roll_cdeg = roll;
    a.pitch_cdeg = pitch;
    a.yaw_cdeg = yaw;
    const double k = std::numbers::pi / 18000.0;
    // R_ned_frd = T_ned_enu * R_enu_flu * T_flu_frd
    const Mat expected = mul(mul(ned_from_enu, from_euler(roll * k, pitch * k, yaw * k)), flu_from_frd);
    const auto m = to_mavlink(a);
    const Mat got = from_euler(m.roll_rad, m.pitch_rad, m.yaw_rad);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        EXPECT_GT(got[i][j], expected[i][j] - 1e-6) << roll << " " << pitch << " " << yaw << " [" << i << j << "]";
        EXPECT_LT(got[i][j], expected[i][j] + 1e-6) << roll << " " << pitch << " " << yaw << " [" << i << j << "]";
      }
    EXPECT_GT(m.yaw_rad, -std::numbers::pi - 1e-6);
    EXPECT_LE(m.yaw_rad, std::numbers::pi + 1e-6);
  }
}

TEST(EnuToNed, FacingEastIsYaw90DegreesInNed) {
  protocols::AttitudeTelemetry a;  // yaw 0 in ENU faces east
  const auto m = to_mavlink(a);
  EXPECT_GT(m.yaw_rad, std::numbers::pi / 2 - 1e-6);
  EXPECT_LT(m.yaw_rad, std::numbers::pi / 2 + 1e-6);
}

TEST(EnuToNed, PositionAndVelocitySwapXYAndNegateZ) {
  protocols::PositionTelemetry p;
  p.x_mm = 1500;   // 1.5 m east
  p.y_mm = -250;   // 0.25 m south
  p.z_mm = 1200;   // 1.2 m up
  p.vx_mmps = 300;
  p.vy_mmps = -40;
  p.vz_mmps = 10;
  const auto m = to_mavlink(p);
  auto near = [](float v, double want) { return v > want - 1e-6 && v < want + 1e-6; };
  EXPECT_TRUE(near(m.x_m, -0.25)) << m.x_m;
  EXPECT_TRUE(near(m.y_m, 1.5)) << m.y_m;
  EXPECT_TRUE(near(m.z_m, -1.2)) << m.z_m;
  EXPECT_TRUE(near(m.vx_mps, -0.04)) << m.vx_mps;
  EXPECT_TRUE(near(m.vy_mps, 0.3)) << m.vy_mps;
  EXPECT_TRUE(near(m.vz_mps, -0.01)) << m.vz_mps;
}

TEST(MavlinkEncoder, FrameHeaderSequenceAndTruncation) {
  mav::Encoder enc(7, 42);
  uint8_t f[mav::kMaxFrameBytes];
  mav::NamedValueFloat v;
  v.time_boot_ms = 1;
  v.value = 2.0f;
  ASSERT_TRUE(mav::set_name(v, "lgmd_u"));
  const size_t n = enc.encode(v, f, sizeof f);
  // 18-byte payload, name "lgmd_u" leaves 4 trailing zeros: 14 bytes sent.
  ASSERT_EQ(n, mav::kHeaderBytes + 14 + mav::kChecksumBytes);
  EXPECT_EQ(f[0], 0xFD);
  EXPECT_EQ(f[1], 14);
  EXPECT_EQ(f[2], 0);
  EXPECT_EQ(f[4], 0);  // first sequence number
  EXPECT_EQ(f[5], 7);
  EXPECT_EQ(f[6], 42);
  EXPECT_EQ(f[7], 251);
  EXPECT_EQ(f[8], 0);
  EXPECT_EQ(f[9], 0);
  const uint16_t crc = mav::crc_accumulate(170, mav::crc_x25(f + 1, mav::kHeaderBytes - 1 + 14));
  EXPECT_EQ(f[n - 2], crc & 0xFF);
  EXPECT_EQ(f[n - 1], crc >> 8);
  // An all-zero ATTITUDE keeps one payload byte.
  EXPECT_EQ(enc.encode(mav::Attitude{}, f, sizeof f), mav::kHeaderBytes + 1 + mav::kChecksumBytes);
  EXPECT_EQ(f[4], 1);
  EXPECT_EQ(enc.encode(mav::Attitude{}, f, 5), 0u);  // too short: nothing written, no sequence used
  EXPECT_EQ(enc.next_sequence(), 2);
  for (int i = 0; i < 300; ++i) enc.encode(mav::Heartbeat{}, f, sizeof f);
  EXPECT_EQ(enc.next_sequence(), static_cast<uint8_t>(302 % 256));
  EXPECT_FALSE(mav::set_name(v, "longer_than_10"));
  EXPECT_EQ(std::string(v.name, 10), "longer_tha");
}

TEST(MavlinkEncoder, CrcIsMavlinksX25) {
  // CRC-16/MCRF4XX check value: "123456789" -> 0x6F91.
  const uint8_t digits[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(mav::crc_x25(digits, sizeof digits), 0x6F91);
  EXPECT_EQ(mav::crc_extra(mav::MessageId::heartbeat), 50);
  EXPECT_EQ(mav::crc_extra(mav::MessageId::sys_status), 124);
  EXPECT_EQ(mav::crc_extra(mav::MessageId::attitude), 39);
  EXPECT_EQ(mav::crc_extra(mav::MessageId::local_position_ned), 185);
  EXPECT_EQ(mav::crc_extra(mav::MessageId::named_value_float), 170);
}

TEST(MavlinkStream, EachTelemetryMessageBecomesItsFrames) {
  std::vector<std::vector<uint8_t>> frames;
  MavlinkStream s([&](const uint8_t* f, size_t n) {
    frames.emplace_back(f, f + n);
    return true;
  });
  protocols::TelemetryMessage m;
  m.id = protocols::TelemetryId::lgmd;
  m.lgmd.u_potential = 1;
  s.on_telemetry(0.0, m);  // four values, then the first heartbeat
  ASSERT_EQ(frames.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(frames[i][7], 251);
  EXPECT_EQ(frames[4][7], 0);
  m.id = protocols::TelemetryId::status;
  m.status.armed = true;
  m.status.mode = protocols::FlightMode::hover;
  s.on_telemetry(0.1, m);  // heartbeat + sys_status
  ASSERT_EQ(frames.size(), 7u);
  EXPECT_EQ(frames[5][7], 0);
  EXPECT_EQ(frames[5][10 + 6] & mav::kModeFlagSafetyArmed, mav::kModeFlagSafetyArmed);  // base_mode
  EXPECT_EQ(frames[6][7], 1);
  m.id = protocols::TelemetryId::attitude;
  s.on_telemetry(0.5, m);  // no heartbeat yet: 0.4 s since the last
  EXPECT_EQ(frames.size(), 8u);
  s.on_telemetry(1.2, m);  // 1.1 s: attitude and a heartbeat
  ASSERT_EQ(frames.size(), 10u);
  EXPECT_EQ(frames[9][7], 0);
  for (size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i][4], i);  // consecutive sequence numbers
  EXPECT_EQ(s.stats().frames, 10u);
  EXPECT_EQ(s.stats().dropped, 0u);

  m.id = protocols::TelemetryId::escape_decision;  // two named values: the decision and its seq
  m.escape_decision.time_ms = 1300;
  m.escape_decision.decided_age_ms = 100;
  m.escape_decision.decision = protocols::EscapeDecision::ignored_refractory;
  m.escape_decision.first_seq = 4321;
  s.on_telemetry(1.3, m);
  ASSERT_EQ(frames.size(), 12u);
  for (size_t i : {10u, 11u}) {
    EXPECT_EQ(frames[i][7], 251);
    const uint8_t* p = frames[i].data() + mav::kHeaderBytes;
    uint32_t t = 0;
    float v = 0;
    std::memcpy(&t, p, 4);
    std::memcpy(&v, p + 4, 4);
    EXPECT_EQ(t, 1200u) << "the decision's time";
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(p + 8), 10), i == 10 ? "escape_dec" : "escape_seq");
    EXPECT_FLOAT_EQ(v, i == 10 ? 8.0f : 4321.0f);
  }
}

TEST(MavlinkStream, UdpReaches127001AndCountsDropsWithoutAListener) {
  std::string error;
  EXPECT_FALSE(MavlinkStream::open(0, error));
  EXPECT_NE(error.find("port 0"), std::string::npos) << error;

  const int rx = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(rx, 0);
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&at), sizeof at), 0);
  socklen_t len = sizeof at;
  ASSERT_EQ(::getsockname(rx, reinterpret_cast<sockaddr*>(&at), &len), 0);
  const uint16_t port = ntohs(at.sin_port);
  auto stream = MavlinkStream::open(port, error);
  ASSERT_TRUE(stream) << error;
  protocols::TelemetryMessage m;
  m.id = protocols::TelemetryId::status;
  stream->on_telemetry(0.0, m);  // HEARTBEAT + SYS_STATUS
  uint8_t buf[300];
  sockaddr_in from{};
  socklen_t from_len = sizeof from;
  const ssize_t n = ::recvfrom(rx, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &from_len);
  ASSERT_GT(n, 0);
  EXPECT_EQ(buf[0], 0xFD);
  EXPECT_EQ(buf[7], 0);  // HEARTBEAT first
  EXPECT_EQ(ntohl(from.sin_addr.s_addr), INADDR_LOOPBACK);
  EXPECT_EQ(stream->stats().dropped, 0u);
  ::close(rx);  // the ground station goes away: sends are refused, counted, never fatal
  for (int i = 0; i < 5; ++i) stream->on_telemetry(0.1 * i, m);
  EXPECT_EQ(stream->stats().frames, 12u);
  EXPECT_GE(stream->stats().dropped, 1u);
}

}  // namespace
}  // namespace rig::telemetry_out
