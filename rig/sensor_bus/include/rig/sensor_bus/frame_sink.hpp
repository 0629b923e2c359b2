#pragma once
// Where the server's response frames go: the transport (rig/process: the
// rig-internal bus or a SocketCAN socket) implements this. at_us is the
// simulated time the frame is due at the node: the request's bus time, or
// later when a delay is injected (in lockstep the transport tells the port
// so: protocols::lockstep::BusReplyDue).
#include <cstdint>
#include <vector>

#include "protocols/can_frame.hpp"

namespace rig::sensor_bus {

using TimeUs = uint64_t;  // simulated time, as protocols/lockstep.hpp

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void send(const protocols::CanFrame& frame, TimeUs at_us) = 0;
  // The request (node, txn) seen at now_us will get no response at all (a
  // silent device): a lockstep transport answers BusReplyDue{kBusReplyNever}
  // so the master times out in simulated time, not after its wall bound.
  virtual void no_response(uint8_t node, uint8_t txn, TimeUs now_us) {
    (void)node;
    (void)txn;
    (void)now_us;
  }
};

// Collects frames in order (tests, and transports that drain after each call).
class FrameQueue final : public FrameSink {
 public:
  struct Timed {
    protocols::CanFrame frame;
    TimeUs at_us;
  };
  struct Unanswered {
    uint8_t node;
    uint8_t txn;
    TimeUs at_us;
  };
  void send(const protocols::CanFrame& frame, TimeUs at_us) override { frames.push_back({frame, at_us}); }
  void no_response(uint8_t node, uint8_t txn, TimeUs now_us) override {
    unanswered.push_back({node, txn, now_us});
  }
  std::vector<Timed> frames;
  std::vector<Unanswered> unanswered;
};

}  // namespace rig::sensor_bus
