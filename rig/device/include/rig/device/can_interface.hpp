#pragma once
// Is a SocketCAN interface fit to carry the sensor bus? Checked before a
// trial uses it (can0 behind a gs_usb / candleLight adapter, or vcan0):
// the interface exists, is administratively up, its operational state, its
// link kind ("can", "vcan", ...) and, for a real controller, its CAN state
// (error-active, warning, passive, bus-off, ...) as the kernel reports it
// over rtnetlink (the same source as `ip -details link show IFACE`).
// The bitrate is the interface's own (set with `ip link set can0 type can
// bitrate 1000000`); this check does not change anything.
#include <cstdint>
#include <optional>
#include <string>

namespace rig::device {

// linux/can/netlink.h's enum can_state, in the kernel's numbering.
enum class CanState : uint8_t {
  error_active = 0,
  error_warning = 1,
  error_passive = 2,
  bus_off = 3,
  stopped = 4,
  sleeping = 5,
};
const char* to_string(CanState s);

struct CanInterfaceStatus {
  std::string name;
  int index = 0;
  bool admin_up = false;      // IFF_UP
  bool running = false;       // IFF_RUNNING (carrier)
  std::string operstate;      // /sys/class/net/IFACE/operstate: up, down, unknown, ...
  std::string kind;           // IFLA_INFO_KIND: can, vcan, ... ("" when the kernel gives none)
  std::optional<CanState> can_state;  // a real controller's state; vcan has none

  bool is_can() const { return kind == "can" || kind == "vcan" || kind == "vxcan"; }
  bool bus_off() const { return can_state == CanState::bus_off; }
  // Exists, is a CAN interface, is up, and its controller (if any) can send.
  bool usable() const;
  // Why not usable(), in words naming the interface; "" when usable.
  std::string problem() const;
  // One line: "can0: up, kind can, operstate up, state error-active".
  std::string summary() const;
};

// Reads the interface's status. nullopt when it does not exist or netlink
// cannot be asked, with `error` naming the interface and what failed.
std::optional<CanInterfaceStatus> read_can_interface(const std::string& name, std::string& error);

}  // namespace rig::device
