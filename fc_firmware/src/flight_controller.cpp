#include "fc/flight_controller.hpp"

#include "fc/board_pinout.hpp"

namespace fc {
namespace {

const char* state_name(drivers::DeviceState s) {
  switch (s) {
    case drivers::DeviceState::not_started: return "not_started";
    case drivers::DeviceState::absent: return "absent";
    case drivers::DeviceState::wrong_identity: return "wrong_identity";
    case drivers::DeviceState::config_failed: return "config_failed";
    case drivers::DeviceState::ok: return "ok";
    case drivers::DeviceState::failing: return "failing";
    case drivers::DeviceState::lost: return "lost";
  }
  return "?";
}

uint32_t errors_of(const drivers::DeviceHealth& h) {
  return h.nacks + h.timeouts + h.other_errors + h.stuck_events + h.invalid_data;
}

}  // namespace

FlightController::FlightController(hal::Board& board, const Params& params, const mission::Mission& mission)
    : board_(board),
      params_(params),
      params_valid_(validate(params) == nullptr),
      i2c_(board.i2c(pinout::kSensorI2c) ? *board.i2c(pinout::kSensorI2c) : static_cast<hal::I2cMaster&>(null_i2c_)),
      spi_(board.spi(pinout::kRadioSpi) ? *board.spi(pinout::kRadioSpi) : static_cast<hal::SpiMaster&>(null_spi_)),
      gpio_(board.gpio() ? *board.gpio() : static_cast<hal::Gpio&>(null_gpio_)),
      detector_uart_(board.usart(pinout::kDetectorUsart)),
      console_uart_(board.usart(pinout::kDebugUsart)),
      pwm_(board.pwm()),
      imu_(i2c_, pinout::kMpu6050Addr7),
      flow_(i2c_, pinout::kPx4FlowAddr7),
      ranger_(i2c_, pinout::kSrf02Addr7),
      radio_(spi_, pinout::kRadioCs, gpio_, pinout::kRadioCe),
      estimator_(params),
      commands_(params),
      sequencer_(params, mission),
      position_ctrl_(params),
      attitude_ctrl_(params),
      mixer_(params),
      param_list_next_(kParamCount) {}

void FlightController::init() {
  hal::Clock& clock = board_.clock();
  // ESCs first: they must see the minimum pulse from power-up to arm safely.
  motors_ = control::Mixer::stopped();
  bool pwm_ok = pwm_ != nullptr && pwm_->configure(pinout::kEscFrameRateHz) == hal::Status::ok &&
                pwm_->channels() >= pinout::kMotorCount;
  if (pwm_ok)
    for (uint8_t i = 0; i < pinout::kMotorCount; ++i) pwm_->set_pulse_us(i, motors_.pulse_us[i]);

  radio_.init(clock);
  imu_.init(clock);
  flow_.init();
  ranger_.init(clock.now_us());
  drivers::ImuSample first;
  if (imu_.read(first)) estimator_.reset(first);

  boot_ok_ = pwm_ok && imu_.health().state == drivers::DeviceState::ok &&
             flow_.health().state == drivers::DeviceState::ok && ranger_.health().state == drivers::DeviceState::ok;
  console_.text("fc: boot imu=").text(state_name(imu_.health().state))
      .text(" flow=").text(state_name(flow_.health().state))
      .text(" ranger=").text(state_name(ranger_.health().state))
      .text(" radio=").text(state_name(radio_.health().state))
      .text(" pwm=").text(pwm_ok ? "ok" : "missing")
      .text(" detector_link=").text(detector_uart_ ? "wired" : "missing");
  console_.send(console_uart_);
  if (!params_valid_) {
    const ParamInfo* bad = validate(params_);
    console_.text("fc: parameter ").text(bad->name).text(" out of range [").number(static_cast<int64_t>(bad->min))
        .text(", ").number(static_cast<int64_t>(bad->max)).text("] ").text(bad->unit).text(": not armable");
    console_.send(console_uart_);
  }
  const hal::TimeUs now = clock.now_us();
  // The schedule lies on multiples of kLoopPeriodUs, which are whole
  // SysTick ticks: the board port's sleep_until_us() sleeps in WFI up to the
  // last tick before a deadline and busy-waits the rest, so a deadline off
  // the tick grid costs up to a tick of spinning every cycle.
  next_tick_us_ = now - now % kLoopPeriodUs;
  last_imu_us_ = now;
  next_telemetry_us_ = now;
  initialised_ = true;
}

void FlightController::cycle() {
  hal::Clock& clock = board_.clock();
  next_tick_us_ += kLoopPeriodUs;
  const hal::TimeUs now = clock.now_us();
  if (now > next_tick_us_) {
    ++overruns_;
    // Restart at the next slot of the grid: never a burst of catch-up cycles.
    next_tick_us_ = (now / kLoopPeriodUs + 1) * kLoopPeriodUs;
  }
  clock.sleep_until_us(next_tick_us_);
  step();
}

void FlightController::read_sensors(hal::TimeUs now) {
  drivers::ImuSample imu;
  if (imu_.read(imu)) {
    float dt = static_cast<float>(now - last_imu_us_) * 1e-6f;
    const float nominal = static_cast<float>(kLoopPeriodUs) * 1e-6f;
    if (dt < 0.5f * nominal || dt > 5.0f * nominal) dt = nominal;  // first sample or after a gap
    estimator_.on_imu(imu, dt);
    last_imu_us_ = now;
  }
  drivers::RangeSample range;
  if (ranger_.update(now, range)) estimator_.on_range(range);
  if (cycles_ % kFlowDivider == 0) {
    drivers::FlowSample flow;
    if (flow_.read(flow)) estimator_.on_flow(flow, now);
  }
}

void FlightController::step() {
  if (!initialised_) init();
  const uint32_t c0 = board_.cycles().cycles();
  const hal::TimeUs now = board_.clock().now_us();
  read_sensors(now);
  poll_console();
  continue_param_list();
  if (detector_uart_ != nullptr) commands_.poll(*detector_uart_, now);
  commands_.update(now);

  failsafe::Inputs in;
  in.imu = imu_.health().state;
  in.flow = flow_.health().state;
  in.ranger = ranger_.health().state;
  in.radio = radio_.health().state;
  in.link_alive = commands_.link_alive();
  in.range_fresh = estimator_.have_range() &&
                   now - estimator_.last_range_us() <= static_cast<hal::TimeUs>(params_.ranger_timeout_ms * 1000.0f);
  in.flow_fresh = estimator_.have_flow() &&
                  now - estimator_.last_flow_us() <= static_cast<hal::TimeUs>(params_.flow_timeout_ms * 1000.0f);
  in.params_valid = params_valid_;
  in.boot_ok = boot_ok_;
  decision_ = failsafe::decide(in);

  const float dt = static_cast<float>(kLoopPeriodUs) * 1e-6f;
  const mission::SequencerOutput out =
      sequencer_.step(now, dt, estimator_.state(), commands_.demand(), decision_, last_thrust_n_);
  armed_ = out.armed;
  mode_ = out.mode;
  setpoint_ = out.setpoint;
  escape_log_.record(commands_.received(), commands_.received_count(), sequencer_.escape_gate(),
                     commands_.demand(), out.mode == protocols::FlightMode::escape, now);
  commands_.clear_received();
  if (armed_) {
    const control::AttitudeTarget target = position_ctrl_.update(setpoint_, estimator_.state(), dt);
    const math::Vec3 torque =
        attitude_ctrl_.update(target.attitude, estimator_.state().attitude, estimator_.state().rate_radps, dt,
                              target.att_kp_per_s, target.rate_max_radps);
    motors_ = mixer_.mix(target.thrust_n, torque);
    last_thrust_n_ = target.thrust_n;
    if (motors_.saturated) ++saturations_;
  } else {
    position_ctrl_.reset();
    attitude_ctrl_.reset();
    motors_ = control::Mixer::stopped();
    last_thrust_n_ = 0.0f;
  }
  if (pwm_ != nullptr)
    for (uint8_t i = 0; i < pinout::kMotorCount; ++i) pwm_->set_pulse_us(i, motors_.pulse_us[i]);

  if (now >= next_telemetry_us_) {
    send_telemetry(now);
    next_telemetry_us_ += static_cast<hal::TimeUs>(1e6f / params_.telemetry_rate_hz);
    if (next_telemetry_us_ <= now) next_telemetry_us_ = now + 1;
  }
  report_changes(now);
  console_.flush(console_uart_);
  ++cycles_;
  const uint32_t used = board_.cycles().cycles() - c0;
  const uint32_t per_us = board_.cycles().cycles_per_second() / 1000000u;
  loop_time_us_ = static_cast<uint16_t>(per_us > 0 ? (used / per_us > 65535u ? 65535u : used / per_us) : 0u);
}

telemetry::Snapshot FlightController::snapshot() const {
  telemetry::Snapshot s;
  s.time_ms = static_cast<uint32_t>(board_.clock().now_us() / 1000u);
  s.estimate = estimator_.state();
  s.motors = motors_;
  s.thrust_fraction = last_thrust_n_ / (4.0f * params_.motor_thrust_max_n);
  s.mode = mode_;
  s.armed = armed_;
  s.failsafe_flags = decision_.flags;
  if (overruns_ > 0) s.failsafe_flags |= failsafe::flags::control_overrun;
  if (motors_.saturated) s.failsafe_flags |= failsafe::flags::motor_saturation;
  s.loop_time_us = loop_time_us_;
  if (commands_.has_result()) {
    const auto& r = commands_.last_result();
    s.last_command = commands_.demand().active ? commands_.demand().command : protocols::EscapeCommand::none;
    s.lgmd_flags = static_cast<uint8_t>((r.spike ? protocols::lgmd_flags::spike : 0) |
                                        (r.collision ? protocols::lgmd_flags::collision : 0) |
                                        (r.ffi_active ? protocols::lgmd_flags::ffi_active : 0));
    s.potentials[0] = r.u_potential;
    s.potentials[1] = r.d_potential;
    s.potentials[2] = r.l_potential;
    s.potentials[3] = r.r_potential;
  }
  s.detector_status = commands_.detector_status();
  s.link_crc_errors = commands_.crc_errors();
  s.link_framing_errors = commands_.framing_errors();
  s.link_timeouts = commands_.stats().link_timeouts;
  s.imu_errors = errors_of(imu_.health());
  s.flow_errors = errors_of(flow_.health());
  s.ranger_errors = errors_of(ranger_.health());
  s.radio_tx_failures = radio_.stats().lost + radio_.stats().fifo_full + errors_of(radio_.health());
  s.bus_timeouts = imu_.health().timeouts + flow_.health().timeouts + ranger_.health().timeouts;
  s.control_overruns = overruns_;
  s.escape_commands = commands_.stats().escapes_started;
  return s;
}

void FlightController::send_telemetry(hal::TimeUs) {
  uint8_t frame[protocols::kNrf24MaxPayloadBytes];
  telemetry::Snapshot s = snapshot();
  command::EscapeDecisionEntry e;
  if (telemetry_.next_is_escape_decision() && escape_log_.next(e)) {
    s.have_escape_decision = true;
    s.escape_decision = command::EscapeDecisionLog::to_telemetry(e, s.time_ms);
  }
  const size_t n = telemetry_.next(s, frame, sizeof frame);
  if (n > 0 && radio_.send(frame, n)) ++telemetry_sent_;
}

void FlightController::poll_console() {
  if (console_uart_ == nullptr) return;
  uint8_t buf[32];
  for (size_t n = console_uart_->read(buf, sizeof buf); n > 0; n = console_uart_->read(buf, sizeof buf)) {
    for (size_t i = 0; i < n; ++i) {
      const char ch = static_cast<char>(buf[i]);
      if (ch == '\n' || ch == '\r') {
        if (console_overflow_) {
          console_.text("error: line longer than ").number(static_cast<int64_t>(sizeof console_line_)).text(" characters");
          console_.send(console_uart_);
        } else if (console_len_ > 0) {
          execute(console::parse_command(console_line_, console_len_));
        }
        console_len_ = 0;
        console_overflow_ = false;
      } else if (console_len_ < sizeof console_line_) {
        console_line_[console_len_++] = ch;
      } else {
        console_overflow_ = true;
      }
    }
  }
}

void FlightController::execute(const console::Command& c) {
  using console::CommandKind;
  auto reply_error = [&](const char* what) {
    console_.text("error: ").text(what);
    console_.send(console_uart_);
  };
  const float alt_min = 0.3f, alt_max = params_.flow_max_height_m;
  auto altitude_ok = [&](float a) {
    if (a >= alt_min && a <= alt_max) return true;
    console_.text("error: altitude ").number(static_cast<int64_t>(a * 100.0f)).text(" cm out of range [")
        .number(static_cast<int64_t>(alt_min * 100.0f)).text(", ").number(static_cast<int64_t>(alt_max * 100.0f))
        .text("] cm");
    console_.send(console_uart_);
    return false;
  };
  auto install = [&](const mission::Mission& m, const char* what) {
    if (!sequencer_.set_mission(m)) { reply_error("mission can only change on the ground"); return; }
    console_.text("ok mission ").text(what).text(" legs=").number(m.count)
        .text(" altitude_cm=").number(static_cast<int64_t>(m.altitude_m * 100.0f));
    console_.send(console_uart_);
  };
  switch (c.kind) {
    case CommandKind::empty: return;
    case CommandKind::invalid:
      console_.text("error: ").text(c.error);
      if (c.arg != nullptr) {
        console_.text(": '");
        for (size_t i = 0; i < c.arg_len && i < 24; ++i) {
          const char ch[2] = {c.arg[i], '\0'};
          console_.text(ch);
        }
        console_.text(c.arg_len > 24 ? "...'" : "'");
      }
      console_.send(console_uart_);
      return;
    case CommandKind::arm:
      if (!sequencer_.request_arm()) { reply_error("arm: already armed or flying"); return; }
      console_.text("ok arm: arming once the pre-arm checks pass (failsafe flags now ")
          .hex16(decision_.flags).text(")");
      console_.send(console_uart_);
      return;
    case CommandKind::avoid:
      sequencer_.set_avoidance(c.on);
      console_.text("ok avoid ").text(c.on ? "on" : "off");
      console_.send(console_uart_);
      return;
    case CommandKind::mission_hover: {
      if (!altitude_ok(c.value[0])) return;
      mission::Mission m;
      m.altitude_m = c.value[0];
      m.land_at_end = false;
      m.add({mission::LegKind::hover, 0.0f, 0.0f, 1e9f, 0.0f});
      install(m, "hover");
      return;
    }
    case CommandKind::mission_forward: {
      if (!altitude_ok(c.value[0])) return;
      if (c.value[1] < 0.0f || c.value[1] > 2.0f) { reply_error("mission forward: speed out of range [0, 2] m/s"); return; }
      if (c.value[2] < 0.0f) { reply_error("mission forward: start time must be >= 0 s"); return; }
      mission::Mission m;
      m.altitude_m = c.value[0];
      m.land_at_end = false;
      m.add({mission::LegKind::hover_until, 0.0f, 0.0f, c.value[2], 0.0f});
      m.add({mission::LegKind::hold_velocity, c.value[1], 0.0f, 1e9f, 0.0f});
      install(m, "forward");
      return;
    }
    case CommandKind::mission_waypoints:
      if (!altitude_ok(c.value[0])) return;
      console_mission_ = mission::Mission{};
      console_mission_.altitude_m = c.value[0];
      console_mission_.land_at_end = false;
      install(console_mission_, "waypoints");
      return;
    case CommandKind::param_list:
      param_list_next_ = 0;
      continue_param_list();
      return;
    case CommandKind::param_get:
    case CommandKind::param_set: {
      const ParamInfo* info = find_param(c.name, c.name_len);
      if (info == nullptr) {
        console_.text("error: param: no parameter named '");
        for (size_t i = 0; i < c.name_len && i < 40; ++i) {
          const char ch[2] = {c.name[i], '\0'};
          console_.text(ch);
        }
        console_.text("' (param list shows them)");
        console_.send(console_uart_);
        return;
      }
      if (c.kind == CommandKind::param_set) {
        const float v = c.value[0];
        if (!(v >= info->min && v <= info->max)) {
          console_.text("error: param set ").text(info->name).text(": ").decimal(v, 4).text(" ").text(info->unit)
              .text(" out of range [").decimal(info->min, 4).text(", ").decimal(info->max, 4).text("]");
          console_.send(console_uart_);
          return;
        }
        if (armed_ || mode_ != protocols::FlightMode::disarmed || sequencer_.arm_requested()) {
          console_.text("error: param set ").text(info->name).text(": only on the ground, disarmed");
          console_.send(console_uart_);
          return;
        }
        params_.*info->field = v;
        params_valid_ = validate(params_) == nullptr;
        apply_params();
      }
      console_.text(c.kind == CommandKind::param_set ? "ok param set" : "ok param");
      param_line(*info);
      console_.send(console_uart_);
      return;
    }
    case CommandKind::waypoint:
      if (console_mission_.altitude_m <= 0.0f) { reply_error("waypoint before 'mission waypoints ALT_M'"); return; }
      if (c.value[2] != 0.0f && !altitude_ok(c.value[2])) return;
      if (!console_mission_.add({mission::LegKind::waypoint, c.value[0], c.value[1], 0.0f, c.value[2]})) {
        reply_error("waypoint: the mission is full (16 legs)");
        return;
      }
      install(console_mission_, "waypoints");
      return;
  }
}

void FlightController::param_line(const ParamInfo& info) {
  console_.text(" ").text(info.name).text(" = ").decimal(params_.*info.field, 4).text(" ").text(info.unit)
      .text(" [").decimal(info.min, 4).text(", ").decimal(info.max, 4).text("]");
}

void FlightController::continue_param_list() {
  // A few lines per cycle, as the queue has room: the whole table (~60 lines)
  // would not fit the console's 1 KiB queue at once.
  while (param_list_next_ < kParamCount && console_.queued() + console::LineWriter::kMax + 1 <= console::LineWriter::kQueue) {
    console_.text("param");
    param_line(kParamTable[param_list_next_++]);
    console_.send(console_uart_);
    if (param_list_next_ == kParamCount) {
      console_.text("ok param list: ").number(static_cast<int64_t>(kParamCount)).text(" parameters");
      console_.send(console_uart_);
    }
  }
}

void FlightController::apply_params() {
  // Only ever on the ground, disarmed: the controllers, mixer and estimator
  // start over with the new table (nothing of theirs matters at rest; the
  // estimator re-levels on a fresh IMU sample), the sequencer keeps its
  // mission and the detector link its state.
  estimator_ = estimation::Estimator(params_);
  drivers::ImuSample still;
  if (imu_.read(still)) estimator_.reset(still);
  commands_.set_params(params_);
  const bool avoid = sequencer_.avoidance();
  sequencer_ = mission::FlightSequencer(params_, sequencer_.mission());
  sequencer_.set_avoidance(avoid);
  position_ctrl_ = control::PositionController(params_);
  attitude_ctrl_ = control::AttitudeController(params_);
  mixer_ = control::Mixer(params_);
}

void FlightController::report_changes(hal::TimeUs now) {
  const uint16_t flags = decision_.flags;
  if (mode_ != reported_mode_) {
    console_.text("fc: t=").number(static_cast<int64_t>(now / 1000u)).text("ms mode ").text(protocols::to_string(mode_));
    console_.send(console_uart_);
    reported_mode_ = mode_;
  }
  if (flags != reported_flags_) {
    console_.text("fc: t=").number(static_cast<int64_t>(now / 1000u)).text("ms failsafe flags ").hex16(flags);
    console_.send(console_uart_);
    reported_flags_ = flags;
  }
}

}  // namespace fc
