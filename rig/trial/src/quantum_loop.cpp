#include "rig/trial/quantum_loop.hpp"

#include <algorithm>
#include <chrono>

#include "rig/links/byte_runs.hpp"

namespace rig::trial {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Hands the link's deliveries to a firmware as lockstep byte runs (exact to
// the microsecond, never early: rig/links/byte_runs.hpp).
bool deliver_bytes(endpoint::FirmwareEndpoint& fw, uint8_t usart, const std::vector<links::Delivery>& d,
                   const links::LineConfig& line, std::string& error) {
  std::vector<uint8_t> bytes;
  size_t at = 0;
  for (const auto& run : links::to_byte_runs(d, usart, links::char_spacing_ns(line))) {
    bytes.resize(run.count);
    for (uint16_t k = 0; k < run.count; ++k) bytes[k] = d[at + k].value;
    if (!fw.deliver_usart(usart, bytes.data(), run.count, run.first_us, run.spacing_ns, error, run.line_flags))
      return false;
    at += run.count;
  }
  return true;
}

}  // namespace

std::string describe_failure(endpoint::FirmwareEndpoint& fw, const endpoint::QuantumResult& q) {
  std::string m = q.message;
  const std::string& err = fw.stderr_text();
  if (!err.empty()) m += " (its stderr ends: " + err.substr(err.size() > 300 ? err.size() - 300 : 0) + ")";
  return m;
}

QuantumLoop::QuantumLoop(TrialParts parts, lockstep::QuantumClock clock, double stop_after_collision_s,
                         TimeUs timeline_period_us, volatile sig_atomic_t* interrupt)
    : p_(parts),
      clock_(clock),
      stop_after_collision_s_(stop_after_collision_s),
      console_(parts.outputs.console()),
      timeline_(parts.outputs.timeline(), timeline_period_us),
      interrupt_(interrupt) {
  lockstep_.add(p_.fc);
  lockstep_.add(p_.detector);
}

bool QuantumLoop::run(TrialOutcome& o) {
  std::string error;
  std::vector<endpoint::QuantumResult> results;
  while (clock_.running()) {
    if (interrupt_ != nullptr && *interrupt_ != 0) {
      o.interrupted_by_signal = *interrupt_;
      return true;
    }
    const auto phase0 = Clock::now();
    if (p_.process_faults != nullptr &&
        !p_.process_faults->apply_due(clock_.now_us(), {&p_.fc, &p_.detector}, lockstep_, p_.motors, error)) {
      o.firmware_failure = error;
      return false;
    }
    if (!sense_and_camera(p_.world.true_state(), error) || !link_to_fc(error) || !link_to_detector(error)) {
      o.firmware_failure = error;
      return false;
    }
    timing_.other_s += seconds_since(phase0);

    const auto fw0 = Clock::now();
    const bool ran = run_firmware(results, error);
    timing_.firmware_s += seconds_since(fw0);
    if (!ran) {
      o.firmware_failure = error;
      return false;
    }

    const auto io0 = Clock::now();
    take_outputs(results, o);
    const bool ahead = grant_ahead(error);
    timing_.other_s += seconds_since(io0);
    if (!ahead) {
      o.firmware_failure = error;
      return false;
    }

    const auto ph0 = Clock::now();
    step_world(results[0].done);
    timing_.physics_s += seconds_since(ph0);
    clock_.advance();
    observe(o);
  }
  return true;
}

