#pragma once
// Telemetry to the ground station (protocols/telemetry.hpp): one frame per
// nRF24L01 packet, the seven messages in turn (attitude, position, motors,
// status, lgmd, faults, escape_decision), so each goes out at
// telemetry_rate_hz / 7. Until the FC has decided on an escape command there
// is no escape_decision to send and its slot goes to the next message.
// Every fault the FC counts appears in the faults or status message (the
// escape decision log's lost entries as gaps in decision_index).
#include <cstddef>
#include <cstdint>

#include "fc/control/mixer.hpp"
#include "fc/estimation/estimator.hpp"
#include "protocols/telemetry.hpp"

namespace fc::telemetry {

struct Snapshot {
  uint32_t time_ms = 0;
  estimation::StateEstimate estimate;
  control::MotorOutput motors;
  float thrust_fraction = 0.0f;  // collective / (4 x motor maximum)
  protocols::FlightMode mode = protocols::FlightMode::disarmed;
  bool armed = false;
  uint16_t failsafe_flags = 0;
  uint16_t loop_time_us = 0;
  // detector link
  protocols::EscapeCommand last_command = protocols::EscapeCommand::none;
  uint8_t lgmd_flags = 0;
  uint16_t detector_status = 0;
  float potentials[4] = {};  // u, d, l, r
  // counters (saturated to 16 bits on the wire)
  uint32_t link_crc_errors = 0;
  uint32_t link_framing_errors = 0;
  uint32_t link_timeouts = 0;
  uint32_t imu_errors = 0;
  uint32_t flow_errors = 0;
  uint32_t ranger_errors = 0;
  uint32_t radio_tx_failures = 0;
  uint32_t bus_timeouts = 0;
  uint32_t control_overruns = 0;
  uint32_t escape_commands = 0;
  // the escape decision log's entry for this packet, if next_is_escape_decision()
  bool have_escape_decision = false;
  protocols::EscapeDecisionTelemetry escape_decision;
};

class TelemetryCycle {
 public:
  static constexpr uint8_t kMessages = 7;
  static constexpr uint8_t kEscapeDecisionSlot = 6;
  // Encodes the next message of the cycle into out; its length, 0 on error.
  size_t next(const Snapshot& s, uint8_t* out, size_t cap);
  // The next message is the escape decision's: fill the snapshot's entry.
  bool next_is_escape_decision() const { return index_ == kEscapeDecisionSlot; }

 private:
  uint8_t index_ = 0;
};

}  // namespace fc::telemetry
