#include "fc/mission/flight_sequencer.hpp"

#include <cmath>

namespace fc::mission {

using control::HorizontalMode;
using control::Setpoint;
using control::VerticalMode;
using math::Vec3;
using protocols::FlightMode;

namespace {

Vec3 heading_to_world(float yaw, float x, float y) {
  const float c = std::cos(yaw), s = std::sin(yaw);
  return {c * x - s * y, s * x + c * y, 0.0f};
}

// Moves ref (horizontal) toward target by at most accel * dt; returns the step.
Vec3 ramp_toward(Vec3& ref, const Vec3& target, float accel_mps2, float dt) {
  Vec3 step{target.x - ref.x, target.y - ref.y, 0.0f};
  const float step_len = std::sqrt(step.x * step.x + step.y * step.y);
  const float step_max = accel_mps2 * dt;
  if (step_len > step_max) step *= step_max / step_len;
  ref += step;
  return step;
}

// The brake ends once the vehicle has been slower than escape_brake_done_mps
// for kBrakeStillUs: the tilt lags, so the speed can pass zero while the
// vehicle still leans back, and the hover's gentler loops would take over
// that swing. If the estimate never settles (noise, a gust), the spot is
// taken kBrakeMaxUs after the escape ended anyway.
constexpr hal::TimeUs kBrakeStillUs = 250000;
constexpr hal::TimeUs kBrakeMaxUs = 2000000;

}  // namespace

bool FlightSequencer::set_mission(const Mission& m) {
  if (phase_ != Phase::idle && phase_ != Phase::esc_arming && phase_ != Phase::landed) return false;
  mission_ = m;
  return true;
}

bool FlightSequencer::request_arm() {
  if (phase_ != Phase::idle) return false;
  arm_requested_ = true;
  return true;
}

void FlightSequencer::begin_leg(const estimation::StateEstimate& est) {
  leg_elapsed_s_ = 0.0f;
  escaped_height_m_ = 0.0f;
  hold_point_ = {est.position_m.x, est.position_m.y, altitude_m()};
}

bool FlightSequencer::leg_done(const estimation::StateEstimate& est, hal::TimeUs now_us) const {
  const Leg& leg = mission_.legs[leg_];
  if (leg.kind == LegKind::hover_until) return static_cast<float>(now_us) * 1e-6f >= leg.duration_s;
  if (leg.kind == LegKind::waypoint) {
    const float dx = leg.x - est.position_m.x, dy = leg.y - est.position_m.y;
    return std::sqrt(dx * dx + dy * dy) < p_.waypoint_radius_m;
  }
  return leg_elapsed_s_ >= leg.duration_s;
}

bool FlightSequencer::holds_spot() const {
  if (mission_done_) return true;
  const LegKind kind = mission_.legs[leg_].kind;
  return kind == LegKind::hover || kind == LegKind::hover_until;
}

Setpoint FlightSequencer::leg_setpoint() const {
  Setpoint sp;
  sp.yaw_rad = yaw0_;
  sp.position_m = hold_point_;
  sp.max_speed_mps = p_.cruise_speed_mps > 0.1f ? p_.cruise_speed_mps : 0.1f;
  const Leg& leg = mission_.legs[leg_];
  switch (leg.kind) {
    case LegKind::hover:
    case LegKind::hover_until: sp.horizontal = HorizontalMode::position; break;
    case LegKind::hold_velocity:
      sp.horizontal = HorizontalMode::velocity;
      sp.velocity_mps = heading_to_world(yaw0_, leg.x, leg.y);
      break;
    case LegKind::waypoint:
      sp.horizontal = HorizontalMode::position;
      sp.position_m.x = leg.x;
      sp.position_m.y = leg.y;
      break;
  }
  sp.vertical = VerticalMode::height;
  sp.position_m.z = (leg.kind == LegKind::waypoint && leg.z > 0.0f) ? leg.z : leg_height_m();
  return sp;
}

SequencerOutput FlightSequencer::step(hal::TimeUs now_us, float dt, const estimation::StateEstimate& est,
                                      const command::EscapeDemand& escape, const failsafe::Decision& fs,
                                      float last_thrust_n) {
  SequencerOutput out;
  const float in_phase_s = static_cast<float>(now_us - phase_start_us_) * 1e-6f;
  auto enter = [&](Phase ph) {
    phase_ = ph;
    phase_start_us_ = now_us;
    if (ph == Phase::legs) escapes_from_us_ = now_us + static_cast<hal::TimeUs>(p_.escape_refractory_ms * 1000.0f);
  };

  if (fs.disarm && phase_ != Phase::idle && phase_ != Phase::landed) enter(Phase::failsafe_disarmed);
  gate_ = protocols::EscapeDecision::ignored_not_flying;  // every phase but the legs, below

  switch (phase_) {
    case Phase::idle:
      if (fs.armable && arm_requested_) enter(Phase::esc_arming);
      return out;
    case Phase::esc_arming: {
      const bool still = math::norm(est.rate_radps) < 0.1f;
      if (!fs.armable || !still) { enter(Phase::idle); return out; }  // still requested: tries again
      if (in_phase_s >= p_.arm_settle_s) {
        yaw0_ = est.attitude.yaw();
        hold_point_ = {est.position_m.x, est.position_m.y, 0.0f};
        height_sp_ = est.height_m;
        arm_requested_ = false;
        mission_done_ = false;
        enter(Phase::takeoff);
      }
      return out;
    }
    case Phase::landed:
    case Phase::failsafe_disarmed:
      if (phase_ == Phase::failsafe_disarmed) gate_ = protocols::EscapeDecision::ignored_failsafe;
      out.mode = phase_ == Phase::landed ? FlightMode::disarmed : FlightMode::failsafe;
      return out;
    default: break;
  }

  out.armed = true;
  Setpoint sp;
  sp.yaw_rad = yaw0_;
  sp.max_speed_mps = p_.cruise_speed_mps > 0.1f ? p_.cruise_speed_mps : 0.1f;
  if (phase_ == Phase::takeoff) {
    out.mode = FlightMode::takeoff;
    const float rise = 0.5f * p_.climb_rate_max_mps * dt;
    const float target = altitude_m();
    height_sp_ = height_sp_ + rise < target ? height_sp_ + rise : target;
    sp.horizontal = HorizontalMode::position;
    sp.position_m = {hold_point_.x, hold_point_.y, height_sp_};
    if (height_sp_ >= target && std::fabs(est.height_m - target) < 0.1f) {
      leg_ = 0;
      if (mission_.count == 0) {
        if (mission_.land_at_end) enter(Phase::land);
        else { enter(Phase::legs); mission_done_ = true; hold_point_ = {est.position_m.x, est.position_m.y, target}; }
      }
      else { enter(Phase::legs); begin_leg(est); }
    }
  } else if (phase_ == Phase::legs && mission_done_) {
    out.mode = FlightMode::hover;
    sp.horizontal = HorizontalMode::position;
    sp.position_m = hold_point_;
  } else if (phase_ == Phase::legs) {
    const LegKind kind = mission_.legs[leg_].kind;
    out.mode = (kind == LegKind::hover || kind == LegKind::hover_until) ? FlightMode::hover : FlightMode::cruise;
    sp = leg_setpoint();
  } else {  // land
    out.mode = FlightMode::land;
    sp.horizontal = HorizontalMode::position;
    sp.position_m = hold_point_;
    sp.vertical = VerticalMode::climb_rate;
    sp.velocity_mps = {0.0f, 0.0f, -p_.land_speed_mps};
    const float hover_thrust = p_.mass_kg * math::kGravity;
    const bool down = est.height_m < p_.landed_height_m && std::fabs(est.climb_rate_mps) < 0.15f &&
                      last_thrust_n < 0.7f * hover_thrust;
    landed_for_s_ = down ? landed_for_s_ + dt : 0.0f;
    if (landed_for_s_ >= p_.landed_time_s) {
      enter(Phase::landed);
      out.armed = false;
      out.mode = FlightMode::disarmed;
      return out;
    }
  }

  // --- overrides: escape, then failsafe holds ---
  const bool flying = phase_ == Phase::legs;
  bool paused = false;
  // A demand refused in the refractory time stays refused after it, until a
  // result confirms it again: the demand outlives its last confirmation by
  // escape_min_hold_ms, and flying it when the refractory time ends would fly
  // a detection up to that old, made in the very time (the flight phase's
  // first second, the vehicle's own manoeuvre) the refractory time ignores.
  if (!escape.active) refused_valid_ = false;
  const bool refused_earlier = refused_valid_ && escape.seq == refused_seq_;
  const bool refractory = now_us < escapes_from_us_ || refused_earlier;
  const bool wanted = flying && escape.active && avoidance_;
  if (wanted && refractory && !ignoring_) ++escapes_ignored_;
  ignoring_ = wanted && refractory;
  if (ignoring_) {
    refused_seq_ = escape.seq;
    refused_valid_ = true;
  }
  const bool escaping = wanted && !refractory;
  if (flying) {
    gate_ = !avoidance_ ? protocols::EscapeDecision::ignored_avoidance_off
            : refractory ? protocols::EscapeDecision::ignored_refractory
                         : protocols::EscapeDecision::accepted;
  }
  if (was_escaping_ && !escaping && flying) {
    escapes_from_us_ = now_us + static_cast<hal::TimeUs>(p_.escape_refractory_ms * 1000.0f);
    // The escape is over: the leg goes on from here (see the header); a
    // hover first brakes, below, and holds where the vehicle stops.
    hold_point_.x = est.position_m.x;
    hold_point_.y = est.position_m.y;
    escaped_height_m_ = est.height_m > p_.escape_min_height_m ? est.height_m : p_.escape_min_height_m;
    if (!mission_done_ && mission_.legs[leg_].kind == LegKind::waypoint && mission_.legs[leg_].z > 0.0f)
      escaped_height_m_ = 0.0f;  // a waypoint's own height wins
    if (mission_done_) {
      hold_point_.z = escaped_height_m_;
      sp.position_m = hold_point_;
    } else {
      sp = leg_setpoint();
    }
    if (holds_spot()) {
      braking_ = true;
      brake_start_us_ = now_us;
      brake_moving_us_ = now_us;
    }
  }
  if (escaping || !flying) braking_ = false;
  if (braking_) {
    const float speed = std::sqrt(est.velocity_mps.x * est.velocity_mps.x + est.velocity_mps.y * est.velocity_mps.y);
    if (speed >= p_.escape_brake_done_mps) brake_moving_us_ = now_us;
    const bool stopped = now_us - brake_moving_us_ >= kBrakeStillUs || now_us - brake_start_us_ >= kBrakeMaxUs;
    if (stopped) {
      braking_ = false;
      hold_point_.x = est.position_m.x;
      hold_point_.y = est.position_m.y;
      sp.position_m.x = hold_point_.x;
      sp.position_m.y = hold_point_.y;
    } else {
      // Zero velocity on the escape's loops, the deceleration limited to
      // escape_brake_accel_mps2; the height is the leg's (where the escape
      // ended). No ramp with feed-forward as at the escape's start: when a
      // ramp's feed-forward stops the lagging tilt carries on, and a brake
      // ramp to zero reversed the vehicle at 0.7 m/s (the closed-loop
      // escape test). The velocity loop's command fades as the speed does.
      paused = true;
      sp.horizontal = HorizontalMode::velocity;
      sp.velocity_mps.x = 0.0f;
      sp.velocity_mps.y = 0.0f;
      sp.vel_kp_per_s = p_.escape_vel_kp;
      sp.accel_max_mps2 = p_.escape_brake_accel_mps2;
      sp.tilt_max_rad = p_.escape_tilt_max_rad;
      sp.att_kp_per_s = p_.escape_att_kp;
      sp.rate_max_radps = p_.escape_rate_max_radps;
    }
  }
  const bool escape_started = escaping && !was_escaping_;
  was_escaping_ = escaping;
  if (escaping) {
    out.mode = FlightMode::escape;
    paused = true;
    const float yaw = est.attitude.yaw();
    sp.vel_kp_per_s = p_.escape_vel_kp;
    sp.accel_max_mps2 = p_.escape_accel_max_mps2;
    sp.tilt_max_rad = p_.escape_tilt_max_rad;
    sp.att_kp_per_s = p_.escape_att_kp;
    sp.rate_max_radps = p_.escape_rate_max_radps;
    sp.climb_kp_per_s = p_.escape_climb_kp;
    sp.climb_accel_max_mps2 = p_.escape_climb_accel_max_mps2;
    sp.climb_rate_max_mps = p_.escape_climb_rate_mps;
    sp.horizontal = HorizontalMode::velocity;
    // Feed-forward: the velocity reference ramps from the vehicle's velocity
    // to Algorithm 1's at escape_accel_max_mps2, and that ramp's acceleration
    // goes straight to the thrust direction. The velocity loop then only
    // corrects, so its gain can stay low (a gain high enough to saturate the
    // acceleration from the error alone made the rig's escapes oscillate).
    const math::Vec3 target = heading_to_world(yaw, escape.body_velocity_mps.x, escape.body_velocity_mps.y);
    if (escape_started) escape_ref_vel_ = {est.velocity_mps.x, est.velocity_mps.y, 0.0f};
    const math::Vec3 step = ramp_toward(escape_ref_vel_, target, p_.escape_accel_max_mps2, dt);
    sp.velocity_mps = {escape_ref_vel_.x, escape_ref_vel_.y, target.z};
    sp.accel_ff_mps2 = dt > 0.0f ? (1.0f / dt) * step : math::Vec3{};
    if (escape.body_velocity_mps.z > 0.0f) {
      // Up at escape_climb_rate_mps toward escape_max_height_m, as "down" stops above the floor.
      sp.vertical = VerticalMode::height;
      sp.position_m.z = p_.escape_max_height_m;
      sp.max_climb_mps = p_.escape_climb_rate_mps;
      sp.alt_kp_per_s = p_.escape_alt_kp;
    } else if (escape.body_velocity_mps.z < 0.0f) {
      // Down at escape_climb_rate_mps, but toward escape_min_height_m rather than the floor:
      // height mode with the descent capped slows down before it.
      sp.vertical = VerticalMode::height;
      sp.position_m.z = p_.escape_min_height_m;
      sp.max_climb_mps = p_.escape_climb_rate_mps;
      sp.alt_kp_per_s = p_.escape_alt_kp;
    }
  }
  // Any failsafe hold pauses the mission where the vehicle is; the escape
  // still wins while the detector link is alive (it cannot be otherwise).
  const bool hold = fs.hover || fs.hold_climb_rate || fs.hold_level;
  if (flying && hold && !escaping) {
    if (!failsafe_hold_) failsafe_point_ = {est.position_m.x, est.position_m.y, leg_height_m()};
    failsafe_hold_ = true;
    paused = true;
    out.mode = FlightMode::failsafe;
    sp.horizontal = HorizontalMode::position;
    sp.position_m = failsafe_point_;
    sp.velocity_mps = {};
    sp.vertical = VerticalMode::height;
  } else {
    failsafe_hold_ = false;
  }
  if (fs.hold_climb_rate && phase_ != Phase::land) {
    sp.vertical = VerticalMode::climb_rate;
    sp.velocity_mps.z = 0.0f;
  }
  if (fs.hold_level && phase_ != Phase::takeoff) sp.horizontal = HorizontalMode::level;
  out.setpoint = sp;

  if (flying && !paused && !mission_done_) {
    leg_elapsed_s_ += dt;
    if (leg_done(est, now_us)) {
      if (++leg_ >= mission_.count) {
        const Leg& last = mission_.legs[mission_.count - 1];
        hold_point_ = {est.position_m.x, est.position_m.y,
                       (last.kind == LegKind::waypoint && last.z > 0.0f) ? last.z : leg_height_m()};
        if (mission_.land_at_end) {
          hold_point_.z = 0.0f;
          landed_for_s_ = 0.0f;
          enter(Phase::land);
        } else {
          mission_done_ = true;
          leg_ = static_cast<uint8_t>(mission_.count - 1);
        }
      } else {
        begin_leg(est);
      }
    }
  }
  return out;
}

}  // namespace fc::mission
