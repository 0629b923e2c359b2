#pragma once
// The board this port targets: an STM32F407VG (LQFP100) with an 8 MHz HSE
// crystal (as on the STM32F4-Discovery), and one pin-out shared by both
// firmwares (the flight controller and the LGMD detector) so that neither
// needs a port of its own. Pins were chosen from the alternate-function map
// of the STM32F407 datasheet (DS8626 table 9) such that nothing overlaps with
// the DCMI pins; a peripheral without pins here is "not wired" (its Board
// accessor returns nullptr).
//
// Parameter table: every value with its unit, range and source.
#include <cstdint>

#include "hal/stm32f4/timing.hpp"

namespace hal::stm32f4::config {

struct PinId {
  uint8_t port;  // 0 = A .. 4 = E
  uint8_t pin;   // 0..15
};
constexpr uint8_t A = 0, B = 1, C = 2, D = 3, E = 4;

// ---- clocks -----------------------------------------------------------------
constexpr uint32_t kHseHz = 8'000'000u;   // Discovery crystal (UM1472 6.3.1)
constexpr uint32_t kHsiHz = 16'000'000u;  // internal RC (RM0090 6.2.2)
// 168 MHz SYSCLK, 48 MHz USB from both sources (VCO input 2 MHz, 336 MHz out).
constexpr timing::PllConfig kPllFromHse{4, 168, 2, 7};
constexpr timing::PllConfig kPllFromHsi{8, 168, 2, 7};
static_assert(timing::pll(kHseHz, kPllFromHse).sysclk_hz == 168'000'000u);
static_assert(timing::pll(kHsiHz, kPllFromHsi).sysclk_hz == 168'000'000u);
static_assert(timing::pll(kHseHz, kPllFromHse).usb_hz == 48'000'000u);
constexpr uint32_t kApb1Divider = 4;  // PCLK1 <= 42 MHz (DS8626 table 5)
constexpr uint32_t kApb2Divider = 2;  // PCLK2 <= 84 MHz
// Bounded waits on RCC flags, in polling iterations (each a few cycles at
// 16 MHz HSI): HSE start-up is <= 2 ms typical (DS8626 6.3.7); 200000
// iterations is >= 25 ms. QEMU's netduinoplus2 has no RCC model, so these
// waits time out there and the port falls back to the HSI.
constexpr uint32_t kHseReadyPolls = 200'000u;
constexpr uint32_t kPllReadyPolls = 200'000u;
constexpr uint32_t kClockSwitchPolls = 20'000u;

constexpr uint32_t kSysTickHz = 1000u;  // Clock resolution is sub-tick (SysTick VAL)

// ---- USARTs: 1..6, baud in bit/s (the detector link and consoles) -----------
struct UsartPins {
  bool wired;
  PinId tx, rx;
  uint8_t af;
  uint32_t baud;
};
constexpr uint32_t kDefaultBaud = 115'200u;  // detector->FC link (protocols/)
constexpr UsartPins kUsart[6] = {
    {true, {A, 9}, {A, 10}, 7, kDefaultBaud},   // USART1: debug console / QEMU serial0
    {true, {A, 2}, {A, 3}, 7, kDefaultBaud},    // USART2: detector <-> FC link
    {true, {D, 8}, {D, 9}, 7, kDefaultBaud},    // USART3: telemetry / spare
    {true, {A, 0}, {A, 1}, 8, kDefaultBaud},    // UART4
    {true, {C, 12}, {D, 2}, 8, kDefaultBaud},   // UART5
    {false, {C, 6}, {C, 7}, 8, kDefaultBaud},   // USART6: PC6/PC7 are DCMI D0/D1
};
constexpr uint8_t kUsartIrqPriority = 6;

// ---- I2C: 1..3 (MPU6050, PX4Flow, ranger; OV7670 SCCB) -----------------------
struct I2cPins {
  bool wired;
  PinId scl, sda;
  uint32_t scl_hz;  // <= 400000 (fast mode)
};
constexpr I2cPins kI2c[3] = {
    {true, {B, 8}, {B, 9}, 400'000u},    // I2C1: PB6/PB7 are taken by DCMI D5/VSYNC
    {true, {B, 10}, {B, 11}, 100'000u},  // I2C2: OV7670 SCCB (100 kHz, OV7670 DS 6)
    {false, {A, 8}, {C, 9}, 100'000u},   // I2C3: PA8 is the camera XCLK (MCO1)
};
constexpr uint8_t kI2cAf = 4;

// ---- SPI: 1..3, chip selects are GPIO outputs (active low) --------------------
struct SpiPins {
  bool wired;
  PinId sck, miso, mosi;
  uint8_t af;
  PinId cs[2];
  uint8_t cs_count;
  uint32_t max_hz;  // nRF24L01 allows 10 MHz (nRF24L01+ PS 8.3.2)
};
constexpr SpiPins kSpi[3] = {
    {true, {A, 5}, {B, 4}, {B, 5}, 5, {{E, 7}, {E, 8}}, 2, 10'000'000u},  // SPI1: nRF24L01
    {true, {B, 13}, {B, 14}, {B, 15}, 5, {{E, 15}, {E, 15}}, 1, 10'000'000u},
    {false, {C, 10}, {C, 11}, {C, 12}, 6, {{A, 15}, {A, 15}}, 1, 10'000'000u},  // PC12 = UART5 TX
};
constexpr uint32_t kSpiByteTimeoutPolls = 10'000u;

// ---- ESC PWM: TIM1 CH1..CH4 (PE9, PE11, PE13, PE14, AF1) -----------------------
constexpr PinId kPwmPins[4] = {{E, 9}, {E, 11}, {E, 13}, {E, 14}};
constexpr uint8_t kPwmAf = 1;
constexpr uint32_t kPwmDefaultRateHz = 400u;  // standard PWM ESCs: 50..490 Hz
constexpr uint16_t kPwmIdlePulseUs = 1000u;   // ESC "off" until the firmware says otherwise

// ---- CAN1 (PD0 RX, PD1 TX, AF9); CAN2's pins collide with SPI2 / DCMI ------------
constexpr PinId kCan1Rx{D, 0};
constexpr PinId kCan1Tx{D, 1};
constexpr uint8_t kCanAf = 9;
constexpr uint32_t kCanBitrate = 1'000'000u;  // sensor bus (protocols/sensor_bus)
constexpr uint32_t kCanInitPolls = 100'000u;  // INAK handshake: 11 recessive bits
constexpr uint8_t kCanIrqPriority = 5;

// ---- DCMI (AF13) + MCO1 camera clock on PA8 (AF0) --------------------------------
constexpr PinId kDcmiPins[11] = {
    {A, 4},  // HSYNC
    {A, 6},  // PIXCLK
    {B, 7},  // VSYNC
    {C, 6}, {C, 7}, {E, 0}, {E, 1}, {E, 4}, {B, 6}, {E, 5}, {E, 6},  // D0..D7
};
constexpr uint8_t kDcmiAf = 13;
constexpr PinId kCameraXclk{A, 8};
constexpr uint8_t kDcmiIrqPriority = 4;

// ---- GPIO for hal::Pin (radio CE/IRQ, LEDs of the Discovery board) ---------------
struct GpioPin {
  PinId id;
  bool output;
};
constexpr GpioPin kGpio[4] = {
    {{E, 10}, true},   // radio_ce
    {{E, 12}, false},  // radio_irq (nRF24L01 IRQ is active low, open drain: pull-up)
    {{D, 12}, true},   // led_status (green LD4)
    {{D, 14}, true},   // led_fault (red LD5)
};

}  // namespace hal::stm32f4::config
