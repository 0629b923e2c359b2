#pragma once
// Where the server's response frames go: the transport (rig/process: the
// rig-internal bus or a SocketCAN socket) implements this. at_us is the
// simulated time the frame is due at the node (the request's bus time plus
// any injected delay); a transport in lockstep counts it into the grant of
// the quantum that contains at_us.
#include <cstdint>
#include <vector>

#include "protocols/can_frame.hpp"

namespace rig::sensor_bus {

using TimeUs = uint64_t;  // simulated time, as protocols/lockstep.hpp

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void send(const protocols::CanFrame& frame, TimeUs at_us) = 0;
};

// Collects frames in order (tests, and transports that drain after each call).
class FrameQueue final : public FrameSink {
 public:
  struct Timed {
    protocols::CanFrame frame;
    TimeUs at_us;
  };
  void send(const protocols::CanFrame& frame, TimeUs at_us) override { frames.push_back({frame, at_us}); }
  std::vector<Timed> frames;
};

}  // namespace rig::sensor_bus
