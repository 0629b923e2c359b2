#pragma once
// Datagrams to 127.0.0.1:PORT and nowhere else (the live telemetry is for
// a ground station on this machine; nothing leaves the host). Sends never
// block: a datagram the socket cannot take, or one refused because nothing
// listens on the port yet, is dropped and counted.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace rig::telemetry_out {

class UdpSender {
 public:
  // Port 1..65535; nullopt with `error` naming the port when the socket fails.
  static std::optional<UdpSender> open(uint16_t port, std::string& error);
  UdpSender(UdpSender&& other) noexcept;
  UdpSender& operator=(UdpSender&&) = delete;
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  ~UdpSender();

  // True when the datagram left; false (and counted) when it was dropped.
  bool send(const uint8_t* data, size_t n);
  uint16_t port() const { return port_; }
  uint64_t sent() const { return sent_; }
  uint64_t dropped() const { return dropped_; }

 private:
  UdpSender(int fd, uint16_t port) : fd_(fd), port_(port) {}
  int fd_ = -1;
  uint16_t port_ = 0;
  uint64_t sent_ = 0;
  uint64_t dropped_ = 0;
};

}  // namespace rig::telemetry_out
