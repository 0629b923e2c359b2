#pragma once
// Everything the flight controller's sensor bus reaches, as the rig wires it:
// the MPU6050, PX4Flow and SRF02 on I2C1, the nRF24L01 on SPI1 (CE and IRQ
// on GPIO), behind one sensor-bus server with its candump log. The physical
// faces are set from the world's true state at the start of every quantum;
// the radio's payloads are decoded as telemetry for the ground-station log.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "emulators/mpu6050/mpu6050_emulator.hpp"
#include "emulators/nrf24l01/nrf24l01_emulator.hpp"
#include "emulators/px4flow/px4flow_emulator.hpp"
#include "emulators/ranger/srf02_emulator.hpp"
#include "protocols/telemetry.hpp"
#include "rig/process/firmware_process.hpp"
#include "rig/sensor_bus/candump_writer.hpp"
#include "rig/sensor_bus/sensor_bus_server.hpp"
#include "rig/world/world.hpp"
#include "rig/trial/bus_bridge.hpp"
#include "rig/trial/bus_fault_injector.hpp"
#include "rig/trial/sensor_fault_injector.hpp"

namespace rig::trial {

// The FC's latest estimate as its telemetry reported it.
struct FcEstimate {
  bool have_attitude = false, have_position = false, have_status = false;
  protocols::AttitudeTelemetry attitude;
  protocols::PositionTelemetry position;
  protocols::StatusTelemetry status;
  protocols::FaultTelemetry faults;
  protocols::LgmdTelemetry lgmd;  // the escape the FC is flying (last_command)
  uint64_t status_reports = 0;  // status frames received so far
  uint64_t lgmd_reports = 0;    // lgmd frames received so far
  // The FC's escape decisions as received, by decision_index unwrapped past
  // its 16 bits (a later frame of an entry replaces the earlier: it has grown).
  std::map<uint64_t, protocols::EscapeDecisionTelemetry> escape_decisions;
  uint64_t escape_decision_reports = 0;  // escape_decision frames received so far
};

class FcPeripherals {
 public:
  FcPeripherals(uint64_t seed, std::ostream& candump, std::ostream& ground_station);

  rig::process::BusHandler bus_handler() { return bridge_.handler(); }
  // The radio link's faults (not owned; nullptr: a clean channel).
  void set_radio_air_path(emulators::nrf24l01::AirPath* air) { radio_.set_air_path(air); }
  // The scenario's sensor faults, applied in every update() from now on.
  void set_sensor_faults(const scenario::SensorFaults& faults, uint64_t seed, uint64_t quantum_us);
  const std::optional<SensorFaultInjector>& sensor_faults() const { return sensor_faults_; }
  // The scenario's sensor-bus faults (sensor_bus.faults), on the frames
  // between the FC and the server and at its I2C devices, from now on.
  void set_bus_faults(const scenario::SensorBusFaults& faults, uint64_t seed);
  const std::optional<BusFaultInjector>& bus_faults() const { return bus_faults_; }
  // Physical faces from the true state at now_us (through the sensor faults, if set).
  void update(const world::World& world, const world::TrueState& state, uint64_t now_us);
  // Decodes the payloads the ground station received up to now_us.
  void collect_telemetry(uint64_t now_us);
  // Called with every message collect_telemetry() decodes (t_s: the rig's
  // simulated time of reception), after it is logged: the live MAVLink
  // stream's feed.
  using TelemetryListener = std::function<void(double t_s, const protocols::TelemetryMessage&)>;
  void set_telemetry_listener(TelemetryListener listener) { listener_ = std::move(listener); }
  // Called with the bytes of every packet the ground station received, as
  // a radio modem would put them on its serial line: a packet that decodes
  // gives its frame (the radio's padding after it left out), one that does
  // not its whole payload as it arrived (`lgmd-rig run --tap radio=PATH`).
  using RadioBytesListener = std::function<void(const uint8_t* data, size_t n)>;
  void set_radio_bytes_listener(RadioBytesListener listener) { radio_bytes_ = std::move(listener); }

  // The devices on I2C1, for a board image's byte-level I2C master.
  emulators::mpu6050::Mpu6050Emulator& imu() { return imu_; }
  emulators::px4flow::Px4FlowEmulator& flow() { return flow_; }
  emulators::ranger::Srf02Emulator& ranger() { return ranger_; }
  // The radio on SPI1, for a board image's word-level SPI master.
  emulators::nrf24l01::Nrf24l01Emulator& radio() { return radio_; }

  const FcEstimate& estimate() const { return estimate_; }
  const rig::sensor_bus::SensorBusServer& server() const { return server_; }
  // The FC started again (a reboot): its transaction counter starts over,
  // so the server forgets its transaction in progress and its last one (a
  // first request equal to the last one before the reboot would otherwise
  // be dropped as a duplicate and time out).
  void firmware_restarted() { server_.reset_node(protocols::sensor_node::flight_controller); }
  uint64_t telemetry_packets() const { return packets_; }
  uint64_t telemetry_bad() const { return bad_packets_; }

 private:
  emulators::mpu6050::Mpu6050Emulator imu_;
  emulators::px4flow::Px4FlowEmulator flow_;
  emulators::ranger::Srf02Emulator ranger_;
  emulators::nrf24l01::Nrf24l01Emulator radio_;
  rig::sensor_bus::CandumpWriter candump_;
  BusBridge bridge_;
  rig::sensor_bus::SensorBusServer server_;
  std::ostream& ground_station_;
  TelemetryListener listener_;
  RadioBytesListener radio_bytes_;
  size_t radio_taken_ = 0;
  uint64_t packets_ = 0, bad_packets_ = 0;
  FcEstimate estimate_;
  std::optional<SensorFaultInjector> sensor_faults_;
  std::optional<BusFaultInjector> bus_faults_;
};

}  // namespace rig::trial
