#pragma once
// A minimal sensor-bus server for the process tests: frames in ->
// emulators::bus::I2cBus with one register target -> frames out, with the
// two injected faults the port must handle (a late reply, no reply).
#include <cstdint>
#include <vector>

#include "emulators/bus/i2c_bus.hpp"
#include "protocols/lockstep.hpp"
#include "protocols/sensor_bus.hpp"
#include "rig/process/firmware_process.hpp"

namespace rig::process::testing {

namespace rp = rig::process;
namespace ls = protocols::lockstep;

// An MPU6050-like register file at 0x68: WHO_AM_I (0x75) reads 0x68; writes land in regs.
class RegisterTarget final : public emulators::bus::I2cTarget {
 public:
  uint8_t address7() const override { return 0x68; }
  emulators::bus::Reply transfer(emulators::bus::TimeUs now_us, const uint8_t* tx, size_t n_tx,
                                 uint8_t* rx, size_t n_rx) override {
    last_time_us = now_us;
    if (n_tx == 0) return emulators::bus::Reply::nack_data;
    uint8_t reg = tx[0];
    for (size_t i = 1; i < n_tx; ++i) regs[reg++] = tx[i];
    for (size_t i = 0; i < n_rx; ++i) rx[i] = regs[reg++];
    return emulators::bus::Reply::ack;
  }
  uint8_t regs[256] = {};
  uint64_t last_time_us = 0;
  RegisterTarget() { regs[0x75] = 0x68; }
};

struct SensorServer {
  emulators::bus::I2cBus bus;
  RegisterTarget target;
  protocols::SensorRequestAssembler assembler{1};
  std::vector<uint64_t> request_times_us;
  SensorServer() { bus.attach(target); }

  struct PinWrite {
    uint8_t pin;
    uint8_t level;
    uint64_t time_us;
  };
  std::vector<PinWrite> pin_writes;
  uint8_t pins[8] = {};
  uint64_t delay_us = 0;  // injected: the reply is complete this much later
  bool silent = false;    // injected: no reply at all

  void operator()(uint8_t, uint64_t now_us, const protocols::CanFrame& in, rp::BusReplies& replies) {
    if (!assembler.push(in)) return;
    const protocols::SensorRequest& req = assembler.request();
    request_times_us.push_back(now_us);
    if (silent) {
      replies.due_us = ls::kBusReplyNever;
      return;
    }
    if (delay_us > 0) replies.due_us = now_us + delay_us;
    protocols::SensorResponse resp;
    resp.node = req.node;
    resp.txn = req.txn;
    resp.op = req.op;
    resp.bus = req.bus;
    resp.address = req.address;
    emulators::bus::Reply reply = emulators::bus::Reply::ack;
    if (req.op == protocols::SensorOp::gpio_write) {
      pin_writes.push_back({req.address, req.tx[0], now_us});
      pins[req.address & 7] = req.tx[0];
    } else if (req.op == protocols::SensorOp::gpio_read) {
      resp.rx[0] = pins[req.address & 7];
    } else {
      reply = bus.transfer(now_us, req.address, req.tx, req.tx_len, resp.rx, req.rx_len);
    }
    resp.status = static_cast<protocols::BusReply>(reply);
    resp.rx_len = reply == emulators::bus::Reply::ack ? req.rx_len : 0;
    protocols::CanFrame frames[protocols::kSensorMaxFrames];
    const size_t n = protocols::encode_sensor_response(resp, frames, protocols::kSensorMaxFrames);
    replies.frames.assign(frames, frames + n);
  }
};

}  // namespace rig::process::testing
