#pragma once
// A CAN controller (bxCAN on the board; SocketCAN or the rig-internal bus on
// the host). Non-blocking: send() queues in a TX mailbox, receive() pops the
// RX FIFO.
#include "hal/status.hpp"
#include "protocols/can_frame.hpp"

namespace hal {

using protocols::CanFrame;

struct CanStats {
  uint32_t tx_frames = 0;
  uint32_t rx_frames = 0;
  uint32_t rx_overruns = 0;
  uint32_t bus_errors = 0;
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  virtual Status send(const CanFrame& frame) = 0;
  virtual bool receive(CanFrame& out) = 0;
  virtual CanStats stats() const = 0;
};

}  // namespace hal
