#include "rig/trial/trial_runner.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <opencv2/imgcodecs.hpp>

#include "detector/flight_params.hpp"
#include "lgmd/params.hpp"
#include "protocols/detector_link.hpp"
#include "rig/links/byte_runs.hpp"
#include "rig/links/link.hpp"
#include "rig/process/firmware_process.hpp"
#include "rig/world/vehicle_params_file.hpp"
#include "rig/world/world.hpp"
#include "rig/trial/detector_peripherals.hpp"
#include "rig/trial/fc_peripherals.hpp"
#include "rig/trial/mission_console.hpp"
#include "rig/trial/motor_harness.hpp"
#include "rig/trial/plots.hpp"
#include "rig/trial/timeline.hpp"
#include "rig/trial/world_from_scenario.hpp"

namespace rig::trial {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using protocols::lockstep::TimeUs;

namespace {

constexpr uint8_t kFcDetectorUsart = 2;  // fc::pinout::kDetectorUsart
constexpr uint8_t kFcConsoleUsart = 3;   // fc::pinout::kDebugUsart
constexpr uint8_t kDetectorUsart = 1;    // the detector's link to the FC
constexpr uint16_t kFcNode = 1, kDetectorNode = 2;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

links::FaultConfig faults_from(const scenario::LinkFaults& f) {
  links::FaultConfig c;
  c.bit_error_rate = f.bit_error_rate;
  c.byte_drop_rate = f.byte_drop_rate;
  c.garbage_rate = f.garbage_rate;
  c.duplicate_rate = f.duplicate_rate;
  c.burst_rate = f.burst_rate;
  c.burst_length_bytes = f.burst_length_bytes;
  c.jitter_max_ns = static_cast<links::TimeNs>(std::llround(f.jitter_max_s * 1e9));
  c.baud_mismatch_pct = f.baud_mismatch_pct;
  auto windows = [&](const std::vector<std::array<double, 2>>& ws, links::OutageKind kind) {
    for (const auto& w : ws) {
      links::OutageWindow o;
      o.start_ns = static_cast<links::TimeNs>(std::llround(w[0] * 1e9));
      o.duration_ns = static_cast<links::TimeNs>(std::llround((w[1] - w[0]) * 1e9));
      o.kind = kind;
      c.outage_windows.push_back(o);
    }
  };
  windows(f.silent_windows_s, links::OutageKind::disconnect);
  windows(f.stall_windows_s, links::OutageKind::stall);
  return c;
}

// Hands the link's deliveries to a firmware as lockstep byte runs (exact to
// the microsecond, never early: rig/links/byte_runs.hpp).
bool deliver_bytes(rig::process::FirmwareProcess& fw, uint8_t usart,
                   const std::vector<links::Delivery>& d, const links::LineConfig& line,
                   std::string& error) {
  std::vector<uint8_t> bytes;
  size_t at = 0;
  for (const auto& run : links::to_byte_runs(d, usart, links::char_spacing_ns(line))) {
    bytes.resize(run.count);
    for (uint16_t k = 0; k < run.count; ++k) bytes[k] = d[at + k].value;
    if (!fw.deliver_usart(usart, bytes.data(), run.count, run.first_us, run.spacing_ns, error))
      return false;
    at += run.count;
  }
  return true;
}

// The rig's own decode of what the detector sent (before the link's faults):
// the LGMD state for the timeline and the escape commands for the verdict.
class DetectorTap {
 public:
  void push(const uint8_t* bytes, const protocols::lockstep::ByteRun& run, TrialOutcome& o) {
    for (uint32_t i = 0; i < run.count; ++i) {
      auto ev = decoder_.push(bytes[i]);
      while (ev != protocols::DetectorLinkDecoder::Event::none) {
        if (ev == protocols::DetectorLinkDecoder::Event::lgmd_result) {
          latest_ = decoder_.lgmd_result();
          have_ = true;
          const auto cmd = latest_.collision ? latest_.escape : protocols::EscapeCommand::none;
          if (cmd != protocols::EscapeCommand::none && cmd != last_command_) {
            o.escapes.push_back({static_cast<double>(protocols::lockstep::byte_time_us(run, i)) * 1e-6,
                                 cmd, latest_.seq});
          }
          last_command_ = cmd;
        }
        ev = decoder_.poll();
      }
    }
  }
  bool have() const { return have_; }
  const protocols::LgmdResult& latest() const { return latest_; }
  protocols::DetectorLinkStats stats() const { return decoder_.stats(); }

