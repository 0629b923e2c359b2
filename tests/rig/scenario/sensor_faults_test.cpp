// The scenario's sensor faults: every field reads back, and every mistake is
// reported with file, line and field path.
#include "rig/scenario/load.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

class SensorFaultsLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sensor_faults_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "vehicles");
    std::ofstream(dir_ / "vehicles" / "quad330.yaml") << "mass_kg: 1.0\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::optional<rig::scenario::Scenario> load(const std::string& sensors, rig::scenario::Diagnostics& diag) {
    std::ofstream(dir_ / "s.yaml") << "name: s\nduration_s: 5\nmission: {kind: hover}\nsensors:\n" << sensors;
    return rig::scenario::load_scenario((dir_ / "s.yaml").string(), dir_.string(), diag);
  }
  std::string file() const { return (dir_ / "s.yaml").string(); }
  fs::path dir_;
};

TEST_F(SensorFaultsLoad, EveryFieldReadsBack) {
  rig::scenario::Diagnostics diag;
  const auto s = load(R"(  imu:
    accel_bias_mps2: [0.1, 0.2, 0.3]
    gyro_bias_radps: [0, 0, 0.05]
    bias_from_s: 4
    accel_noise_sd_mps2: 0.5
    gyro_noise_sd_radps: 0.01
    stuck_windows: [{from_s: 1, to_s: 2}]
    dropout_windows: [{from_s: 3, to_s: 3.5}]
    saturation_mps2: 20
    saturation_radps: 3
  flow:
    quality_drop_windows: [{from_s: 1, to_s: 2, quality: 0.1}]
    stuck_windows: [{from_s: 4, to_s: 4.5}]
  ranger:
    dropout_windows: [{from_s: 2, to_s: 2.5}]
    spike_rate_hz: 3
    spike_range_m: 0.25
)", diag);
  ASSERT_TRUE(s) << diag.joined();
  const auto& f = s->sensors;
  EXPECT_EQ(f.imu.accel_bias_mps2[2], 0.3);
  EXPECT_EQ(f.imu.gyro_bias_radps[2], 0.05);
  EXPECT_EQ(f.imu.bias_from_s, 4.0);
  EXPECT_EQ(f.imu.accel_noise_sd_mps2, 0.5);
  EXPECT_EQ(f.imu.gyro_noise_sd_radps, 0.01);
  ASSERT_EQ(f.imu.stuck_windows_s.size(), 1u);
  EXPECT_EQ(f.imu.dropout_windows_s[0][1], 3.5);
  EXPECT_EQ(f.imu.saturation_mps2, 20.0);
  EXPECT_EQ(f.imu.saturation_radps, 3.0);
  EXPECT_EQ(f.flow.quality_drop_windows[0].quality, 0.1);
  EXPECT_EQ(f.flow.stuck_windows_s[0][0], 4.0);
  EXPECT_EQ(f.ranger.dropout_windows_s[0][0], 2.0);
  EXPECT_EQ(f.ranger.spike_rate_hz, 3.0);
  EXPECT_EQ(f.ranger.spike_range_m, 0.25);
  EXPECT_TRUE(f.imu.any() && f.flow.any() && f.ranger.any());
}

TEST_F(SensorFaultsLoad, AbsentMeansOff) {
  rig::scenario::Diagnostics diag;
  const auto s = load("  imu: {}\n", diag);
  ASSERT_TRUE(s) << diag.joined();
  EXPECT_FALSE(s->sensors.imu.any() || s->sensors.flow.any() || s->sensors.ranger.any());
}

