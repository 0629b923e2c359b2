#pragma once
// Every tunable of the flight controller in one table: gains, rates, limits,
// timeouts. Each entry has its unit (in the name where not SI), its allowed
// range and where its default comes from. validate() checks a table before
// the firmware uses it and names the first field out of range.
//
// The control loop runs at kLoopRateHz, paced by hal::Clock::sleep_until_us;
// that rate is structural (task dividers depend on it), so it is a constant,
// not a parameter.
#include <cstddef>
#include <cstdint>

namespace fc {

constexpr uint32_t kLoopRateHz = 500;
constexpr uint32_t kLoopPeriodUs = 1000000u / kLoopRateHz;
static_assert(kLoopPeriodUs * kLoopRateHz == 1000000u, "loop period must be whole microseconds");

struct Params {
  // --- vehicle (assumed; the rig's vehicle description should match) -------
  float mass_kg = 1.0f;                   // [0.2, 5]  33 cm quad with FC, PX4Flow, detector: estimate
  float arm_length_m = 0.165f;            // [0.05, 0.5] seed: 33 cm rotor-to-rotor diagonal / 2
  float motor_thrust_max_n = 6.0f;        // [1, 30]   per motor at 2000 us; thrust/weight 2.4
  float yaw_torque_per_thrust_m = 0.016f; // [0, 0.1]  k_Q/k_T of 8-inch propellers (typical)
  float inertia_xx_kgm2 = 0.0080f;        // [1e-4, 0.5] roll/pitch inertia estimate
  float inertia_zz_kgm2 = 0.0140f;        // [1e-4, 0.5] yaw inertia estimate
  // --- estimator -----------------------------------------------------------
  float mahony_kp = 1.0f;                 // [0, 10]   1/s, accel correction (Mahony 2008 typical 0.5-2)
  float mahony_ki = 0.05f;                // [0, 1]    1/s^2, gyro bias learning
  float accel_trust_band_mps2 = 1.5f;     // [0.1, 10] use accel for tilt only while | |f|-g | < band
  float height_gain_pos = 3.0f;           // [0.1, 20] 1/s, ranger correction of height
  float height_gain_vel = 3.0f;           // [0, 50]   1/s^2, ranger correction of climb rate
  float height_gain_bias = 0.5f;          // [0, 20]   1/s^3, ranger correction of vertical accel bias
  float ranger_gate_m = 0.3f;             // [0, 2]    a range this far from the predicted height is
                                          //           not the floor (an object passing under): ignored...
  float ranger_relock_ms = 1500.0f;       // [0, 10000] ...unless it persists this long (a new floor level)
  float ranger_min_m = 0.17f;             // [0, 1]    SRF02 minimum range (datasheet ~16 cm): readings at
                                          //           or below it mean "this close or closer"
  float flow_vel_gain = 4.0f;             // [0.1, 50] 1/s, flow correction of accel-predicted velocity
  float flow_min_quality = 60.0f;         // [0, 255]  PX4Flow quality below this: flow not used
  float flow_min_height_m = 0.25f;        // [0, 1]    below: flow out of focus / on the floor, velocity taken as 0
  float flow_max_height_m = 4.0f;         // [0.5, 10] PX4Flow usable range indoors
  // --- control cascade -------------------------------------------------------
  float pos_kp = 1.0f;                    // [0, 10]   1/s, waypoint position error -> velocity setpoint
  float alt_kp = 1.5f;                    // [0, 10]   1/s, height error -> climb rate setpoint
  float climb_rate_max_mps = 1.0f;        // [0.1, 5]
  float climb_kp = 5.0f;                  // [0, 20]   1/s, climb rate error -> vertical accel
  float climb_ki = 2.0f;                  // [0, 20]   1/s^2
  float vel_kp = 1.5f;                    // [0, 10]   1/s, velocity error -> horizontal accel
  float vel_ki = 0.3f;                    // [0, 10]   1/s^2
  float accel_max_mps2 = 3.0f;            // [0.5, 10] horizontal accel limit
  float tilt_max_rad = 0.35f;             // [0.05, 0.8] 20 deg
  float att_kp = 5.0f;                    // [0, 30]   1/s, attitude error -> body rate setpoint (~1/3 of rate_kp)
  float yaw_att_kp = 3.0f;                // [0, 30]   1/s
  float rate_max_radps = 3.0f;            // [0.5, 20]
  float rate_kp = 12.0f;                  // [0, 100]  1/s, rate error -> angular accel (x inertia); below the
                                          //           motor lag's 25 rad/s for 60 deg phase margin
  float rate_ki = 6.0f;                   // [0, 100]  1/s^2
  float yaw_rate_kp = 5.0f;               // [0, 100]  1/s
  float integrator_limit = 2.0f;          // [0, 5]    clamp of every integrator, in its output unit
  // --- mission -------------------------------------------------------------
  float takeoff_height_m = 1.0f;          // [0.3, 3]  paper's flights: ~1 m indoors
  float cruise_speed_mps = 0.5f;          // [0, 2]    forward speed of the "hold speed" mission
  float cruise_time_s = 20.0f;            // [0, 600]  then land
  float waypoint_radius_m = 0.15f;        // [0.05, 1]
  float land_speed_mps = 0.4f;            // [0.1, 1]
  float landed_height_m = 0.30f;          // [0, 1]    land detector: below this, not descending, thrust low
  float landed_time_s = 0.5f;             // [0.1, 5]  ... for this long -> motors off
  float arm_settle_s = 2.0f;              // [0.5, 10] ESC arming pulses and still-on-the-ground time before arming
  float idle_throttle = 0.10f;            // [0.05, 0.3] armed motors spin at this throttle (ESC start 0.05)
  // --- escape command (seed Algorithm 1, docs/lgmd_model.md) --------------
  float speed0_mps = 1.0f;                // [0.1, 2]  the model's default is 0.5; see docs/fc_firmware.md "Escapes"
  float escape_min_height_m = 0.4f;       // [0.2, 2]  an escape down stops here (the floor is an obstacle too)
  float escape_min_hold_ms = 1000.0f;     // [0, 10000] keep escaping this long after the last confirm
  float escape_max_height_m = 2.0f;       // [0.5, 10] an escape up stops here (indoors the ceiling is an obstacle too)
  float escape_refractory_ms = 1000.0f;   // [0, 10000] escapes are ignored this long after the flight phase starts
                                          //           and after an escape ends: the vehicle's own climb-out and
                                          //           escape manoeuvre loom in the camera (a self-induced escape)
  float escape_accel_max_mps2 = 8.0f;     // [0.5, 15] horizontal accel limit while escaping (cruise: accel_max_mps2)
  float escape_tilt_max_rad = 0.7f;       // [0.05, 0.8] 40 deg while escaping: 12.8 N of the vehicle's 21 N
  float escape_vel_kp = 4.0f;             // [0, 10]   1/s, velocity loop gain while escaping: the object
                                          //           is confirmed ~0.8 s before contact (docs/fc_firmware.md),
                                          //           vel_kp's 0.67 s time constant would use it all up
  float escape_att_kp = 10.0f;            // [0, 30]   1/s, attitude loop gain while escaping: att_kp's 0.2 s
                                          //           time constant was most of the lag from command to tilt
  float escape_rate_max_radps = 6.0f;     // [0.5, 20] body rate limit while escaping (cruise: rate_max_radps)
  float escape_climb_kp = 16.0f;          // [0, 40]   1/s, climb-rate loop gain while escaping up or down
                                          //           (climb_kp's 0.2 s time constant: the hovering test's
                                          //           vertical escapes have ~0.35 s from command to contact)
  float escape_alt_kp = 4.0f;             // [0, 20]   1/s, height error -> climb rate while escaping up or down:
                                          //           alt_kp slowed the descent to 0.75 m/s 0.1 m into it
  float escape_climb_accel_max_mps2 = 10.0f; // [0.5, 15] vertical accel limit while escaping: 19.8 N by the FC's
                                          //           thrust model, 17 N of the vehicle's 21 N
  float escape_climb_rate_mps = 1.5f;     // [0.1, 3]  climb/descent speed of an escape up or down (speed0 is the
                                          //           side-step's): vertical escapes get the least warning
                                          //           (0.25-0.35 s in the hovering test) and 1.5 m/s sideways
                                          //           braked into self-induced escapes
  float escape_brake_accel_mps2 = 3.0f;   // [0.5, 15] after a side-step in a hover, the vehicle brakes at this rate
                                          //           and holds where it stops: holding where the escape ended
                                          //           (the position loop's pos_kp/vel_kp) overshot speed0's 1 m/s
                                          //           by 0.5 m and flew back, and that ego-motion confirmed a
                                          //           false escape (hover-push-left seed 1, board FC). 3 = the
                                          //           cruise's accel_max_mps2 (17 deg); from 1 m/s it stops
                                          //           0.26 m on (closed-loop test; 0.17 m at a constant 3)
  float escape_brake_done_mps = 0.1f;     // [0.01, 1] the brake ends (hold point taken) below this speed
  float link_timeout_ms = 500.0f;         // [50, 5000] detector silent longer -> failsafe hover
  float frame_max_age_ms = 200.0f;        // [10, 5000] older frames (detector time) are stale
  // --- failsafe ------------------------------------------------------------
  float imu_fail_limit = 10.0f;           // [1, 500]  consecutive failed IMU reads -> IMU lost
  float ranger_timeout_ms = 300.0f;       // [100, 2000] no valid range this long -> ranger lost
  float flow_timeout_ms = 200.0f;         // [50, 2000] no valid flow this long -> flow lost
  // --- telemetry -----------------------------------------------------------
  float telemetry_rate_hz = 60.0f;        // [6, 300]  radio packets per second (7 messages in turn: 8.6 Hz each)
};

struct ParamInfo {
  const char* name;
  const char* unit;
  float min;
  float max;
  float Params::*field;
};

// The table that validate() and the debug console walk, in declaration order.
extern const ParamInfo kParamTable[];
extern const size_t kParamCount;

// nullptr when every field is inside its range, else the first offending entry.
const ParamInfo* validate(const Params& p);

// The entry named name[0..n) (the console's param commands), or nullptr.
const ParamInfo* find_param(const char* name, size_t n);

}  // namespace fc