 private:
  protocols::DetectorLinkDecoder decoder_;
  protocols::LgmdResult latest_{};
  bool have_ = false;
  protocols::EscapeCommand last_command_ = protocols::EscapeCommand::none;
};

Eigen::Vector3d rpy_deg(const Eigen::Quaterniond& q) {
  // ZYX (yaw, pitch, roll) of body -> world.
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -r(2, 0))));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw) * (180.0 / M_PI);
}

// utime + stime of a live process, from /proc/PID/stat (fields 14 and 15).
double process_cpu_s(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t paren = stat.rfind(')');
  if (paren == std::string::npos) return 0;
  std::istringstream fields(stat.substr(paren + 2));
  std::string f;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::stoull(f);
    if (i == 15) stime = std::stoull(f);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string describe_failure(rig::process::FirmwareProcess& fw,
                             const rig::process::QuantumResult& q) {
  std::string m = q.message;
  const std::string& err = fw.stderr_text();
  if (!err.empty()) m += " (its stderr ends: " + err.substr(err.size() > 300 ? err.size() - 300 : 0) + ")";
  return m;
}

}  // namespace

std::optional<TrialReport> run_trial(const scenario::Scenario& scenario_in,
                                     const TrialOptions& options, std::string& error) {
  const auto wall0 = Clock::now();
  scenario::Scenario sc = scenario_in;
  if (options.seed) sc.seed = *options.seed;

  for (const auto* exe : {&options.fc_executable, &options.detector_executable}) {
    if (::access(exe->c_str(), X_OK) != 0) {
      error = "firmware '" + *exe + "' is not an executable file";
      return std::nullopt;
    }
  }
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec || !fs::is_directory(options.out_dir)) {
    error = "cannot create the output folder " + options.out_dir + ": " + ec.message();
    return std::nullopt;
  }
  const fs::path out(options.out_dir);

  // --- the world and the rig's side of every bus --------------------------
  world::WorldSpec wspec;
  try {
    wspec = world_spec_from(sc);
  } catch (const world::VehicleFileError& e) {
    error = e.what();
    return std::nullopt;
  }
  if (options.physics_step_us == 0 || options.quantum_us % options.physics_step_us != 0) {
    error = "the quantum (" + std::to_string(options.quantum_us) +
            " us) must be a multiple of the physics step (" +
            std::to_string(options.physics_step_us) + " us)";
    return std::nullopt;
  }
  wspec.step_s = options.physics_step_us * 1e-6;
  std::unique_ptr<world::World> world;
  std::unique_ptr<MotorHarness> harness;
  try {
    world = std::make_unique<world::World>(wspec);
    harness = std::make_unique<MotorHarness>(wspec.vehicle);
  } catch (const std::exception& e) {
    error = std::string("scene: ") + e.what();
    return std::nullopt;
  }

  std::ofstream timeline_file(out / "timeline.csv", std::ios::binary);
  std::ofstream link_log(out / "link_detector_fc.log", std::ios::binary);
  std::ofstream fc_candump(out / "sensor_bus_fc.candump", std::ios::binary);
  std::ofstream det_candump(out / "sensor_bus_detector.candump", std::ios::binary);
  std::ofstream ground_station(out / "ground_station.csv", std::ios::binary);
  std::ofstream console(out / "console_fc.log", std::ios::binary);
  std::ofstream camera_index;  // camera/frames.csv: which saved frame is which VSYNC
  if (!timeline_file || !link_log || !fc_candump || !det_candump || !ground_station || !console) {
    error = "cannot write into " + options.out_dir;
    return std::nullopt;
  }

  links::LinkConfig lc;
  lc.name = "detector_fc";
  lc.end_a = "detector";
  lc.end_b = "fc";
  lc.line.baud = sc.detector_link.baud;
  // Both firmwares run a quantum at the same time, so a byte the detector
  // finishes inside quantum k can reach the FC in quantum k+1 at the
  // earliest: the rig adds one quantum of latency to the line (1 ms by
  // default, deterministic), on top of the scenario's. Without it every byte
  // would be "late" and delivered at the start of the next quantum instead.
  lc.line.latency_ns =
      static_cast<links::TimeNs>(std::llround(sc.detector_link.latency_s * 1e9)) +
      links::ns_from_us(options.quantum_us);
  lc.a_to_b = faults_from(sc.detector_link.faults);
  lc.seed = sc.seed * 31 + 7;
  std::unique_ptr<links::Link> link;
  try {
    link = std::make_unique<links::Link>(lc, &link_log);
  } catch (const std::exception& e) {
    error = std::string("links.detector_fc: ") + e.what();
    return std::nullopt;
  }

  FcPeripherals fc_io(sc.seed, fc_candump, ground_station);
  std::unique_ptr<DetectorPeripherals> det_io;
  try {
    det_io = std::make_unique<DetectorPeripherals>(
        sc.camera, *world, det_candump, "/lgmd-rig-" + std::to_string(::getpid()) + "-camera");
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }

  // --- the two firmware processes ----------------------------------------
  rig::process::FirmwareSpec fc_spec;
  fc_spec.name = "fc-firmware";
  fc_spec.executable = options.fc_executable;
  fc_spec.usarts = {{kFcDetectorUsart, sc.detector_link.baud}, {kFcConsoleUsart, 115200}};
  fc_spec.cans = {{1, sc.sensor_bus == scenario::SensorBus::socketcan ? sc.can_interface : ""}};
  fc_spec.node_id = kFcNode;
  fc_spec.seed = sc.seed;
  fc_spec.extra_args = {"--i2c1=can1", "--spi1=can1", "--gpio=can1"};
  fc_spec.reply_timeout_ms = options.reply_timeout_ms;

  rig::process::FirmwareSpec det_spec;
  det_spec.name = "lgmd-detector";
  det_spec.executable = options.detector_executable;
  det_spec.usarts = {{kDetectorUsart, sc.detector_link.baud}};
  det_spec.cans = {{1, ""}};
  det_spec.camera_shm = det_io->shm_name();
  det_spec.node_id = kDetectorNode;
  det_spec.seed = sc.seed;
  det_spec.extra_args = {"--i2c2=can1"};
  det_spec.reply_timeout_ms = options.reply_timeout_ms;

  auto fc = rig::process::FirmwareProcess::launch(fc_spec, error);
  if (!fc) return std::nullopt;
  auto det = rig::process::FirmwareProcess::launch(det_spec, error);
  if (!det) return std::nullopt;
  fc->set_bus_handler(fc_io.bus_handler());
  det->set_bus_handler(det_io->bus_handler());
  rig::process::Lockstep lockstep;
  lockstep.add(*fc);
  lockstep.add(*det);

  // The mission goes to the FC's console at start, as an operator would type it.
  {
    const std::string lines = mission_console_lines(sc);
    const uint32_t byte_ns = 10'000'000'000u / 115200u;
    if (!fc->deliver_usart(kFcConsoleUsart, reinterpret_cast<const uint8_t*>(lines.data()),
                           lines.size(), 1 + byte_ns / 1000, byte_ns, error))
      return std::nullopt;
  }

  // --- the loop ------------------------------------------------------------
  TrialReport report;
  TrialOutcome& o = report.outcome;
  o.scenario = sc.name;
  o.seed = sc.seed;
  TimelineWriter timeline(timeline_file);
  Timeline rows;
  DetectorTap tap;
  std::string console_line;
  const TimeUs q = options.quantum_us;
  const TimeUs end_us = static_cast<TimeUs>(std::llround(sc.duration_s * 1e6));
  TimeUs t = 0;
  TimeUs next_row_us = 0;
  TimeUs stop_us = end_us;
  size_t collisions_seen = 0;
  uint64_t lgmd_reports_seen = 0;  // FC lgmd telemetry frames already looked at
  bool failed = false;

  while (t < stop_us) {
    const TimeUs t_next = t + q;
    const auto phase0 = Clock::now();
    const world::TrueState state = world->true_state();
    fc_io.update(*world, state, t);

    // Camera: a frame whose VSYNC falls in this quantum.
    if (!det_io->poll_configuration(t, error)) {
      o.firmware_failure = error;
      failed = true;
      break;
    }
    const auto render0 = Clock::now();
    if (det_io->streaming() && det_io->next_frame_us() <= t_next) {
      const TimeUs before = det_io->next_frame_us();
      det_io->deliver_frame(state, *det);
      const uint32_t n = det_io->frames_delivered();
      if (options.save_camera_every > 0 && n > 0 && (n - 1) % options.save_camera_every == 0) {
        char name[48];
        std::snprintf(name, sizeof name, "frame_%05u.png", n - 1);
        if (!camera_index.is_open()) {
          fs::create_directories(out / "camera", ec);
          camera_index.open(out / "camera" / "frames.csv", std::ios::binary);
          camera_index << "frame,vsync_s,file\n";
        }
        cv::imwrite((out / "camera" / name).string(), det_io->last_image());
        char row[96];
        std::snprintf(row, sizeof row, "%u,%.6f,%s\n", n - 1, static_cast<double>(before) * 1e-6, name);
        camera_index << row;
      }
      if (det_io->next_frame_us() <= before) {  // the injector must move on
        o.firmware_failure = "camera: the frame schedule did not advance";
        failed = true;
        break;
      }
    }
    const double render_this_s = seconds_since(render0);
    report.render_s += render_this_s;

    // Detector -> FC bytes due in this quantum.
    const auto due = link->take_due(links::Direction::a_to_b, links::ns_from_us(t_next));
    if (!deliver_bytes(*fc, kFcDetectorUsart, due, lc.line, error)) {
      o.firmware_failure = "fc-firmware USART2: " + error;
      failed = true;
      break;
    }
    report.other_s += seconds_since(phase0) - render_this_s;

    const auto fw0 = Clock::now();
    auto results = lockstep.run_until(t_next);
    report.firmware_s += seconds_since(fw0);
    rig::process::FirmwareProcess* procs[2] = {fc.get(), det.get()};
    for (size_t k = 0; k < results.size(); ++k) {
      if (!results[k].ok()) {
        o.firmware_failure = describe_failure(*procs[k], results[k]);
        failed = true;
      }
    }
    if (failed) break;

    const auto io0 = Clock::now();
    // The detector's output: into the link model, and the rig's own decode.
    {
      const auto& d = results[1].done;
      const auto& bytes = results[1].tx[kDetectorUsart - 1];
      size_t at = 0;
      for (uint8_t r = 0; r < d.n_tx_runs; ++r) {
        const auto& run = d.tx_runs[r];
        if (run.usart != kDetectorUsart) continue;
        link->send(links::Direction::a_to_b, links::sent_ns_of_run(run, lc.line),
                   std::span<const uint8_t>(bytes.data() + at, run.count));
        tap.push(bytes.data() + at, run, o);
        at += run.count;
      }
    }
    // The FC's console.
    {
      for (const uint8_t c : results[0].tx[kFcConsoleUsart - 1]) {
        if (c == '\n') {
          char stamp[32];
          std::snprintf(stamp, sizeof stamp, "%.6f ", static_cast<double>(t_next) * 1e-6);
          console << stamp << console_line << '\n';
          console_line.clear();
        } else if (c != '\r') {
          console_line += static_cast<char>(c);
        }
      }
    }
    fc_io.collect_telemetry(t_next);
    // An escape was acted on when the FC, in escape mode, reports flying that
    // very command (it keeps the first direction of an episode).
    if (fc_io.estimate().lgmd_reports != lgmd_reports_seen) {
      lgmd_reports_seen = fc_io.estimate().lgmd_reports;
      const FcEstimate& fe = fc_io.estimate();
      if (fe.have_status && fe.status.mode == protocols::FlightMode::escape) {
        const double now_s = static_cast<double>(t_next) * 1e-6;
        const protocols::EscapeCommand flying = fe.lgmd.last_command;
        for (auto& e : o.escapes)
          if (e.command == flying && e.t_s <= now_s && now_s - e.t_s <= kEscapeActWindow_s) e.acted = true;
      }
    }
    // The detector needs nothing of the next quantum's world unless a camera
    // frame is due in it: grant it that quantum now, so that it runs while
    // the world steps (the same grant as it would get next, only sooner).
    if (det_io->streaming() && det_io->next_frame_us() > t_next + q && t_next + q <= stop_us) {
      rig::process::QuantumResult ahead;
      if (!det->grant_ahead(t_next + q, ahead)) {
        o.firmware_failure = describe_failure(*det, ahead);
        failed = true;
        break;
      }
    }
    report.other_s += seconds_since(io0);

    // Physics to t_next in steps; each ESC pulse change takes effect at the
    // first step that starts at or after its time.
    const auto ph0 = Clock::now();
    {
      const auto& d = results[0].done;
      uint16_t next_pwm = 0;
      for (TimeUs ts = t; ts < t_next; ts += options.physics_step_us) {
        for (; next_pwm < d.n_pwm_events && d.pwm_events[next_pwm].time_us <= ts; ++next_pwm)
          harness->set_pulse_us(d.pwm_events[next_pwm].channel, d.pwm_events[next_pwm].pulse_us);
        world->set_rotor_loads(harness->step(wspec.step_s));
        world->step();
      }
      for (; next_pwm < d.n_pwm_events; ++next_pwm)  // changes in the last step's span
        harness->set_pulse_us(d.pwm_events[next_pwm].channel, d.pwm_events[next_pwm].pulse_us);
    }
    report.physics_s += seconds_since(ph0);
    t = t_next;

    const auto& col = world->collisions();
    for (; collisions_seen < col.size(); ++collisions_seen) {
      o.collisions.push_back({col[collisions_seen].time_s, col[collisions_seen].object});
      stop_us = std::min(stop_us, t + static_cast<TimeUs>(options.stop_after_collision_s * 1e6));
    }

    if (t >= next_row_us) {
      next_row_us += options.timeline_period_us;
      const world::TrueState s = world->true_state();
      TimelineRow row;
      row.t_s = static_cast<double>(t) * 1e-6;
      row.pos_m = {s.position_m.x(), s.position_m.y(), s.position_m.z()};
      row.vel_mps = {s.velocity_mps.x(), s.velocity_mps.y(), s.velocity_mps.z()};
      const Eigen::Vector3d rpy = rpy_deg(s.attitude);
      row.rpy_deg = {rpy.x(), rpy.y(), rpy.z()};
      const FcEstimate& e = fc_io.estimate();
      row.est_pos_m = {e.position.x_mm * 1e-3, e.position.y_mm * 1e-3, e.position.z_mm * 1e-3};
      row.est_vel_mps = {e.position.vx_mmps * 1e-3, e.position.vy_mmps * 1e-3,
                         e.position.vz_mmps * 1e-3};
      row.est_rpy_deg = {e.attitude.roll_cdeg * 0.01, e.attitude.pitch_cdeg * 0.01,
                         e.attitude.yaw_cdeg * 0.01};
      row.fc_mode = e.have_status ? protocols::to_string(e.status.mode) : "";
      for (int ch = 0; ch < 4; ++ch) row.motor_us[static_cast<size_t>(ch)] = harness->pulse_us(ch);
      if (tap.have()) {
        const auto& r = tap.latest();
        row.u = r.u_potential;
        row.d = r.d_potential;
        row.l = r.l_potential;
        row.r = r.r_potential;
        row.kappa = r.kappa;
        row.spike = r.spike;
        row.collision = r.collision;
        row.command = protocols::to_string(r.collision ? r.escape : protocols::EscapeCommand::none);
      }
      row.clearance_m = world->clearance_m();
      timeline.write(row);
      rows.push_back(row);
    }
  }

  o.sim_time_s = static_cast<double>(t) * 1e-6;
  o.completed = !failed && (t >= end_us || !o.collisions.empty());
  o.min_clearance_m = world->min_clearance_m();
  for (const auto& c : world->clearances()) {
    if (c.min_m <= o.min_clearance_m) {
      o.min_clearance_to = c.name;
      o.min_clearance_t_s = c.time_s;
    }
  }

  if (fc->alive()) report.fc_cpu_s = process_cpu_s(fc->pid());
  if (det->alive()) report.detector_cpu_s = process_cpu_s(det->pid());
  // Shut both down and keep what they said.
  for (auto* fw : {fc.get(), det.get()}) {
    if (!failed) {
      const auto last = fw->shutdown();
      if (last.outcome != rig::process::Outcome::exited || last.exit_status != 0) {
        if (o.firmware_failure.empty())
          o.firmware_failure = fw->name() + " did not end cleanly at shutdown: " + last.message;
      }
    }
    write_text(out / (fw->name() + ".stderr"), fw->stderr_text());
  }
  if (!console_line.empty()) console << "(unterminated) " << console_line << '\n';

  const auto link_stats = tap.stats();
  const auto& lcnt = link->counts(links::Direction::a_to_b);
  o.counters = {
      {"detector_frames_rendered", det_io->frames_delivered()},
      {"detector_link_results_decoded", link_stats.lgmd_results},
      {"detector_link_heartbeats_decoded", link_stats.heartbeats},
      {"fc_sensor_bus_requests", fc_io.server().stats().requests},
      {"fc_sensor_bus_bad_requests", fc_io.server().stats().bad_requests},
      {"detector_sensor_bus_requests", det_io->server().stats().requests},
      {"telemetry_packets", fc_io.telemetry_packets()},
      {"telemetry_undecodable", fc_io.telemetry_bad()},
  };
  for (const auto& field : links::kFaultCountFields)
    o.counters.push_back({std::string("link_detector_fc_") + field.name, lcnt.*field.member});
  o.counters.push_back({"detector_link_crc_errors_seen_by_rig", link_stats.framing.bad_crc});
  o.wall_time_s = seconds_since(wall0);

  report.verdict = judge(sc.pass, o);
  report.out_dir = options.out_dir;
  write_text(out / "verdict.json", verdict_json(report.verdict, o));
  if (options.write_plots) {
    std::string plot_error;
    if (!write_trajectory_png(sc, rows, o, (out / "trajectory.png").string(), plot_error) ||
        !write_potentials_png(sc, rows, o, detector::flight_model_params().t_s, (out / "potentials.png").string(),
                              plot_error)) {
      report.verdict.passed = false;
      report.verdict.reasons.push_back("plot: " + plot_error);
      write_text(out / "verdict.json", verdict_json(report.verdict, o));
    }
  }
  return report;
}

}  // namespace rig::trial
