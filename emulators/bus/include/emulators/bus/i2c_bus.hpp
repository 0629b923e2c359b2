#pragma once
// Routes I2C transactions by 7-bit address to the targets attached to one bus,
// as wires would: no target at an address is a NACK of the address byte.
#include <array>
#include <cstddef>

#include "emulators/bus/targets.hpp"

namespace emulators::bus {

class I2cBus {
 public:
  static constexpr size_t kMaxTargets = 8;

  // False if the bus is full or another target already answers that address.
  bool attach(I2cTarget& target) {
    if (count_ == kMaxTargets || find(target.address7()) != nullptr) return false;
    targets_[count_++] = &target;
    return true;
  }

  Reply transfer(TimeUs now_us, uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                 size_t n_rx) {
    I2cTarget* target = find(addr7);
    if (target == nullptr) return Reply::nack_address;
    return target->transfer(now_us, tx, n_tx, rx, n_rx);
  }

  I2cTarget* find(uint8_t addr7) const {
    for (size_t i = 0; i < count_; ++i)
      if (targets_[i]->address7() == addr7) return targets_[i];
    return nullptr;
  }

 private:
  std::array<I2cTarget*, kMaxTargets> targets_{};
  size_t count_ = 0;
};

}  // namespace emulators::bus
