#include "emulators/ranger/srf02_emulator.hpp"

#include <algorithm>
#include <cmath>

namespace emulators::ranger {

void Srf02Emulator::finish_ranging() {
  ranging_ = false;
  ++rangings_;
  if (faults_.frozen_data && rangings_ > 1) return;
  std::normal_distribution<double> noise(0.0, params_.noise_sd_m);
  double r = range_m_ + noise(rng_);
  if (range_m_ > params_.max_range_m) {
    result_ = 0;  // no echo
    return;
  }
  r = std::max(r, params_.min_range_m);
  double value = 0.0;
  switch (pending_) {
    case Srf02Command::range_inch: value = r / 0.0254; break;
    case Srf02Command::range_cm: value = r * 100.0; break;
    case Srf02Command::range_us: value = 2.0 * r / params_.speed_of_sound_mps * 1e6; break;
  }
  result_ = static_cast<uint16_t>(std::clamp(std::round(value), 0.0, 65535.0));
}

uint8_t Srf02Emulator::read_register(uint8_t reg) const {
  const auto min_cm = static_cast<uint16_t>(std::round(params_.min_range_m * 100.0));
  switch (reg) {
    case 0: return params_.software_revision;
    case 1: return faults_.wrong_identity ? 0x00 : 0x80;
    case 2: return static_cast<uint8_t>(result_ >> 8);
    case 3: return static_cast<uint8_t>(result_ & 0xFF);
    case 4: return static_cast<uint8_t>(min_cm >> 8);
    case 5: return static_cast<uint8_t>(min_cm & 0xFF);
    default: return 0;
  }
}

bus::Reply Srf02Emulator::transfer(bus::TimeUs now_us, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                                   size_t n_rx) {
  if (faults_.bus_stuck) return bus::Reply::stuck;
  if (ranging_ && now_us >= ranging_done_us_) finish_ranging();
  if (faults_.no_answer || ranging_) return bus::Reply::nack_address;
  if (n_tx > 0) pointer_ = tx[0];
  if (n_tx > 1 && pointer_ == 0) {
    const uint8_t cmd = tx[1];
    if (cmd >= 0x50 && cmd <= 0x52) {
      pending_ = static_cast<Srf02Command>(cmd);
      ranging_ = true;
      ranging_done_us_ = now_us + params_.ranging_time_us;
    } else {
      return bus::Reply::nack_data;  // commands not modelled (fake ranging, address change)
    }
  }
  for (size_t i = 0; i < n_rx; ++i) rx[i] = read_register(static_cast<uint8_t>(pointer_ + i));
  pointer_ = static_cast<uint8_t>(pointer_ + n_rx);
  return bus::Reply::ack;
}

}  // namespace emulators::ranger
