#include "rig/trial/bus_fault_injector.hpp"

#include <algorithm>

#include "protocols/sensor_bus.hpp"

namespace rig::trial {

namespace {

// Separate streams per fault (golden-ratio spacing, as the sensor streams).
uint64_t derive(uint64_t seed, uint64_t salt) { return seed * 0x9E3779B97F4A7C15ull + salt; }

}  // namespace

BusFaultInjector::BusFaultInjector(const scenario::SensorBusFaults& faults, uint64_t seed)
    : f_(faults),
      loss_rng_(derive(seed, 1)),
      delay_rng_(derive(seed, 2)),
      corruption_rng_(derive(seed, 3)),
      babble_rng_(derive(seed, 4)),
      nack_rng_(derive(seed, 5)),
      tally_("sensor_bus.faults.",
             {
                 {"frame_loss_rate", "sensor_bus_frames_lost", f_.frame_loss_rate > 0},
                 {"frame_delay_rate", "sensor_bus_responses_delayed", f_.frame_delay_rate > 0},
                 {"corruption_rate", "sensor_bus_frames_corrupted", f_.corruption_rate > 0},
                 {"bus_off_windows", "sensor_bus_bus_off_frames", !f_.bus_off_windows_s.empty()},
                 {"babbling", "sensor_bus_babble_frames_hit", f_.babbling.any()},
                 {"i2c.nack_rate", "sensor_bus_i2c_nacks", f_.i2c.nack_rate > 0},
                 {"i2c.stuck_windows", "sensor_bus_i2c_stuck_transfers", !f_.i2c.stuck_windows_s.empty()},
                 {"i2c.clock_stretch_windows", "sensor_bus_i2c_stretched_transfers",
                  !f_.i2c.clock_stretch_windows_s.empty()},
             }) {}

bool BusFaultInjector::draw(std::mt19937_64& rng, double p) {
  if (p <= 0) return false;
  return std::bernoulli_distribution(std::min(1.0, p))(rng);
}

void BusFaultInjector::outage(TimeUs at_us) {
  if (first_outage_s_ < 0) first_outage_s_ = window_seconds(at_us);
}

BusFaultInjector::TimeUs BusFaultInjector::frame_time_us(const protocols::CanFrame& frame) {
  const uint64_t bits = (frame.extended ? kExtFrameOverheadBits : kStdFrameOverheadBits) + 8ull * frame.dlc;
  return (bits * 1'000'000ull + kBitrate_bps - 1) / kBitrate_bps;
}

bool BusFaultInjector::beats(uint32_t babbler_id, const protocols::CanFrame& frame) {
  // Arbitration runs over the 11 base bits first; on a tie the standard
  // frame wins (its RTR bit against the extended frame's recessive SRR).
  if (!frame.extended) return babbler_id < frame.id;
  return babbler_id <= (frame.id >> 18);
}

BusFaultInjector::Fate BusFaultInjector::frame(const protocols::CanFrame& fr, TimeUs at_us, bool response) {
  Fate fate;
  const double t_s = window_seconds(at_us);
  if (in_windows(f_.bus_off_windows_s, t_s)) {
    tally_.strike(bus_off);
    outage(at_us);
    fate.lost = true;
    return fate;
  }
  const auto& b = f_.babbling;
  if (b.any() && in_windows(b.windows_s, t_s) && beats(b.id, fr)) {
    // The share of the bus its frames take; at 1 or more it never lets go.
    protocols::CanFrame babble;
    babble.extended = false;
    babble.id = b.id;
    babble.dlc = 8;
    const double busy = b.rate_hz * window_seconds(frame_time_us(babble));
    if (busy >= 1.0) {
      tally_.strike(babbling);
      ++babble_blocked_;
      outage(at_us);
      fate.lost = true;
      return fate;
    }
    if (draw(babble_rng_, busy)) {
      tally_.strike(babbling);
      fate.delay_us += frame_time_us(babble);  // one babble frame goes first
    }
  }
  if (draw(loss_rng_, f_.frame_loss_rate)) {
    tally_.strike(loss);
    fate.lost = true;
    return fate;
  }
  if (draw(corruption_rng_, f_.corruption_rate)) {
    tally_.strike(corruption);
    int tries = 0;
    do {
      fate.delay_us += frame_time_us(fr) + (kErrorFrameBits * 1'000'000ull + kBitrate_bps - 1) / kBitrate_bps;
      ++retransmissions_;
    } while (++tries < kMaxRetransmissions && draw(corruption_rng_, f_.corruption_rate));
  }
  protocols::SensorCanId id;
  if (response && protocols::parse_sensor_can_id(fr, id) && id.segment == 0 &&
      draw(delay_rng_, f_.frame_delay_rate)) {
    tally_.strike(delay);
    fate.delay_us += static_cast<TimeUs>(f_.frame_delay_us);
  }
  return fate;
}

BusFaultInjector::Fate BusFaultInjector::request_frame(const protocols::CanFrame& f, TimeUs at_us) {
  return frame(f, at_us, false);
}

BusFaultInjector::Fate BusFaultInjector::response_frame(const protocols::CanFrame& f, TimeUs at_us) {
  return frame(f, at_us, true);
}

rig::sensor_bus::DeviceFault BusFaultInjector::fault_for(const protocols::SensorRequest& q, TimeUs now_us) {
  rig::sensor_bus::DeviceFault out;
  const auto& i = f_.i2c;
  if (q.op != protocols::SensorOp::i2c_transfer || (i.address != 0 && q.address != i.address)) return out;
  const double t_s = window_seconds(now_us);
  if (in_windows(i.stuck_windows_s, t_s)) {
    tally_.strike(i2c_stuck);
    outage(now_us);
    out.stuck = true;
  } else if (draw(nack_rng_, i.nack_rate)) {
    tally_.strike(i2c_nack);
    out.nack_address = true;
  } else if (in_windows(i.clock_stretch_windows_s, t_s)) {
    tally_.strike(i2c_stretch);
    out.response_delay_us = static_cast<uint64_t>(i.clock_stretch_us);
  }
  return out;
}

std::vector<std::pair<std::string, uint64_t>> BusFaultInjector::counters() const {
  auto out = tally_.counters();
  if (tally_.configured(corruption)) out.emplace_back("sensor_bus_retransmissions", retransmissions_);
  if (tally_.configured(babbling)) out.emplace_back("sensor_bus_babble_blocked_frames", babble_blocked_);
  return out;
}

}  // namespace rig::trial
