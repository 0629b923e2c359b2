#pragma once
// Devantech SRF02 ultrasonic ranger on I2C (SRF02 technical specification):
// write 0x51 to register 0 to start a ranging in centimetres, leave the bus
// alone while it runs (the SRF02 does not answer then), read registers 0..3
// after kRangingWaitUs, start the next one. Register 1 always reads 0x80: the
// driver's identity check, made at init and on every result.
//
// update() is called from the scheduler every cycle and never waits: it does
// at most one transaction. A result of 0 (no echo) counts as invalid data.
// Identical results for kStuckReadings rangings in a row count as stuck: a
// live ultrasonic reading of a hovering vehicle jitters by a centimetre.
// Readings at the autotuned minimum (registers 4, 5) are exempt: standing on
// the floor, a live SRF02 reports its minimum every time.
#include <cstdint>

#include "fc/drivers/device_health.hpp"
#include "hal/clock.hpp"
#include "hal/i2c.hpp"

namespace fc::drivers {

struct RangeSample {
  float range_m = 0.0f;       // along the beam (body -z)
  hal::TimeUs measured_us = 0;
};

class Srf02 {
 public:
  static constexpr uint8_t kCmdRangeCm = 0x51;
  static constexpr uint8_t kUnusedRegValue = 0x80;
  static constexpr uint32_t kRangingWaitUs = 70000;    // datasheet 65 ms + margin
  static constexpr uint32_t kResultDeadlineUs = 100000; // still silent then: failed ranging
  static constexpr uint32_t kTimeoutUs = 1000;
  static constexpr uint16_t kLossLimit = 5;
  static constexpr uint16_t kStuckReadings = 30;
  static constexpr float kMaxRangeM = 6.0f;

  Srf02(hal::I2cMaster& bus, uint8_t addr7) : bus_(bus), addr7_(addr7) {}

  DeviceState init(hal::TimeUs now_us);
  // True when a new, valid range was produced in this call.
  bool update(hal::TimeUs now_us, RangeSample& out);
  const DeviceHealth& health() const { return health_; }
  uint32_t rangings() const { return rangings_; }

 private:
  bool trigger(hal::TimeUs now_us);

  hal::I2cMaster& bus_;
  uint8_t addr7_;
  DeviceHealth health_{};
  bool waiting_ = false;
  hal::TimeUs triggered_us_ = 0;
  uint16_t last_cm_ = 0;
  uint16_t min_cm_ = 0;
  uint16_t identical_ = 0;
  uint32_t rangings_ = 0;
};

}  // namespace fc::drivers
