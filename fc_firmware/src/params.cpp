#include "fc/params.hpp"

namespace fc {

#define FC_PARAM(name, unit, lo, hi) {#name, unit, lo, hi, &Params::name}

const ParamInfo kParamTable[] = {
    FC_PARAM(mass_kg, "kg", 0.2f, 5.0f),
    FC_PARAM(arm_length_m, "m", 0.05f, 0.5f),
    FC_PARAM(motor_thrust_max_n, "N", 1.0f, 30.0f),
    FC_PARAM(yaw_torque_per_thrust_m, "m", 0.0f, 0.1f),
    FC_PARAM(inertia_xx_kgm2, "kg m^2", 1e-4f, 0.5f),
    FC_PARAM(inertia_zz_kgm2, "kg m^2", 1e-4f, 0.5f),
    FC_PARAM(mahony_kp, "1/s", 0.0f, 10.0f),
    FC_PARAM(mahony_ki, "1/s^2", 0.0f, 1.0f),
    FC_PARAM(accel_trust_band_mps2, "m/s^2", 0.1f, 10.0f),
    FC_PARAM(height_gain_pos, "1/s", 0.1f, 20.0f),
    FC_PARAM(height_gain_vel, "1/s^2", 0.0f, 50.0f),
    FC_PARAM(height_gain_bias, "1/s^3", 0.0f, 20.0f),
    FC_PARAM(ranger_gate_m, "m", 0.0f, 2.0f),
    FC_PARAM(ranger_relock_ms, "ms", 0.0f, 10000.0f),
    FC_PARAM(ranger_min_m, "m", 0.0f, 1.0f),
    FC_PARAM(flow_vel_gain, "1/s", 0.1f, 50.0f),
    FC_PARAM(flow_min_quality, "0-255", 0.0f, 255.0f),
    FC_PARAM(flow_min_height_m, "m", 0.0f, 1.0f),
    FC_PARAM(flow_max_height_m, "m", 0.5f, 10.0f),
    FC_PARAM(pos_kp, "1/s", 0.0f, 10.0f),
    FC_PARAM(alt_kp, "1/s", 0.0f, 10.0f),
    FC_PARAM(climb_rate_max_mps, "m/s", 0.1f, 5.0f),
    FC_PARAM(climb_kp, "1/s", 0.0f, 20.0f),
    FC_PARAM(climb_ki, "1/s^2", 0.0f, 20.0f),
    FC_PARAM(vel_kp, "1/s", 0.0f, 10.0f),
    FC_PARAM(vel_ki, "1/s^2", 0.0f, 10.0f),
    FC_PARAM(accel_max_mps2, "m/s^2", 0.5f, 10.0f),
    FC_PARAM(tilt_max_rad, "rad", 0.05f, 0.8f),
    FC_PARAM(att_kp, "1/s", 0.0f, 30.0f),
    FC_PARAM(yaw_att_kp, "1/s", 0.0f, 30.0f),
    FC_PARAM(rate_max_radps, "rad/s", 0.5f, 20.0f),
    FC_PARAM(rate_kp, "1/s", 0.0f, 100.0f),
    FC_PARAM(rate_ki, "1/s^2", 0.0f, 100.0f),
    FC_PARAM(yaw_rate_kp, "1/s", 0.0f, 100.0f),
    FC_PARAM(integrator_limit, "output unit", 0.0f, 5.0f),
    FC_PARAM(takeoff_height_m, "m", 0.3f, 3.0f),
    FC_PARAM(cruise_speed_mps, "m/s", 0.0f, 2.0f),
    FC_PARAM(cruise_time_s, "s", 0.0f, 600.0f),
    FC_PARAM(waypoint_radius_m, "m", 0.05f, 1.0f),
    FC_PARAM(land_speed_mps, "m/s", 0.1f, 1.0f),
    FC_PARAM(landed_height_m, "m", 0.0f, 1.0f),
    FC_PARAM(landed_time_s, "s", 0.1f, 5.0f),
    FC_PARAM(arm_settle_s, "s", 0.5f, 10.0f),
    FC_PARAM(idle_throttle, "0-1", 0.05f, 0.3f),
    FC_PARAM(speed0_mps, "m/s", 0.1f, 2.0f),
    FC_PARAM(escape_min_height_m, "m", 0.2f, 2.0f),
    FC_PARAM(escape_min_hold_ms, "ms", 0.0f, 10000.0f),
    FC_PARAM(escape_max_height_m, "m", 0.5f, 10.0f),
    FC_PARAM(escape_refractory_ms, "ms", 0.0f, 10000.0f),
    FC_PARAM(escape_accel_max_mps2, "m/s^2", 0.5f, 15.0f),
    FC_PARAM(escape_tilt_max_rad, "rad", 0.05f, 0.8f),
    FC_PARAM(escape_vel_kp, "1/s", 0.0f, 10.0f),
    FC_PARAM(escape_att_kp, "1/s", 0.0f, 30.0f),
    FC_PARAM(escape_rate_max_radps, "rad/s", 0.5f, 20.0f),
    FC_PARAM(escape_climb_kp, "1/s", 0.0f, 40.0f),
    FC_PARAM(escape_alt_kp, "1/s", 0.0f, 20.0f),
    FC_PARAM(escape_climb_accel_max_mps2, "m/s^2", 0.5f, 15.0f),
    FC_PARAM(escape_climb_rate_mps, "m/s", 0.1f, 3.0f),
    FC_PARAM(escape_brake_accel_mps2, "m/s^2", 0.5f, 15.0f),
    FC_PARAM(escape_brake_done_mps, "m/s", 0.01f, 1.0f),
    FC_PARAM(link_timeout_ms, "ms", 50.0f, 5000.0f),
    FC_PARAM(frame_max_age_ms, "ms", 10.0f, 5000.0f),
    FC_PARAM(imu_fail_limit, "count", 1.0f, 500.0f),
    FC_PARAM(ranger_timeout_ms, "ms", 100.0f, 2000.0f),
    FC_PARAM(flow_timeout_ms, "ms", 50.0f, 2000.0f),
    FC_PARAM(telemetry_rate_hz, "Hz", 6.0f, 300.0f),
};

#undef FC_PARAM

const size_t kParamCount = sizeof(kParamTable) / sizeof(kParamTable[0]);

const ParamInfo* validate(const Params& p) {
  for (size_t i = 0; i < kParamCount; ++i) {
    const float v = p.*(kParamTable[i].field);
    // written so that NaN fails too
    if (!(v >= kParamTable[i].min && v <= kParamTable[i].max)) return &kParamTable[i];
  }
  return nullptr;
}

const ParamInfo* find_param(const char* name, size_t n) {
  for (size_t i = 0; i < kParamCount; ++i) {
    const char* t = kParamTable[i].name;
    size_t k = 0;
    while (k < n && t[k] != '\0' && t[k] == name[k]) ++k;
    if (k == n && t[k] == '\0') return &kParamTable[i];
  }
  return nullptr;
}

}  // namespace fc
