#pragma once
// PX4Flow driver: reads both frames of the PX4Flow firmware's i2c_frame.h in
// one 47-byte transaction from register 0x00 (as PX4's px4flow driver does):
// the 22-byte i2c_frame, whose frame_count tells that the sensor is alive,
// and the 25-byte integral frame that the estimator uses, converted to
// radians, seconds and metres.
//
// The integral frame restarts on every read, so no motion is lost between
// reads whatever the read rate. The optical convention (see the emulator and
// docs/fc_firmware.md): flow equals the gyro for rotation in place, and
// v_x = -d (flow_y - gyro_y) / dt, v_y = d (flow_x - gyro_x) / dt.
//
// Faults: no answer / timeouts (counted, lost after kLossLimit in a row),
// implausible frames (another device at the address: checked at init as
// wrong identity, afterwards counted as invalid data), and a frame_count that
// stops advancing for kStuckReads reads in a row (stuck). Byte-identical
// integral frames alone prove nothing: standing still over a blank floor, a
// live sensor reports zeros too.
#include <cstdint>

#include "fc/drivers/device_health.hpp"
#include "hal/i2c.hpp"

namespace fc::drivers {

struct FlowSample {
  float flow_x_rad = 0.0f;     // integrated image rate about body x over dt
  float flow_y_rad = 0.0f;
  float gyro_x_rad = 0.0f;     // the PX4Flow's own gyro, integrated over the same dt
  float gyro_y_rad = 0.0f;
  float gyro_z_rad = 0.0f;
  float dt_s = 0.0f;           // integration_timespan
  float ground_distance_m = 0.0f;
  float temperature_c = 0.0f;
  uint8_t quality = 0;         // 0-255
  uint16_t frames = 0;         // camera frames in dt
};

class Px4Flow {
 public:
  static constexpr uint8_t kFrameReg = 0x00;
  static constexpr uint8_t kFrameSize = 22;
  static constexpr uint8_t kIntegralFrameSize = 25;
  static constexpr uint32_t kTimeoutUs = 1500;     // 26 bytes at 400 kHz ~ 0.6 ms
  static constexpr uint16_t kLossLimit = 10;
  static constexpr uint16_t kStuckReads = 10;
  static constexpr uint32_t kMaxTimespanUs = 5000000;  // a frame claiming more is not a PX4Flow

  Px4Flow(hal::I2cMaster& bus, uint8_t addr7) : bus_(bus), addr7_(addr7) {}

  DeviceState init();
  // One integral frame. False when nothing usable arrived (counted).
  bool read(FlowSample& out);
  const DeviceHealth& health() const { return health_; }

 private:
  bool fetch(FlowSample& out, bool& plausible);

  hal::I2cMaster& bus_;
  uint8_t addr7_;
  DeviceHealth health_{};
  uint16_t last_frame_count_ = 0;
  bool have_frame_count_ = false;
  uint16_t stale_reads_ = 0;
};

}  // namespace fc::drivers
