#pragma once
// The flight controller: every module wired to the board's peripherals
// (fc/board_pinout.hpp) and run by one scheduler at kLoopRateHz.
//
// One cycle (step), in order:
//   every cycle   IMU burst read -> attitude, height and velocity prediction
//                 SRF02 state machine (a range every 70 ms) -> height correction
//                 detector link: drain USART2, decode, accept/reject, timeouts
//                 failsafe decision -> flight sequencer -> setpoint
//                 escape decisions: what the link and the sequencer made of
//                 each escape command received (fc/command/escape_decisions.hpp)
//                 position/velocity/height loops -> attitude/rate loops ->
//                 mixer -> four ESC pulses
//   every 5th     PX4Flow integral frame (100 Hz) -> velocity correction
//   at telemetry_rate_hz  one telemetry frame to the nRF24L01
//   every cycle   debug console (USART3): commands in (fc/console/command_parser.hpp),
//                 boot report, phase and failsafe changes out
// cycle() paces it: sleep_until_us(next tick), then step(); a tick already
// past counts as an overrun and the schedule restarts from now (it never
// tries to catch up with a burst of cycles).
#include <cstdint>

#include "fc/command/detector_commands.hpp"
#include "fc/command/escape_decisions.hpp"
#include "fc/console/command_parser.hpp"
#include "fc/console/console.hpp"
#include "fc/control/attitude_controller.hpp"
#include "fc/control/mixer.hpp"
#include "fc/control/position_controller.hpp"
#include "fc/drivers/mpu6050.hpp"
#include "fc/drivers/nrf24l01.hpp"
#include "fc/drivers/null_peripherals.hpp"
#include "fc/drivers/px4flow.hpp"
#include "fc/drivers/srf02.hpp"
#include "fc/estimation/estimator.hpp"
#include "fc/failsafe/failsafe.hpp"
#include "fc/mission/flight_sequencer.hpp"
#include "fc/params.hpp"
#include "fc/telemetry/telemetry_frames.hpp"
#include "hal/board.hpp"

namespace fc {

class FlightController {
 public:
  static constexpr uint32_t kFlowDivider = 5;  // 500 Hz / 5 = 100 Hz

  FlightController(hal::Board& board, const Params& params, const mission::Mission& mission);

  // Brings every device up (bounded: the datasheets' reset waits, ~0.2 s).
  void init();
  void cycle();
  void step();
  // What the console's "arm" does: arm as soon as the pre-arm checks pass.
  bool request_arm() { return sequencer_.request_arm(); }

  // --- inspection (telemetry, tests) ---
  const estimation::StateEstimate& estimate() const { return estimator_.state(); }
  const mission::FlightSequencer& sequencer() const { return sequencer_; }
  const command::DetectorCommands& commands() const { return commands_; }
  const command::EscapeDecisionLog& escape_decisions() const { return escape_log_; }
  const failsafe::Decision& failsafe() const { return decision_; }
  const control::MotorOutput& motors() const { return motors_; }
  const control::Setpoint& setpoint() const { return setpoint_; }
  protocols::FlightMode mode() const { return mode_; }
  bool armed() const { return armed_; }
  const drivers::DeviceHealth& imu_health() const { return imu_.health(); }
  const drivers::DeviceHealth& flow_health() const { return flow_.health(); }
  const drivers::DeviceHealth& ranger_health() const { return ranger_.health(); }
  const drivers::DeviceHealth& radio_health() const { return radio_.health(); }
  const drivers::RadioStats& radio_stats() const { return radio_.stats(); }
  uint32_t overruns() const { return overruns_; }
  uint32_t cycles_run() const { return cycles_; }
  uint32_t telemetry_sent() const { return telemetry_sent_; }
  telemetry::Snapshot snapshot() const;

 private:
  void read_sensors(hal::TimeUs now);
  void send_telemetry(hal::TimeUs now);
  void report_changes(hal::TimeUs now);
  void poll_console();
  void execute(const console::Command& c);
  void param_line(const ParamInfo& info);
  void continue_param_list();
  void apply_params();

  hal::Board& board_;
  Params params_;
  bool params_valid_;
  drivers::NullI2c null_i2c_;
  drivers::NullSpi null_spi_;
  drivers::NullGpio null_gpio_;
  hal::I2cMaster& i2c_;
  hal::SpiMaster& spi_;
  hal::Gpio& gpio_;
  hal::Uart* detector_uart_;
  hal::Uart* console_uart_;
  hal::PwmOut* pwm_;

  drivers::Mpu6050 imu_;
  drivers::Px4Flow flow_;
  drivers::Srf02 ranger_;
  drivers::Nrf24l01 radio_;
  estimation::Estimator estimator_;
  command::DetectorCommands commands_;
  command::EscapeDecisionLog escape_log_;
  mission::FlightSequencer sequencer_;
  control::PositionController position_ctrl_;
  control::AttitudeController attitude_ctrl_;
  control::Mixer mixer_;
  telemetry::TelemetryCycle telemetry_;
  console::LineWriter console_;
  char console_line_[96] = {};
  size_t console_len_ = 0;
  bool console_overflow_ = false;
  mission::Mission console_mission_{};  // a waypoint mission being typed in
  size_t param_list_next_ = 0;          // `param list`: the next entry to print (kParamCount: done)

  failsafe::Decision decision_{};
  control::MotorOutput motors_{};
  control::Setpoint setpoint_{};
  protocols::FlightMode mode_ = protocols::FlightMode::disarmed;
  bool armed_ = false;
  bool boot_ok_ = false;
  bool initialised_ = false;
  float last_thrust_n_ = 0.0f;
  hal::TimeUs next_tick_us_ = 0;
  hal::TimeUs last_imu_us_ = 0;
  hal::TimeUs next_telemetry_us_ = 0;
  uint32_t cycles_ = 0;
  uint32_t overruns_ = 0;
  uint32_t saturations_ = 0;
  uint32_t telemetry_sent_ = 0;
  uint16_t loop_time_us_ = 0;
  uint16_t reported_flags_ = 0xFFFF;
  protocols::FlightMode reported_mode_ = protocols::FlightMode::failsafe;
};

}  // namespace fc
