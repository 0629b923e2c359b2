// The rig-internal CAN bus: BusPacket messages (a 16-byte header and up to
// 16 protocols/can_record.hpp records) on an inherited SOCK_SEQPACKET socket.
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <cerrno>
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
  FdCanLink(int fd, bool owns)
      : fd_(fd), owns_(owns), nonblocking_((fcntl(fd, F_GETFL) & O_NONBLOCK) != 0) {}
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

  bool carries_packets() const override { return true; }

  bool send_packet(const BusPacket& p) override {
    uint8_t buf[kBusPacketMaxBytes];
    const size_t n = encode_packet(p, buf);
    return n > 0 && hal::host::send_packet(fd_, buf, n);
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
  // One recv() per packet: MSG_DONTWAIT to poll, else a blocking recv bounded
  // by SO_RCVTIMEO (set only when the bound changes), so waiting for a
  // response costs one system call rather than poll() + recv().
  LinkRecv receive_whole(BusPacket& out, int timeout_ms) {
    uint8_t buf[kBusPacketMaxBytes + 1];
    if (nonblocking_) {  // a descriptor set O_NONBLOCK by whoever made it: poll, then recv
      const long n = recv_packet(fd_, buf, sizeof buf, timeout_ms, &spin_);
      if (n == -2) return LinkRecv::timeout;
      if (n <= 0) return LinkRecv::closed;
      return decode_packet(buf, static_cast<size_t>(n), out) ? LinkRecv::frame : LinkRecv::rejected;
    }
    ssize_t r;
    if (timeout_ms != 0) {  // a response is usually due within microseconds: spin first
      if (const uint64_t budget = spin_.budget_ns(); budget > 0) {
        const long n = spin_recv_packet(fd_, buf, sizeof buf, budget);
        if (n == -2) {
          spin_.miss();
        } else {
          spin_.hit();
          if (n <= 0) return LinkRecv::closed;
          return decode_packet(buf, static_cast<size_t>(n), out) ? LinkRecv::frame : LinkRecv::rejected;
        }
      }
    }
    for (;;) {
      if (timeout_ms == 0) {
        r = recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
      } else {
        if (timeout_ms != rcvtimeo_ms_ && !set_rcvtimeo(timeout_ms)) return LinkRecv::closed;
        r = recv(fd_, buf, sizeof buf, 0);
      }
      if (r >= 0 || errno != EINTR) break;
    }
    if (r == 0) return LinkRecv::closed;
    if (r < 0) return errno == EAGAIN || errno == EWOULDBLOCK ? LinkRecv::timeout : LinkRecv::closed;
    return decode_packet(buf, static_cast<size_t>(r), out) ? LinkRecv::frame : LinkRecv::rejected;
  }

  bool set_rcvtimeo(int timeout_ms) {
    timeval tv{};
    if (timeout_ms > 0) {
      tv.tv_sec = timeout_ms / 1000;
      tv.tv_usec = (timeout_ms % 1000) * 1000;
    }  // < 0: {0, 0}, no bound
    if (setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) return false;
    rcvtimeo_ms_ = timeout_ms;
    return true;
  }

  int fd_;
  bool owns_;
  bool nonblocking_;
  int rcvtimeo_ms_ = -1;  // a fresh socket has no bound
  SpinPolicy spin_;
  BusPacket held_;        // the packet receive() hands out frame by frame
  size_t next_ = 0;
};

}  // namespace

std::unique_ptr<CanLink> open_fd_can(int fd, std::string& error, bool owns_fd) {
  if (!is_seqpacket_socket(fd)) {
    error = "fd:" + std::to_string(fd) + " is not an open SOCK_SEQPACKET socket";
    return nullptr;
  }
  return std::make_unique<FdCanLink>(fd, owns_fd);
}

}  // namespace hal::host
