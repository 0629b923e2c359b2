#include "fc/failsafe/failsafe.hpp"

namespace fc::failsafe {

using drivers::DeviceState;

Decision decide(const Inputs& in) {
  Decision d;
  const bool imu_ok = in.imu == DeviceState::ok || in.imu == DeviceState::failing;
  const bool ranger_ok = (in.ranger == DeviceState::ok || in.ranger == DeviceState::failing) && in.range_fresh;
  const bool flow_ok = (in.flow == DeviceState::ok || in.flow == DeviceState::failing) && in.flow_fresh;
  const bool radio_ok = in.radio == DeviceState::ok || in.radio == DeviceState::failing;
  if (!imu_ok) d.flags |= flags::imu_lost;
  if (!ranger_ok) d.flags |= flags::ranger_lost;
  if (!flow_ok) d.flags |= flags::flow_lost;
  if (!radio_ok) d.flags |= flags::radio_lost;
  if (!in.link_alive) d.flags |= flags::detector_link_lost;
  if (!in.params_valid) d.flags |= flags::params_invalid;
  if (!in.boot_ok) d.flags |= flags::device_missing_at_boot;

  d.disarm = !imu_ok || !in.params_valid;
  d.hover = !in.link_alive;
  d.hold_climb_rate = !ranger_ok;
  d.hold_level = !flow_ok;
  // Taking off needs attitude, height and a velocity estimate; the flow is
  // only fresh once the vehicle is off the floor, so at take-off its driver
  // state is what counts. The detector link is not needed to take off: the
  // vehicle hovers until it comes up.
  const bool flow_device_ok = in.flow == DeviceState::ok || in.flow == DeviceState::failing;
  d.armable = imu_ok && ranger_ok && flow_device_ok && in.params_valid && in.boot_ok;
  return d;
}

}  // namespace fc::failsafe
