#pragma once
// The master's side of the sensor bus on a board's own CAN controller: one
// transaction at a time, the request's frames into the TX mailboxes, then
// the response frames from the RX FIFO until the response is complete or the
// deadline passes. The wire format is the host port's (protocols/
// sensor_bus.hpp), so the rig's sensor-bus server answers either. Unlike the
// host port (hal/host/src/sensor_bus_master.cpp, which waits on sockets and
// advances a lockstep clock by the modelled bus time), time here is the
// board's own clock: the transaction takes as long as its frames take on
// the wire, and the wait is a bounded poll.
#include <cstddef>
#include <cstdint>

#include "hal/can.hpp"
#include "hal/clock.hpp"
#include "protocols/sensor_bus.hpp"

namespace hal::sensor_bus_can {

struct CanSensorBusStats {
  uint32_t transactions = 0;
  uint32_t timeouts = 0;        // no complete response by the deadline
  uint32_t send_timeouts = 0;   // no free TX mailbox by the deadline (part of timeouts)
  uint32_t send_errors = 0;     // the controller refused a frame (not started, bad frame)
  uint32_t foreign_frames = 0;  // received frames that are not this node's responses
  uint32_t rejected_frames = 0; // response frames the assembler refused (bad, stale, duplicate)
};

class CanSensorBus {
 public:
  // bitrate_bps: the bus's bit rate, for the frames' wire time in the
  // deadline. latency_us: what the far side may add on top of the wire
  // time (a USB-CAN adapter moves frames in 1 ms USB frames each way).
  CanSensorBus(hal::CanBus& can, hal::Clock& clock, uint8_t node, uint32_t bitrate_bps, uint32_t latency_us);

  // One request/response. timeout_us bounds the device's part (as an I2C
  // driver's timeout does on a local bus); the deadline adds the wire time
  // of the request's and the response's frames and the latency allowance.
  // rx gets rx_len bytes when the reply is ack.
  protocols::BusReply transact(protocols::SensorOp op, protocols::SensorBusId bus, uint8_t address,
                               const uint8_t* tx, size_t n_tx, uint8_t* rx, size_t n_rx, uint32_t timeout_us);

  // A frame that is not a transaction (a motor report) into a TX mailbox,
  // without waiting: false when every mailbox is busy or the controller
  // refused it (counted as a send error).
  bool post(const protocols::CanFrame& frame);

  // Worst-case wire time of n frames of dlc 8, extended ids (67 + 64 bits
  // each, stuff bits not counted, as the emulator's bxCAN model counts).
  uint32_t frames_wire_us(size_t n_frames) const;

  const CanSensorBusStats& stats() const { return stats_; }
  hal::Clock& clock() { return clock_; }
  uint8_t node() const { return node_; }

 private:
  hal::CanBus& can_;
  hal::Clock& clock_;
  uint8_t node_;
  uint32_t bitrate_bps_;
  uint32_t latency_us_;
  uint8_t next_txn_ = 0;
  protocols::SensorResponseAssembler assembler_;
  CanSensorBusStats stats_{};
};

hal::Status to_status(protocols::BusReply r);

}  // namespace hal::sensor_bus_can
