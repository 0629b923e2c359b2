#pragma once
// A real board on a serial device (lgmd-rig run --realtime --board
// detector=DEV): a FreeRunningEndpoint whose only wire is one USART, the tty
// (or PTY standing in for one) at the link's baud, raw 8N1
// (rig/device SerialPort). The board's sensors, camera and clock are its
// own, so it has no sensor bus and no motor outputs: what the rig sees of it
// is the bytes it sends, when they arrive. The device going away (adapter
// unplugged, the far end of a PTY closed) ends the trial, named.
#include <optional>
#include <string>

#include "rig/device/serial_port.hpp"
#include "rig/endpoint/free_running_endpoint.hpp"

namespace rig::endpoint {

class DeviceEndpoint final : public FreeRunningEndpoint {
 public:
  // name: the firmware it stands for ("lgmd-detector"); usart: the USART of
  // that firmware the device is (its link). nullopt with error naming the
  // path when it cannot be opened (not a tty, a baud the port refuses).
  static std::optional<DeviceEndpoint> open(const std::string& name, const std::string& path, uint8_t usart,
                                            uint32_t baud, std::string& error);

  const std::string& name() const override { return name_; }
  const char* kind() const override { return "device"; }
  bool alive() const override { return port_.is_open(); }
  double cpu_s() const override { return 0.0; }
  const std::string& stderr_text() override { return no_stderr_; }
  void set_bus_handler(BusHandler) override {}
  const std::string& path() const { return port_.path(); }

  bool write_usart(uint8_t usart, const uint8_t* data, size_t n, std::string& error) override;
  void poll_fds(std::vector<pollfd>& out) const override;
  void service(const pollfd* fds, TimeUs now_us, FreeRunOutput& out) override;
  const std::string& failure() const override { return failure_; }
  QuantumResult shutdown(TimeUs now_us) override;

 private:
  DeviceEndpoint(std::string name, rig::device::SerialPort port, uint8_t usart)
      : name_(std::move(name)), port_(std::move(port)), usart_(usart) {}
  void gone(const std::string& why, TimeUs now_us);

  std::string name_;
  rig::device::SerialPort port_;
  uint8_t usart_;
  std::string failure_;
  std::string no_stderr_;
};

}  // namespace rig::endpoint
