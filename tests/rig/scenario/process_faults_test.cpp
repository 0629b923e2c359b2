// The scenario's process faults and the pass criteria judged against them:
// every field reads back, and every mistake is reported with file, line and
// field path.
#include "rig/scenario/load.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using rig::scenario::ProcessFaultKind;

namespace {

class ProcessFaultsLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("process_faults_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "vehicles");
    std::ofstream(dir_ / "vehicles" / "quad330.yaml") << "mass_kg: 1.0\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::optional<rig::scenario::Scenario> load(const std::string& tail, rig::scenario::Diagnostics& diag) {
    std::ofstream(dir_ / "s.yaml") << "name: s\nduration_s: 5\nmission: {kind: hover}\n" << tail;
    return rig::scenario::load_scenario((dir_ / "s.yaml").string(), dir_.string(), diag);
  }
  // The one error of a file that must be refused.
  std::string error_of(const std::string& tail) {
    rig::scenario::Diagnostics diag;
    EXPECT_FALSE(load(tail, diag));
    EXPECT_EQ(diag.errors.size(), 1u) << diag.joined();
    return diag.joined();
  }
  std::string file() const { return (dir_ / "s.yaml").string(); }
  fs::path dir_;
};

TEST_F(ProcessFaultsLoad, EveryFieldReadsBack) {
  rig::scenario::Diagnostics diag;
  const auto s = load(
      "processes: {at_s: 6.5, detector: reboot, fc: hang, reboot_down_s: 0.25}\n"
      "pass: {failsafe_within_s: 0.8, mode_after_fault: failsafe}\n",
      diag);
  ASSERT_TRUE(s) << diag.joined();
  EXPECT_EQ(s->processes.at_s, 6.5);
  EXPECT_EQ(s->processes.detector, ProcessFaultKind::reboot);
  EXPECT_EQ(s->processes.fc, ProcessFaultKind::hang);
  EXPECT_EQ(s->processes.reboot_down_s, 0.25);
  EXPECT_TRUE(s->processes.any());
  ASSERT_TRUE(s->pass.failsafe_within_s);
  EXPECT_EQ(*s->pass.failsafe_within_s, 0.8);
  ASSERT_TRUE(s->pass.mode_after_fault);
  EXPECT_EQ(*s->pass.mode_after_fault, protocols::FlightMode::failsafe);
}

TEST_F(ProcessFaultsLoad, OffByDefault) {
  rig::scenario::Diagnostics diag;
  const auto s = load("", diag);
  ASSERT_TRUE(s) << diag.joined();
  EXPECT_FALSE(s->processes.any());
  EXPECT_FALSE(s->pass.failsafe_within_s);
  EXPECT_FALSE(s->pass.mode_after_fault);
}

TEST_F(ProcessFaultsLoad, ABaselineMayKeepItsTime) {
  // A campaign matrix over processes.detector includes none at the same time.
  rig::scenario::Diagnostics diag;
  const auto s = load("processes: {at_s: 5, detector: none}\n", diag);
  ASSERT_TRUE(s) << diag.joined();
  EXPECT_FALSE(s->processes.any());
}

TEST_F(ProcessFaultsLoad, EveryMistakeIsNamed) {
  EXPECT_NE(error_of("processes: {detector: crash}\n").find(file() + ":4: processes.at_s: missing"), std::string::npos);
  EXPECT_NE(error_of("processes: {at_s: 5, detector: explode}\n").find("processes.detector"), std::string::npos);
  EXPECT_NE(error_of("processes: {at_s: 5, fc: crash, detector: sleep}\n").find("crash, hang, reboot"),
            std::string::npos);
  EXPECT_NE(error_of("processes: {at_s: 0, fc: crash}\n").find("processes.at_s"), std::string::npos);
  EXPECT_NE(error_of("processes: {at_s: 2e6, fc: crash}\n").find("processes.at_s"), std::string::npos);
  EXPECT_NE(error_of("processes: {at_s: 5, fc: crash, reboot_down_s: 1}\n").find("processes.reboot_down_s: only with a reboot"),
            std::string::npos);
  EXPECT_NE(error_of("processes: {at_s: 5, fc: reboot, reboot_down_s: 61}\n").find("processes.reboot_down_s"),
            std::string::npos);
  EXPECT_NE(error_of("processes: {at_s: 5, fc: crash, when: 3}\n").find("processes.when"), std::string::npos);
}

TEST_F(ProcessFaultsLoad, PassCriteriaNeedAProcessFaultAndARange) {
  EXPECT_NE(error_of("pass: {failsafe_within_s: 1}\n").find("pass.failsafe_within_s: needs a fault to be judged against"),
            std::string::npos);
  EXPECT_NE(error_of("pass: {mode_after_fault: hover}\n").find("pass.mode_after_fault: needs a fault to be judged against"),
            std::string::npos);
  const std::string procs = "processes: {at_s: 5, detector: crash}\n";
  EXPECT_NE(error_of(procs + "pass: {failsafe_within_s: 0}\n").find("pass.failsafe_within_s"), std::string::npos);
  EXPECT_NE(error_of(procs + "pass: {failsafe_within_s: 61}\n").find("pass.failsafe_within_s"), std::string::npos);
  const std::string bad_mode = error_of(procs + "pass: {mode_after_fault: landed}\n");
  EXPECT_NE(bad_mode.find("pass.mode_after_fault"), std::string::npos);
  EXPECT_NE(bad_mode.find("failsafe"), std::string::npos) << "the error lists the modes: " << bad_mode;
}

}  // namespace