bool QuantumLoop::sense_and_camera(const world::TrueState& state, std::string& error) {
  const TimeUs t = clock_.now_us();
  p_.fc_bench.io().update(p_.world, state, t);
  DetectorPeripherals& cam = p_.detector_bench.io();
  if (!cam.poll_configuration(t, error)) return false;
  if (!cam.streaming() || cam.next_frame_us() > clock_.next_us()) return true;
  const auto render0 = Clock::now();
  const TimeUs vsync_us = cam.next_frame_us();
  const uint32_t delivered_before = cam.frames_delivered();  // a dropped frame (camera.faults) adds none
  cam.deliver_frame(state, p_.detector);
  if (const uint32_t n = cam.frames_delivered(); n > delivered_before)
    p_.outputs.camera_frame(n - 1, static_cast<double>(vsync_us) * 1e-6, cam.last_image());
  const double render_s = seconds_since(render0);
  timing_.render_s += render_s;
  timing_.other_s -= render_s;  // the caller counts the whole phase as other
  if (cam.next_frame_us() <= vsync_us) {  // the injector must move on
    error = "camera: the frame schedule did not advance";
    return false;
  }
  return true;
}

bool QuantumLoop::link_to_fc(std::string& error) {
  const auto due = p_.link.take_due(links::Direction::a_to_b, links::ns_from_us(clock_.next_us()));
  if (p_.params != nullptr) {
    // The sender learns of acks and reboots as the FC would: from what the line delivered.
    using Event = protocols::DetectorLinkDecoder::Event;
    for (const auto& d : due)
      for (auto e = ack_rx_.push(d.value); e != Event::none; e = ack_rx_.poll()) {
        const double t_s = static_cast<double>(d.at_ns) * 1e-9;
        if (e == Event::lgmd_param_ack) p_.params->on_ack(ack_rx_.param_ack(), t_s);
        else if (e == Event::heartbeat) p_.params->on_heartbeat(ack_rx_.heartbeat(), t_s);
      }
  }
  if (deliver_bytes(p_.fc, FcBench::kDetectorUsart, due, p_.line, error)) return true;
  error = p_.fc.name() + " USART" + std::to_string(FcBench::kDetectorUsart) + ": " + error;
  return false;
}

bool QuantumLoop::link_to_detector(std::string& error) {
  if (p_.params == nullptr) return true;  // nothing else travels FC -> detector in a trial
  if (auto frame = p_.params->due(clock_.now_us()))
    p_.link.send(links::Direction::b_to_a, links::ns_from_us(clock_.now_us()), *frame);
  const auto due = p_.link.take_due(links::Direction::b_to_a, links::ns_from_us(clock_.next_us()));
  if (deliver_bytes(p_.detector, DetectorBench::kLinkUsart, due, p_.line, error)) return true;
  error = p_.detector.name() + " USART" + std::to_string(DetectorBench::kLinkUsart) + ": " + error;
  return false;
}

bool QuantumLoop::run_firmware(std::vector<endpoint::QuantumResult>& results, std::string& error) {
  results = lockstep_.run_until(clock_.next_us());
  endpoint::FirmwareEndpoint* endpoints[2] = {&p_.fc, &p_.detector};
  bool ok = true;
  for (size_t k = 0; k < results.size(); ++k) {
    if (!results[k].ok() && p_.process_faults != nullptr &&
        p_.process_faults->hang_detected(k, results[k], clock_.next_us(), endpoints[k]->reply_timeout_ms(),
                                         lockstep_)) {
      results[k] = endpoint::QuantumResult{};  // it put nothing out
      results[k].done.now_us = clock_.next_us();
      continue;
    }
    if (!results[k].ok()) {
      error = describe_failure(*endpoints[k], results[k]);  // the last one named, as before
      ok = false;
    }
  }
  return ok;
}

void QuantumLoop::take_outputs(const std::vector<endpoint::QuantumResult>& results, TrialOutcome& o) {
  const TimeUs t_next = clock_.next_us();
  // The detector's output: into the link model, and the rig's own decode.
  const auto& d = results[1].done;
  const auto& bytes = results[1].tx[DetectorBench::kLinkUsart - 1];
  size_t at = 0;
  for (uint8_t r = 0; r < d.n_tx_runs; ++r) {
    const auto& run = d.tx_runs[r];
    if (run.usart != DetectorBench::kLinkUsart) continue;
    p_.link.send(links::Direction::a_to_b, links::sent_ns_of_run(run, p_.line),
                 std::span<const uint8_t>(bytes.data() + at, run.count));
    tap_.push(bytes.data() + at, run, o.escapes);
    at += run.count;
  }
  console_.push(results[0].tx[FcBench::kConsoleUsart - 1], t_next);
  p_.fc_bench.io().collect_telemetry(t_next);
  escapes_.update(p_.fc_bench.io().estimate(), t_next, o.escapes);
  watch_mode(o);
}

