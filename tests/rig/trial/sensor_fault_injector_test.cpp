// Sensor faults at the physical faces: each one, configured, changes what
// its emulator is given (or its knob) exactly inside its window, and is
// counted; one that never struck is named; spikes are seeded.
#include "rig/trial/sensor_fault_injector.hpp"

#include <gtest/gtest.h>

namespace {

using rig::trial::SensorFaultInjector;
using rig::trial::SensorTruth;

constexpr uint64_t kQuantumUs = 2000;

struct Bench {
  emulators::mpu6050::Mpu6050Emulator imu{1};
  emulators::px4flow::Px4FlowEmulator flow{2};
  emulators::ranger::Srf02Emulator ranger{3};
  SensorTruth calm() const {
    SensorTruth t;
    t.specific_force_mps2 = {0.5, -0.5, 9.81};
    t.angular_rate_radps = {0.01, 0.0, -0.3};
    t.flow.texture_quality = 1.0;
    t.range_m = 1.0;
    return t;
  }
  // Runs quanta from 0 to end_s; returns what `probe` saw at t_s.
  template <typename Probe>
  void run(SensorFaultInjector& inj, double end_s, Probe probe) {
    for (uint64_t t = 0; t < static_cast<uint64_t>(end_s * 1e6); t += kQuantumUs) {
      SensorTruth truth = calm();
      inj.apply(t, truth, imu, flow, ranger);
      probe(static_cast<double>(t) / 1e6, truth);  // as a window edge reads, see fault_tally.hpp
    }
  }
};

uint64_t counter(const SensorFaultInjector& inj, const std::string& name) {
  for (const auto& [k, v] : inj.counters())
    if (k == name) return v;
  ADD_FAILURE() << "no counter " << name;
  return 0;
}

TEST(SensorFaults, NothingConfiguredChangesNothingAndCountsNothing) {
  Bench b;
  SensorFaultInjector inj({}, 1, kQuantumUs);
  b.run(inj, 1.0, [&](double, const SensorTruth& t) {
    EXPECT_EQ(t.specific_force_mps2.z, 9.81);
    EXPECT_EQ(t.range_m, 1.0);
    EXPECT_FALSE(b.imu.faults().frozen_data || b.imu.faults().no_answer || b.flow.faults().frozen_data);
  });
  EXPECT_TRUE(inj.counters().empty());
  EXPECT_TRUE(inj.not_applied().empty());
}

TEST(SensorFaults, AWindowOpensOnTheQuantumItsEdgeNames) {
  // 0.07 s is one of the edges that 70000 * 1e-6 misses by an ulp.
  rig::scenario::SensorFaults f;
  f.imu.stuck_windows_s = {{0.07, 0.09}};
  Bench b;
  SensorFaultInjector inj(f, 1, kQuantumUs);
  for (uint64_t t_us = 0; t_us < 100'000; t_us += kQuantumUs) {
    SensorTruth truth = b.calm();
    inj.apply(t_us, truth, b.imu, b.flow, b.ranger);
    EXPECT_EQ(b.imu.faults().frozen_data, t_us >= 70'000 && t_us < 90'000) << t_us << " us";
  }
  EXPECT_EQ(counter(inj, "sensor_imu_stuck_quanta"), 10u);
}

TEST(SensorFaults, ImuWindowsBiasNoiseAndSaturation) {
  rig::scenario::SensorFaults f;
  f.imu.stuck_windows_s = {{0.1, 0.2}};
  f.imu.dropout_windows_s = {{0.3, 0.35}};
  f.imu.accel_bias_mps2 = {0.4, 0, 0};
  f.imu.gyro_bias_radps = {0, 0, 0.02};
  f.imu.bias_from_s = 0.5;
  f.imu.accel_noise_sd_mps2 = 0.2;
  f.imu.saturation_mps2 = 8.0;
  f.imu.saturation_radps = 0.1;
  Bench b;
  SensorFaultInjector inj(f, 1, kQuantumUs);
  b.run(inj, 1.0, [&](double t, const SensorTruth& s) {
    EXPECT_EQ(b.imu.faults().frozen_data, t >= 0.1 && t < 0.2) << t;
    EXPECT_EQ(b.imu.faults().no_answer, t >= 0.3 && t < 0.35) << t;
    EXPECT_EQ(b.imu.noise().accel_bias_mps2.x, t >= 0.5 ? 0.4 : 0.0) << t;
    EXPECT_EQ(b.imu.noise().gyro_bias_radps.z, t >= 0.5 ? 0.02 : 0.0) << t;
    EXPECT_EQ(b.imu.noise().accel_noise_sd_mps2, 0.2);
    EXPECT_EQ(b.imu.noise().gyro_noise_sd_radps, emulators::mpu6050::NoiseModel{}.gyro_noise_sd_radps);
    EXPECT_EQ(s.specific_force_mps2.z, 8.0);
    EXPECT_EQ(s.specific_force_mps2.x, 0.5);
    EXPECT_EQ(s.angular_rate_radps.z, -0.1);
  });
  EXPECT_EQ(counter(inj, "sensor_imu_stuck_quanta"), 50u);
  EXPECT_EQ(counter(inj, "sensor_imu_dropout_quanta"), 25u);
  EXPECT_EQ(counter(inj, "sensor_imu_accel_bias_quanta"), 250u);
  EXPECT_EQ(counter(inj, "sensor_imu_gyro_bias_quanta"), 250u);
  EXPECT_EQ(counter(inj, "sensor_imu_accel_noise_quanta"), 500u);
  EXPECT_EQ(counter(inj, "sensor_imu_accel_saturated_quanta"), 500u);
  EXPECT_EQ(counter(inj, "sensor_imu_gyro_saturated_quanta"), 500u);
  EXPECT_TRUE(inj.not_applied().empty());
}

TEST(SensorFaults, FlowQualityDropAndStuckFrame) {
  rig::scenario::SensorFaults f;
  f.flow.quality_drop_windows = {{0.2, 0.4, 0.25}};
  f.flow.stuck_windows_s = {{0.6, 0.7}};
  Bench b;
  SensorFaultInjector inj(f, 1, kQuantumUs);
  b.run(inj, 1.0, [&](double t, const SensorTruth& s) {
    EXPECT_EQ(s.flow.texture_quality, t >= 0.2 && t < 0.4 ? 0.25 : 1.0) << t;
    EXPECT_EQ(b.flow.faults().frozen_data, t >= 0.6 && t < 0.7) << t;
  });
  EXPECT_EQ(counter(inj, "sensor_flow_quality_drop_quanta"), 100u);
  EXPECT_EQ(counter(inj, "sensor_flow_stuck_quanta"), 50u);
}

TEST(SensorFaults, RangerDropoutAndSeededSpikes) {
  rig::scenario::SensorFaults f;
  f.ranger.dropout_windows_s = {{0.5, 0.6}};
  f.ranger.spike_rate_hz = 5.0;
  f.ranger.spike_range_m = 0.2;
  auto spikes = [&](uint64_t seed, std::vector<double>& starts) {
    Bench b;
    SensorFaultInjector inj(f, seed, kQuantumUs);
    double last = -1;
    b.run(inj, 10.0, [&](double t, const SensorTruth& s) {
      if (t >= 0.5 && t < 0.6) {
        EXPECT_GT(s.range_m, b.ranger.params().max_range_m) << t;  // no echo
      } else if (s.range_m == 0.2 && last != 0.2) {
        starts.push_back(t);
      } else if (s.range_m != 0.2) {
        EXPECT_EQ(s.range_m, 1.0) << t;
      }
      last = s.range_m;
    });
    EXPECT_EQ(counter(inj, "sensor_ranger_dropout_quanta"), 50u);
    return counter(inj, "sensor_ranger_spikes");
  };
  std::vector<double> a, a2, c;
  const uint64_t n = spikes(1, a);
  EXPECT_EQ(spikes(1, a2), n);
  EXPECT_EQ(a, a2);  // same seed, same spikes
  spikes(2, c);
  EXPECT_NE(a, c);
  // 5 per second over 10 s, each holding 65 ms (so ~0.68 of the time free to start one).
  EXPECT_GT(n, 20u);
  EXPECT_LT(n, 60u);
}

TEST(SensorFaults, WindowsAfterTheEndAreNamedAsNeverApplied) {
  rig::scenario::SensorFaults f;
  f.imu.stuck_windows_s = {{50, 60}};
  f.flow.quality_drop_windows = {{50, 60, 0}};
  f.ranger.dropout_windows_s = {{0.1, 0.2}};
  Bench b;
  SensorFaultInjector inj(f, 1, kQuantumUs);
  b.run(inj, 1.0, [](double, const SensorTruth&) {});
  EXPECT_EQ(inj.not_applied(),
            (std::vector<std::string>{"sensors.imu.stuck_windows", "sensors.flow.quality_drop_windows"}));
}

}  // namespace
