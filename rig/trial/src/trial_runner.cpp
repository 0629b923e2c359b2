#include "rig/trial/trial_runner.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "detector/flight_params.hpp"
#include "rig/board/image_digest.hpp"
#include "rig/endpoint/device_endpoint.hpp"
#include "rig/links/link.hpp"
#include "rig/lockstep/quantum_clock.hpp"
#include "rig/process/firmware_process.hpp"
#include "rig/process/free_running_process.hpp"
#include "rig/telemetry_out/mavlink_stream.hpp"
#include "rig/trial/detector_bench.hpp"
#include "rig/trial/fc_bench.hpp"
#include "rig/trial/link_faults.hpp"
#include "rig/trial/link_tap.hpp"
#include "rig/trial/mission_console.hpp"
#include "rig/trial/motor_harness.hpp"
#include "rig/trial/param_upload.hpp"
#include "rig/trial/plots.hpp"
#include "rig/trial/process_fault_injector.hpp"
#include "rig/trial/quantum_loop.hpp"
#include "rig/trial/realtime_loop.hpp"
#include "rig/trial/radio_air_path.hpp"
#include "rig/trial/trial_outputs.hpp"
#include "rig/trial/world_from_scenario.hpp"
#include "rig/world/vehicle_params_file.hpp"
#include "rig/world/world.hpp"

