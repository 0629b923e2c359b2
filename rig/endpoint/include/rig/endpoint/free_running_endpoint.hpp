#pragma once
// A firmware that runs on its own clock (lgmd-rig run --realtime): nothing
// is granted and nothing is waited for. The rig writes USART bytes to it
// when the link model says they arrive, reads what it sends as it comes,
// serves its sensor-bus requests as they come and takes its motor outputs
// (motor reports, protocols/sensor_bus.hpp) as they come, all stamped with the rig's
// wall-clock time. A host firmware in the HAL's free-running mode is one
// implementation (rig/process FreeRunningProcess); a real board on a tty is
// another: to the rig both are bytes on a line that arrive when they arrive.
#include <poll.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "protocols/sensor_bus.hpp"
#include "rig/endpoint/firmware_endpoint.hpp"

namespace rig::endpoint {

// What one service() call took from the endpoint.
struct FreeRunOutput {
  std::array<std::vector<uint8_t>, 6> rx;      // bytes it sent on each USART (index usart-1)
  std::vector<protocols::MotorReport> motors;  // motor reports, in arrival order
  void clear() {
    for (auto& r : rx) r.clear();
    motors.clear();
  }
};

class FreeRunningEndpoint {
 public:
  virtual ~FreeRunningEndpoint() = default;

  virtual const std::string& name() const = 0;
  // For the verdict: "host" (a host build, free-running) or "device".
  virtual const char* kind() const = 0;
  virtual bool alive() const = 0;
  virtual double cpu_s() const = 0;
  virtual const std::string& stderr_text() = 0;
  // Sensor-bus requests (a device endpoint has none: its sensors are its own).
  virtual void set_bus_handler(BusHandler handler) = 0;

  // Bytes arriving at its USART now (written at once; bounded wall wait).
  virtual bool write_usart(uint8_t usart, const uint8_t* data, size_t n, std::string& error) = 0;
  // What to poll, and the work when woken: fds starts at this endpoint's
  // first entry (nullptr: poll nothing, only check whether it still runs).
  // now_us is the rig's time, given to the bus handler.
  virtual void poll_fds(std::vector<pollfd>& out) const = 0;
  virtual void service(const pollfd* fds, TimeUs now_us, FreeRunOutput& out) = 0;
  // Non-empty once it ended or failed (exited, crashed, hung up), naming it.
  virtual const std::string& failure() const = 0;
  // Ends it (bounded; requests it makes meanwhile are served at now_us):
  // outcome exited with its status, or crashed/hung.
  virtual QuantumResult shutdown(TimeUs now_us) = 0;
};

}  // namespace rig::endpoint
