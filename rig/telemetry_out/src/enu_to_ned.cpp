#include "rig/telemetry_out/enu_to_ned.hpp"

#include <cmath>
#include <numbers>

namespace rig::telemetry_out {

namespace {
constexpr double kRadPerCdeg = std::numbers::pi / 18000.0;
float rad(int16_t cdeg) { return static_cast<float>(cdeg * kRadPerCdeg); }
float m(int32_t mm) { return static_cast<float>(mm * 1e-3); }
}  // namespace

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

protocols::mavlink::Attitude to_mavlink(const protocols::AttitudeTelemetry& a) {
  protocols::mavlink::Attitude out;
  out.time_boot_ms = a.time_ms;
  out.roll_rad = rad(a.roll_cdeg);
  out.pitch_rad = -rad(a.pitch_cdeg);
  out.yaw_rad = static_cast<float>(wrap_pi(std::numbers::pi / 2.0 - a.yaw_cdeg * kRadPerCdeg));
  out.rollspeed_radps = rad(a.roll_rate_cdegps);
  out.pitchspeed_radps = -rad(a.pitch_rate_cdegps);
  out.yawspeed_radps = -rad(a.yaw_rate_cdegps);
  return out;
}

protocols::mavlink::LocalPositionNed to_mavlink(const protocols::PositionTelemetry& p) {
  protocols::mavlink::LocalPositionNed out;
  out.time_boot_ms = p.time_ms;
  out.x_m = m(p.y_mm);
  out.y_m = m(p.x_mm);
  out.z_m = -m(p.z_mm);
  out.vx_mps = m(p.vy_mmps);
  out.vy_mps = m(p.vx_mmps);
  out.vz_mps = -m(p.vz_mmps);
  return out;
}

}  // namespace rig::telemetry_out
