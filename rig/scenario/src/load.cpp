#include "rig/scenario/load.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "detector/flight_params.hpp"
#include "lgmd/yaml/params_yaml.hpp"

namespace rig::scenario {
namespace fs = std::filesystem;

namespace {

constexpr double kBig = 1e6;
// The arena and everything in it must fit a room-sized box; a value outside
// this is a typo (mm for m), not a scene.
constexpr double kMaxCoordinate_m = 100.0;

// Limits on what one scenario may hold (docs/scenarios.md): each far above
// any room-sized trial, each low enough that checking a file stays instant.
constexpr size_t kMaxObstacles = 256;
constexpr size_t kMaxIntruders = 64;
constexpr size_t kMaxPathPoints = 1000;  // per intruder
constexpr size_t kMaxWaypoints = 1000;
constexpr size_t kMaxFaultWindows = 1000;  // per kind, per link
constexpr size_t kMaxNameLength = 64;

const std::vector<std::string> kTextures = {"checker", "stripes", "noise", "plain", "bricks"};
// The escape commands a scenario may name (protocols' name table).
const std::vector<std::string> kCommands = {
    protocols::to_string(protocols::EscapeCommand::up), protocols::to_string(protocols::EscapeCommand::down),
    protocols::to_string(protocols::EscapeCommand::left), protocols::to_string(protocols::EscapeCommand::right)};

// The FC's flight modes a scenario may name (protocols/telemetry.hpp).
const std::vector<std::string> kModes = [] {
  std::vector<std::string> v;
  for (uint8_t k = 0; k <= 6; ++k) v.emplace_back(protocols::to_string(static_cast<protocols::FlightMode>(k)));
  return v;
}();

ObstacleShape read_shape(Fields& f) {
  return f.choice_or("shape", "box", {"box", "cylinder"}) == "cylinder" ? ObstacleShape::cylinder
                                                                       : ObstacleShape::box;
}

ArenaSpec read_arena(Fields& f) {
  ArenaSpec a;
  if (auto size = f.opt_vec3("size_m", 1.0, kMaxCoordinate_m)) a.size_m = *size;
  a.floor_texture = f.choice_or("floor_texture", a.floor_texture, kTextures);
  a.wall_texture = f.choice_or("wall_texture", a.wall_texture, kTextures);
  f.finish();
  return a;
}

ObstacleSpec read_obstacle(Fields& f, size_t index) {
  ObstacleSpec o;
  o.name = f.string_or("name", "obstacle" + std::to_string(index));
  o.shape = read_shape(f);
  o.center_m = f.get_vec3("center_m", -kMaxCoordinate_m, kMaxCoordinate_m);
  o.size_m = f.get_vec3("size_m", 0.001, kMaxCoordinate_m);
  o.texture = f.choice_or("texture", o.texture, kTextures);
  f.finish();
  return o;
}

IntruderSpec read_intruder(Fields& f, size_t index) {
  IntruderSpec in;
  in.name = f.string_or("name", "intruder" + std::to_string(index));
  in.shape = read_shape(f);
  in.size_m = f.get_vec3("size_m", 0.001, kMaxCoordinate_m);
  in.texture = f.choice_or("texture", in.texture, kTextures);
  auto points = f.seq_of_maps("path", kMaxPathPoints);
  if (points.empty()) f.error("path", "needs at least one {t_s, position_m} point");
  double last_t = -1.0;
  for (auto& p : points) {
    Waypoint w;
    w.t_s = p.get_number("t_s", 0.0, kBig);
    w.position_m = p.get_vec3("position_m", -kMaxCoordinate_m, kMaxCoordinate_m);
    if (w.t_s <= last_t) p.error("t_s", "times along a path must increase");
    last_t = w.t_s;
    p.finish();
    in.path.push_back(w);
  }
  f.finish();
  return in;
}

MissionSpec read_mission(Fields& f) {
  MissionSpec m;
  const std::string kind = f.get_choice("kind", {"hover", "forward", "waypoints"});
  m.kind = kind == "forward"     ? MissionKind::forward
           : kind == "waypoints" ? MissionKind::waypoints
                                 : MissionKind::hover;
  if (auto start = f.opt_vec3("start_m", -kMaxCoordinate_m, kMaxCoordinate_m)) m.start_m = *start;
  m.start_yaw_deg = f.number_or("start_yaw_deg", 0.0, -180.0, 180.0);
  m.altitude_m = f.number_or("altitude_m", m.altitude_m, 0.2, 10.0);
  if (m.kind == MissionKind::forward) {
    m.forward_speed_mps = f.get_number("forward_speed_mps", 0.0, 3.0);
    m.forward_start_s = f.number_or("forward_start_s", 0.0, 0.0, kBig);
  }
  if (m.kind == MissionKind::waypoints) {
    auto points = f.seq_of_maps("waypoints", kMaxWaypoints);
    if (points.empty()) f.error("waypoints", "needs at least one {position_m}");
    for (auto& p : points) {
      m.waypoints_m.push_back(p.get_vec3("position_m", -kMaxCoordinate_m, kMaxCoordinate_m));
      p.finish();
    }
  }
  m.land_at_end = f.bool_or("land_at_end", false);
  f.finish();
  return m;
}

CameraSpec read_camera(Fields& f) {
  CameraSpec c;
  c.width_px = static_cast<uint16_t>(f.integer_or("width_px", c.width_px, 8, 640));
  c.height_px = static_cast<uint16_t>(f.integer_or("height_px", c.height_px, 8, 480));
  c.horizontal_fov_deg = f.number_or("horizontal_fov_deg", c.horizontal_fov_deg, 10.0, 170.0);
  c.fps = f.number_or("fps", c.fps, 1.0, 120.0);
  if (auto mount = f.opt_vec3("mount_offset_m", -1.0, 1.0)) c.mount_offset_m = *mount;
  if (auto faults = f.opt_map("faults")) {
    c.faults = read_camera_faults(*faults);
    // Two neighbours may move towards each other by twice the jitter: it must
    // stay below half the period for the frame order to hold.
    const double half_period_us = 0.5e6 / c.fps;
    if (c.faults.vsync_jitter_us >= half_period_us) {
      char text[160];
      std::snprintf(text, sizeof text, "%u is not below half the frame period at camera.fps %g (%g us)",
                    c.faults.vsync_jitter_us, c.fps, half_period_us);
      faults->error("vsync_jitter_us", text);
    }
  }
  f.finish();
  return c;
}

LinkSpec read_link(Fields& f) {
  LinkSpec l;
  l.baud = static_cast<uint32_t>(f.integer_or("baud", l.baud, 1200, 4000000));
  l.latency_s = f.number_or("latency_s", 0.0, 0.0, 1.0);
  if (auto faults = f.opt_map("faults")) {
    LinkFaults& x = l.faults;
    x.bit_error_rate = faults->number_or("bit_error_rate", 0.0, 0.0, 0.5);
    x.byte_drop_rate = faults->number_or("byte_drop_rate", 0.0, 0.0, 1.0);
    x.garbage_rate = faults->number_or("garbage_rate", 0.0, 0.0, 1.0);
    x.duplicate_rate = faults->number_or("duplicate_rate", 0.0, 0.0, 1.0);
    x.burst_rate = faults->number_or("burst_rate", 0.0, 0.0, 1.0);
    x.burst_length_bytes = static_cast<uint32_t>(faults->integer_or("burst_length_bytes", 8, 1, 65536));
    x.jitter_max_s = faults->number_or("jitter_max_s", 0.0, 0.0, 1.0);
    // 8N1 survives about +-4 %; the line model takes (-50, 50).
    x.baud_mismatch_pct = faults->number_or("baud_mismatch_pct", 0.0, -20.0, 20.0);
    using Windows = std::vector<std::array<double, 2>>;
    for (const auto& [key, into] : {std::pair<const char*, Windows*>{"silent_windows", &x.silent_windows_s},
                                    std::pair<const char*, Windows*>{"stall_windows", &x.stall_windows_s}}) {
      for (auto& w : faults->seq_of_maps(key, kMaxFaultWindows)) {
        const double from = w.get_number("from_s", 0.0, kBig);
        const double to = w.get_number("to_s", 0.0, kBig);
        if (to <= from) w.error("to_s", "must be after from_s");
        into->push_back({from, to});
        w.finish();
      }
    }
    faults->finish();
  }
  f.finish();
  return l;
}

std::string resolve_relative(const std::string& base_file, const std::string& p) {
  if (p.empty()) return p;
  fs::path path(p);
  if (path.is_absolute()) return p;
  return (fs::path(base_file).parent_path() / path).lexically_normal().string();
}

std::string resolve_vehicle(Fields& f, const std::string& scenario_file,
                            const std::string& fixtures_dir) {
  const std::string v = f.string_or("vehicle", "quad330");
  std::string resolved;
  if (v.find('/') == std::string::npos && v.find(".yaml") == std::string::npos) {
    resolved = (fs::path(fixtures_dir) / "vehicles" / (v + ".yaml")).string();
  } else {
    resolved = resolve_relative(scenario_file, v);
  }
  std::error_code ec;
  if (!fs::exists(resolved, ec))
    f.error("vehicle", "no vehicle file at " + resolved);
  else if (!fs::is_regular_file(resolved, ec))
    f.error("vehicle", resolved + " is not a regular file");
  return resolved;
}

// The name becomes the output folder out/NAME: one path component of
// letters, digits, '.', '_' and '-', not starting with '.'.
void check_name(Fields& f, const std::string& name) {
  if (!f.has("name")) return;  // reported as missing already
  bool ok = !name.empty() && name.size() <= kMaxNameLength && name[0] != '.';
  for (const char c : name)
    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-');
  if (!ok)
    f.error("name", "must be 1 to " + std::to_string(kMaxNameLength) +
                        " letters, digits, '.', '_' or '-', not starting with '.' (it names the "
                        "output folder out/NAME)");
}

std::optional<Scenario> read_scenario(const YAML::Node& root, const std::string& path,
                                      const std::string& fixtures_dir, Diagnostics& diag);

}  // namespace

std::optional<Scenario> load_scenario(const std::string& path, const std::string& fixtures_dir,
                                      Diagnostics& diag) {
  const auto root = load_yaml_file(path, diag);
  if (!root) return std::nullopt;
  return read_scenario(*root, path, fixtures_dir, diag);
}

std::optional<Scenario> load_scenario_text(const std::string& text, const std::string& path,
                                           const std::string& fixtures_dir, Diagnostics& diag) {
  const auto root = parse_yaml_text(text, path, diag);
  if (!root) return std::nullopt;
  return read_scenario(*root, path, fixtures_dir, diag);
}

namespace {

// lgmd.params: a path to a parameter file (relative to the scenario) or a
// mapping of parameter: value. Both are read by lgmd's own loader (the one
// range table, lgmd/params.hpp) onto the detector's compiled-in flight set;
// an inline key's error names the line of that key in the scenario.
void read_lgmd_params(Fields& f, const std::string& scenario_file, LgmdSpec& out) {
  const YAML::Node node = f.node("params");
  lgmd::Params p = detector::flight_model_params();
  std::string error;
  if (node.IsScalar()) {
    const std::string file = resolve_relative(scenario_file, node.Scalar());
    if (!lgmd::load_params_yaml(file, p, error)) {
      f.error("params", error);
      return;
    }
    out.params_source = file;
  } else if (node.IsMap()) {
    for (const auto& kv : node) {
      if (!kv.first.IsScalar() || !kv.second.IsScalar()) {
        f.error_at(kv.first.Mark(), "params", "a parameter's name and value must be a name and a number or a name");
        return;
      }
      if (!lgmd::set_param(kv.first.Scalar(), kv.second.Scalar(), p, error)) {
        f.error_at(kv.first.Mark(), "params", error);
        return;
      }
    }
    out.params_source = "inline in " + scenario_file + ":" + std::to_string(node.Mark().line + 1);
  } else {
    f.error("params", "expected a parameter file's path or a mapping of parameter: value");
    return;
  }
  if (const char* bad = lgmd::check_params(p)) {
    f.error("params", bad);
    return;
  }
  out.params = p;
}

std::optional<Scenario> read_scenario(const YAML::Node& root_node, const std::string& path,
                                      const std::string& fixtures_dir, Diagnostics& diag) {
  const YAML::Node* root = &root_node;
  Fields top(*root, path, "", diag);

  Scenario s;
  s.file = path;
  s.name = top.get_string("name");
  check_name(top, s.name);
  s.description = top.string_or("description", "");
  s.seed = top.unsigned_or("seed", 1);
  s.duration_s = top.get_number("duration_s", 0.1, 3600.0);
  s.vehicle_file = resolve_vehicle(top, path, fixtures_dir);

  if (auto arena = top.opt_map("arena")) s.arena = read_arena(*arena);
  size_t i = 0;
  for (auto& o : top.seq_of_maps("obstacles", kMaxObstacles)) s.obstacles.push_back(read_obstacle(o, i++));
  i = 0;
  for (auto& in : top.seq_of_maps("intruders", kMaxIntruders)) s.intruders.push_back(read_intruder(in, i++));
  if (auto mission = top.opt_map("mission")) {
    s.mission = read_mission(*mission);
  } else {
    top.error("mission", "missing (a mapping with at least kind: hover|forward|waypoints)");
  }
  if (auto camera = top.opt_map("camera")) s.camera = read_camera(*camera);
  if (auto links = top.opt_map("links")) {
    if (auto d = links->opt_map("detector_fc")) s.detector_link = read_link(*d);
    if (auto r = links->opt_map("radio")) {
      // A 2.4 GHz packet link: its rate is the nRF24's register and it has no
      // UART clock; these fields would be accepted and do nothing.
      for (const char* unused : {"baud", "latency_s"})
        if (r->has(unused)) r->error(unused, "not a property of the radio link (an nRF24L01 packet link)");
      s.radio_link = read_link(*r);
      if (s.radio_link.faults.baud_mismatch_pct != 0)
        r->error("faults", "baud_mismatch_pct: the radio link has no UART clock to mismatch");
    }
    links->finish();
  }
  if (auto bus = top.opt_map("sensor_bus")) {
    s.sensor_bus = bus->choice_or("transport", "internal", {"internal", "socketcan"}) == "socketcan"
                       ? SensorBus::socketcan
                       : SensorBus::internal;
    s.can_interface = bus->string_or("interface", s.can_interface);
    if (auto faults = bus->opt_map("faults")) s.sensor_bus_faults = read_sensor_bus_faults(*faults);
    bus->finish();
  }
  if (auto lgmd = top.opt_map("lgmd")) {
    s.lgmd.avoidance = lgmd->bool_or("avoidance", true);
    if (lgmd->has("params")) read_lgmd_params(*lgmd, path, s.lgmd);
    lgmd->finish();
  }
  if (auto sensors = top.opt_map("sensors")) s.sensors = read_sensor_faults(*sensors);
  if (auto processes = top.opt_map("processes")) s.processes = read_process_faults(*processes);
  if (auto pass = top.opt_map("pass")) {
    const std::string rule =
        pass->choice_or("collision", "forbidden", {"forbidden", "required", "ignored"});
    s.pass.collision = rule == "required"  ? CollisionRule::required
                       : rule == "ignored" ? CollisionRule::ignored
                                           : CollisionRule::forbidden;
    s.pass.min_clearance_m = pass->number_or("min_clearance_m", 0.0, 0.0, 10.0);
    s.pass.escape_required = pass->bool_or("escape_required", false);
    if (pass->has("failsafe_within_s")) s.pass.failsafe_within_s = pass->number_or("failsafe_within_s", 0.0, 0.001, 60.0);
    if (pass->has("mode_after_fault")) {
      const std::string m = pass->choice_or("mode_after_fault", "hover", kModes);
      for (uint8_t k = 0; k <= 6; ++k)
        if (m == protocols::to_string(static_cast<protocols::FlightMode>(k)))
          s.pass.mode_after_fault = static_cast<protocols::FlightMode>(k);
    }
    // Judged against a process fault or a sensor-bus outage: without one
    // they would judge nothing.
    const auto& bus = s.sensor_bus_faults;
    const bool bus_outage = !bus.bus_off_windows_s.empty() || !bus.i2c.stuck_windows_s.empty() || bus.babbling.any();
    for (const char* key : {"failsafe_within_s", "mode_after_fault"})
      if (pass->has(key) && !top.has("processes") && !bus_outage)
        pass->error(key,
                    "needs a fault to be judged against (processes: {at_s, fc, detector}, or sensor_bus.faults "
                    "bus_off_windows, i2c.stuck_windows or babbling)");
    for (const std::string& name : pass->string_list("escape_allowed", kCommands)) {
      protocols::EscapeCommand c{};
      protocols::escape_command_from_string(name, c);  // string_list accepted only kCommands
      s.pass.escape_allowed.push_back(c);
    }
    pass->finish();
  }
  top.finish();

  // Cross-field checks that a schema of single fields cannot express.
  const auto& a = s.arena.size_m;
  const auto inside = [&](const Vec3& p) {
    return p[0] > -a[0] / 2 && p[0] < a[0] / 2 && p[1] > -a[1] / 2 && p[1] < a[1] / 2 &&
           p[2] >= 0.0 && p[2] < a[2];
  };
  if (!inside(s.mission.start_m)) top.error("mission", "start_m lies outside the arena");
  if (s.mission.altitude_m >= a[2]) top.error("mission", "altitude_m is above the arena ceiling");
  for (const auto& o : s.obstacles)
    if (!inside(o.center_m)) top.error("obstacles", o.name + ": center_m lies outside the arena");

  if (!diag.ok()) return std::nullopt;
  return s;
}

}  // namespace

}  // namespace rig::scenario
