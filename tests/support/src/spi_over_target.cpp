#include "test_support/spi_over_target.hpp"

#include <vector>

namespace test_support {

hal::Status SpiOverTargets::transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) {
  if (cs >= kMaxCs) return hal::Status::bad_arg;
  std::vector<uint8_t> tx_buf(n, 0), rx_buf(n, 0xFF);  // no device: MISO floats high
  if (tx != nullptr) tx_buf.assign(tx, tx + n);
  hal::Status status = hal::Status::ok;
  if (targets_[cs] != nullptr) {
    const auto reply = targets_[cs]->transfer(clock_.now_us(), tx_buf.data(), rx_buf.data(), n);
    if (reply == emulators::bus::Reply::stuck) status = hal::Status::timeout;
  }
  if (rx != nullptr) for (size_t i = 0; i < n; ++i) rx[i] = rx_buf[i];
  return status;
}

void WiredGpio::wire_output(hal::Pin pin, emulators::bus::SpiTarget& target, uint8_t target_pin) {
  wires_.at(static_cast<size_t>(pin)) = Wire{&target, target_pin, false};
}

void WiredGpio::wire_input(hal::Pin pin, emulators::bus::SpiTarget& target, uint8_t target_pin) {
  wires_.at(static_cast<size_t>(pin)) = Wire{&target, target_pin, true};
}

void WiredGpio::write(hal::Pin pin, bool high) {
  const auto i = static_cast<size_t>(pin);
  if (i >= kPins) return;
  latch_[i] = high;
  const Wire& w = wires_[i];
  if (w.target != nullptr && !w.is_input) w.target->set_input_pin(w.target_pin, high, clock_.now_us());
}

bool WiredGpio::read(hal::Pin pin) const {
  const auto i = static_cast<size_t>(pin);
  if (i >= kPins) return false;
  const Wire& w = wires_[i];
  if (w.target != nullptr && w.is_input) return w.target->output_pin(w.target_pin);
  return latch_[i];
}

}  // namespace test_support
