#include "rig/trial/realtime_loop.hpp"

#include <poll.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "rig/links/byte_runs.hpp"

namespace rig::trial {

namespace {

uint64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000000ull + static_cast<uint64_t>(ts.tv_nsec);
}

std::string ms_text(uint64_t us) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(us) * 1e-3);
  return buf;
}

}  // namespace

RealtimeLoop::RealtimeLoop(RealtimeParts parts, RealtimeOptions options, volatile sig_atomic_t* interrupt)
    : p_(parts),
      opt_(options),
      interrupt_(interrupt),
      stop_us_(options.duration_us),
      console_(parts.outputs.console()),
      timeline_(parts.outputs.timeline(), options.timeline_period_us) {}

bool RealtimeLoop::run(TrialOutcome& o) {
  RealtimeRecord& rt = o.realtime;
  rt.on = true;
  rt.max_behind_us = opt_.max_behind_us;
  std::string error;
  std::vector<pollfd> fds;
  endpoint::FreeRunOutput fc_out, det_out;
  const uint64_t origin_ns = mono_ns();
  const uint64_t step_ns = uint64_t{opt_.physics_step_us} * 1000u;
  while (now_us() < stop_us_) {
    if (interrupt_ != nullptr && *interrupt_ != 0) {
      o.interrupted_by_signal = *interrupt_;
      return true;
    }
    const uint64_t wall_ns = mono_ns() - origin_ns;
    const uint64_t due_ns = (steps_ + 1) * step_ns;  // the step (k, k+1] runs once k+1 has come
    if (wall_ns >= due_ns) {
      const uint64_t late_us = (wall_ns - due_ns) / 1000u;
      if (late_us > rt.worst_late_us) rt.worst_late_us = late_us;
      if (late_us > opt_.physics_step_us) {
        ++rt.late_steps;
        rt.total_late_us += late_us;
      }
      if (late_us > opt_.max_behind_us) {
        rt.fell_behind = "the world step ending at t=" + ms_text(due_ns / 1000u) + " ms started " + ms_text(late_us) +
                         " ms after that time on the wall clock, over the bound of " +
                         ms_text(opt_.max_behind_us) + " ms (--max-behind-ms)";
        return false;
      }
      if (!step(o, error)) {
        o.firmware_failure = error;
        return false;
      }
    }
    // Wait for the firmwares, until the next step or the next delivery. A
    // late world catching up does not wait, but still serves the firmwares
    // between its steps: a board's sensor transaction must not time out
    // because the world is behind.
    const uint64_t next_due_ns = (steps_ + 1) * step_ns;
    uint64_t wake_ns = next_due_ns;
    for (const auto dir : {links::Direction::a_to_b, links::Direction::b_to_a})
      if (const auto next = p_.link.next_delivery_ns(dir); next && *next < wake_ns) wake_ns = *next;
    fds.clear();
    p_.fc.poll_fds(fds);
    const size_t det_first = fds.size();
    p_.detector.poll_fds(fds);
    const uint64_t after_step_ns = mono_ns() - origin_ns;
    const uint64_t wait_ns = wake_ns > after_step_ns ? wake_ns - after_step_ns : 0;
    const timespec ts{static_cast<time_t>(wait_ns / 1000000000ull), static_cast<long>(wait_ns % 1000000000ull)};
    const int pr = ppoll(fds.data(), fds.size(), &ts, nullptr);
    if (pr < 0 && errno != EINTR) {
      o.firmware_failure = std::string("realtime loop: poll: ") + std::strerror(errno);
      return false;
    }
    const uint64_t now_ns = mono_ns() - origin_ns;
    fc_out.clear();
    det_out.clear();
    p_.fc.service(pr > 0 ? fds.data() : nullptr, now_ns / 1000u, fc_out);
    p_.detector.service(pr > 0 ? fds.data() + det_first : nullptr, now_ns / 1000u, det_out);
    for (auto* e : {&p_.fc, &p_.detector}) {
      if (!e->failure().empty()) {
        o.firmware_failure = e->failure();
        return false;
      }
    }
    take(fc_out, det_out, now_ns, o);
    if (!relay(now_ns, o, error)) {
      o.firmware_failure = error;
      return false;
    }
  }
  return true;
}

void RealtimeLoop::take(const endpoint::FreeRunOutput& fc, const endpoint::FreeRunOutput& det, uint64_t wall_ns,
                        TrialOutcome& o) {
  // The detector's bytes enter the link when the rig has read them: they
  // left its TX then, as far as the line is concerned, so each reaches the
  // FC a character time (plus the line's latency) after the rig read it,
  // never in a window already handed over.
  const auto& bytes = det.rx[DetectorBench::kLinkUsart - 1];
  if (!bytes.empty()) {
    const uint32_t spacing_ns = links::char_spacing_ns(p_.line);
    p_.link.send(links::Direction::a_to_b, wall_ns, bytes);
    protocols::lockstep::ByteRun run;
    run.usart = DetectorBench::kLinkUsart;
    run.count = static_cast<uint16_t>(bytes.size() > 0xFFFF ? 0xFFFF : bytes.size());
    run.spacing_ns = spacing_ns;
    run.first_us = (wall_ns + spacing_ns) / 1000u;
    tap_.push(bytes.data(), run, o.escapes);
  }
  // Motor outputs take effect at the next world step, as a pulse change
  // reaches the ESC at its next frame.
  for (const auto& m : fc.motors)
    for (size_t c = 0; c < protocols::kMotorReportChannels; ++c)
      p_.motors.set_pulse_us(static_cast<int>(c), m.pulse_us[c]);
  const auto& console = fc.rx[FcBench::kConsoleUsart - 1];
  console_bytes_.insert(console_bytes_.end(), console.begin(), console.end());
}

