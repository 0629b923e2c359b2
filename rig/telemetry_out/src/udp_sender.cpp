#include "rig/telemetry_out/udp_sender.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace rig::telemetry_out {

std::optional<UdpSender> UdpSender::open(uint16_t port, std::string& error) {
  if (port == 0) {
    error = "telemetry UDP port 0: expected a port in 1..65535";
    return std::nullopt;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) {
    error = "telemetry UDP socket: " + std::string(std::strerror(errno));
    return std::nullopt;
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // 127.0.0.1 only, by construction
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) {
    error = "telemetry UDP to 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno);
    ::close(fd);
    return std::nullopt;
  }
  return UdpSender(fd, port);
}

UdpSender::UdpSender(UdpSender&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)), port_(o.port_), sent_(o.sent_), dropped_(o.dropped_) {}

UdpSender::~UdpSender() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSender::send(const uint8_t* data, size_t n) {
  // ECONNREFUSED (no listener yet) and EAGAIN (socket full) both drop.
  if (fd_ >= 0 && ::send(fd_, data, n, MSG_DONTWAIT | MSG_NOSIGNAL) == static_cast<ssize_t>(n)) {
    ++sent_;
    return true;
  }
  ++dropped_;
  return false;
}

}  // namespace rig::telemetry_out
