#pragma once
// A real flight controller running the HIL image (fc-firmware-hil.elf), or
// a stand-in for one (lgmd-rig run --realtime --board
// fc=DEV,console=DEV2,can=IFACE): a FreeRunningEndpoint on three wires.
//   - its detector link (USART2) and its console (USART3): serial devices,
//     raw 8N1 at their bauds (rig/device SerialPort), as DeviceEndpoint's;
//   - its sensor bus: a SocketCAN interface (can0 behind a USB-CAN adapter,
//     vcan0 for a stand-in) on which the board sends the sensor-bus
//     requests of its I2C, SPI and GPIO and its motor reports
//     (protocols/sensor_bus.hpp). Each request frame goes to the bus
//     handler, whose answer goes back on the interface at once, or, when a
//     device fault delays it, once its due time has come on the rig's
//     clock (checked whenever the loop wakes: at least once per world
//     step). An answer that will never come (a silent device) is not sent:
//     the board's own bus timeout ends the transaction, as on the bench.
// The interface is checked before the trial (it exists, is a CAN link, is
// up and not bus-off: rig/device can_interface.hpp), again every second of
// the trial and at its end; bus-off, or a device going away, ends the trial
// with the reason named. Frames that are not data frames (error frames,
// remote frames) are counted, not served.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hal/host/can_link.hpp"
#include "rig/device/serial_port.hpp"
#include "rig/endpoint/free_running_endpoint.hpp"

namespace rig::endpoint {

struct FcDeviceWiring {
  std::string link_path;  // the FC's detector-link USART
  uint8_t link_usart = 2;
  uint32_t link_baud = 115200;
  std::string console_path;  // the FC's console USART
  uint8_t console_usart = 3;
  uint32_t console_baud = 115200;
  std::string can_interface = "can0";
  uint8_t bus = 1;  // the bus number the handler is given (the board's CAN1)
};

struct FcDeviceCounts {
  uint64_t can_frames_received = 0;  // data frames off the interface
  uint64_t can_frames_sent = 0;      // answers put on it
  uint64_t can_frames_rejected = 0;  // error or remote frames, malformed records
  uint64_t answers_held = 0;         // answers sent late by a device fault
  uint64_t answers_never = 0;        // requests a silent device never answered
  uint64_t motor_reports = 0;
};

class FcDeviceEndpoint final : public FreeRunningEndpoint {
 public:
  // nullptr with `error` naming the wire that failed: a port that cannot be
  // opened, an interface that does not exist or is not usable.
  static std::unique_ptr<FcDeviceEndpoint> open(const std::string& name, const FcDeviceWiring& wiring,
                                                std::string& error);

  const std::string& name() const override { return name_; }
  const char* kind() const override { return "device"; }
  bool alive() const override { return link_.is_open() && console_.is_open() && can_ != nullptr; }
  double cpu_s() const override { return 0.0; }
  const std::string& stderr_text() override { return no_stderr_; }
  void set_bus_handler(BusHandler handler) override { handler_ = std::move(handler); }

  bool write_usart(uint8_t usart, const uint8_t* data, size_t n, std::string& error) override;
  void poll_fds(std::vector<pollfd>& out) const override;
  void service(const pollfd* fds, TimeUs now_us, FreeRunOutput& out) override;
  const std::string& failure() const override { return failure_; }
  QuantumResult shutdown(TimeUs now_us) override;

  const FcDeviceWiring& wiring() const { return wiring_; }
  const FcDeviceCounts& counts() const { return counts_; }
  // "can0: up, kind can, operstate up, state error-active" as last read.
  const std::string& can_summary() const { return can_summary_; }

 private:
  FcDeviceEndpoint(std::string name, FcDeviceWiring wiring, rig::device::SerialPort link,
                   rig::device::SerialPort console, std::unique_ptr<hal::host::CanLink> can, std::string summary);
  void fail(const std::string& why, TimeUs now_us);
  void drain(rig::device::SerialPort& port, std::vector<uint8_t>& rx, TimeUs now_us);
  void serve_can(TimeUs now_us, FreeRunOutput& out);
  void send_due(TimeUs now_us);
  void send(const protocols::CanFrame& f, TimeUs now_us);
  void check_interface(TimeUs now_us);

  struct HeldAnswer {
    TimeUs due_us;
    protocols::CanFrame frame;
  };

  std::string name_;
  FcDeviceWiring wiring_;
  rig::device::SerialPort link_;
  rig::device::SerialPort console_;
  std::unique_ptr<hal::host::CanLink> can_;
  std::string can_summary_;
  BusHandler handler_;
  BusReplies replies_;
  std::vector<HeldAnswer> held_;  // in due order
  TimeUs next_check_us_ = 0;
  FcDeviceCounts counts_;
  std::string failure_;
  std::string no_stderr_;
};

}  // namespace rig::endpoint
