#pragma once
// The flight controller's pin-out: which HAL peripheral carries which device.
// One place, read by the firmware (fc_firmware/app) and by whoever wires a
// board for it (the rig's process launcher, the STM32F4 port, the tests).
//
//   USART2  detector link (LGMD board -> FC), 115200 8N1, RX only
//   USART3  debug console (text, TX), 115200 8N1
//   I2C1    400 kHz: MPU6050 @0x68 (AD0 low), PX4Flow @0x42, SRF02 @0x70
//   SPI1    cs 0: nRF24L01 (CE = hal::Pin::radio_ce, IRQ = hal::Pin::radio_irq)
//   PWM     ESC timer, 4 channels at 400 Hz, 1000-2000 us
//
// Motor channels, X frame seen from above (x forward, y left, z up):
//
//            front
//     ch0 FL  x   x  ch1 FR      ch0 and ch2 spin clockwise seen from above,
//               X                ch1 and ch3 counter-clockwise
//     ch3 RL  x   x  ch2 RR
#include <cstdint>

#include "hal/gpio.hpp"

namespace fc::pinout {

constexpr uint8_t kDetectorUsart = 2;
constexpr uint32_t kDetectorBaud = 115200;
constexpr uint8_t kDebugUsart = 3;
constexpr uint32_t kDebugBaud = 115200;

constexpr uint8_t kSensorI2c = 1;
constexpr uint32_t kSensorI2cHz = 400000;
constexpr uint8_t kMpu6050Addr7 = 0x68;  // MPU-6000/6050 PS rev 3.4, 9.2: AD0 low
constexpr uint8_t kPx4FlowAddr7 = 0x42;  // PX4Flow default (0x84 8-bit), address pins open
constexpr uint8_t kSrf02Addr7 = 0x70;    // SRF02 default 0xE0 8-bit (Devantech SRF02 technical spec)

constexpr uint8_t kRadioSpi = 1;
constexpr uint8_t kRadioCs = 0;
constexpr hal::Pin kRadioCe = hal::Pin::radio_ce;
constexpr hal::Pin kRadioIrq = hal::Pin::radio_irq;  // active low

constexpr uint32_t kEscFrameRateHz = 400;
constexpr uint8_t kMotorCount = 4;
constexpr uint16_t kEscPulseMinUs = 1000;  // motor stopped / ESC arming level
constexpr uint16_t kEscPulseMaxUs = 2000;  // full throttle

enum class Motor : uint8_t { front_left = 0, front_right = 1, rear_right = 2, rear_left = 3 };

}  // namespace fc::pinout
