#pragma once
// Small register-level targets for the server's tests, and a node that
// talks to the server as a firmware's host port would (encoder + response
// assembler from protocols/sensor_bus.hpp).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "emulators/bus/targets.hpp"
#include "protocols/sensor_bus.hpp"
#include "rig/sensor_bus/sensor_bus_server.hpp"

namespace rig::sensor_bus::testing {

// A register file with an auto-incrementing pointer (as the MPU6050's).
class RegisterTarget final : public emulators::bus::I2cTarget {
 public:
  explicit RegisterTarget(uint8_t address7) : address_(address7) {
    for (size_t i = 0; i < regs.size(); ++i) regs[i] = static_cast<uint8_t>(0xA0 ^ i);
  }
  uint8_t address7() const override { return address_; }
  emulators::bus::Reply transfer(emulators::bus::TimeUs now_us, const uint8_t* tx, size_t n_tx,
                                 uint8_t* rx, size_t n_rx) override {
    ++calls;
    last_time_us = now_us;
    if (n_tx > 0) pointer = tx[0];
    for (size_t i = 1; i < n_tx; ++i) regs[pointer++] = tx[i];
    for (size_t i = 0; i < n_rx; ++i) rx[i] = regs[pointer++];
    return emulators::bus::Reply::ack;
  }
  std::array<uint8_t, 256> regs{};
  uint8_t pointer = 0;
  int calls = 0;
  emulators::bus::TimeUs last_time_us = 0;

 private:
  uint8_t address_;
};

// Full duplex: answers each byte with the previous one received (a shift
// register), records everything, has an input pin and an output pin.
class ShiftTarget final : public emulators::bus::SpiTarget {
 public:
  emulators::bus::Reply transfer(emulators::bus::TimeUs, const uint8_t* tx, uint8_t* rx,
                                 size_t n) override {
    ++calls;
    for (size_t i = 0; i < n; ++i) {
      rx[i] = last;
      last = tx[i];
      received.push_back(tx[i]);
    }
    return emulators::bus::Reply::ack;
  }
  void set_input_pin(uint8_t pin, bool high, emulators::bus::TimeUs) override {
    if (pin == 0) ce = high;
  }
  bool output_pin(uint8_t pin) const override { return pin == 1 && irq; }
  uint8_t last = 0x0E;
  std::vector<uint8_t> received;
  int calls = 0;
  bool ce = false;
  bool irq = false;
};

// Sends one request through the server as frames and assembles the answer.
inline std::optional<protocols::SensorResponse> transact(SensorBusServer& server, FrameQueue& bus,
                                                         const protocols::SensorRequest& q,
                                                         TimeUs now_us) {
  protocols::CanFrame frames[protocols::kSensorMaxFrames];
  const size_t n = protocols::encode_sensor_request(q, frames, protocols::kSensorMaxFrames);
  if (n == 0) return std::nullopt;
  bus.frames.clear();
  for (size_t i = 0; i < n; ++i) server.receive(frames[i], now_us);
  protocols::SensorResponseAssembler node(q.node);
  node.expect(q);
  for (const FrameQueue::Timed& t : bus.frames)
    if (node.push(t.frame)) return node.response();
  return std::nullopt;
}

inline protocols::SensorRequest i2c_read(uint8_t txn, uint8_t address, uint8_t reg, uint8_t n) {
  protocols::SensorRequest q;
  q.node = protocols::sensor_node::flight_controller;
  q.txn = txn;
  q.op = protocols::SensorOp::i2c_transfer;
  q.bus = protocols::SensorBusId::i2c1;
  q.address = address;
  q.tx_len = 1;
  q.tx[0] = reg;
  q.rx_len = n;
  return q;
}

}  // namespace rig::sensor_bus::testing
