#pragma once
// What every sensor driver reports about its device: where it is in its
// life (absent at boot, ok, failing, lost), and every fault counted by kind.
// Counters only ever grow; telemetry carries them.
#include <cstdint>

#include "hal/status.hpp"

namespace fc::drivers {

enum class DeviceState : uint8_t {
  not_started = 0,
  absent,          // no answer at init (NACK / timeout)
  wrong_identity,  // answered, but is not the part we drive
  config_failed,   // registers did not read back as written
  ok,
  failing,         // recent transfers failed, below the loss limit
  lost,            // too many consecutive failures, or stuck data
};

struct DeviceHealth {
  DeviceState state = DeviceState::not_started;
  uint32_t transfers = 0;
  uint32_t nacks = 0;
  uint32_t timeouts = 0;
  uint32_t other_errors = 0;
  uint32_t stuck_events = 0;   // data stopped changing / counter stopped advancing
  uint32_t invalid_data = 0;   // answered, but the value is out of range or flagged invalid
  uint16_t consecutive_failures = 0;
  hal::Status last_error = hal::Status::ok;

  bool usable() const { return state == DeviceState::ok || state == DeviceState::failing; }

  // Counts one transfer; returns true when it succeeded.
  bool record(hal::Status s, uint16_t loss_limit) {
    ++transfers;
    if (s == hal::Status::ok) {
      consecutive_failures = 0;
      if (state == DeviceState::failing) state = DeviceState::ok;
      return true;
    }
    last_error = s;
    if (s == hal::Status::nack) ++nacks;
    else if (s == hal::Status::timeout) ++timeouts;
    else ++other_errors;
    if (consecutive_failures < UINT16_MAX) ++consecutive_failures;
    if (state == DeviceState::ok) state = DeviceState::failing;
    if (state == DeviceState::failing && consecutive_failures >= loss_limit) state = DeviceState::lost;
    return false;
  }
};

}  // namespace fc::drivers
