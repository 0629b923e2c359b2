#include "host_gpio.hpp"

#include <algorithm>

#include "sensor_bus_master.hpp"

namespace hal::host {

namespace ls = protocols::lockstep;

void HostGpio::write(Pin pin, bool high) {
  const auto i = static_cast<size_t>(pin);
  if (i >= kPins) {
    ++faults_;
    return;
  }
  if (out_level_[i] != high) output_edges_.push_back({static_cast<uint8_t>(i), high, clock_.now_us()});
  out_level_[i] = high;
  if (bus_ != nullptr) {
    const uint8_t level = high ? 1 : 0;
    TimeUs due = 0;
    if (bus_->transact(protocols::SensorOp::gpio_write, protocols::SensorBusId::gpio,
                       static_cast<uint8_t>(i), &level, 1, nullptr, 0, due) != protocols::BusReply::ack)
      ++faults_;
  }
}

bool HostGpio::read(Pin pin) const {
  const auto i = static_cast<size_t>(pin);
  if (i >= kPins) {
    ++faults_;
    return false;
  }
  if (bus_ != nullptr) {
    uint8_t level = 0;
    TimeUs due = 0;
    if (bus_->transact(protocols::SensorOp::gpio_read, protocols::SensorBusId::gpio,
                       static_cast<uint8_t>(i), nullptr, 0, &level, 1, due) != protocols::BusReply::ack) {
      ++faults_;
      return out_level_[i];
    }
    return level != 0;
  }
  if (!is_input_[i]) return out_level_[i];
  const TimeUs now = clock_.now_us();
  auto it = pending_inputs_.begin();
  while (it != pending_inputs_.end() && it->time_us <= now) {
    in_level_[it->pin] = it->high;
    ++it;
  }
  pending_inputs_.erase(pending_inputs_.begin(), it);
  return in_level_[i];
}

bool HostGpio::on_grant(const ls::Grant& grant, std::string& error) {
  for (size_t k = 0; k < grant.n_pin_events; ++k) {
    const ls::PinEvent& e = grant.pin_events[k];
    if (e.pin >= kPins) {
      error = "pin edge " + std::to_string(k) + " names pin " + std::to_string(e.pin) +
              " (this port has " + std::to_string(kPins) + ")";
      return false;
    }
    is_input_[e.pin] = true;
    pending_inputs_.push_back(e);
  }
  std::stable_sort(pending_inputs_.begin(), pending_inputs_.end(),
                   [](const ls::PinEvent& a, const ls::PinEvent& b) { return a.time_us < b.time_us; });
  return true;
}

void HostGpio::on_flush(TimeUs now_us, ls::Done* done) {
  (void)now_us;
  if (done == nullptr) {
    output_edges_.clear();
    return;
  }
  for (const ls::PinEvent& e : output_edges_) {
    if (done->n_pin_events == ls::kMaxPinEvents) {
      done->flags |= ls::kDonePinOverflow;
      break;
    }
    done->pin_events[done->n_pin_events++] = e;
  }
  output_edges_.clear();
}

}  // namespace hal::host
