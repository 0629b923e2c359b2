#include "rig/endpoint/fc_device_endpoint.hpp"

#include <algorithm>
#include <cstdio>

#include "protocols/lockstep.hpp"
#include "protocols/sensor_bus.hpp"
#include "rig/device/can_interface.hpp"

namespace rig::endpoint {

namespace {

constexpr int kWriteTimeoutMs = 1000;          // a tty that takes nothing for this long has stalled
constexpr TimeUs kInterfaceCheckPeriodUs = 1'000'000;

std::string seconds(TimeUs us) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(us) * 1e-6);
  return buf;
}

}  // namespace

std::unique_ptr<FcDeviceEndpoint> FcDeviceEndpoint::open(const std::string& name, const FcDeviceWiring& w,
                                                         std::string& error) {
  if (w.link_path == w.console_path) {
    error = "the detector link and the console are both " + w.link_path + ": they are two USARTs, two devices";
    return nullptr;
  }
  std::string why;
  auto link = rig::device::SerialPort::open(w.link_path, w.link_baud, why);
  if (!link) {
    error = "detector link (USART" + std::to_string(w.link_usart) + "): " + why;
    return nullptr;
  }
  auto console = rig::device::SerialPort::open(w.console_path, w.console_baud, why);
  if (!console) {
    error = "console (USART" + std::to_string(w.console_usart) + "): " + why;
    return nullptr;
  }
  const auto status = rig::device::read_can_interface(w.can_interface, why);
  if (!status) {
    error = "sensor bus: " + why;
    return nullptr;
  }
  if (!status->usable()) {
    error = "sensor bus: " + status->problem();
    return nullptr;
  }
  auto can = hal::host::open_socketcan(w.can_interface, why);
  if (!can) {
    error = "sensor bus: " + why;
    return nullptr;
  }
  return std::unique_ptr<FcDeviceEndpoint>(new FcDeviceEndpoint(name, w, std::move(*link), std::move(*console),
                                                                std::move(can), status->summary()));
}

FcDeviceEndpoint::FcDeviceEndpoint(std::string name, FcDeviceWiring wiring, rig::device::SerialPort link,
                                   rig::device::SerialPort console, std::unique_ptr<hal::host::CanLink> can,
                                   std::string summary)
    : name_(std::move(name)),
      wiring_(std::move(wiring)),
      link_(std::move(link)),
      console_(std::move(console)),
      can_(std::move(can)),
      can_summary_(std::move(summary)),
      next_check_us_(kInterfaceCheckPeriodUs) {}

void FcDeviceEndpoint::fail(const std::string& why, TimeUs now_us) {
  if (failure_.empty()) failure_ = "firmware '" + name_ + "' (device) " + why + " at t=" + seconds(now_us) + " s";
}

bool FcDeviceEndpoint::write_usart(uint8_t usart, const uint8_t* data, size_t n, std::string& error) {
  rig::device::SerialPort* port = usart == wiring_.link_usart      ? &link_
                                  : usart == wiring_.console_usart ? &console_
                                                                   : nullptr;
  if (port == nullptr) {
    error = "USART" + std::to_string(usart) + " is not wired (the device's are USART" +
            std::to_string(wiring_.link_usart) + " and USART" + std::to_string(wiring_.console_usart) + ")";
    return false;
  }
  if (!port->is_open() || n == 0) return true;
  std::string why;
  if (port->write_all(data, n, kWriteTimeoutMs, why)) return true;
  // Named by the loop as the device's failure; the write itself is not the loop's error.
  if (failure_.empty()) failure_ = "firmware '" + name_ + "' (device " + port->path() + "): " + why;
  port->close();
  return true;
}

void FcDeviceEndpoint::poll_fds(std::vector<pollfd>& out) const {
  // Always three entries, so that service() finds each at its index.
  out.push_back({link_.is_open() ? link_.fd() : -1, POLLIN, 0});
  out.push_back({console_.is_open() ? console_.fd() : -1, POLLIN, 0});
  out.push_back({can_ ? can_->poll_fd() : -1, POLLIN, 0});
}

