#include "fc/drivers/px4flow.hpp"

namespace fc::drivers {
namespace {

int16_t le16s(const uint8_t* p) { return static_cast<int16_t>(static_cast<uint16_t>(p[0] | (p[1] << 8))); }
uint16_t le16u(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint32_t le32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

}  // namespace

bool Px4Flow::fetch(FlowSample& out, bool& plausible) {
  uint8_t raw[kFrameSize + kIntegralFrameSize];
  plausible = false;
  if (!health_.record(bus_.read_regs(addr7_, kFrameReg, raw, sizeof raw, kTimeoutUs), kLossLimit)) return false;
  const uint16_t frame_count = le16u(raw + 0);
  const uint8_t* g = raw + kFrameSize;
  out.frames = le16u(g + 0);
  out.flow_x_rad = static_cast<float>(le16s(g + 2)) * 1e-4f;
  out.flow_y_rad = static_cast<float>(le16s(g + 4)) * 1e-4f;
  out.gyro_x_rad = static_cast<float>(le16s(g + 6)) * 1e-4f;
  out.gyro_y_rad = static_cast<float>(le16s(g + 8)) * 1e-4f;
  out.gyro_z_rad = static_cast<float>(le16s(g + 10)) * 1e-4f;
  const uint32_t timespan_us = le32(g + 12);
  out.dt_s = static_cast<float>(timespan_us) * 1e-6f;
  out.ground_distance_m = static_cast<float>(le16s(g + 20)) * 1e-3f;
  const int16_t temp_cdeg = le16s(g + 22);
  out.temperature_c = static_cast<float>(temp_cdeg) * 0.01f;
  out.quality = g[24];
  plausible = timespan_us <= kMaxTimespanUs && temp_cdeg >= -4000 && temp_cdeg <= 8500;

  const bool advanced = !have_frame_count_ || frame_count != last_frame_count_;
  last_frame_count_ = frame_count;
  have_frame_count_ = true;
  if (!advanced || out.frames == 0 || timespan_us == 0) {
    if (++stale_reads_ == kStuckReads) {
      ++health_.stuck_events;
      health_.state = DeviceState::lost;
    }
    return false;
  }
  stale_reads_ = 0;
  return true;
}

DeviceState Px4Flow::init() {
  health_.state = DeviceState::not_started;
  FlowSample first;
  bool plausible = false;
  fetch(first, plausible);  // also restarts the sensor's integration
  if (health_.consecutive_failures > 0) return health_.state = DeviceState::absent;
  if (!plausible) return health_.state = DeviceState::wrong_identity;
  stale_reads_ = 0;
  return health_.state = DeviceState::ok;
}

bool Px4Flow::read(FlowSample& out) {
  if (!health_.usable()) return false;
  bool plausible = false;
  FlowSample s;
  if (!fetch(s, plausible)) return false;
  if (!plausible) {
    ++health_.invalid_data;
    return false;
  }
  out = s;
  return true;
}

}  // namespace fc::drivers