void QuantumLoop::watch_mode(TrialOutcome& o) {
  const FcEstimate& e = p_.fc_bench.io().estimate();
  if (e.status_reports == status_reports_seen_) return;
  status_reports_seen_ = e.status_reports;
  const double t = static_cast<double>(clock_.next_us()) * 1e-6;
  o.last_fc_status_t_s = t;
  if (o.fc_modes.empty() || o.fc_modes.back().mode != e.status.mode) o.fc_modes.push_back({t, e.status.mode});
}

bool QuantumLoop::grant_ahead(std::string& error) {
  // The detector needs nothing of the next quantum's world unless a camera
  // frame is due in it: grant it that quantum now, so that it runs while
  // the world steps (the same grant as it would get next, only sooner).
  const DetectorPeripherals& cam = p_.detector_bench.io();
  // Not past a process fault's boundary: it must find the detector between quanta.
  if (!lockstep_.active(ProcessFaultInjector::kDetector) ||
      (p_.process_faults != nullptr &&
       p_.process_faults->pending_by(ProcessFaultInjector::kDetector, clock_.next_us())))
    return true;
  if (!lockstep::may_grant_ahead(clock_, cam.streaming(), cam.streaming() ? cam.next_frame_us() : 0)) return true;
  // Nor when FC -> detector bytes fall due in that quantum: they are handed
  // over before the quantum they arrive in is run.
  if (const auto next = p_.link.next_delivery_ns(links::Direction::b_to_a);
      next && *next <= links::ns_from_us(clock_.next_us() + clock_.quantum_us()))
    return true;
  endpoint::QuantumResult ahead;
  if (p_.detector.grant_ahead(clock_.next_us() + clock_.quantum_us(), ahead)) return true;
  error = describe_failure(p_.detector, ahead);
  return false;
}

void QuantumLoop::step_world(const protocols::lockstep::Done& d) {
  // Each ESC pulse change takes effect at the first step that starts at or
  // after its time; those in the last step's span, at the end.
  auto time_of = [&](size_t i) { return d.pwm_events[i].time_us; };
  auto apply = [&](size_t i) { p_.motors.set_pulse_us(d.pwm_events[i].channel, d.pwm_events[i].pulse_us); };
  size_t next_pwm = 0;
  const double step_s = static_cast<double>(clock_.physics_step_us()) * 1e-6;
  for (TimeUs k = 0; k < clock_.steps_per_quantum(); ++k) {
    next_pwm = lockstep::apply_due(next_pwm, d.n_pwm_events, clock_.step_start_us(k), time_of, apply);
    p_.world.set_rotor_loads(p_.motors.step(step_s));
    p_.world.step();
  }
  for (; next_pwm < d.n_pwm_events; ++next_pwm) apply(next_pwm);
}

void QuantumLoop::observe(TrialOutcome& o) {
  const TimeUs t = clock_.now_us();
  const auto& col = p_.world.collisions();
  for (; collisions_seen_ < col.size(); ++collisions_seen_) {
    o.collisions.push_back({col[collisions_seen_].time_s, col[collisions_seen_].object});
    clock_.stop_no_later_than(t + static_cast<TimeUs>(stop_after_collision_s_ * 1e6));
  }
  timeline_.update(t, p_.world, p_.fc_bench.io().estimate(), p_.motors, tap_);
}

}  // namespace rig::trial
