#include "tools/openloop/openloop_run.hpp"

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>

#include "detector/flight_params.hpp"
#include "detector/ov7670_setup.hpp"
#include "emulators/camera/ov7670.hpp"
#include "emulators/camera/stimulus_injector.hpp"
#include "emulators/stm32f4/profile.hpp"
#include "lgmd/params.hpp"
#include "lgmd/yaml/params_yaml.hpp"
#include "tools/openloop/replay_frame_source.hpp"
#include "tools/openloop/result_rows.hpp"
#include "tools/replay/lgmd_figure.hpp"
#include "protocols/camera_shm.hpp"
#include "protocols/sensor_bus.hpp"
#include "tools/replay/result_csv.hpp"
#include "rig/process/camera_writer.hpp"
#include "rig/board/i2c_target_devices.hpp"
#include "rig/board/image_digest.hpp"
#include "rig/endpoint/lockstep.hpp"
#include "rig/process/firmware_process.hpp"
#include "rig/trial/detector_bench.hpp"
#include "rig/trial/detector_camera_port.hpp"
#include "rig/trial/param_upload.hpp"
#include "rig/links/byte_runs.hpp"
#include "self_path.hpp"
#include "rig/output/output_file.hpp"

namespace tools::openloop {

namespace {

namespace cam = emulators::camera;
using rig::process::TimeUs;

// The mode lgmd-detector configures (its OV7670 set-up) is the mode the
// camera port carries.
constexpr uint16_t kCameraWidth = detector::kCameraWidth;
constexpr uint16_t kCameraHeight = detector::kCameraHeight;
constexpr TimeUs kQuantumUs = 10'000;          // longest quantum between events
constexpr TimeUs kConfigQuietUs = 1'000;       // SCCB silent this long: configured
constexpr TimeUs kConfigDeadlineUs = 5'000'000;  // no configured camera by then: fail
constexpr uint32_t kGraceFrames = 2;           // frame periods after the last frame

struct Collector {
  protocols::DetectorLinkDecoder decoder;
  OpenloopSummary& s;
  void push(const uint8_t* bytes, size_t n, const protocols::lockstep::Done& done, uint8_t usart) {
    // The byte times come from the Done's runs for this USART, in order.
    size_t k = 0;
    for (size_t r = 0; r < done.n_tx_runs; ++r) {
      const auto& run = done.tx_runs[r];
      if (run.usart != usart) continue;
      for (uint32_t i = 0; i < run.count && k < n; ++i, ++k)
        take(decoder.push(bytes[k]), protocols::lockstep::byte_time_us(run, i));
    }
    for (; k < n; ++k) take(decoder.push(bytes[k]), done.now_us);
  }
  void take(protocols::DetectorLinkDecoder::Event e, TimeUs t) {
    using E = protocols::DetectorLinkDecoder::Event;
    for (; e != E::none; e = decoder.poll()) {
      if (e == E::lgmd_result) {
        s.decoded.push_back(decoder.lgmd_result());
        s.result_done_us.push_back(t);
      } else if (e == E::heartbeat) {
        s.heartbeats.push_back(decoder.heartbeat());
        s.heartbeat_done_us.push_back(t);
      } else if (e == E::lgmd_param_ack) {
        s.acks.push_back(decoder.param_ack());
        s.ack_done_us.push_back(t);
      }
    }
  }
};

}  // namespace

int run_openloop(const OpenloopOptions& o, std::ostream& out, std::ostream& err,
                 OpenloopSummary* summary_out) {
  OpenloopSummary local;
  OpenloopSummary& s = summary_out != nullptr ? *summary_out : local;
  s = OpenloopSummary{};
  std::string error;
  auto fail = [&](const std::string& what) {
    err << "lgmd-openloop: " << what << "\n";
    return 1;
  };
  // Outputs are checked before any work: neither may be an input or the
  // other output, nor a folder or other node that cannot take a file.
  const std::vector<std::string> inputs{o.video, o.params_path};
  const std::vector<std::string> plot_inputs{o.video, o.params_path, o.csv_path};
  if (const std::string why = rig::output::refuse_outputs({o.csv_path, o.plot_path}, inputs); !why.empty())
    return fail(why);

  // Without --params the firmware runs its compiled-in flight parameters
  // (detector_firmware flight_params.hpp). With it, the file is read as
  // lgmd-replay reads it (lgmd::Params{} with the file's keys) and sent to
  // the firmware over its USART as an LgmdParamSet; the frames start only
  // once it has acknowledged that very set (rig/trial/param_upload.hpp).
  lgmd::Params params = detector::flight_model_params();
  std::optional<rig::trial::ParamUpload> upload;
  if (!o.params_path.empty()) {
    params = lgmd::Params{};
    if (!lgmd::load_params_yaml(o.params_path, params, error)) return fail(error);
    upload.emplace(params, o.params_path);
  }
  if (o.width != lgmd::kDefaultWidth || o.height != lgmd::kDefaultHeight)
    return fail("--size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                ": lgmd-detector runs its compiled-in model size " +
                std::to_string(lgmd::kDefaultWidth) + "x" + std::to_string(lgmd::kDefaultHeight));

  // The stimulus: lgmd-replay's reader at the model size, replicated onto the sensor.
  std::unique_ptr<ReplayFrameSource> video;
  try {
    video = std::make_unique<ReplayFrameSource>(o.video, o.width, o.height);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  const float fps = video->fps() > 0.0 ? static_cast<float>(video->fps()) : params.frame_rate_hz;

  // The detector's camera connector as a trial wires it (rig/trial), fed
  // from the video instead of the rendered world.
  cam::InjectorOptions inject;
  inject.loops = o.loops;
  inject.optics = cam::Optics::replicate;
  std::unique_ptr<rig::trial::DetectorCameraPort> port;
  try {
    port = std::make_unique<rig::trial::DetectorCameraPort>(*video, inject,
                                                            "/lgmd-openloop-" + std::to_string(::getpid()), nullptr);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  cam::Ov7670& sensor = port->sensor();
  cam::StimulusInjector& injector = port->injector();
  if (o.no_camera) sensor.set_fault(cam::Ov7670Fault::absent);
  if (o.stop_after_frames > 0) sensor.stop_streaming_after(o.stop_after_frames);

  // The same wiring as a trial's detector bench (its pin-out). `sccb` is
  // declared before the endpoint that holds it, so it outlives it.
  rig::board::I2cTargetDevices sccb;
  std::unique_ptr<rig::endpoint::FirmwareEndpoint> fw;
  rig::board::BoardEndpoint* board = nullptr;
  std::string what_runs;  // in the summary line
  if (o.firmware_kind == OpenloopOptions::FirmwareKind::host) {
    const std::string executable = o.firmware.empty() ? self_directory() + "/lgmd-detector" : o.firmware;
    if (::access(executable.c_str(), X_OK) != 0)
      return fail("firmware '" + executable + "' is not an executable (use --firmware PATH)");
    const rig::process::FirmwareSpec spec = rig::trial::DetectorBench::host_firmware_spec(
        executable, port->shm_name(), protocols::kDetectorLinkBaud, 0, rig::process::FirmwareSpec{}.reply_timeout_ms);
    fw = rig::process::FirmwareProcess::launch(spec, error);
    if (!fw) return fail(error);
    s.firmware_kind = "host";
    what_runs = "lgmd-detector";
  } else {
    const auto sha = rig::board::sha256_hex_of_file(o.board_image, error);
    if (!sha) return fail("--board-image: " + error + " (scripts/board-size.sh builds the images)");
    try {
      emulators::stm32f4::MachineConfig machine;
      machine.profile = o.profile_rows > 0;
      auto b = rig::trial::DetectorBench::board_endpoint(o.board_image, sensor, port->shm_name(), sccb, machine);
      board = b.get();
      fw = std::move(b);
    } catch (const std::exception& e) {
      return fail(e.what());
    }
    s.firmware_kind = "board";
    s.board_image = o.board_image;
    s.board_image_sha256 = *sha;
    what_runs = "the board image " + o.board_image;
  }
  port->unlink_shm();  // mapped by both sides now: a crash cannot leak it
  fw->set_bus_handler(port->bus_handler());

  Collector collect{protocols::DetectorLinkDecoder{}, s};
  size_t acks_seen = 0;
  TimeUs now = 0;
  TimeUs stop_at = 0;  // 0: not yet known
  bool ended = false;
  for (;;) {
    // When the next quantum ends: the next VSYNC, or kQuantumUs on.
    TimeUs end = now + kQuantumUs;
    if (upload) {
      for (; acks_seen < s.acks.size(); ++acks_seen)
        upload->on_ack(s.acks[acks_seen], static_cast<double>(s.ack_done_us[acks_seen]) * 1e-6);
      if (auto frame = upload->due(now)) {
        // The bytes arrive one character time apart, the first one character after now.
        const uint32_t spacing_ns = rig::links::char_spacing_ns(rig::links::LineConfig{});
        if (!fw->deliver_usart(rig::trial::DetectorBench::kLinkUsart, frame->data(), frame->size(),
                               now + spacing_ns / 1000 + 1, spacing_ns, error))
          return fail("sending the parameter set: " + error);
      }
      if (!upload->record().accepted()) return fail(upload->record().failure());
      if (!upload->record().last().acked && now >= upload->deadline_us()) return fail(upload->record().failure());
    }
    const bool params_ready = !upload || (upload->record().last().acked && upload->record().accepted());
    if (params_ready && !injector.started() && sensor.stats().resets > 0 && sensor.mode().supported &&
        now >= sensor.last_access_us() + kConfigQuietUs) {
      const cam::SensorMode m = sensor.mode();
      if (m.width != kCameraWidth || m.height != kCameraHeight ||
          m.format != cam::SensorFormat::yuv422)
        return fail("the firmware configured the OV7670 for " + std::to_string(m.width) + "x" +
                    std::to_string(m.height) + " " + cam::to_string(m.format) +
                    ", the camera port carries 160x120 YUV422");
      injector.start(now);
    }
    if (!injector.started() && o.no_camera && now >= 3'000'000) stop_at = now;  // fault trial
    if (!injector.started() && !o.no_camera && now > kConfigDeadlineUs)
      return fail("lgmd-detector did not configure the camera within 5 s of simulated time (" +
                  std::to_string(sensor.stats().writes) + " SCCB writes, mode: " +
                  (sensor.mode().supported ? "ok" : sensor.mode().why_unsupported) + ")");
    if (injector.started() && !ended) end = std::min(end, injector.next_due_us());
    if (stop_at != 0) end = std::min(end, stop_at);
    if (end <= now) end = now + 1;

    if (injector.started() && !ended && injector.next_due_us() == end) {
      cam::SensorMode mode;
      const cam::InjectOutcome got = port->deliver_next(*fw, mode);
      if (got == cam::InjectOutcome::frame) {
        s.frame_vsync_us.push_back(end);
        ++s.frames_sent;
      } else if (got == cam::InjectOutcome::end_of_stimulus ||
                 (got == cam::InjectOutcome::sensor_not_streaming && o.stop_after_frames > 0 &&
                  end >= injector.next_due_us() + 1'000'000)) {
        ended = true;
        stop_at = end + kGraceFrames * mode.frame_period_us;
      } else if (got == cam::InjectOutcome::mode_unsupported) {
        return fail("the OV7670 emulator cannot stream the mode the firmware set: " +
                    injector.last_reason());
      }
      // sensor_not_streaming (a fault knob): time goes on, nothing is delivered.
      if (got == cam::InjectOutcome::sensor_not_streaming && stop_at == 0)
        stop_at = end + 2'000'000;  // watch the firmware report it for 2 s, then stop
    }

    rig::endpoint::QuantumResult q = rig::endpoint::run_until(*fw, end);
    if (!q.ok()) {
      s.firmware_stderr = fw->stderr_text();
      return fail(q.message + (s.firmware_stderr.empty() ? "" : "\nfirmware stderr:\n" + s.firmware_stderr));
    }
    collect.push(q.tx[0].data(), q.tx[0].size(), q.done, 1);
    now = q.done.now_us > end ? q.done.now_us : end;
    if (stop_at != 0 && now >= stop_at) break;
  }
  s.end_us = now;
  for (int r = 0; r < 256; ++r) s.sensor_registers[size_t(r)] = sensor.peek(static_cast<uint8_t>(r));
  for (const auto& w : sensor.write_log()) s.sccb_writes.push_back({w.reg, w.value});
  {
    const cam::SensorMode m = sensor.mode();
    s.sensor_width = m.width;
    s.sensor_height = m.height;
    s.sensor_frame_period_us = m.frame_period_us;
    s.sensor_yuyv = m.supported && m.format == cam::SensorFormat::yuv422 &&
                    m.yuv_order == cam::YuvOrder::yuyv;
  }
  if (board != nullptr) s.compute_cycles = rig::trial::read_compute_cycles(*board);
  std::string profile;
  if (board != nullptr && o.profile_rows > 0)
    profile = emulators::stm32f4::format_profile(
        emulators::stm32f4::profile_by_function(board->image(), board->machine().block_profile()), o.profile_rows);
  s.firmware_cpu_s = fw->cpu_s();
  rig::endpoint::QuantumResult last = fw->shutdown();
  if (last.outcome != rig::endpoint::Outcome::exited || last.exit_status != 0) {
    s.firmware_stderr = fw->stderr_text();
    return fail("lgmd-detector did not end cleanly at shutdown: " + last.message);
  }
  s.results = static_cast<uint32_t>(s.decoded.size());
  s.link = collect.decoder.stats();

  if (upload) s.params = upload->record();
  if (s.link.framing.frames_ok != s.decoded.size() + s.heartbeats.size() + s.acks.size() || s.link.bad_field != 0)
    return fail("the detector link carried damaged frames (" +
                std::to_string(s.link.framing.frames_ok) + " good, " +
                std::to_string(s.link.bad_field) + " with bad fields)");
  // Row k is camera frame k: the shm's sequence numbers start at 1.
  for (size_t k = 0; k < s.decoded.size(); ++k)
    if (s.decoded[k].seq != k + 1)
      return fail("result " + std::to_string(k) + " is for camera frame " +
                  std::to_string(int64_t{s.decoded[k].seq} - 1) + ": frame " + std::to_string(k) +
                  " got no result (dropped by the firmware)");
  if (s.decoded.size() != s.frames_sent)
    return fail(std::to_string(s.frames_sent) + " frames sent, " +
                std::to_string(s.decoded.size()) + " results received");

  std::vector<tools::replay::ResultRow> rows;
  rows.reserve(s.decoded.size());
  for (size_t k = 0; k < s.decoded.size(); ++k)
    rows.push_back(to_row(s.decoded[k], static_cast<uint32_t>(k), fps));
  if (rows.empty() && !(o.no_camera || o.stop_after_frames > 0))
    return fail(o.video + ": no frame reached the firmware");

  tools::replay::ResultCsvWriter csv;
  if (!csv.open(o.csv_path, error, inputs)) return fail(error);
  for (const auto& row : rows)
    if (!csv.write(row, error)) return fail(error);
  if (!csv.commit(error)) return fail(error);
  // After the CSV, so that a plot that cannot be written costs only itself.
  if (!o.plot_path.empty() &&
      !tools::replay::write_lgmd_png(rows, params.t_s, "lgmd-openloop: " + o.video, o.plot_path, error, plot_inputs))
    return fail(error + " (the CSV " + o.csv_path + " was written)");
  out << "lgmd-openloop: " << rows.size() << " frames through " << what_runs << " in "
      << static_cast<double>(s.end_us) / 1e6 << " s simulated, " << s.heartbeats.size()
      << " heartbeats" << (upload ? ", parameters " + o.params_path + " acknowledged" : std::string()) << " (last status 0x" << std::hex
      << (s.heartbeats.empty() ? 0u : unsigned{s.heartbeats.back().status}) << std::dec << ") -> "
      << o.csv_path << "\n";
  if (board != nullptr) {
    const auto& c = s.compute_cycles;
    if (c.read)
      out << "  C-LGMD on the M4: " << static_cast<uint64_t>(c.mean() + 0.5) << " cycles per frame (mean of "
          << c.frames_processed << " frames, max " << c.max
          << "; one emulated cycle per instruction: a lower bound); emulator CPU " << s.firmware_cpu_s << " s\n";
    else
      out << "  C-LGMD cycles per frame not read: " << c.why_not << "\n";
    if (!profile.empty()) out << "  profile of the image (share, instructions, address, function):\n" << profile;
  }
  return 0;
}

}  // namespace tools::openloop
