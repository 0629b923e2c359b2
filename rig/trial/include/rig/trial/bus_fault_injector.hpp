#pragma once
// Applies a scenario's sensor-bus faults (scenario/bus_faults.hpp) where the
// FC's sensor-bus frames travel between its process and the rig's server
// (BusBridge, either transport), and, for the I2C faults, at the device as
// the server runs a transfer (TransactionFaults). The CAN model, at
// kBitrate_bps: a frame lost, in a bus-off window or blocked by a babbling
// node never arrives (the master times out in simulated time); a corrupted
// frame is what CAN hardware makes of a CRC error, an error frame and a
// retransmission, i.e. it arrives later, never with wrong data; a delay or
// a babbler's frame ahead of it makes it later. Every fault draws from its
// own seeded stream, so adding one fault never moves where another strikes.
// Counts, per fault, how often it struck, so verdict.json says how often
// each was applied and names those that never were.
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "protocols/can_frame.hpp"
#include "rig/scenario/bus_faults.hpp"
#include "rig/sensor_bus/sensor_bus_server.hpp"
#include "rig/trial/fault_tally.hpp"

namespace rig::trial {

class BusFaultInjector final : public rig::sensor_bus::TransactionFaults {
 public:
  using TimeUs = rig::sensor_bus::TimeUs;
  // The parameter table of the CAN timing model.
  static constexpr uint64_t kBitrate_bps = 1'000'000;  // CAN1 as the FC board configures it
  static constexpr uint64_t kExtFrameOverheadBits = 67;  // 29-bit id frame without data, stuff bits left out
  static constexpr uint64_t kStdFrameOverheadBits = 47;  // 11-bit id frame without data
  static constexpr uint64_t kErrorFrameBits = 20;        // error flag + echo + delimiter + intermission
  // A bound on the loop only: at corruption_rate 0.9, 0.1 % of corrupted
  // frames reach it, 9.7 ms late, far past every driver's timeout.
  static constexpr int kMaxRetransmissions = 64;

  explicit BusFaultInjector(const scenario::SensorBusFaults& faults, uint64_t seed);

  // What becomes of one frame on the bus at at_us: lost, or later by delay_us.
  struct Fate {
    bool lost = false;
    TimeUs delay_us = 0;
  };
  // A request frame the node sent.
  Fate request_frame(const protocols::CanFrame& frame, TimeUs at_us);
  // A response frame the server sent, due at at_us.
  Fate response_frame(const protocols::CanFrame& frame, TimeUs at_us);
  // The I2C faults of the transfer the server is about to run.
  rig::sensor_bus::DeviceFault fault_for(const protocols::SensorRequest& request, TimeUs now_us) override;

  static TimeUs frame_time_us(const protocols::CanFrame& frame);
  // Whether the babbler's standard id wins arbitration against this frame.
  static bool beats(uint32_t babbler_id, const protocols::CanFrame& frame);

  // Per configured fault: ("sensor_bus_frames_lost", n), ... (only the configured ones).
  std::vector<std::pair<std::string, uint64_t>> counters() const;
  // The first frame or transfer an outage struck (a bus-off window, an I2C
  // stuck window, a babbler that takes the whole bus), seconds; < 0: none.
  double first_outage_s() const { return first_outage_s_; }
  // The configured faults that never struck, as scenario fields ("sensor_bus.faults.corruption_rate").
  std::vector<std::string> not_applied() const { return tally_.not_applied(); }

 private:
  enum Field { loss, delay, corruption, bus_off, babbling, i2c_nack, i2c_stuck, i2c_stretch };
  Fate frame(const protocols::CanFrame& frame, TimeUs at_us, bool response);
  bool draw(std::mt19937_64& rng, double p);
  void outage(TimeUs at_us);

  scenario::SensorBusFaults f_;
  std::mt19937_64 loss_rng_, delay_rng_, corruption_rng_, babble_rng_, nack_rng_;
  FaultTally tally_;  // indexed by Field
  uint64_t retransmissions_ = 0;
  uint64_t babble_blocked_ = 0;
  double first_outage_s_ = -1;
};

}  // namespace rig::trial
