#pragma once
// The whole flight controller in-process on a fake board, flying the
// QuadModel: emulated MPU6050, PX4Flow and SRF02 on one I2C bus, the
// nRF24L01 and its ground station on SPI1, the detector link on a fake
// USART2 fed by a DetectorStream, the ESC pulses read back from the fake PWM.
// Physics runs at 1 kHz inside the clock's stepper, so it advances exactly
// when the firmware sleeps.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "emulators/bus/i2c_bus.hpp"
#include "emulators/mpu6050/mpu6050_emulator.hpp"
#include "emulators/nrf24l01/nrf24l01_emulator.hpp"
#include "emulators/px4flow/px4flow_emulator.hpp"
#include "emulators/ranger/srf02_emulator.hpp"
#include "fc/flight_controller.hpp"
#include "fc/mission/mission.hpp"
#include "fc/params.hpp"
#include "helpers/quad_model.hpp"
#include "protocols/detector_link.hpp"
#include "test_support/fake_board.hpp"
#include "test_support/fake_uart.hpp"
#include "test_support/i2c_over_bus.hpp"
#include "test_support/spi_over_target.hpp"

namespace fc_test {

// The detector board as the FC sees it: an LgmdResult every 1/30 s, its bytes
// spaced at 115200 baud. The test sets what the detector currently says.
struct DetectorStream {
  bool enabled = true;
  bool collision = false;
  protocols::EscapeCommand escape = protocols::EscapeCommand::none;
  uint32_t seq = 0;
  uint64_t next_us = 0;
  uint64_t period_us = 33333;
  // A hook that may rewrite (corrupt, truncate, ...) each frame's bytes.
  std::function<void(std::vector<uint8_t>&)> mangle;
  void emit_due(uint64_t up_to_us, test_support::FakeUart& uart);
};

class SimVehicle {
 public:
  // before_boot runs after the rig is wired and before the firmware's init()
  // (to start with a fault, for example).
  SimVehicle(const fc::Params& params, const fc::mission::Mission& mission, uint64_t seed = 1,
             const std::function<void(SimVehicle&)>& before_boot = {});

  // Runs firmware cycles until the simulated time reaches t_us.
  void run_until_us(uint64_t t_us);
  void run_for_s(double s) { run_until_us(clock.now_us() + static_cast<uint64_t>(s * 1e6)); }
  // Runs until pred() holds or the deadline passes; true if it held.
  bool run_until(const std::function<bool()>& pred, double max_s);
  double t_s() const { return static_cast<double>(clock.now_us()) * 1e-6; }

  test_support::SimClock clock;
  QuadModel quad;
  emulators::bus::I2cBus i2c_bus;
  emulators::mpu6050::Mpu6050Emulator imu;
  emulators::px4flow::Px4FlowEmulator flow;
  emulators::ranger::Srf02Emulator ranger;
  emulators::nrf24l01::Nrf24l01Emulator radio;
  test_support::I2cOverBus i2c;
  test_support::SpiOverTargets spi;
  test_support::WiredGpio gpio;
  test_support::FakeUart detector_uart;
  test_support::FakeUart console_uart;
  test_support::FakePwm pwm;
  test_support::FakeBoard board;
  DetectorStream detector;
  std::function<void(SimVehicle&)> each_ms;  // called after every physics step
  std::unique_ptr<fc::FlightController> fc;

 private:
  void physics(uint64_t from_us, uint64_t to_us);
  uint64_t physics_us_ = 0;
};

}  // namespace fc_test
