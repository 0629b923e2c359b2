#include "rig/board/i2c_target_devices.hpp"

#include "emulators/stm32f4/sim_clock.hpp"

namespace rig::board {

using emulators::bus::Reply;

bool I2cTargetDevices::attach_serve(uint8_t address7, Serve serve) {
  for (const Slot& s : slots_)
    if (s.address7 == address7) return false;
  slots_.push_back(Slot{address7, std::move(serve)});
  open_ = nullptr;  // slots_ may have moved
  return true;
}

bool I2cTargetDevices::address(uint8_t addr7, bool read, uint64_t t_ps) {
  // A repeated START to the same device for reading continues the
  // transaction (register pointer written, then read); anything else ends
  // the open one first.
  if (open_ != nullptr && !(read && !reading_ && open_->address7 == addr7)) commit();
  if (open_ == nullptr) {
    Slot* slot = nullptr;
    for (Slot& s : slots_)
      if (s.address7 == addr7) slot = &s;
    if (slot == nullptr) return false;
    const emulators::bus::TimeUs now_us = t_ps / emulators::stm32f4::kPsPerUs;
    const Reply r = slot->serve(false, now_us, nullptr, 0, nullptr, 0);
    if (r == Reply::stuck) ++stuck_replies_;
    // nack_data to the address alone: the device answered its address and
    // refuses only a transaction that has no bytes yet (the OV7670 takes one
    // register per transaction), so the address is ACKed.
    if (r != Reply::ack && r != Reply::nack_data) return false;
    open_ = slot;
    start_us_ = now_us;
    tx_.clear();
    rx_.clear();
  }
  reading_ = read;
  return true;
}

bool I2cTargetDevices::write(uint8_t byte, uint64_t) {
  if (open_ == nullptr || reading_) return false;
  tx_.push_back(byte);
  const Reply r = open_->serve(false, start_us_, tx_.data(), tx_.size(), nullptr, 0);
  if (r == Reply::stuck) ++stuck_replies_;
  if (r == Reply::ack) return true;
  tx_.pop_back();  // the device refused it: not part of the transaction
  return false;
}

uint8_t I2cTargetDevices::read(uint64_t) {
  if (open_ == nullptr || !reading_) return 0xFF;  // nobody drives SDA: the pull-up
  scratch_.assign(rx_.size() + 1, 0xFF);
  const Reply r = open_->serve(false, start_us_, tx_.data(), tx_.size(), scratch_.data(), scratch_.size());
  if (r == Reply::stuck) ++stuck_replies_;
  const uint8_t byte = r == Reply::ack ? scratch_.back() : 0xFF;
  rx_.push_back(byte);
  return byte;
}

void I2cTargetDevices::read_acked(bool, uint64_t) {
  // The master's NACK of the last byte is followed by its STOP or a
  // repeated START, where the transaction is committed.
}

void I2cTargetDevices::stop(uint64_t) {
  if (open_ != nullptr) commit();
}

void I2cTargetDevices::commit() {
  scratch_.assign(rx_.size(), 0);
  const Reply r = open_->serve(true, start_us_, tx_.data(), tx_.size(), scratch_.data(), scratch_.size());
  ++transactions_;
  if (r != Reply::ack || scratch_ != rx_) ++mismatches_;
  open_ = nullptr;
  reading_ = false;
}

}  // namespace rig::board