TEST_F(SensorFaultsLoad, MistakesNameFileLineAndField) {
  rig::scenario::Diagnostics diag;
  EXPECT_FALSE(load(R"(  imu:
    accel_bias_mps2: [0, 0, 80]
    stuck_windows: [{from_s: 2, to_s: 1}]
  flow:
    quality_drop_windows: [{from_s: 1, to_s: 2, quality: 1.5}]
  ranger:
    spike_rate_hz: -1
    spikes: 3
  camera: {}
)", diag));
  const std::string j = diag.joined();
  const std::string f = file();
  EXPECT_NE(j.find(f + ":6: sensors.imu.accel_bias_mps2: component 2 (z) = 80 is outside [-50, 50]"), std::string::npos) << j;
  EXPECT_NE(j.find(f + ":7: sensors.imu.stuck_windows[0].to_s: must be after from_s"), std::string::npos) << j;
  EXPECT_NE(j.find(f + ":9: sensors.flow.quality_drop_windows[0].quality: 1.5 is outside [0, 1]"), std::string::npos) << j;
  EXPECT_NE(j.find(f + ":11: sensors.ranger.spike_rate_hz: -1 is outside [0, 100]"), std::string::npos) << j;
  EXPECT_NE(j.find(f + ":12: sensors.ranger.spikes: unknown field"), std::string::npos) << j;
  EXPECT_NE(j.find(f + ":13: sensors.camera: unknown field"), std::string::npos) << j;
}

TEST_F(SensorFaultsLoad, CameraFaultsReadBackAndAreChecked) {
  std::ofstream(dir_ / "c.yaml") << R"(name: c
duration_s: 5
mission: {kind: hover}
camera:
  faults:
    drop_rate: 0.1
    frozen_windows: [{from_s: 1, to_s: 2}]
    blackout_windows: [{from_s: 3, to_s: 4}]
    gain_steps: [{from_s: 1, gain: 2}, {from_s: 3, gain: 0.5}]
    noise_sd: 4
    vsync_jitter_us: 5000
)";
  rig::scenario::Diagnostics diag;
  const auto s = rig::scenario::load_scenario((dir_ / "c.yaml").string(), dir_.string(), diag);
  ASSERT_TRUE(s) << diag.joined();
  const auto& f = s->camera.faults;
  EXPECT_EQ(f.drop_rate, 0.1);
  EXPECT_EQ(f.frozen_windows_s[0][1], 2.0);
  EXPECT_EQ(f.blackout_windows_s[0][0], 3.0);
  ASSERT_EQ(f.gain_steps.size(), 2u);
  EXPECT_EQ(f.gain_steps[1].gain, 0.5);
  EXPECT_EQ(f.noise_sd, 4.0);
  EXPECT_EQ(f.vsync_jitter_us, 5000u);

  std::ofstream(dir_ / "bad.yaml") << R"(name: c
duration_s: 5
mission: {kind: hover}
camera:
  faults:
    drop_rate: 2
    gain_steps: [{from_s: 3, gain: 2}, {from_s: 1, gain: 20}]
)";
  rig::scenario::Diagnostics bad;
  EXPECT_FALSE(rig::scenario::load_scenario((dir_ / "bad.yaml").string(), dir_.string(), bad));
  const std::string j = bad.joined();
  const std::string file = (dir_ / "bad.yaml").string();
  EXPECT_NE(j.find(file + ":6: camera.faults.drop_rate: 2 is outside [0, 1]"), std::string::npos) << j;
  EXPECT_NE(j.find(file + ":7: camera.faults.gain_steps[1].gain: 20 is outside [0, 16]"), std::string::npos) << j;
  EXPECT_NE(j.find(file + ":7: camera.faults.gain_steps[1].from_s: gain steps must be in increasing time"),
            std::string::npos)
      << j;
}

TEST_F(SensorFaultsLoad, VsyncJitterMustStayBelowHalfTheFramePeriod) {
  std::ofstream(dir_ / "jitter.yaml") << R"(name: c
duration_s: 5
mission: {kind: hover}
camera:
  fps: 50
  faults:
    vsync_jitter_us: 10000
)";
  rig::scenario::Diagnostics bad;
  EXPECT_FALSE(rig::scenario::load_scenario((dir_ / "jitter.yaml").string(), dir_.string(), bad));
  const std::string file = (dir_ / "jitter.yaml").string();
  EXPECT_NE(bad.joined().find(file + ":7: camera.faults.vsync_jitter_us: 10000 is not below half the frame "
                                     "period at camera.fps 50 (10000 us)"),
            std::string::npos)
      << bad.joined();

  std::ofstream(dir_ / "negative.yaml") << R"(name: c
duration_s: 5
mission: {kind: hover}
camera: {faults: {vsync_jitter_us: -1}}
)";
  rig::scenario::Diagnostics negative;
  EXPECT_FALSE(rig::scenario::load_scenario((dir_ / "negative.yaml").string(), dir_.string(), negative));
  EXPECT_NE(negative.joined().find("camera.faults.vsync_jitter_us: -1 is outside [0, 499999]"), std::string::npos)
      << negative.joined();

  std::ofstream(dir_ / "ok.yaml") << R"(name: c
duration_s: 5
mission: {kind: hover}
camera: {fps: 50, faults: {vsync_jitter_us: 9999}}
)";
  rig::scenario::Diagnostics ok;
  EXPECT_TRUE(rig::scenario::load_scenario((dir_ / "ok.yaml").string(), dir_.string(), ok)) << ok.joined();
}

}  // namespace
