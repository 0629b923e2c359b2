#pragma once
// Fault knobs for one device on the sensor bus, addressed as the firmware
// addresses it: (bus, I2C 7-bit address / SPI chip select / GPIO pin).
// This is the parameter table: each field carries its unit and effect.
#include <cstdint>

#include "protocols/sensor_bus.hpp"

namespace rig::sensor_bus {

struct DeviceFault {
  // The device does not acknowledge its address (I2C) / select (SPI, GPIO):
  // the reply is nack_address, the emulator is not called.
  bool nack_address = false;
  // The device acknowledges its address but refuses data: nack_data, the
  // emulator is not called.
  bool nack_data = false;
  // The device holds the bus: the reply is stuck, the emulator is not called.
  bool stuck = false;
  // No response at all (the master times out); the emulator is not called.
  bool silent = false;
  // Response frames are due this much later than the request's bus time.
  // Unit: microseconds of simulated time. Range: any.
  uint64_t response_delay_us = 0;

  bool any() const { return nack_address || nack_data || stuck || silent || response_delay_us > 0; }
};

struct DeviceKey {
  protocols::SensorBusId bus = protocols::SensorBusId::i2c1;
  uint8_t address = 0;
  bool operator<(const DeviceKey& o) const {
    return bus != o.bus ? bus < o.bus : address < o.address;
  }
};

}  // namespace rig::sensor_bus
