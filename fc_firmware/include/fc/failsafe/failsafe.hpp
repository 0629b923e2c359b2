#pragma once
// What the FC does when something it flies on goes away, and the flags that
// tell the ground station (telemetry status.failsafe_flags).
//
//   IMU lost             -> disarm: without rates and attitude nothing can be
//                           stabilised; PX4 and ArduPilot terminate likewise
//   detector link silent -> hover where it is (no escapes can come)
//   ranger lost          -> hover, but holding climb rate 0 on the
//                           accelerometer-propagated estimate (the height
//                           itself cannot be held)
//   flow lost            -> hover, but holding level (zero tilt): no
//                           horizontal velocity to hold
//   In each case the mission is paused, and resumed when the cause clears
//   (a lost sensor driver does not come back within a flight).
//   radio lost           -> flag only (it is the reporting channel)
// A device missing at boot, or a parameter out of range, keeps it on the
// ground (not armable).
#include <cstdint>

#include "fc/drivers/device_health.hpp"

namespace fc::failsafe {

namespace flags {
constexpr uint16_t detector_link_lost = 1u << 0;
constexpr uint16_t imu_lost = 1u << 1;
constexpr uint16_t flow_lost = 1u << 2;
constexpr uint16_t ranger_lost = 1u << 3;
constexpr uint16_t radio_lost = 1u << 4;
constexpr uint16_t params_invalid = 1u << 5;
constexpr uint16_t device_missing_at_boot = 1u << 6;
constexpr uint16_t motor_saturation = 1u << 7;
constexpr uint16_t control_overrun = 1u << 8;
}  // namespace flags

struct Inputs {
  drivers::DeviceState imu = drivers::DeviceState::not_started;
  drivers::DeviceState flow = drivers::DeviceState::not_started;
  drivers::DeviceState ranger = drivers::DeviceState::not_started;
  drivers::DeviceState radio = drivers::DeviceState::not_started;
  bool link_alive = false;
  bool range_fresh = false;  // a valid range within ranger_timeout_ms
  bool flow_fresh = false;   // a valid flow within flow_timeout_ms
  bool params_valid = true;
  bool boot_ok = true;       // every device came up at init
};

struct Decision {
  uint16_t flags = 0;
  bool disarm = false;
  bool hover = false;           // hold position, mission paused
  bool hold_climb_rate = false; // no height: climb rate 0
  bool hold_level = false;      // no horizontal velocity: zero tilt
  bool armable = false;
};

Decision decide(const Inputs& in);

}  // namespace fc::failsafe
