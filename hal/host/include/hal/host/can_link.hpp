#pragma once
// Where a host CAN controller's frames go: a SocketCAN interface or the
// rig-internal bus. Both carry the same protocols::CanFrame. The rig's end
// of a bus (rig/process) uses the same links.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "hal/host/channel.hpp"
#include "protocols/can_frame.hpp"

namespace hal::host {

enum class LinkRecv : uint8_t { frame, timeout, closed, rejected };

// One packet of the rig-internal bus (docs/lockstep.md, "The rig-internal
// bus"): the frames of one sensor-bus request with its simulated start, or
// the rig's response frames with their due time, travel as one socket
// message each way, so a transaction costs one send and one receive per
// side instead of a system call per frame plus BusTime/BusReply messages on
// the lockstep socket.
struct BusPacket {
  enum class Kind : uint8_t {
    frames = 0,    // plain CAN frames (the firmware's own traffic, deliver_can)
    request = 1,   // a sensor-bus request; time_us = its simulated start (BusTime)
    response = 2,  // the rig's answer; time_us = due (0: at the bus time,
                   // protocols::lockstep::kBusReplyNever: never, count 0)
  };
  static constexpr size_t kMaxFrames = 16;
  Kind kind = Kind::frames;
  uint8_t count = 0;
  uint64_t time_us = 0;
  protocols::CanFrame frames[kMaxFrames];
};
// Bytes on the wire: a 16-byte header {kind, count, 6 zero bytes, time_us
// little-endian} and count 16-byte protocols/can_record.hpp records.
constexpr size_t kBusPacketHeaderBytes = 16;
constexpr size_t kBusPacketMaxBytes = kBusPacketHeaderBytes + 16 * BusPacket::kMaxFrames;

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
  // The rig-internal bus's channel (rings: readiness without a system call);
  // nullptr for SocketCAN.
  virtual Channel* channel() { return nullptr; }

  // Whole packets: only the rig-internal bus carries them (SocketCAN frames
  // go one by one, with BusTime/BusReply on the lockstep socket).
  virtual bool carries_packets() const { return false; }
  virtual bool send_packet(const BusPacket& p) {
    (void)p;
    return false;
  }
  // The next packet (frames left over from one receive() started on come
  // first, as a `frames` packet); timeout_ms as for receive(), < 0 forever.
  virtual LinkRecv receive_packet(BusPacket& out, int timeout_ms) {
    (void)out;
    (void)timeout_ms;
    return LinkRecv::closed;
  }
};

// SocketCAN raw socket bound to `interface`; nullptr with error naming the
// interface (missing interface, no SocketCAN in this kernel).
std::unique_ptr<CanLink> open_socketcan(const std::string& interface, std::string& error);
// The rig-internal bus on an inherited SOCK_SEQPACKET socket carrying
// BusPacket messages, through `rings` when given (channel.hpp; rig_side says
// which end this is). owns_fd: close it with the link (the rig's end); an
// inherited fd in a firmware process is not.
std::unique_ptr<CanLink> open_fd_can(int fd, std::string& error, bool owns_fd = false,
                                     ChannelRings* rings = nullptr, bool rig_side = false);

}  // namespace hal::host
