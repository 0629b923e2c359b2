// The scenario's sensor-bus faults: every field reads back, and every
// mistake is reported with file, line and field path.
#include "rig/scenario/load.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

class BusFaultsLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bus_faults_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "vehicles");
    std::ofstream(dir_ / "vehicles" / "quad330.yaml") << "mass_kg: 1.0\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::optional<rig::scenario::Scenario> load(const std::string& faults, rig::scenario::Diagnostics& diag) {
    std::ofstream(dir_ / "s.yaml") << "name: s\nduration_s: 5\nmission: {kind: hover}\nsensor_bus:\n  faults:\n"
                                   << faults;
    return rig::scenario::load_scenario((dir_ / "s.yaml").string(), dir_.string(), diag);
  }
  std::string file() const { return (dir_ / "s.yaml").string(); }
  fs::path dir_;
};

TEST_F(BusFaultsLoad, EveryFieldReadsBack) {
  rig::scenario::Diagnostics diag;
  const auto s = load(R"(    frame_loss_rate: 0.01
    frame_delay_rate: 0.2
    frame_delay_us: 3000
    corruption_rate: 0.05
    bus_off_windows: [{from_s: 1, to_s: 1.5}]
    babbling: {id: 0x010, rate_hz: 9000, windows: [{from_s: 2, to_s: 2.5}]}
    i2c:
      address: 0x68
      nack_rate: 0.1
      stuck_windows: [{from_s: 3, to_s: 3.1}]
      clock_stretch_windows: [{from_s: 4, to_s: 4.2}]
      clock_stretch_us: 2500
)", diag);
  ASSERT_TRUE(s) << diag.joined();
  const auto& f = s->sensor_bus_faults;
  EXPECT_TRUE(f.any());
  EXPECT_DOUBLE_EQ(f.frame_loss_rate, 0.01);
  EXPECT_DOUBLE_EQ(f.frame_delay_rate, 0.2);
  EXPECT_DOUBLE_EQ(f.frame_delay_us, 3000);
  EXPECT_DOUBLE_EQ(f.corruption_rate, 0.05);
  ASSERT_EQ(f.bus_off_windows_s.size(), 1u);
  EXPECT_DOUBLE_EQ(f.bus_off_windows_s[0][1], 1.5);
  EXPECT_EQ(f.babbling.id, 0x010u);
  EXPECT_DOUBLE_EQ(f.babbling.rate_hz, 9000);
  ASSERT_EQ(f.babbling.windows_s.size(), 1u);
  EXPECT_EQ(f.i2c.address, 0x68);
  EXPECT_DOUBLE_EQ(f.i2c.nack_rate, 0.1);
  ASSERT_EQ(f.i2c.stuck_windows_s.size(), 1u);
  ASSERT_EQ(f.i2c.clock_stretch_windows_s.size(), 1u);
  EXPECT_DOUBLE_EQ(f.i2c.clock_stretch_us, 2500);
  EXPECT_EQ(s->sensor_bus, rig::scenario::SensorBus::internal);
}

TEST_F(BusFaultsLoad, NoneByDefault) {
  rig::scenario::Diagnostics diag;
  std::ofstream(dir_ / "n.yaml") << "name: n\nduration_s: 5\nmission: {kind: hover}\n";
  const auto s = rig::scenario::load_scenario((dir_ / "n.yaml").string(), dir_.string(), diag);
  ASSERT_TRUE(s) << diag.joined();
  EXPECT_FALSE(s->sensor_bus_faults.any());
}

TEST_F(BusFaultsLoad, MistakesAreNamedWithFileLineAndField) {
  rig::scenario::Diagnostics diag;
  EXPECT_FALSE(load(R"(    frame_loss_rate: 1.0
    frame_delay_us: 100
    corruption_rate: -0.1
    bus_off_windows: [{from_s: 2, to_s: 1}]
    babbling: {id: 0x800, rate_hz: 100}
    i2c: {address: 200, clock_stretch_us: 100, nack: 0.1}
)", diag));
  const std::string j = diag.joined();
  for (const std::string want :
       {":6: sensor_bus.faults.frame_loss_rate: ", "sensor_bus.faults.frame_delay_rate: must be > 0",
        ":8: sensor_bus.faults.corruption_rate: ", "sensor_bus.faults.bus_off_windows[0].to_s: must be after from_s",
        "sensor_bus.faults.babbling.id: ", "sensor_bus.faults.babbling.windows: a babbling node needs",
        "sensor_bus.faults.i2c.address: ", "sensor_bus.faults.i2c.clock_stretch_us: set without",
        "sensor_bus.faults.i2c.nack"})
    EXPECT_NE(j.find(want.front() == ':' ? file() + want : want), std::string::npos) << "missing '" << want << "' in:\n" << j;
}

}  // namespace
