#pragma once
// Applies a scenario's sensor faults (scenario/sensor_faults.hpp) at the
// sensors' physical faces, once per quantum, before the FC runs it: sets the
// emulators' fault knobs (frozen data, no answer, bias, noise) and alters
// the true values they are given (clipped IMU readings, the floor's texture
// quality, the ranger's echo). Seeded (ranger spikes); counts, per fault,
// the quanta it was in effect (spikes: how many began), so verdict.json says
// how often each was applied and names the ones that never were.
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "emulators/mpu6050/mpu6050_emulator.hpp"
#include "emulators/px4flow/px4flow_emulator.hpp"
#include "emulators/ranger/srf02_emulator.hpp"
#include "rig/scenario/sensor_faults.hpp"
#include "rig/trial/fault_tally.hpp"

namespace rig::trial {

// What the sensors would measure this quantum without faults.
struct SensorTruth {
  emulators::mpu6050::Vector3 specific_force_mps2;
  emulators::mpu6050::Vector3 angular_rate_radps;
  emulators::px4flow::FlowState flow;
  double range_m = 0.0;
};

class SensorFaultInjector {
 public:
  SensorFaultInjector(const scenario::SensorFaults& faults, uint64_t seed, uint64_t quantum_us);

  // Alters `truth` and the emulators' knobs for the quantum starting at now_us.
  void apply(uint64_t now_us, SensorTruth& truth, emulators::mpu6050::Mpu6050Emulator& imu,
             emulators::px4flow::Px4FlowEmulator& flow, emulators::ranger::Srf02Emulator& ranger);

  // Per configured fault: ("sensor_imu_stuck_quanta", n), ... (only the configured ones).
  std::vector<std::pair<std::string, uint64_t>> counters() const { return tally_.counters(); }
  // The configured faults whose count is 0, as scenario fields ("sensors.imu.stuck_windows").
  std::vector<std::string> not_applied() const { return tally_.not_applied(); }

 private:
  scenario::SensorFaults f_;
  uint64_t quantum_us_;
  std::mt19937_64 spike_rng_;
  uint64_t spike_until_us_ = 0;
  emulators::mpu6050::NoiseModel imu_default_noise_;
  FaultTally tally_;
};

}  // namespace rig::trial
