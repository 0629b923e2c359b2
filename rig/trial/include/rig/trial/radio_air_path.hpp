#pragma once
// The radio link's faults (scenario links.radio.faults) between the FC's
// nRF24L01 and the ground station: every attempt's payload goes through the
// same line model as the detector link (rig/links), and the station hears
// the attempt only when the model delivers exactly its bytes (a whole-write
// duplicate is the same packet: the station drops the copy by its PID) no
// later than the radio's ACK wait after the attempt ends. Anything else -
// a flipped bit, a dropped or inserted byte, a silent window, a stall or
// jitter past the ACK wait - fails the station's CRC or its timing, so the
// packet is not received and not acknowledged, and the FC's radio retries
// and then counts a transmit failure, as over a real noisy channel.
#include <cstdint>
#include <vector>

#include "emulators/nrf24l01/nrf24l01_emulator.hpp"
#include "rig/links/line_model.hpp"
#include "rig/scenario/scenario.hpp"

namespace rig::trial {

class RadioAirPath final : public emulators::nrf24l01::AirPath {
 public:
  // The nRF24's shortest auto-retransmit delay: an ACK later than this is missed.
  static constexpr uint64_t kAckWaitUs = 250;

  // Throws std::invalid_argument naming a bad fault field.
  RadioAirPath(const scenario::LinkFaults& faults, uint64_t seed);

  bool carries(uint64_t start_us, uint64_t end_us, const std::vector<uint8_t>& payload) override;

  const links::FaultCounts& counts() const { return line_.counts(); }
  uint64_t attempts() const { return attempts_; }
  uint64_t attempts_spoilt() const { return spoilt_; }

 private:
  links::LineModel line_;
  uint64_t attempts_ = 0, spoilt_ = 0;
};

}  // namespace rig::trial