namespace rig::trial {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The telemetry radio's name, for --tap (the detector link's is its config's).
constexpr const char* kRadioLink = "radio";

// The detector -> FC link as the scenario describes it. Both firmwares run a
// quantum at the same time, so a byte the detector finishes inside quantum k
// can reach the FC in quantum k+1 at the earliest: the rig adds one quantum
// of latency to the line (2 ms by default, deterministic), on top of the
// scenario's. Without it every byte would be "late" and delivered at the
// start of the next quantum instead.
links::LinkConfig detector_link_config(const scenario::Scenario& sc, uint32_t quantum_us, bool realtime) {
  links::LinkConfig lc;
  lc.name = "detector_fc";
  lc.end_a = "detector";
  lc.end_b = "fc";
  lc.line.baud = sc.detector_link.baud;
  lc.line.latency_ns = static_cast<links::TimeNs>(std::llround(sc.detector_link.latency_s * 1e9)) +
                       (realtime ? 0 : links::ns_from_us(quantum_us));  // realtime: no quanta
  lc.a_to_b = faults_from(sc.detector_link.faults);
  lc.seed = sc.seed * 31 + 7;
  return lc;
}

// Both firmwares asked to end; what they said goes to their .stderr files.
template <class Endpoint, class Shutdown>
void shut_down(Endpoint& fw, bool failed, bool gone, TrialOutcome& o, TrialOutputs& out, std::string& outputs_error,
               Shutdown do_shutdown) {
  if (!failed && !gone) {
    const auto last = do_shutdown(fw);
    if ((last.outcome != endpoint::Outcome::exited || last.exit_status != 0) && o.firmware_failure.empty())
      o.firmware_failure = fw.name() + " did not end cleanly at shutdown: " + last.message;
  }
  std::string error;
  if (!out.write_stderr(fw.name(), fw.stderr_text(), error)) outputs_error += (outputs_error.empty() ? "" : "; ") + error;
}

void count(const DetectorTap& detector_tap, FcBench& fc, DetectorBench& det, const links::Link& link,
           const RadioAirPath& radio, const ProcessFaultInjector& processes, const scenario::Scenario& sc,
           const telemetry_out::MavlinkStream* mavlink, const std::vector<std::unique_ptr<LinkTap>>& taps,
           TrialOutcome& o) {
  const auto link_stats = detector_tap.stats();
  const auto& lcnt = link.counts(links::Direction::a_to_b);
  o.counters = {
      {"detector_frames_rendered", det.io().frames_delivered()},
      {"detector_link_results_decoded", link_stats.lgmd_results},
      {"detector_link_heartbeats_decoded", link_stats.heartbeats},
      {"detector_link_param_acks_decoded", link_stats.param_acks},
      {"fc_sensor_bus_requests", fc.io().server().stats().requests},
      {"fc_sensor_bus_bad_requests", fc.io().server().stats().bad_requests},
      {"detector_sensor_bus_requests", det.io().server().stats().requests},
      {"telemetry_packets", fc.io().telemetry_packets()},
      {"telemetry_undecodable", fc.io().telemetry_bad()},
  };
  for (const auto& field : links::kFaultCountFields)
    o.counters.push_back({std::string("link_detector_fc_") + field.name, lcnt.*field.member});
  o.counters.push_back({"detector_link_crc_errors_seen_by_rig", link_stats.framing.bad_crc});
  // What the FC saw of the same faults, from its latest faults telemetry
  // (its USART's framing errors count in link_framing_errors).
  o.counters.push_back({"fc_reported_link_crc_errors", fc.io().estimate().faults.link_crc_errors});
  o.counters.push_back({"fc_reported_link_framing_errors", fc.io().estimate().faults.link_framing_errors});
  for (const auto& field : links::kFaultCountFields)
    o.counters.push_back({std::string("link_radio_") + field.name, radio.counts().*field.member});
  o.counters.push_back({"radio_attempts", radio.attempts()});
  for (auto& c : fc.board_counters()) o.counters.push_back(std::move(c));  // a board FC's buses
  o.counters.push_back({"radio_attempts_spoilt_by_link_faults", radio.attempts_spoilt()});
  o.faults_not_applied = faults_not_applied(sc.detector_link.faults, lcnt, "links.detector_fc.faults.");
  for (auto& f : faults_not_applied(sc.radio_link.faults, radio.counts(), "links.radio.faults."))
    o.faults_not_applied.push_back(std::move(f));
  for (auto& c : fc.io().sensor_faults()->counters()) o.counters.push_back(std::move(c));
  for (auto& f : fc.io().sensor_faults()->not_applied()) o.faults_not_applied.push_back(std::move(f));
  // sensor_bus.faults
  for (auto& c : fc.io().bus_faults()->counters()) o.counters.push_back(std::move(c));
  for (auto& f : fc.io().bus_faults()->not_applied()) o.faults_not_applied.push_back(std::move(f));
  o.bus_outage_s = fc.io().bus_faults()->first_outage_s();
  for (auto& c : det.io().faults()->counters()) o.counters.push_back(std::move(c));
  for (auto& f : det.io().faults()->not_applied()) o.faults_not_applied.push_back(std::move(f));
  for (auto& c : processes.counters()) o.counters.push_back(std::move(c));
  for (auto& f : processes.not_applied()) o.faults_not_applied.push_back(std::move(f));
  o.process_faults = processes.records();
  for (const auto& tap : taps) {
    o.counters.push_back({"tap_" + tap->link() + "_bytes", tap->bytes()});
    o.counters.push_back({"tap_" + tap->link() + "_dropped_bytes", tap->dropped()});
  }
  if (mavlink) {  // --mavlink-udp: one datagram per MAVLink frame
    o.counters.push_back({"mavlink_udp_datagrams_sent", mavlink->stats().frames - mavlink->stats().dropped});
    o.counters.push_back({"mavlink_udp_datagrams_failed", mavlink->stats().dropped});
  }
}

void record_clearance(const world::World& world, TrialOutcome& o) {
  o.min_clearance_m = world.min_clearance_m();
  for (const auto& c : world.clearances()) {
    if (c.min_m <= o.min_clearance_m) {
      o.min_clearance_to = c.name;
      o.min_clearance_t_s = c.time_s;
    }
  }
}


// The finish both loops share: the verdict judged and written after the
// logs are flushed, then the plots.
void finish_report(const scenario::Scenario& sc, const TrialOptions& options, TrialOutputs& outputs,
                   const Timeline& timeline, std::string outputs_error, TrialReport& report) {
  TrialOutcome& o = report.outcome;
  report.verdict = judge(sc.pass, o);
  report.out_dir = options.out_dir;
  // The logs are flushed before the verdict is written, so a verdict never
  // stands beside logs that a full disk cut short without saying so.
  std::string flush_error;
  if (!outputs.flush(flush_error)) outputs_error += (outputs_error.empty() ? "" : "; ") + flush_error;
  if (!outputs_error.empty()) {
    report.verdict.passed = false;
    report.verdict.reasons.push_back("outputs: " + outputs_error);
  }
  if (!outputs.write_verdict(verdict_json(report.verdict, o), report.verdict_error)) return;
  if (options.write_plots) {
    const std::string dir = outputs.dir().string();
    std::string plot_error;
    if (!write_trajectory_png(sc, timeline, o, dir + "/trajectory.png", plot_error) ||
        !write_potentials_png(sc, timeline, o, detector::flight_model_params().t_s, dir + "/potentials.png",
                              plot_error)) {
      report.verdict.passed = false;
      report.verdict.reasons.push_back("plot: " + plot_error);
      outputs.write_verdict(verdict_json(report.verdict, o), report.verdict_error);
    }
  }
}

// --realtime: both firmwares free-running, the world on the wall clock.
std::optional<TrialReport> run_realtime(const scenario::Scenario& sc, const TrialOptions& options,
                                        Clock::time_point wall0, world::World& world, MotorHarness& motors,
                                        TrialOutputs& outputs, links::Link& link, const links::LinkConfig& lc,
                                        FcBench& fc_bench, DetectorBench& det_bench, const RadioAirPath& radio_air,
                                        const telemetry_out::MavlinkStream* mavlink,
                                        const std::vector<std::unique_ptr<LinkTap>>& taps, std::string& error) {
  std::unique_ptr<endpoint::FreeRunningEndpoint> fc;
  endpoint::FcDeviceEndpoint* fc_device = nullptr;  // its bus counts, for the verdict
  std::string fc_image = options.fc_executable;
  if (!options.fc_device) {
    auto fc_spec = fc_bench.firmware_spec(options.fc_executable, options.reply_timeout_ms);
    fc_spec.extra_args.push_back("--pwm=can1");  // its ESC outputs: motor reports on the sensor bus
    fc = rig::process::FreeRunningProcess::launch(fc_spec, error);
  } else {
    endpoint::FcDeviceWiring w = *options.fc_device;
    w.link_usart = FcBench::kDetectorUsart;
    w.link_baud = sc.detector_link.baud;
    w.console_usart = FcBench::kConsoleUsart;
    w.console_baud = FcBench::kConsoleBaud;
    auto dev = endpoint::FcDeviceEndpoint::open("fc-firmware", w, error);
    if (!dev) {
      error = "--board fc=" + w.link_path + ": " + error;
      return std::nullopt;
    }
    fc_device = dev.get();
    fc_image = w.link_path + " (console " + w.console_path + ", sensor bus " + w.can_interface + ")";
    if (options.announce)
      options.announce("fc: device " + w.link_path + " (USART" + std::to_string(w.link_usart) + ", " +
                       std::to_string(w.link_baud) + " baud), console " + w.console_path + " (USART" +
                       std::to_string(w.console_usart) + ", " + std::to_string(w.console_baud) +
                       " baud), sensor bus " + dev->can_summary());
    fc = std::move(dev);
  }
  if (!fc) return std::nullopt;
  std::unique_ptr<endpoint::FreeRunningEndpoint> det;
  if (options.detector_device.empty()) {
    det = rig::process::FreeRunningProcess::launch(
        det_bench.firmware_spec(options.detector_executable, options.reply_timeout_ms), error);
  } else {
    // The board's camera and SCCB are its own: the rig's camera port stays
    // unconfigured and renders nothing.
    auto dev = endpoint::DeviceEndpoint::open("lgmd-detector", options.detector_device, DetectorBench::kLinkUsart,
                                              sc.detector_link.baud, error);
    if (dev) det = std::make_unique<endpoint::DeviceEndpoint>(std::move(*dev));
    else error = "--board detector=" + options.detector_device + ": " + error;
  }
  if (!det) return std::nullopt;
  fc->set_bus_handler(fc_bench.io().bus_handler());
  det->set_bus_handler(det_bench.io().bus_handler());
  // The mission, typed on the console at once (the PTY holds it until the
  // FC reads it).
  const std::string mission = mission_console_lines(sc);
  if (!fc->write_usart(FcBench::kConsoleUsart, reinterpret_cast<const uint8_t*>(mission.data()), mission.size(),
                       error))
    return std::nullopt;

  TrialReport report;
  TrialOutcome& o = report.outcome;
  o.scenario = sc.name;
  o.seed = sc.seed;
  o.firmwares = {FirmwareRun{fc->name(), fc->kind(), fc_image, ""},
                 FirmwareRun{det->name(), det->kind(),
                             options.detector_device.empty() ? options.detector_executable : options.detector_device,
                             ""}};
  std::optional<ParamUpload> params;
  if (sc.lgmd.params) params.emplace(*sc.lgmd.params, sc.lgmd.params_source);
  RealtimeOptions ro;
  ro.duration_us = static_cast<uint64_t>(std::llround(sc.duration_s * 1e6));
  ro.physics_step_us = options.physics_step_us;
  ro.timeline_period_us = options.timeline_period_us;
  ro.stop_after_collision_s = options.stop_after_collision_s;
  ro.max_behind_us = uint64_t{options.max_behind_ms} * 1000u;
  ro.step_load_us = options.realtime_step_load_us;
  RealtimeLoop loop(RealtimeParts{world, motors, link, lc.line, fc_bench, det_bench, *fc, *det, outputs,
                                  params ? &*params : nullptr},
                    ro, options.interrupt);
  const bool failed = !loop.run(o);
  if (params) o.lgmd_params = params->record();
  o.sim_time_s = static_cast<double>(loop.now_us()) * 1e-6;
  o.completed = !failed && o.interrupted_by_signal == 0 && (loop.reached_end() || !o.collisions.empty());
  o.realtime.steps = loop.now_us() / options.physics_step_us;
  record_clearance(world, o);
  report.fc_cpu_s = fc->cpu_s();
  report.detector_cpu_s = det->cpu_s();
  std::string outputs_error;
  const uint64_t end_us = loop.now_us();
  auto free_shutdown = [end_us](endpoint::FreeRunningEndpoint& fw) { return fw.shutdown(end_us); };
  // A firmware that failed is named already; one that is still running is ended either way.
  shut_down(*fc, failed && !fc->alive(), false, o, outputs, outputs_error, free_shutdown);
  shut_down(*det, failed && !det->alive(), false, o, outputs, outputs_error, free_shutdown);
  loop.console().finish();
  const ProcessFaultInjector no_process_faults(sc.processes);
  count(loop.detector_tap(), fc_bench, det_bench, link, radio_air, no_process_faults, sc, mavlink, taps, o);
  if (fc_device != nullptr) {
    const endpoint::FcDeviceCounts& c = fc_device->counts();
    o.counters.push_back({"fc_device_can_frames_received", c.can_frames_received});
    o.counters.push_back({"fc_device_can_frames_sent", c.can_frames_sent});
    o.counters.push_back({"fc_device_can_frames_rejected", c.can_frames_rejected});
    o.counters.push_back({"fc_device_answers_held", c.answers_held});
    o.counters.push_back({"fc_device_answers_never", c.answers_never});
    o.counters.push_back({"fc_device_motor_reports", c.motor_reports});
  }
  o.counters.push_back({"realtime_line_flags_dropped", o.realtime.line_flags_dropped});
  o.counters.push_back({"realtime_line_noise_delivered", o.realtime.line_flags_noise_delivered});
  o.wall_time_s = seconds_since(wall0);
  report.physics_s = loop.world_s();
  report.firmware_s = o.wall_time_s - loop.world_s();
  finish_report(sc, options, outputs, loop.timeline(), outputs_error, report);
  return report;
}

}  // namespace

