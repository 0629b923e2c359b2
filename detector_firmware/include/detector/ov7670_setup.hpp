#pragma once
// Bringing up the OV7670 over SCCB (hal::I2cMaster on I2C2, 7-bit 0x21):
// reset through COM7, wait out the reset, check the product id, write the
// register table of the chosen mode, and read it back.
//
// The mode is QQVGA (160x120) YUV422 with Y first (YUYV) at 30 fps from a
// 24 MHz XCLK; the table's values and sources are in ov7670_setup.cpp. Every
// step reports a status instead of waiting forever: a camera that does not
// answer SCCB leaves the detector running and saying so on its link.
#include <cstddef>
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/i2c.hpp"

namespace detector {

namespace ov7670 {
constexpr uint8_t kAddress7 = 0x21;
constexpr uint8_t kRegPid = 0x0A;
constexpr uint8_t kRegVer = 0x0B;
constexpr uint8_t kRegCom7 = 0x12;
constexpr uint8_t kCom7Reset = 0x80;
constexpr uint8_t kExpectedPid = 0x76;
constexpr uint8_t kExpectedVer = 0x73;
}  // namespace ov7670

// The mode the table selects.
constexpr uint16_t kCameraWidth = 160;
constexpr uint16_t kCameraHeight = 120;
constexpr uint32_t kCameraXclkHz = 24'000'000;
// 2 PCLK per pixel * 784 pixel times * 510 lines at f_int = 24 MHz (datasheet).
constexpr uint32_t kCameraFramePeriodUs = 33'320;

struct RegisterWrite {
  uint8_t reg;
  uint8_t value;
};

// The QQVGA YUV422 30 fps table, in the order it is written.
const RegisterWrite* qqvga_yuv_table(size_t& count);

enum class CameraSetupStatus : uint8_t {
  ok = 0,
  no_answer,      // reset write or id read not acknowledged / timed out
  wrong_id,       // answered with another PID/VER
  write_failed,   // a table write was refused
  verify_failed,  // a register read back differs from what was written
};
const char* to_string(CameraSetupStatus s);

struct CameraSetupResult {
  CameraSetupStatus status = CameraSetupStatus::no_answer;
  uint8_t reg = 0;        // the register at fault (write/verify), or the id register
  uint8_t value = 0;      // what was read (wrong_id, verify_failed)
  uint32_t transactions = 0;
};

struct CameraSetupTiming {
  uint32_t sccb_timeout_us = 5'000;   // per transaction
  uint32_t reset_wait_us = 2'000;     // datasheet asks >= 1 ms after COM7 reset
  uint8_t id_attempts = 3;            // id read retries, reset_wait_us / 2 apart
};

CameraSetupResult setup_ov7670(hal::I2cMaster& sccb, hal::Clock& clock,
                               const CameraSetupTiming& timing = {});

}  // namespace detector
