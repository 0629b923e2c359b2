// The rig-internal CAN bus: 16-byte records (protocols/can_record.hpp) on an
// inherited SOCK_SEQPACKET socket.
#include "can_link.hpp"
#include "protocols/can_record.hpp"
#include "seqpacket_io.hpp"

namespace hal::host {
namespace {

class FdCanLink final : public CanLink {
 public:
  explicit FdCanLink(int fd) : fd_(fd) {}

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

 private:
  int fd_;
};

}  // namespace

std::unique_ptr<CanLink> open_fd_can(int fd, std::string& error) {
  if (!is_seqpacket_socket(fd)) {
    error = "fd:" + std::to_string(fd) + " is not an open SOCK_SEQPACKET socket";
    return nullptr;
  }
  return std::make_unique<FdCanLink>(fd);
}

}  // namespace hal::host
