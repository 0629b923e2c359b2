#pragma once
// What a board offers its firmware. A port (hal/host, hal/stm32f4) implements
// Board and owns main(): it brings the hardware up, builds its Board and calls
// the firmware's entry point. Which port a firmware gets is decided by the
// CMake target it links (lgmd-detector links hal_host; lgmd-detector.elf links
// hal_stm32f4); firmware code never tests which one it is on.
//
// Peripherals are named as on the STM32F407 (USART1..6, I2C1..3, SPI1..3,
// CAN1..2) so that a firmware's pin-out reads the same on both ports. An
// accessor returns nullptr for a peripheral this board has not wired; the
// firmware reports that as a fault instead of crashing.
#include <cstdint>

#include "hal/camera.hpp"
#include "hal/can.hpp"
#include "hal/clock.hpp"
#include "hal/gpio.hpp"
#include "hal/i2c.hpp"
#include "hal/pwm.hpp"
#include "hal/spi.hpp"
#include "hal/uart.hpp"

namespace hal {

class Board {
 public:
  virtual ~Board() = default;
  virtual Clock& clock() = 0;
  virtual CycleCounter& cycles() = 0;
  virtual Uart* usart(uint8_t n) = 0;        // n = 1..6
  virtual I2cMaster* i2c(uint8_t n) = 0;     // n = 1..3
  virtual SpiMaster* spi(uint8_t n) = 0;     // n = 1..3
  virtual CanBus* can(uint8_t n) = 0;        // n = 1..2
  virtual Gpio* gpio() = 0;
  virtual PwmOut* pwm() = 0;                 // ESC timer
  virtual Camera* camera() = 0;              // DCMI
  // False once the port has been told to stop (host: the rig's shutdown or a
  // lost lockstep channel). Board firmware loops forever; host firmware
  // returns from its entry point when this goes false.
  virtual bool running() const = 0;
};

}  // namespace hal

// Each firmware defines this; the port's main() calls it.
int firmware_main(hal::Board& board);
