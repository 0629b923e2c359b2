// SocketCAN raw socket (Linux only). The id's flag bits are masked by
// protocols/socketcan_id.hpp, checked here against <linux/can.h>.
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hal/host/can_link.hpp"
#include "protocols/socketcan_id.hpp"

namespace hal::host {
namespace {

static_assert(protocols::kLinuxCanEffFlag == CAN_EFF_FLAG);
static_assert(protocols::kLinuxCanRtrFlag == CAN_RTR_FLAG);
static_assert(protocols::kLinuxCanErrFlag == CAN_ERR_FLAG);
static_assert(protocols::kLinuxCanSffMask == CAN_SFF_MASK);
static_assert(protocols::kLinuxCanEffMask == CAN_EFF_MASK);
static_assert(protocols::kLinuxCanMaxDlen == CAN_MAX_DLEN);

class SocketCanLink final : public CanLink {
 public:
  explicit SocketCanLink(int fd) : fd_(fd) {}
  ~SocketCanLink() override { close(fd_); }
  SocketCanLink(const SocketCanLink&) = delete;
  SocketCanLink& operator=(const SocketCanLink&) = delete;

  bool send(const protocols::CanFrame& f) override {
    if (!protocols::is_valid(f)) return false;
    can_frame raw{};
    raw.can_id = protocols::to_socketcan_id(f);
    raw.len = f.dlc;
    std::memcpy(raw.data, f.data, f.dlc);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const ssize_t w = write(fd_, &raw, sizeof raw);
      if (w == static_cast<ssize_t>(sizeof raw)) return true;
      if (w < 0 && (errno == ENOBUFS || errno == EAGAIN || errno == EINTR)) {
        pollfd p{fd_, POLLOUT, 0};
        poll(&p, 1, 10);
        continue;
      }
      return false;
    }
    return false;
  }

  LinkRecv receive(protocols::CanFrame& out, int timeout_ms) override {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return LinkRecv::timeout;
    can_frame raw{};
    const ssize_t r = read(fd_, &raw, sizeof raw);
    if (r < 0) return (errno == EAGAIN || errno == EINTR) ? LinkRecv::timeout : LinkRecv::closed;
    if (r != static_cast<ssize_t>(sizeof raw) || raw.len > CAN_MAX_DLEN) return LinkRecv::rejected;
    protocols::CanFrame f;
    if (protocols::from_socketcan_id(raw.can_id, f) != protocols::SocketCanIdResult::ok)
      return LinkRecv::rejected;
    f.dlc = raw.len;
    std::memcpy(f.data, raw.data, f.dlc);
    out = f;
    return LinkRecv::frame;
  }

  int poll_fd() const override { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::unique_ptr<CanLink> open_socketcan(const std::string& interface, std::string& error) {
  const int fd = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    error = "SocketCAN interface '" + interface + "': this kernel has no SocketCAN (" +
            std::strerror(errno) + "); use the rig-internal bus or scripts/in-uml.sh";
    return nullptr;
  }
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
    error = "SocketCAN interface '" + interface + "' does not exist (" + std::strerror(errno) + ")";
    close(fd);
    return nullptr;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    error = "SocketCAN interface '" + interface + "': bind failed (" + std::strerror(errno) + ")";
    close(fd);
    return nullptr;
  }
  return std::make_unique<SocketCanLink>(fd);
}

}  // namespace hal::host
