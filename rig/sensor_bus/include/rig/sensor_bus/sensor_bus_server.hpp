#pragma once
// The rig's sensor-bus server: it takes the frames the firmwares send on the
// sensor bus one at a time, reassembles each node's requests
// (protocols::SensorRequestAssembler, one per node id), runs the transaction
// on the emulator that sits at the addressed place, and sends the response
// frames with the reply status through a FrameSink, in simulated time.
//
//   I2C  (i2c1..3)  -> emulators::bus::I2cBus of that bus (owned here; attach
//                      the I2C targets to i2c_bus(id)): no target = nack_address
//   SPI  (spi1..3)  -> emulators::bus::SpiTarget attached at (bus, chip select)
//   GPIO (gpio)     -> a pin of a SpiTarget (nRF24L01 CE in, IRQ out), routed
//                      with attach_gpio(); an unrouted pin = nack_address
//
// Anything that is not a well-formed request is counted and dropped (or, for
// a request header that names a bad op, bus or length, answered bad_request
// so the master need not wait for its timeout); nothing a frame holds can
// make it crash. Each frame seen in either direction goes to the candump log.
#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <vector>

#include "emulators/bus/i2c_bus.hpp"
#include "emulators/bus/targets.hpp"
#include "protocols/sensor_bus.hpp"
#include "rig/sensor_bus/candump_writer.hpp"
#include "rig/sensor_bus/device_fault.hpp"
#include "rig/sensor_bus/frame_sink.hpp"

namespace rig::sensor_bus {

struct ServerStats {
  uint64_t frames_in = 0;
  uint64_t frames_out = 0;
  uint64_t not_sensor_bus = 0;   // standard id, remote, unknown kind, or a response kind
  uint64_t motor_reports = 0;    // protocols::MotorReport frames (not transactions: unanswered)
  uint64_t requests = 0;         // complete requests assembled
  uint64_t i2c_transfers = 0;
  uint64_t spi_transfers = 0;
  uint64_t gpio_ops = 0;
  uint64_t bad_requests = 0;     // headers answered bad_request
  uint64_t replies_ack = 0;
  uint64_t replies_nack_address = 0;
  uint64_t replies_nack_data = 0;
  uint64_t replies_stuck = 0;
  uint64_t silenced = 0;         // requests left unanswered by a `silent` fault
  uint64_t delayed = 0;          // responses due later than their request's bus time
  uint64_t faults_applied = 0;   // DeviceFault knobs that changed a reply or its time
  uint64_t unencodable = 0;      // responses the encoder refused (never expected)
  // Sum over the per-node assemblers (protocols::SensorAssemblerStats).
  protocols::SensorAssemblerStats assembly{};
};

// Faults decided anew for each request (a scenario's rated and windowed I2C
// faults, rig/trial/bus_fault_injector.hpp), where set_fault() is fixed.
class TransactionFaults {
 public:
  virtual ~TransactionFaults() = default;
  // Consulted for every complete request whose device has no fixed fault.
  virtual DeviceFault fault_for(const protocols::SensorRequest& request, TimeUs now_us) = 0;
};

class SensorBusServer {
 public:
  // out receives the response frames; log (optional) every frame both ways.
  // Both must outlive the server.
  explicit SensorBusServer(FrameSink& out, CandumpWriter* log = nullptr);

  // The bus's router, to attach I2C targets to; i2c1..3 only (throws
  // std::invalid_argument for another id).
  emulators::bus::I2cBus& i2c_bus(protocols::SensorBusId bus);
  // False when bus is not spi1..3 or that chip select is taken.
  bool attach_spi(protocols::SensorBusId bus, uint8_t chip_select, emulators::bus::SpiTarget& target);
  // hal::Pin value `pin` is the device's pin `device_pin`: gpio_write drives
  // its input, gpio_read reads its output. False when the pin is taken.
  bool attach_gpio(uint8_t pin, emulators::bus::SpiTarget& device, uint8_t device_pin);

  void set_fault(const DeviceKey& device, const DeviceFault& fault);
  void clear_fault(const DeviceKey& device);
  // Not owned; nullptr: none.
  void set_transaction_faults(TransactionFaults* faults) { transaction_faults_ = faults; }
  // Added to every response's due time (a slow bridge). Unit: us.
  void set_response_delay_us(uint64_t delay_us) { global_delay_us_ = delay_us; }
  // How a delayed response leaves. false (the default, for lockstep): at
  // once, inside the receive() of its request, stamped with its due time, so
  // the transport can hand it back with that request (a BusReplyDue ahead
  // of it). true: held in the server until advance_to() reaches its due time
  // (for a transport that puts frames on a bus in real time).
  void set_hold_delayed_responses(bool hold) { hold_delayed_ = hold; }

  // One frame from a node, seen on the bus at simulated time now_us (the
  // node's BusTime for its request). Its response, if any, goes to the sink
  // before this returns (unless held, above).
  void receive(const protocols::CanFrame& frame, TimeUs now_us);
  // Sends the held responses due at or before now_us.
  void advance_to(TimeUs now_us);
  // When the next held response is due (for the scheduler), if any.
  bool next_due_us(TimeUs& out) const;

  // A node restarted: forget its transaction in progress and its last one.
  void reset_node(uint8_t node);

  ServerStats stats() const;
  // The last MotorReport a node sent (a board whose ESC pins the rig cannot
  // see reports its widths on the bus); false when none came yet.
  bool last_motor_report(uint8_t node, protocols::MotorReport& out) const {
    const auto it = last_motor_report_.find(node);
    if (it == last_motor_report_.end()) return false;
    out = it->second;
    return true;
  }

 private:
  struct PendingResponse {
    TimeUs due_us;
    protocols::SensorResponse response;
  };
  struct GpioRoute {
    emulators::bus::SpiTarget* device;
    uint8_t device_pin;
  };

  void serve(const protocols::SensorRequest& request, TimeUs now_us);
  protocols::BusReply run_i2c(const protocols::SensorRequest& q, protocols::SensorResponse& r, TimeUs now_us);
  protocols::BusReply run_spi(const protocols::SensorRequest& q, protocols::SensorResponse& r, TimeUs now_us);
  protocols::BusReply run_gpio(const protocols::SensorRequest& q, protocols::SensorResponse& r, TimeUs now_us);
  void answer_bad_header(const protocols::CanFrame& frame, const protocols::SensorCanId& id, TimeUs now_us);
  void respond(const protocols::SensorResponse& response, TimeUs now_us, uint64_t delay_us);
  void emit(const protocols::SensorResponse& response, TimeUs at_us);
  void count_reply(protocols::BusReply reply);

  FrameSink& out_;
  CandumpWriter* log_;
  std::array<emulators::bus::I2cBus, 3> i2c_{};
  std::map<DeviceKey, emulators::bus::SpiTarget*> spi_;
  std::map<uint8_t, GpioRoute> gpio_;
  std::map<DeviceKey, DeviceFault> faults_;
  TransactionFaults* transaction_faults_ = nullptr;
  std::map<uint8_t, protocols::SensorRequestAssembler> assemblers_;  // by node id
  std::map<uint8_t, protocols::MotorReport> last_motor_report_;     // by node id
  std::deque<PendingResponse> pending_;  // sorted by due time, stable
  uint64_t global_delay_us_ = 0;
  bool hold_delayed_ = false;
  ServerStats stats_;
};

}  // namespace rig::sensor_bus
