// The rig-internal CAN bus: BusPacket messages (a 16-byte header and up to
// 16 protocols/can_record.hpp records) on a Channel (an inherited
// SOCK_SEQPACKET socket, with rings when the rig gives them).
#include <cstring>

#include "hal/host/can_link.hpp"
#include "protocols/can_record.hpp"
#include "seqpacket_io.hpp"
#include "tty_io.hpp"

namespace hal::host {
namespace {

static_assert(kBusPacketHeaderBytes == protocols::kCanRecordBytes);

size_t encode_packet(const BusPacket& p, uint8_t* out) {
  if (p.count > BusPacket::kMaxFrames) return 0;
  std::memset(out, 0, kBusPacketHeaderBytes);
  out[0] = static_cast<uint8_t>(p.kind);
  out[1] = p.count;
  for (int i = 0; i < 8; ++i) out[8 + i] = static_cast<uint8_t>(p.time_us >> (8 * i));
  size_t at = kBusPacketHeaderBytes;
  for (size_t i = 0; i < p.count; ++i) {
    if (protocols::encode_can_record(p.frames[i], out + at, protocols::kCanRecordBytes) !=
        protocols::kCanRecordBytes)
      return 0;
    at += protocols::kCanRecordBytes;
  }
  return at;
}

// False for anything that is not a well-formed packet (the whole packet is
// refused: both ends are this code, so a bad one is a bug, not line noise).
bool decode_packet(const uint8_t* in, size_t n, BusPacket& out) {
  if (n < kBusPacketHeaderBytes || in[0] > static_cast<uint8_t>(BusPacket::Kind::response))
    return false;
  for (size_t i = 2; i < 8; ++i)
    if (in[i] != 0) return false;
  out.kind = static_cast<BusPacket::Kind>(in[0]);
  out.count = in[1];
  if (out.count > BusPacket::kMaxFrames ||
      n != kBusPacketHeaderBytes + protocols::kCanRecordBytes * out.count)
    return false;
  out.time_us = 0;
  for (int i = 0; i < 8; ++i) out.time_us |= static_cast<uint64_t>(in[8 + i]) << (8 * i);
  for (size_t i = 0; i < out.count; ++i) {
    if (protocols::decode_can_record(in + kBusPacketHeaderBytes + i * protocols::kCanRecordBytes,
                                     protocols::kCanRecordBytes,
                                     out.frames[i]) != protocols::CanRecordError::ok)
      return false;
  }
  return true;
}

class FdCanLink final : public CanLink {
 public:
  FdCanLink(int fd, bool owns, ChannelRings* rings, bool rig_side)
      : fd_(fd), owns_(owns), channel_(fd, rings, rig_side) {}
  ~FdCanLink() override {
    if (owns_) close_fd(fd_);
  }
  FdCanLink(const FdCanLink&) = delete;
  FdCanLink& operator=(const FdCanLink&) = delete;

  bool send(const protocols::CanFrame& f) override {
    BusPacket p;
    p.count = 1;
    p.frames[0] = f;
    return send_packet(p);
  }

  LinkRecv receive(protocols::CanFrame& out, int timeout_ms) override {
    if (next_ < held_.count) {
      out = held_.frames[next_++];
      return LinkRecv::frame;
    }
    const LinkRecv r = receive_whole(held_, timeout_ms);
    if (r != LinkRecv::frame) return r;
    if (held_.count == 0) return LinkRecv::rejected;  // a response with no frames: not a frame
    next_ = 1;
    out = held_.frames[0];
    return LinkRecv::frame;
  }

  int poll_fd() const override { return fd_; }
  Channel* channel() override { return &channel_; }

  bool carries_packets() const override { return true; }

  bool send_packet(const BusPacket& p) override {
    uint8_t buf[kBusPacketMaxBytes];
    const size_t n = encode_packet(p, buf);
    return n > 0 && channel_.send(buf, n);
  }

  LinkRecv receive_packet(BusPacket& out, int timeout_ms) override {
    if (next_ < held_.count) {  // the rest of a packet receive() started on
      out.kind = BusPacket::Kind::frames;
      out.time_us = 0;
      out.count = 0;
      while (next_ < held_.count) out.frames[out.count++] = held_.frames[next_++];
      return LinkRecv::frame;
    }
    return receive_whole(out, timeout_ms);
  }

 private:
  // A response is usually due within microseconds: the channel spins first
  // (spin_ learns whether that pays here).
  LinkRecv receive_whole(BusPacket& out, int timeout_ms) {
    uint8_t buf[kBusPacketMaxBytes + 1];
    const long n = channel_.recv(buf, sizeof buf, timeout_ms, timeout_ms != 0 ? &spin_ : nullptr);
    if (n == -2 || (n == -1 && timeout_ms == 0)) return LinkRecv::timeout;
    if (n <= 0) return LinkRecv::closed;
    return decode_packet(buf, static_cast<size_t>(n), out) ? LinkRecv::frame : LinkRecv::rejected;
  }

  int fd_;
  bool owns_;
  Channel channel_;
  SpinPolicy spin_;
  BusPacket held_;  // the packet receive() hands out frame by frame
  size_t next_ = 0;
};

}  // namespace

std::unique_ptr<CanLink> open_fd_can(int fd, std::string& error, bool owns_fd, ChannelRings* rings,
                                     bool rig_side) {
  if (!is_seqpacket_socket(fd)) {
    error = "fd:" + std::to_string(fd) + " is not an open SOCK_SEQPACKET socket";
    return nullptr;
  }
  return std::make_unique<FdCanLink>(fd, owns_fd, rings, rig_side);
}

}  // namespace hal::host
