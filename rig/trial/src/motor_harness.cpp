#include "rig/trial/motor_harness.hpp"

#include <stdexcept>
#include <string>

namespace rig::trial {

namespace {

using emulators::esc_motor::EscMotor;
using emulators::esc_motor::EscMotorParams;
using emulators::esc_motor::Spin;

// FC channel order (fc::pinout::Motor): front-left, front-right, rear-right, rear-left,
// as signs of the rotor's body x (forward) and y (left).
constexpr std::array<std::array<int, 2>, 4> kChannelQuadrant{{{+1, +1}, {+1, -1}, {-1, -1}, {-1, +1}}};

int sign(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

std::array<int, 4> map_channels(const world::VehicleParams& v) {
  std::array<int, 4> map{-1, -1, -1, -1};
  for (int ch = 0; ch < 4; ++ch) {
    for (int r = 0; r < world::kRotorCount; ++r) {
      const auto& p = v.rotors[static_cast<size_t>(r)].position_m;
      if (sign(p.x()) == kChannelQuadrant[static_cast<size_t>(ch)][0] &&
          sign(p.y()) == kChannelQuadrant[static_cast<size_t>(ch)][1]) {
        if (map[static_cast<size_t>(ch)] != -1)
          throw std::invalid_argument("vehicle: two rotors in the quadrant of ESC channel " +
                                      std::to_string(ch));
        map[static_cast<size_t>(ch)] = r;
      }
    }
    if (map[static_cast<size_t>(ch)] == -1)
      throw std::invalid_argument("vehicle: no rotor in the quadrant of ESC channel " +
                                  std::to_string(ch) +
                                  " (channels: front-left, front-right, rear-right, rear-left)");
  }
  return map;
}

EscMotor motor_for(const world::VehicleParams& v, int rotor) {
  EscMotorParams p;
  p.k_thrust = v.thrust_coefficient_n_per_rad2_s2;
  p.k_torque = v.torque_coefficient_nm_per_rad2_s2;
  p.max_speed_radps = v.max_rotor_speed_rad_s;
  // The ESC emulator models spin-up and (slower, drag-only) spin-down; the
  // vehicle file gives one time constant, kept for spin-up.
  const double down_over_up = EscMotorParams{}.tau_down_s / EscMotorParams{}.tau_up_s;
  p.tau_up_s = v.motor_time_constant_s;
  p.tau_down_s = v.motor_time_constant_s * down_over_up;
  const Spin spin = v.rotors[static_cast<size_t>(rotor)].spin == world::RotorSpin::ccw
                        ? Spin::counter_clockwise
                        : Spin::clockwise;
  return EscMotor(spin, p);
}

}  // namespace

MotorHarness::MotorHarness(const world::VehicleParams& vehicle)
    : rotor_of_channel_(map_channels(vehicle)),
      motors_{motor_for(vehicle, rotor_of_channel_[0]), motor_for(vehicle, rotor_of_channel_[1]),
              motor_for(vehicle, rotor_of_channel_[2]), motor_for(vehicle, rotor_of_channel_[3])} {}

void MotorHarness::set_pulse_us(int channel, double pulse_us) {
  if (channel < 0 || channel >= kChannels) return;  // an output no ESC is wired to
  motors_[static_cast<size_t>(channel)].set_pulse_us(pulse_us);
  pulse_us_[static_cast<size_t>(channel)] = static_cast<uint16_t>(pulse_us);
  driven_[static_cast<size_t>(channel)] = true;
}

std::array<world::RotorLoad, MotorHarness::kChannels> MotorHarness::step(double dt_s) {
  std::array<world::RotorLoad, kChannels> loads{};
  for (int ch = 0; ch < kChannels; ++ch) {
    auto& m = motors_[static_cast<size_t>(ch)];
    // The FC's timer latches a pulse width and repeats it every PWM frame
    // until the firmware writes another; the host port reports only the
    // changes. Re-presenting the latched width each step is that repetition
    // (400 Hz frames, 1 kHz steps). Without it the ESC's signal timeout
    // stopped any motor whose command stayed put for 0.1 s in a steady hover.
    if (driven_[static_cast<size_t>(ch)]) m.set_pulse_us(pulse_us_[static_cast<size_t>(ch)]);
    m.step(dt_s);
    loads[static_cast<size_t>(rotor_of_channel_[static_cast<size_t>(ch)])] = {m.thrust_n(),
                                                                               m.reaction_torque_nm()};
  }
  return loads;
}

}  // namespace rig::trial