bool RealtimeLoop::relay(uint64_t wall_ns, TrialOutcome& o, std::string& error) {
  RealtimeRecord& rt = o.realtime;
  auto deliver = [&](links::Direction dir, endpoint::FreeRunningEndpoint& to, uint8_t usart) {
    const auto due = p_.link.take_due(dir, wall_ns);
    if (due.empty()) return true;
    std::vector<uint8_t> bytes;
    bytes.reserve(due.size());
    using Event = protocols::DetectorLinkDecoder::Event;
    for (const auto& d : due) {
      if (dir == links::Direction::a_to_b && p_.params != nullptr) {
        for (auto e = ack_rx_.push(d.value); e != Event::none; e = ack_rx_.poll()) {
          const double t_s = static_cast<double>(d.at_ns) * 1e-9;
          if (e == Event::lgmd_param_ack) p_.params->on_ack(ack_rx_.param_ack(), t_s);
          else if (e == Event::heartbeat) p_.params->on_heartbeat(ack_rx_.heartbeat(), t_s);
        }
      }
      // A line's framing or parity error cannot cross a PTY or a tty: the
      // byte is dropped, as the receiving USART's driver drops it.
      if (d.line_flags & (protocols::lockstep::kLineFramingError | protocols::lockstep::kLineParityError)) {
        ++rt.line_flags_dropped;
        continue;
      }
      if (d.line_flags & protocols::lockstep::kLineNoise) ++rt.line_flags_noise_delivered;
      bytes.push_back(d.value);
    }
    if (to.write_usart(usart, bytes.data(), bytes.size(), error)) return true;
    error = to.name() + " USART" + std::to_string(usart) + ": " + error;
    return false;
  };
  if (p_.params != nullptr)
    if (auto frame = p_.params->due(wall_ns / 1000u)) p_.link.send(links::Direction::b_to_a, wall_ns, *frame);
  return deliver(links::Direction::a_to_b, p_.fc, FcBench::kDetectorUsart) &&
         deliver(links::Direction::b_to_a, p_.detector, DetectorBench::kLinkUsart);
}

bool RealtimeLoop::step(TrialOutcome& o, std::string& error) {
  const auto t0 = std::chrono::steady_clock::now();
  const uint64_t t = now_us();
  const uint64_t t1 = t + opt_.physics_step_us;
  const world::TrueState& state = p_.world.true_state();
  p_.fc_bench.io().update(p_.world, state, t);
  DetectorPeripherals& cam = p_.detector_bench.io();
  if (!shm_unlinked_ && cam.server().stats().requests > 0) {
    // The detector maps the camera before its firmware starts, and its
    // first SCCB request comes after: nothing left to leak from here on.
    cam.unlink_shm();
    shm_unlinked_ = true;
  }
  if (!cam.poll_configuration(t, error)) return false;
  if (cam.streaming() && cam.next_frame_us() <= t1) {
    const uint64_t vsync_us = cam.next_frame_us();
    const uint32_t before = cam.frames_delivered();
    cam.deliver_frame(state, nullptr);
    if (const uint32_t n = cam.frames_delivered(); n > before)
      p_.outputs.camera_frame(n - 1, static_cast<double>(vsync_us) * 1e-6, cam.last_image());
    if (cam.next_frame_us() <= vsync_us) {
      error = "camera: the frame schedule did not advance";
      return false;
    }
  }
  p_.world.set_rotor_loads(p_.motors.step(static_cast<double>(opt_.physics_step_us) * 1e-6));
  p_.world.step();
  if (opt_.step_load_us > 0) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(opt_.step_load_us);
    while (std::chrono::steady_clock::now() < until) {
    }
  }
  ++steps_;
  console_.push(console_bytes_, t1);
  console_bytes_.clear();
  p_.fc_bench.io().collect_telemetry(t1);
  escapes_.update(p_.fc_bench.io().estimate(), t1, o.escapes);
  const FcEstimate& e = p_.fc_bench.io().estimate();
  if (e.status_reports != status_reports_seen_) {
    status_reports_seen_ = e.status_reports;
    const double ts = static_cast<double>(t1) * 1e-6;
    o.last_fc_status_t_s = ts;
    if (o.fc_modes.empty() || o.fc_modes.back().mode != e.status.mode) o.fc_modes.push_back({ts, e.status.mode});
  }
  const auto& col = p_.world.collisions();
  for (; collisions_seen_ < col.size(); ++collisions_seen_) {
    o.collisions.push_back({col[collisions_seen_].time_s, col[collisions_seen_].object});
    const uint64_t stop = t1 + static_cast<uint64_t>(opt_.stop_after_collision_s * 1e6);
    if (stop < stop_us_) stop_us_ = stop;
  }
  timeline_.update(t1, p_.world, p_.fc_bench.io().estimate(), p_.motors, tap_);
  world_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

}  // namespace rig::trial
