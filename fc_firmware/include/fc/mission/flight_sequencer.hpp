#pragma once
// The flight's phases and the setpoint of every cycle:
//   idle (until arming is requested: the console's "arm") ->
//   esc_arming (minimum pulses for arm_settle_s, standing still) ->
//   takeoff (height setpoint rising at half the climb limit) -> the mission's
//   legs -> land (descend at land_speed_mps until the land detector fires)
//   -> landed (disarmed).
// Overrides, in order: failsafe disarm; an active escape demand (seed
// Algorithm 1's expected velocity, body frame, turned into the world frame
// with the current heading; a leg's clock stops meanwhile); failsafe hover /
// climb-rate hold / level hold. When an escape ends the leg resumes from
// where the escape left the vehicle: a hover leg holds that spot, every leg
// keeps that height (until the next leg or landing), a waypoint leg flies on
// to its waypoint. A leg that holds a spot (hover) first brakes to zero
// velocity at up to escape_brake_accel_mps2 and the spot is where the vehicle
// stops, so it does not overshoot and fly back (the return flight's
// image motion confirmed escapes of its own). Seed Algorithm 1 sets the expected speed back to 0 once
// no collision is confirmed, i.e. the vehicle stays where it escaped to;
// flying back to the old spot would put it back in the object's path.
#include <cstdint>

#include "fc/command/detector_commands.hpp"
#include "fc/control/setpoint.hpp"
#include "fc/estimation/estimator.hpp"
#include "fc/failsafe/failsafe.hpp"
#include "fc/mission/mission.hpp"
#include "fc/params.hpp"
#include "protocols/telemetry.hpp"

namespace fc::mission {

enum class Phase : uint8_t { idle, esc_arming, takeoff, legs, land, landed, failsafe_disarmed };

struct SequencerOutput {
  bool armed = false;
  control::Setpoint setpoint;
  protocols::FlightMode mode = protocols::FlightMode::disarmed;
};

class FlightSequencer {
 public:
  FlightSequencer(const Params& p, const Mission& m) : p_(p), mission_(m) {}

  SequencerOutput step(hal::TimeUs now_us, float dt_s, const estimation::StateEstimate& est,
                       const command::EscapeDemand& escape, const failsafe::Decision& fs,
                       float last_thrust_n);

  // Both only while on the ground and disarmed; false otherwise.
  bool set_mission(const Mission& m);
  bool request_arm();
  // avoid off: escape demands are not acted on (the paper's control runs)
  void set_avoidance(bool on) { avoidance_ = on; }
  bool avoidance() const { return avoidance_; }
  const Mission& mission() const { return mission_; }
  bool arm_requested() const { return arm_requested_; }
  float altitude_m() const { return mission_.altitude_m > 0.0f ? mission_.altitude_m : p_.takeoff_height_m; }
  // The height the legs hold: the mission's altitude, or where the last escape ended.
  float leg_height_m() const { return escaped_height_m_ > 0.0f ? escaped_height_m_ : altitude_m(); }

  Phase phase() const { return phase_; }
  // Escape demands that came while the sequencer ignored them (refractory time).
  uint32_t escapes_ignored() const { return escapes_ignored_; }
  // What the last step() made, or would have made, of an escape demand:
  // accepted (flown), or ignored_not_flying / _failsafe / _avoidance_off /
  // _refractory. The same test that decides escape mode; for the FC's report.
  protocols::EscapeDecision escape_gate() const { return gate_; }
  uint8_t leg_index() const { return leg_; }
  float leg_elapsed_s() const { return leg_elapsed_s_; }

 private:
  void begin_leg(const estimation::StateEstimate& est);
  bool leg_done(const estimation::StateEstimate& est, hal::TimeUs now_us) const;
  control::Setpoint leg_setpoint() const;
  // The leg (or the mission's end) holds a spot rather than flying somewhere.
  bool holds_spot() const;

  Params p_;
  Mission mission_;
  Phase phase_ = Phase::idle;
  hal::TimeUs phase_start_us_ = 0;
  uint8_t leg_ = 0;
  float leg_elapsed_s_ = 0.0f;
  math::Vec3 hold_point_{};      // hover leg / land / failsafe hover spot
  bool failsafe_hold_ = false;
  math::Vec3 failsafe_point_{};
  float yaw0_ = 0.0f;            // heading at arming: the odometry frame's x axis
  float height_sp_ = 0.0f;
  float escaped_height_m_ = 0.0f;  // > 0: the height an escape ended at, held by the legs
  bool was_escaping_ = false;
  math::Vec3 escape_ref_vel_{};  // world, horizontal: the escape's velocity reference, ramped
  bool braking_ = false;         // an escape ended in a hover: stopping before the spot is taken
  hal::TimeUs brake_start_us_ = 0;     // when the escape that is braking ended
  hal::TimeUs brake_moving_us_ = 0;    // the last cycle the brake saw escape_brake_done_mps or more
  hal::TimeUs escapes_from_us_ = 0;  // refractory: escape demands before this are ignored
  bool ignoring_ = false;            // an escape demand is being ignored (refractory)
  uint32_t refused_seq_ = 0;         // the detector result holding the demand last refused
  bool refused_valid_ = false;       // ... while that demand lasts
  uint32_t escapes_ignored_ = 0;
  protocols::EscapeDecision gate_ = protocols::EscapeDecision::ignored_not_flying;
  float landed_for_s_ = 0.0f;
  bool arm_requested_ = false;
  bool avoidance_ = true;
  bool mission_done_ = false;  // after the last leg without land_at_end: hover
};

}  // namespace fc::mission
