#pragma once
// A trial as its author wrote it: the scene, the mission, the links, what
// counts as a pass. Units are SI unless the name says otherwise; the world
// frame is ENU (x east/forward along the arena, y north/left, z up).
//
// The schema, field by field with ranges, is docs/scenarios.md; load.hpp
// checks every file against it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lgmd/params.hpp"
#include "protocols/escape_command.hpp"
#include <optional>

#include "protocols/telemetry.hpp"
#include "rig/scenario/process_faults.hpp"
#include "rig/scenario/bus_faults.hpp"
#include "rig/scenario/sensor_faults.hpp"

namespace rig::scenario {

using Vec3 = std::array<double, 3>;

struct ArenaSpec {
  Vec3 size_m{10.0, 6.0, 3.0};  // inner extent; floor at z=0, centred on x=0,y=0
  std::string floor_texture = "noise";
  std::string wall_texture = "checker";
};

enum class ObstacleShape { box, cylinder };

struct ObstacleSpec {
  std::string name;
  ObstacleShape shape = ObstacleShape::box;
  Vec3 center_m{};
  Vec3 size_m{};          // box: full extents x,y,z; cylinder: diameter, diameter, height
  std::string texture = "checker";
};

struct Waypoint {
  double t_s = 0;
  Vec3 position_m{};
};

struct IntruderSpec {
  std::string name;
  ObstacleShape shape = ObstacleShape::box;
  Vec3 size_m{};
  std::vector<Waypoint> path;  // piecewise linear in time; holds the last point
  std::string texture = "checker";
};

enum class MissionKind { hover, forward, waypoints };

struct MissionSpec {
  MissionKind kind = MissionKind::hover;
  Vec3 start_m{0.0, 0.0, 0.0};        // on the floor
  double start_yaw_deg = 0.0;         // 0 = facing +x
  double altitude_m = 1.0;            // hover / cruise height above the floor
  double forward_speed_mps = 0.0;     // forward missions
  double forward_start_s = 0.0;       // when the forward leg begins
  std::vector<Vec3> waypoints_m;      // waypoints missions (flow-odometry frame)
  bool land_at_end = false;
};

struct CameraSpec {
  uint16_t width_px = 99;
  uint16_t height_px = 72;
  double horizontal_fov_deg = 60.0;
  double fps = 30.0;
  Vec3 mount_offset_m{0.10, 0.0, 0.0};  // from the vehicle's centre, body frame
  CameraFaults faults;                  // image faults (sensor_faults.hpp)
};

struct LinkFaults {
  double bit_error_rate = 0.0;      // per bit
  double byte_drop_rate = 0.0;      // per byte
  double garbage_rate = 0.0;        // inserted random bytes per byte sent
  double duplicate_rate = 0.0;      // per write chunk
  std::vector<std::array<double, 2>> silent_windows_s;  // [start, end]: nothing delivered
  std::vector<std::array<double, 2>> stall_windows_s;   // [start, end]: held, all delivered at the end
  double burst_rate = 0.0;          // corruption bursts started per byte
  uint32_t burst_length_bytes = 8;  // bytes each burst corrupts
  double jitter_max_s = 0.0;        // each write delayed by a further uniform [0, jitter_max_s]
  double baud_mismatch_pct = 0.0;   // receiver's baud relative to the sender's, percent
};

struct LinkSpec {
  uint32_t baud = 115200;
  double latency_s = 0.0;
  LinkFaults faults;
};

enum class SensorBus { internal, socketcan };

struct LgmdSpec {
  bool avoidance = true;        // false: the FC ignores escape commands (a control run)
  // lgmd.params: the C-LGMD parameters the rig sends the detector over the
  // link before the flight (LgmdParamSet), range-checked on loading. Keys not
  // given keep the detector's compiled-in flight values. Absent: nothing is
  // sent and the detector flies its compiled-in set.
  std::optional<lgmd::Params> params;
  std::string params_source;    // the parameter file, or "inline in SCENARIO:LINE"
};

// What a collision does to the verdict: forbidden (the normal trial),
// required (a control run that shows the trial can fail), ignored.
enum class CollisionRule { forbidden, required, ignored };

struct PassCriteria {
  CollisionRule collision = CollisionRule::forbidden;
  double min_clearance_m = 0.0;               // clearance must stay above this
  std::vector<protocols::EscapeCommand> escape_allowed;  // commands that count as away from the threat
  bool escape_required = false;               // at least one escape command must occur
  // Judged against the first process fault that struck (processes.at_s):
  // the FC's telemetry reports failsafe or land within this many seconds
  // of it (the FC's status report rate, 10 Hz, bounds the resolution).
  std::optional<double> failsafe_within_s;
  // The mode of the FC's last status report, which must come after the fault.
  std::optional<protocols::FlightMode> mode_after_fault;
};

struct Scenario {
  std::string file;          // where it was read from
  std::string name;
  std::string description;
  uint64_t seed = 1;
  double duration_s = 10.0;
  std::string vehicle_file;  // resolved path to the vehicle description
  ArenaSpec arena;
  std::vector<ObstacleSpec> obstacles;
  std::vector<IntruderSpec> intruders;
  MissionSpec mission;
  CameraSpec camera;
  LinkSpec detector_link;    // detector USART1 -> FC USART2
  LinkSpec radio_link;       // FC nRF24 -> ground station (baud unused)
  SensorBus sensor_bus = SensorBus::internal;
  std::string can_interface = "vcan0";
  SensorBusFaults sensor_bus_faults;  // the FC's sensor bus: CAN frames, I2C devices (bus_faults.hpp)
  LgmdSpec lgmd;
  PassCriteria pass;
  SensorFaults sensors;      // faults at the sensors' physical faces (sensor_faults.hpp)
  ProcessFaults processes;   // a firmware crashing, hanging, rebooting (process_faults.hpp)
};

}  // namespace rig::scenario
