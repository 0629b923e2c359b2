#include "test_support/i2c_over_bus.hpp"

namespace test_support {

hal::Status I2cOverBus::transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                                 size_t n_rx, uint32_t timeout_us) {
  if ((n_tx > 0 && tx == nullptr) || (n_rx > 0 && rx == nullptr) || addr7 > 0x7F)
    return hal::Status::bad_arg;
  ++transactions_;
  using emulators::bus::Reply;
  switch (bus_.transfer(clock_.now_us(), addr7, tx, n_tx, rx, n_rx)) {
    case Reply::ack: return hal::Status::ok;
    case Reply::nack_address:
    case Reply::nack_data: return hal::Status::nack;
    case Reply::stuck:
      clock_.advance_us(timeout_us);
      return hal::Status::timeout;
  }
  return hal::Status::error;
}

}  // namespace test_support