std::optional<TrialReport> run_trial(const scenario::Scenario& scenario_in, const TrialOptions& options,
                                     std::string& error) {
  const auto wall0 = Clock::now();
  scenario::Scenario sc = scenario_in;
  if (options.seed) sc.seed = *options.seed;

  if (!options.detector_device.empty() && !options.realtime) {
    error = "--board detector=" + options.detector_device + ": a board runs on its own clock: needs --realtime";
    return std::nullopt;
  }
  if (options.fc_device && !options.realtime) {
    error = "--board fc=" + options.fc_device->link_path + ": a board runs on its own clock: needs --realtime";
    return std::nullopt;
  }
  for (const auto* exe : {&options.fc_executable, &options.detector_executable}) {
    if (exe == &options.fc_executable && (!options.fc_board_image.empty() || options.fc_device)) continue;
    if (exe == &options.detector_executable &&
        (!options.detector_board_image.empty() || !options.detector_device.empty()))
      continue;
    if (::access(exe->c_str(), X_OK) != 0) {
      error = "firmware '" + *exe + "' is not an executable file";
      return std::nullopt;
    }
  }
  // --- the world and the rig's side of every bus --------------------------
  world::WorldSpec wspec;
  try {
    wspec = world_spec_from(sc);
  } catch (const world::VehicleFileError& e) {
    error = e.what();
    return std::nullopt;
  }
  auto clock = lockstep::QuantumClock::make(options.quantum_us, options.physics_step_us,
                                            static_cast<TimeUs>(std::llround(sc.duration_s * 1e6)), error);
  if (!clock) return std::nullopt;
  wspec.step_s = options.physics_step_us * 1e-6;
  std::unique_ptr<world::World> world;
  std::unique_ptr<MotorHarness> motors;
  try {
    world = std::make_unique<world::World>(wspec);
    motors = std::make_unique<MotorHarness>(wspec.vehicle);
  } catch (const std::exception& e) {
    error = std::string("scene: ") + e.what();
    return std::nullopt;
  }
  auto outputs = TrialOutputs::open(options.out_dir, options.save_camera_every, error);
  if (!outputs) return std::nullopt;

  if (options.realtime) {
    // What the wall-clock loop does not drive (yet): say so rather than run
    // a trial that silently leaves it out.
    if (!options.fc_board_image.empty()) error = "--realtime: a board image runs in lockstep only (--firmware fc=board)";
    else if (!options.detector_board_image.empty())
      error = "--realtime: a board image runs in lockstep only (--firmware detector=board)";
    else if (sc.processes.any()) error = "--realtime: process faults (processes.*) are applied in lockstep only";
    else if (sc.sensor_bus == scenario::SensorBus::socketcan)
      error = "--realtime: the sensor bus must be the rig-internal one (sensor_bus: socketcan is lockstep only)";
    if (!error.empty()) return std::nullopt;
  }
  const links::LinkConfig lc = detector_link_config(sc, options.quantum_us, options.realtime);
  std::unique_ptr<links::Link> link;
  try {
    link = std::make_unique<links::Link>(lc, &outputs->link_log());
  } catch (const std::exception& e) {
    error = std::string("links.detector_fc: ") + e.what();
    return std::nullopt;
  }

  std::vector<std::unique_ptr<LinkTap>> taps;
  // The detector link's other direction has a tap of its own, named the
  // other way round: what the detector's USART receives.
  const std::string reverse_name = lc.end_b + "_" + lc.end_a;
  for (const auto& [name, path] : options.taps) {
    if (name != lc.name && name != reverse_name && name != kRadioLink) {
      error = "--tap " + name + "=" + path + ": no link '" + name + "' (the trial's links: " + lc.name + ", " +
              reverse_name + " (its other direction), " + kRadioLink + ")";
      return std::nullopt;
    }
    for (const auto& earlier : taps)
      if (earlier->link() == name) {
        error = "--tap " + name + "=" + path + ": that link already has a tap (" + earlier->path() + ")";
        return std::nullopt;
      }
    auto tap = LinkTap::open(name, path, error);
    if (!tap) return std::nullopt;
    taps.push_back(std::move(tap));
  }
  LinkTap* link_tap = nullptr;     // detector -> FC
  LinkTap* reverse_tap = nullptr;  // FC -> detector
  LinkTap* radio_tap = nullptr;
  for (const auto& tap : taps)
    (tap->link() == kRadioLink ? radio_tap : tap->link() == reverse_name ? reverse_tap : link_tap) = tap.get();
  if (link_tap != nullptr || reverse_tap != nullptr) {
    // What each USART receives, as the line delivered it (faults included).
    link->set_delivery_tap([link_tap, reverse_tap](links::Direction dir, const std::vector<links::Delivery>& due) {
      LinkTap* tap = dir == links::Direction::a_to_b ? link_tap : reverse_tap;
      if (tap == nullptr) return;
      std::vector<uint8_t> bytes(due.size());
      for (size_t i = 0; i < due.size(); ++i) bytes[i] = due[i].value;
      tap->write(bytes.data(), bytes.size());
    });
  }
  if (options.announce) {
    std::string line = "link " + lc.name + ": " +
                       (!options.detector_device.empty() ? "device " + options.detector_device + " (realtime)"
                        : options.fc_device          ? "fc end device " + options.fc_device->link_path + " (realtime)"
                                                     : std::string("emulated")) +
                       ", " + lc.end_a + " USART" +
                       std::to_string(DetectorBench::kLinkUsart) + " -> " + lc.end_b + " USART" +
                       std::to_string(FcBench::kDetectorUsart) + ", " +
                       std::to_string(lc.line.baud) + " baud";
    if (link_tap != nullptr) line += "; tap " + link_tap->path() + " -> " + link_tap->device();
    if (reverse_tap != nullptr)
      line += "; " + reverse_name + " tap " + reverse_tap->path() + " -> " + reverse_tap->device();
    options.announce(line);
    options.announce(std::string("link ") + kRadioLink +
                     ": emulated, fc nRF24L01 (SPI1) -> ground station (ground_station.csv)" +
                     (radio_tap != nullptr ? "; tap " + radio_tap->path() + " -> " + radio_tap->device() : "") +
                     std::string(options.mavlink_udp_port
                                     ? "; MAVLink v2 to udp 127.0.0.1:" + std::to_string(*options.mavlink_udp_port)
                                     : ""));
  }

  FcBench fc_bench(sc, outputs->fc_candump(), outputs->ground_station());
  std::unique_ptr<RadioAirPath> radio_air;  // links.radio.faults, between the nRF24 and the station
  try {
    radio_air = std::make_unique<RadioAirPath>(sc.radio_link.faults, sc.seed * 31 + 11);
  } catch (const std::exception& e) {
    error = std::string("links.radio: ") + e.what();
    return std::nullopt;
  }
  fc_bench.io().set_radio_air_path(radio_air.get());
  if (radio_tap != nullptr)
    fc_bench.io().set_radio_bytes_listener([radio_tap](const uint8_t* data, size_t n) { radio_tap->write(data, n); });
  fc_bench.io().set_sensor_faults(sc.sensors, sc.seed * 31 + 13, options.quantum_us);
  fc_bench.io().set_bus_faults(sc.sensor_bus_faults, sc.seed * 31 + 19);
  auto mavlink = options.mavlink_udp_port ? telemetry_out::MavlinkStream::open(*options.mavlink_udp_port, error)
                                          : std::nullopt;
  if (options.mavlink_udp_port) {
    if (!mavlink) return std::nullopt;
    fc_bench.io().set_telemetry_listener(
        [&mavlink](double t_s, const protocols::TelemetryMessage& m) { mavlink->on_telemetry(t_s, m); });
  }
  std::unique_ptr<DetectorBench> det_bench;
  try {
    det_bench = std::make_unique<DetectorBench>(sc, *world, outputs->detector_candump(),
                                                "/lgmd-rig-" + std::to_string(::getpid()) + "-camera");
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }

  det_bench->io().inject_faults(sc.camera.faults, sc.seed * 31 + 17);
  if (options.realtime)
    return run_realtime(sc, options, wall0, *world, *motors, *outputs, *link, lc, fc_bench, *det_bench, *radio_air,
                        mavlink ? &*mavlink : nullptr, taps, error);

  // --- the two firmware endpoints -----------------------------------------
  std::unique_ptr<endpoint::FirmwareEndpoint> fc;
  rig::board::BoardEndpoint* fc_board = nullptr;  // a board FC, for its emulation figures
  FirmwareRun fc_run{"fc-firmware", "host", options.fc_executable, ""};
  if (options.fc_board_image.empty()) {
    fc = rig::process::FirmwareProcess::launch(fc_bench.firmware_spec(options.fc_executable, options.reply_timeout_ms),
                                               error);
    if (!fc) return std::nullopt;
  } else {
    const auto sha = rig::board::sha256_hex_of_file(options.fc_board_image, error);
    if (!sha) return std::nullopt;
    try {
      // Its own thread pays only beside a detector emulated in the rig's
      // thread; a host detector runs in its own process anyway.
      auto board = fc_bench.board_endpoint(options.fc_board_image,
                                           options.board_threads > 1 && !options.detector_board_image.empty());
      fc_board = board.get();
      fc = std::move(board);
    } catch (const std::exception& e) {
      error = e.what();
      return std::nullopt;
    }
    fc_run = FirmwareRun{fc->name(), fc->kind(), options.fc_board_image, *sha};
  }
  std::unique_ptr<endpoint::FirmwareEndpoint> det;
  rig::board::BoardEndpoint* det_board = nullptr;  // a board detector, for its DCMI counts and cycles
  FirmwareRun det_run{"lgmd-detector", "host", options.detector_executable, ""};
  if (options.detector_board_image.empty()) {
    det = rig::process::FirmwareProcess::launch(
        det_bench->firmware_spec(options.detector_executable, options.reply_timeout_ms), error);
    if (!det) return std::nullopt;
  } else {
    const auto sha = rig::board::sha256_hex_of_file(options.detector_board_image, error);
    if (!sha) return std::nullopt;
    try {
      auto board = det_bench->board_endpoint(options.detector_board_image);
      det_board = board.get();
      det = std::move(board);
    } catch (const std::exception& e) {
      error = e.what();
      return std::nullopt;
    }
    det_run = FirmwareRun{det->name(), det->kind(), options.detector_board_image, *sha};
  }
  det_run.name = det->name();
  // Mapped by both sides now: a crash cannot leak it. A detector that will
  // reboot maps it again by name, so then it lives until the trial ends.
  if (sc.processes.detector != scenario::ProcessFaultKind::reboot) det_bench->io().unlink_shm();
  ProcessFaultInjector process_faults(sc.processes);
  process_faults.set_restart_listener([&](size_t k) {
    if (k == ProcessFaultInjector::kFc) fc_bench.io().firmware_restarted();
    else det_bench->io().firmware_restarted();
  });
  fc->set_bus_handler(fc_bench.io().bus_handler());
  det->set_bus_handler(det_bench->io().bus_handler());
  if (!fc_bench.deliver_mission(*fc, error, options.fc_board_image.empty() ? 0 : FcBench::kBoardMissionAtUs))
    return std::nullopt;

  // --- the loop ------------------------------------------------------------
  TrialReport report;
  TrialOutcome& o = report.outcome;
  o.scenario = sc.name;
  o.seed = sc.seed;
  o.firmwares = {fc_run, det_run};
  // lgmd.params: sent at t = 0, before the camera is even configured, so the
  // set is in force long before the vehicle leaves the floor (param_upload.hpp).
  std::optional<ParamUpload> params;
  if (sc.lgmd.params) params.emplace(*sc.lgmd.params, sc.lgmd.params_source);
  QuantumLoop loop(TrialParts{*world, *motors, *link, lc.line, fc_bench, *det_bench, *fc, *det, *outputs,
                              sc.processes.any() ? &process_faults : nullptr, params ? &*params : nullptr},
                   *clock,
                   options.stop_after_collision_s, options.timeline_period_us, options.interrupt);
  const bool failed = !loop.run(o);
  if (params) o.lgmd_params = params->record();

  // --- the finish ----------------------------------------------------------
  o.sim_time_s = static_cast<double>(loop.clock().now_us()) * 1e-6;
  o.completed = !failed && o.interrupted_by_signal == 0 && (loop.clock().reached_end() || !o.collisions.empty());
  record_clearance(*world, o);
  report.fc_cpu_s = fc->cpu_s();
  report.detector_cpu_s = det->cpu_s();
  for (const auto& [board, run] : {std::pair{fc_board, &o.firmwares[0]}, std::pair{det_board, &o.firmwares[1]}})
    if (board != nullptr) {
      const rig::board::EmulationStats e = board->emulation_stats();
      run->has_emulation = true;
      run->instructions = e.instructions;
      run->cycles = e.cycles;
      run->sleep_cycles = e.sleep_cycles;
      run->poll_skipped_cycles = e.poll_skipped_cycles;
      run->powered_s = e.simulated_s();
      run->core_hz = e.core_hz;
      run->stack_high_water_bytes = e.stack_high_water_bytes;
      run->stack_bytes = e.stack_bytes;
    }
  if (det_board != nullptr) {
    // Read before shutdown, from the board's RAM as it is at the trial's end.
    report.detector_cycles = read_compute_cycles(*det_board);
    if (report.detector_cycles.read) {
      FirmwareRun& run = o.firmwares[1];
      run.has_compute_cycles = true;
      run.frames_processed = report.detector_cycles.frames_processed;
      run.compute_cycles_mean = report.detector_cycles.mean();
      run.compute_cycles_max = report.detector_cycles.max;
    }
  }
  std::string outputs_error;
  auto lockstep_shutdown = [](endpoint::FirmwareEndpoint& fw) { return fw.shutdown(); };
  shut_down(*fc, failed, process_faults.gone(ProcessFaultInjector::kFc), o, *outputs, outputs_error, lockstep_shutdown);
  shut_down(*det, failed, process_faults.gone(ProcessFaultInjector::kDetector), o, *outputs, outputs_error,
            lockstep_shutdown);
  loop.console().finish();
  count(loop.detector_tap(), fc_bench, *det_bench, *link, *radio_air, process_faults, sc, mavlink ? &*mavlink : nullptr, taps, o);
  if (det_board != nullptr) {
    // What reached the board's pixel port: a frame finding no capture armed
    // is missed as the chip misses it, and one sent while the board was off
    // or stuck never reached it.
    const auto dcmi = det_board->dcmi_stats();
    o.counters.push_back({"detector_dcmi_frames_sent", dcmi.frames_sent});
    o.counters.push_back({"detector_dcmi_frames_captured", dcmi.frames_captured});
    o.counters.push_back({"detector_dcmi_frames_missed", dcmi.frames_missed});
    o.counters.push_back({"detector_dcmi_frames_unreceived", det_board->frames_unreceived()});
    o.counters.push_back({"detector_board_system_resets", det_board->system_resets()});
    o.counters.push_back({"detector_sccb_transactions", det_bench->board_sccb().transactions()});
    o.counters.push_back({"detector_sccb_mismatches", det_bench->board_sccb().mismatches()});
  }
  o.wall_time_s = seconds_since(wall0);
  report.physics_s = loop.timing().physics_s;
  report.render_s = loop.timing().render_s;
  report.firmware_s = loop.timing().firmware_s;
  report.other_s = loop.timing().other_s;

  finish_report(sc, options, *outputs, loop.timeline(), outputs_error, report);
  return report;
}

}  // namespace rig::trial
