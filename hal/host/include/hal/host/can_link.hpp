#pragma once
// Where a host CAN controller's frames go: a SocketCAN interface or the
// rig-internal bus. Both carry the same protocols::CanFrame. The rig's end
// of a bus (rig/process) uses the same links.
#include <cstdint>
#include <memory>
#include <string>

#include "protocols/can_frame.hpp"

namespace hal::host {

enum class LinkRecv : uint8_t { frame, timeout, closed, rejected };

class CanLink {
 public:
  virtual ~CanLink() = default;
  // False when the frame could not be queued on the bus.
  virtual bool send(const protocols::CanFrame& f) = 0;
  // Waits at most timeout_ms of wall time (0: poll). `rejected`: something
  // arrived that is not a data frame (error frame, malformed record).
  virtual LinkRecv receive(protocols::CanFrame& out, int timeout_ms) = 0;
  // The descriptor to poll for readability (the rig multiplexes many links).
  virtual int poll_fd() const = 0;
};

// SocketCAN raw socket bound to `interface`; nullptr with error naming the
// interface (missing interface, no SocketCAN in this kernel).
std::unique_ptr<CanLink> open_socketcan(const std::string& interface, std::string& error);
// The rig-internal bus on an inherited SOCK_SEQPACKET socket carrying one
// 16-byte protocols/can_record.hpp record per packet. owns_fd: close it with
// the link (the rig's end); an inherited fd in a firmware process is not.
std::unique_ptr<CanLink> open_fd_can(int fd, std::string& error, bool owns_fd = false);

}  // namespace hal::host