void FcDeviceEndpoint::drain(rig::device::SerialPort& port, std::vector<uint8_t>& rx, TimeUs now_us) {
  const rig::device::ReadResult r = port.read_available(rx);
  if (r.status == rig::device::ReadStatus::hung_up) fail("hung up: " + r.error, now_us);
  else if (r.status == rig::device::ReadStatus::error) fail("failed: " + r.error, now_us);
}

void FcDeviceEndpoint::service(const pollfd* fds, TimeUs now_us, FreeRunOutput& out) {
  send_due(now_us);
  if (fds != nullptr) {
    if (link_.is_open() && fds[0].revents != 0) drain(link_, out.rx[wiring_.link_usart - 1], now_us);
    if (console_.is_open() && fds[1].revents != 0) drain(console_, out.rx[wiring_.console_usart - 1], now_us);
    if (can_ && fds[2].revents != 0) serve_can(now_us, out);
  }
  if (now_us >= next_check_us_) {
    next_check_us_ = now_us + kInterfaceCheckPeriodUs;
    check_interface(now_us);
  }
}

void FcDeviceEndpoint::serve_can(TimeUs now_us, FreeRunOutput& out) {
  protocols::CanFrame in;
  for (;;) {
    const hal::host::LinkRecv r = can_->receive(in, 0);
    if (r == hal::host::LinkRecv::timeout) return;
    if (r == hal::host::LinkRecv::rejected) {
      ++counts_.can_frames_rejected;
      continue;
    }
    if (r == hal::host::LinkRecv::closed) {
      fail("sensor bus " + wiring_.can_interface + ": the socket failed", now_us);
      can_.reset();
      return;
    }
    ++counts_.can_frames_received;
    protocols::MotorReport m;
    if (protocols::decode_motor_report(in, m)) {
      ++counts_.motor_reports;
      out.motors.push_back(m);
      continue;
    }
    if (!handler_) continue;
    replies_.frames.clear();
    replies_.due_us = 0;
    handler_(wiring_.bus, now_us, in, replies_);
    if (replies_.due_us == protocols::lockstep::kBusReplyNever) {
      ++counts_.answers_never;
      continue;
    }
    if (replies_.due_us > now_us) {
      ++counts_.answers_held;
      for (const auto& f : replies_.frames) held_.push_back({replies_.due_us, f});
      std::stable_sort(held_.begin(), held_.end(),
                       [](const HeldAnswer& a, const HeldAnswer& b) { return a.due_us < b.due_us; });
      continue;
    }
    for (const auto& f : replies_.frames) send(f, now_us);
    if (!can_) return;
  }
}

void FcDeviceEndpoint::send_due(TimeUs now_us) {
  size_t n = 0;
  while (n < held_.size() && held_[n].due_us <= now_us && can_) send(held_[n++].frame, now_us);
  held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(n));
}

void FcDeviceEndpoint::send(const protocols::CanFrame& f, TimeUs now_us) {
  if (can_->send(f)) {
    ++counts_.can_frames_sent;
    return;
  }
  // A frame the interface will not take: its queue stayed full for the
  // send's bound, or the controller is off the bus. Which one is named.
  std::string why;
  const auto status = rig::device::read_can_interface(wiring_.can_interface, why);
  fail("sensor bus " + wiring_.can_interface + ": an answer could not be sent (" +
           (status ? status->summary() : why) + ")",
       now_us);
  can_.reset();
}

void FcDeviceEndpoint::check_interface(TimeUs now_us) {
  if (!can_) return;
  std::string why;
  const auto status = rig::device::read_can_interface(wiring_.can_interface, why);
  if (!status) {
    fail("sensor bus: " + why, now_us);
    can_.reset();
    return;
  }
  can_summary_ = status->summary();
  if (!status->usable()) {
    fail("sensor bus: " + status->problem(), now_us);
    can_.reset();
  }
}

QuantumResult FcDeviceEndpoint::shutdown(TimeUs now_us) {
  check_interface(now_us);
  QuantumResult r;
  r.outcome = Outcome::exited;
  r.exit_status = 0;  // a board is not ended by the rig: its wires are closed, it runs on
  r.message = "devices " + link_.path() + " and " + console_.path() + " closed; " + can_summary_;
  link_.close();
  console_.close();
  can_.reset();
  return r;
}

}  // namespace rig::endpoint
