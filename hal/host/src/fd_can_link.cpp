// The rig-internal CAN bus: 16-byte records (protocols/can_record.hpp) on an
// inherited SOCK_SEQPACKET socket.
#include "hal/host/can_link.hpp"
#include "protocols/can_record.hpp"
#include "seqpacket_io.hpp"
#include "tty_io.hpp"

namespace hal::host {
namespace {

class FdCanLink final : public CanLink {
 public:
  FdCanLink(int fd, bool owns) : fd_(fd), owns_(owns) {}
  ~FdCanLink() override {
    if (owns_) close_fd(fd_);
  }
  FdCanLink(const FdCanLink&) = delete;
  FdCanLink& operator=(const FdCanLink&) = delete;

  bool send(const protocols::CanFrame& f) override {
    uint8_t rec[protocols::kCanRecordBytes];
    if (protocols::encode_can_record(f, rec, sizeof rec) != sizeof rec) return false;
    return send_packet(fd_, rec, sizeof rec);
  }

  LinkRecv receive(protocols::CanFrame& out, int timeout_ms) override {
    uint8_t rec[64];
    const long n = recv_packet(fd_, rec, sizeof rec, timeout_ms);
    if (n == -2) return LinkRecv::timeout;
    if (n <= 0) return LinkRecv::closed;
    if (protocols::decode_can_record(rec, static_cast<size_t>(n), out) !=
            protocols::CanRecordError::ok ||
        n != static_cast<long>(protocols::kCanRecordBytes))
      return LinkRecv::rejected;
    return LinkRecv::frame;
  }

  int poll_fd() const override { return fd_; }

 private:
  int fd_;
  bool owns_;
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
