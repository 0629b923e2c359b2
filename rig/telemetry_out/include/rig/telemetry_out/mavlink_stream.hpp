#pragma once
// The ground station's telemetry as a MAVLink v2 stream. The trial hands it
// every telemetry message the ground station decodes, one call each:
//
//   auto stream = rig::telemetry_out::MavlinkStream::open(14550, error);
//   stream->on_telemetry(t_s, message);   // protocols::TelemetryMessage
//
// and it sends, on UDP to 127.0.0.1:PORT (QGroundControl listens on 14550):
//   attitude  -> ATTITUDE (NED / FRD, radians)
//   position  -> LOCAL_POSITION_NED (metres, m/s)
//   status    -> HEARTBEAT (quadrotor; armed flag; custom_mode = FlightMode;
//                state standby / active / critical in failsafe) and
//                SYS_STATUS (battery mV, load of the 2 ms control cycle,
//                errors_comm = the FC's link CRC + framing errors)
//   lgmd      -> four NAMED_VALUE_FLOAT: lgmd_u, lgmd_d, lgmd_l, lgmd_r
//   faults    -> kept for SYS_STATUS's errors_comm
//   motors    -> nothing (MAVLink's SERVO_OUTPUT_RAW is not sent yet)
// plus a HEARTBEAT whenever 1 s of t_s passed without one (a ground
// station drops a vehicle it has not heard from), from the last status.
// time_boot_ms is the FC's time_ms; t_s (the rig's time of reception)
// only paces the heartbeat.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "protocols/mavlink.hpp"
#include "protocols/telemetry.hpp"
#include "rig/telemetry_out/udp_sender.hpp"

namespace rig::telemetry_out {

constexpr uint8_t kSystemId = 1;
constexpr uint8_t kComponentId = 1;  // MAV_COMP_ID_AUTOPILOT1
constexpr double kHeartbeatPeriod_s = 1.0;
constexpr uint16_t kControlCycle_us = 2000;

struct MavlinkStreamStats {
  uint64_t frames = 0;   // encoded
  uint64_t dropped = 0;  // the sink could not take them (no listener, socket full)
};

class MavlinkStream {
 public:
  // One encoded frame; true when it was taken.
  using FrameSink = std::function<bool(const uint8_t* frame, size_t n)>;

  // UDP to 127.0.0.1:port. nullopt, with error naming the port, when the
  // socket cannot be made.
  static std::optional<MavlinkStream> open(uint16_t port, std::string& error);
  // Frames to any sink (tests, a file).
  explicit MavlinkStream(FrameSink sink);

  void on_telemetry(double t_s, const protocols::TelemetryMessage& m);

  const MavlinkStreamStats& stats() const { return stats_; }

 private:
  template <typename Message>
  void emit(const Message& msg);
  void heartbeat(double t_s);

  FrameSink sink_;
  std::optional<UdpSender> udp_;
  protocols::mavlink::Encoder encoder_{kSystemId, kComponentId};
  protocols::StatusTelemetry status_{};
  protocols::FaultTelemetry faults_{};
  std::optional<double> last_heartbeat_s_;
  MavlinkStreamStats stats_;
};

// The HEARTBEAT and SYS_STATUS a status (and the last faults) become.
protocols::mavlink::Heartbeat heartbeat_of(const protocols::StatusTelemetry& s);
protocols::mavlink::SysStatus sys_status_of(const protocols::StatusTelemetry& s,
                                            const protocols::FaultTelemetry& f);

}  // namespace rig::telemetry_out
