#include "rig/endpoint/device_endpoint.hpp"

#include <cstdio>

namespace rig::endpoint {

namespace {

constexpr int kWriteTimeoutMs = 1000;  // a tty that takes nothing for this long has stalled

std::string seconds(TimeUs us) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(us) * 1e-6);
  return buf;
}

}  // namespace

std::optional<DeviceEndpoint> DeviceEndpoint::open(const std::string& name, const std::string& path, uint8_t usart,
                                                   uint32_t baud, std::string& error) {
  auto port = rig::device::SerialPort::open(path, baud, error);
  if (!port) return std::nullopt;
  return DeviceEndpoint(name, std::move(*port), usart);
}

void DeviceEndpoint::gone(const std::string& why, TimeUs now_us) {
  if (failure_.empty())
    failure_ = "firmware '" + name_ + "' (device " + port_.path() + ") " + why + " at t=" + seconds(now_us) + " s";
  port_.close();
}

bool DeviceEndpoint::write_usart(uint8_t usart, const uint8_t* data, size_t n, std::string& error) {
  if (usart != usart_) {
    error = "USART" + std::to_string(usart) + " is not wired (the device is USART" + std::to_string(usart_) + ")";
    return false;
  }
  if (!port_.is_open() || n == 0) return true;
  std::string why;
  if (port_.write_all(data, n, kWriteTimeoutMs, why)) return true;
  // A hang-up is named by the next service() as the device's failure; the
  // write itself is not the loop's error.
  if (failure_.empty()) failure_ = "firmware '" + name_ + "' (device " + port_.path() + "): " + why;
  port_.close();
  return true;
}

void DeviceEndpoint::poll_fds(std::vector<pollfd>& out) const {
  if (port_.is_open()) out.push_back({port_.fd(), POLLIN, 0});
}

void DeviceEndpoint::service(const pollfd* fds, TimeUs now_us, FreeRunOutput& out) {
  if (!port_.is_open() || fds == nullptr || fds[0].revents == 0) return;
  const rig::device::ReadResult r = port_.read_available(out.rx[usart_ - 1]);
  if (r.status == rig::device::ReadStatus::hung_up) gone("hung up: " + r.error, now_us);
  else if (r.status == rig::device::ReadStatus::error) gone("failed: " + r.error, now_us);
}

QuantumResult DeviceEndpoint::shutdown(TimeUs) {
  QuantumResult r;
  r.outcome = Outcome::exited;
  r.exit_status = 0;  // a board is not ended by the rig: the port is closed, the board runs on
  r.message = "device " + port_.path() + " closed";
  port_.close();
  return r;
}

}  // namespace rig::endpoint
