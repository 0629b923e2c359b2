#pragma once
// The wiring between the FC's ESC outputs and the world's rotors: PWM channel
// -> ESC/motor emulator -> rotor thrust and reaction torque on the body.
//
// Channels are matched to rotors by where the motors sit, not by index: the
// FC numbers its motors front-left, front-right, rear-right, rear-left
// (fc/board_pinout.hpp), the vehicle file lists rotors in ArduPilot QUAD X
// order. A harness wired by index would fly a mirrored airframe.
// Each motor's constants come from the vehicle file, so the world and the
// ESC emulator never disagree about thrust per rad/s.
#include <array>

#include "emulators/esc_motor/esc_motor.hpp"
#include "rig/world/vehicle_params.hpp"
#include "rig/world/world.hpp"

namespace rig::trial {

class MotorHarness {
 public:
  static constexpr int kChannels = 4;
  // Throws std::invalid_argument if the vehicle's rotors do not sit one per
  // quadrant (front-left, front-right, rear-right, rear-left).
  explicit MotorHarness(const world::VehicleParams& vehicle);

  // The pulse width the FC's timer now outputs on `channel`; it repeats every
  // PWM frame until the next call (as TIM1's CCR does), so call on changes.
  void set_pulse_us(int channel, double pulse_us);
  // Advances every motor by dt and returns the loads in the world's rotor order.
  std::array<world::RotorLoad, kChannels> step(double dt_s);
  int rotor_of_channel(int channel) const { return rotor_of_channel_[static_cast<size_t>(channel)]; }
  uint16_t pulse_us(int channel) const { return pulse_us_[static_cast<size_t>(channel)]; }

 private:
  std::array<int, kChannels> rotor_of_channel_{};
  std::array<emulators::esc_motor::EscMotor, kChannels> motors_;  // by channel
  std::array<uint16_t, kChannels> pulse_us_{};
  std::array<bool, kChannels> driven_{};  // the firmware has written this channel's timer
};

}  // namespace rig::trial
