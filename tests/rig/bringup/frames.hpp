#pragma once
// Real encoded frames for the bring-up tests (protocols' own encoders).
#include <cstdint>
#include <vector>

#include "protocols/detector_link.hpp"
#include "protocols/telemetry.hpp"

namespace rig::bringup::test {

inline std::vector<uint8_t> result_frame(uint32_t seq) {
  protocols::LgmdResult r;
  r.seq = seq;
  r.capture_time_us = 33333ull * seq;
  r.u_potential = 1.5f;
  r.d_potential = 2.25f;
  r.l_potential = 100.0f + static_cast<float>(seq);
  r.r_potential = 3.0f;
  r.kappa = 40.0f;
  r.ffi = 0.5f;
  r.spike = seq % 2 == 1;
  r.escape = seq == 3 ? protocols::EscapeCommand::right : protocols::EscapeCommand::none;
  r.processing_time_us = 4100;
  std::vector<uint8_t> f(protocols::kLgmdResultFrameBytes);
  f.resize(protocols::encode_lgmd_result(r, f.data(), f.size()));
  return f;
}

inline std::vector<uint8_t> heartbeat_frame(uint64_t uptime_us) {
  protocols::Heartbeat h;
  h.uptime_us = uptime_us;
  h.frames_captured = 30;
  h.frames_processed = 29;
  h.frames_dropped = 1;
  std::vector<uint8_t> f(protocols::kHeartbeatFrameBytes);
  f.resize(protocols::encode_heartbeat(h, f.data(), f.size()));
  return f;
}

// One nRF24L01 packet as a receiver dumps it: the frame, padded to 32 bytes.
inline std::vector<uint8_t> attitude_packet(uint32_t time_ms) {
  protocols::AttitudeTelemetry a;
  a.time_ms = time_ms;
  a.roll_cdeg = 150;
  a.pitch_cdeg = -220;
  a.yaw_cdeg = 9000;
  std::vector<uint8_t> f(protocols::kNrf24MaxPayloadBytes, 0);
  const size_t n = protocols::encode_telemetry(a, f.data(), f.size());
  f.resize(n);
  f.resize(protocols::kNrf24MaxPayloadBytes, 0);
  return f;
}

inline void append(std::vector<uint8_t>& to, const std::vector<uint8_t>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

}  // namespace rig::bringup::test
