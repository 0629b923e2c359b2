#pragma once
// The host port's I2C, SPI and GPIO masters: each transaction travels over a
// CAN bus as protocols/sensor_bus.hpp request frames to the rig's sensor-bus
// server, which answers with response frames from register-level emulators.
// The firmware's clock advances by the transaction's duration at the bus
// clock (a stuck device: by the caller's timeout), so drivers see the same
// timing as on the board.
#include <cstdint>

#include "hal/gpio.hpp"
#include "hal/i2c.hpp"
#include "hal/spi.hpp"
#include "host_can.hpp"
#include "host_clock.hpp"
#include "protocols/sensor_bus.hpp"

namespace hal::host {

struct SensorBusStats {
  uint32_t transactions = 0;
  uint32_t wall_timeouts = 0;   // the rig did not answer within bus_timeout_ms
  uint32_t bad_responses = 0;   // response frames the assembler rejected
  uint32_t late_replies = 0;    // replies the rig marked late (BusReply)
  uint32_t silent = 0;          // requests the rig said would not be answered
  uint32_t other_nodes = 0;     // sensor-bus frames of other nodes (shared SocketCAN bus)
};

class SensorBusMaster {
 public:
  SensorBusMaster(HostCan& can, HostClock& clock, uint8_t node, uint32_t bus_timeout_ms);

  // One request/response. Returns the reply (BusReply::timeout when no answer
  // in wall time, or the rig said none will come); rx gets the response bytes
  // when ack. due_us: when the rig said the reply is complete (BusReply
  // message; 0 when it said nothing, i.e. at the end of the bus time).
  protocols::BusReply transact(protocols::SensorOp op, protocols::SensorBusId bus,
                               uint8_t address, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                               size_t n_rx, TimeUs& due_us);
  const SensorBusStats& stats() const { return stats_; }
  HostClock& clock() { return clock_; }

 private:
  // The rig-internal bus: one packet each way. False: no usable response
  // (wall timeout, rig gone, or a silent device; due_us says which).
  bool transact_packet(const protocols::SensorRequest& req, const protocols::CanFrame* frames,
                       size_t n_frames, TimeUs& due_us);
  protocols::BusReply finish(uint8_t* rx, size_t n_rx, uint32_t rejected_before);

  HostCan& can_;
  HostClock& clock_;
  uint8_t node_;
  uint32_t bus_timeout_ms_;
  uint8_t next_txn_ = 0;
  protocols::SensorResponseAssembler assembler_;
  SensorBusStats stats_{};
};

hal::Status to_status(protocols::BusReply r);

class SensorBusI2c final : public hal::I2cMaster {
 public:
  SensorBusI2c(SensorBusMaster& master, protocols::SensorBusId bus, uint32_t clock_hz)
      : master_(master), bus_(bus), clock_hz_(clock_hz) {}
  Status transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx, size_t n_rx,
                  uint32_t timeout_us) override;
  uint32_t clock_hz() const override { return clock_hz_; }

 private:
  SensorBusMaster& master_;
  protocols::SensorBusId bus_;
  uint32_t clock_hz_;
};

class SensorBusSpi final : public hal::SpiMaster {
 public:
  SensorBusSpi(SensorBusMaster& master, protocols::SensorBusId bus, uint32_t clock_hz)
      : master_(master), bus_(bus), clock_hz_(clock_hz) {}
  Status transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) override;
  uint32_t clock_hz() const override { return clock_hz_; }

 private:
  SensorBusMaster& master_;
  protocols::SensorBusId bus_;
  uint32_t clock_hz_;
};

// Bus time of one I2C transaction: start, address+R/W and 9 bits per byte,
// a repeated start when it both writes and reads, stop; rounded up to 1 us.
uint32_t i2c_duration_us(size_t n_tx, size_t n_rx, uint32_t clock_hz);
uint32_t spi_duration_us(size_t n, uint32_t clock_hz);

// How long the master was busy: the bus time, or until a late reply was
// due; a reply past timeout_us (or never) is a timeout after timeout_us.
struct BusTiming {
  TimeUs busy_us;
  bool timed_out;
};
BusTiming bus_timing(TimeUs start_us, uint32_t bus_us, TimeUs due_us, uint32_t timeout_us);

}  // namespace hal::host
