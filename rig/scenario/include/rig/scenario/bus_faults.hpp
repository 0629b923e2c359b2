#pragma once
// Faults of the flight controller's sensor bus (scenario field
// `sensor_bus.faults`): what the CAN frames between the FC and the rig's
// sensor-bus server suffer, and what the I2C devices behind the server do
// to a transfer. Everything is off by default. Windows are [from_s, to_s)
// of simulated time; rates are per frame (CAN) or per transfer (I2C) and
// drawn from the trial's seed. docs/scenarios.md has the table with ranges,
// docs/links.md what each does to the firmware.
#include <cstdint>

#include "rig/scenario/sensor_faults.hpp"
#include "rig/scenario/yaml_fields.hpp"

namespace rig::scenario {

// A node that floods the bus with one standard (11-bit) identifier. It
// takes the bus from every sensor-bus frame whose identifier it beats in
// arbitration (docs/links.md).
struct BabblingNode {
  uint32_t id = 0;        // 11-bit standard identifier, 0..0x7FF
  double rate_hz = 0.0;   // its frames per simulated second while babbling
  Windows windows_s;      // when it babbles
  bool any() const { return rate_hz > 0 && !windows_s.empty(); }
};

// At the I2C devices, applied by the server when it runs a transfer.
struct I2cBusFaults {
  uint8_t address = 0;                 // 7-bit address the faults strike; 0: every device
  double nack_rate = 0.0;              // transfers whose address is not acknowledged, per transfer
  Windows stuck_windows_s;             // a device holds SDA low: every transfer in the window fails
  Windows clock_stretch_windows_s;     // a device stretches SCL by clock_stretch_us on every transfer
  double clock_stretch_us = 5000.0;    // the stretch; past the driver's timeout it is a timeout
  bool any() const { return nack_rate > 0 || !stuck_windows_s.empty() || !clock_stretch_windows_s.empty(); }
};

struct SensorBusFaults {
  double frame_loss_rate = 0.0;    // frames that vanish (either direction), per frame
  double frame_delay_rate = 0.0;   // responses held back by frame_delay_us, per response
  double frame_delay_us = 0.0;
  double corruption_rate = 0.0;    // frames hit by a bit error: CRC error, error frame, retransmission
  Windows bus_off_windows_s;       // the rig's CAN controller is bus-off: nothing passes
  BabblingNode babbling;
  I2cBusFaults i2c;
  bool any() const;
};

// Reads `faults: {...}` under sensor_bus with range checks.
SensorBusFaults read_sensor_bus_faults(Fields& f);

}  // namespace rig::scenario
