// A trial's scenario file: the matrix values land in the named fields, the
// result is checked by the scenario loader, and a value the schema refuses
// is reported with the plan's line and the scenario's error.
#include "rig/campaign/derived_scenario.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rig/scenario/load.hpp"

namespace fs = std::filesystem;
using rig::campaign::set_field;

namespace {

TEST(SetField, CreatesMappingsAndIndexesLists) {
  YAML::Node root = YAML::Load("links: {radio: {baud: 9600}}\nintruders: [{size_m: [1, 1, 1]}]\n");
  std::string error;
  ASSERT_TRUE(set_field(root, "links.radio.faults.byte_drop_rate", YAML::Load("0.5"), error)) << error;
  EXPECT_EQ(root["links"]["radio"]["faults"]["byte_drop_rate"].as<double>(), 0.5);
  EXPECT_EQ(root["links"]["radio"]["baud"].as<int>(), 9600);  // untouched
  ASSERT_TRUE(set_field(root, "intruders.0.size_m", YAML::Load("[2, 2, 2]"), error)) << error;
  EXPECT_EQ(root["intruders"][0]["size_m"][1].as<double>(), 2.0);
  EXPECT_FALSE(set_field(root, "intruders.3.size_m", YAML::Load("1"), error));
  EXPECT_NE(error.find("'intruders' is a list of 1 items"), std::string::npos) << error;
  EXPECT_FALSE(set_field(root, "links.radio.baud.x", YAML::Load("1"), error));
  EXPECT_NE(error.find("'links.radio.baud' is a value"), std::string::npos) << error;
}

class TrialScenario : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("derived_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  rig::campaign::Plan plan(const std::string& matrix) {
    std::ofstream(dir_ / "plan.yaml") << "name: p\nscenarios: [hover-push-left]\nmatrix:\n" << matrix;
    rig::scenario::Diagnostics diag;
    auto p = rig::campaign::load_plan((dir_ / "plan.yaml").string(), RIG_FIXTURES_DIR, diag);
    EXPECT_TRUE(p) << diag.joined();
    return p ? *p : rig::campaign::Plan{};
  }
  fs::path dir_;
};

TEST_F(TrialScenario, ValueReachesTheLoadedScenario) {
  const auto p = plan("  links.radio.faults.byte_drop_rate: [0, 1.0]\n");
  const auto trials = rig::campaign::expand(p);
  ASSERT_EQ(trials.size(), 2u);
  std::string error;
  const std::string file = (dir_ / "t1.yaml").string();
  ASSERT_TRUE(rig::campaign::write_trial_scenario(p, trials[1], file, RIG_FIXTURES_DIR, error)) << error;
  rig::scenario::Diagnostics diag;
  const auto s = rig::scenario::load_scenario(file, RIG_FIXTURES_DIR, diag);
  ASSERT_TRUE(s) << diag.joined();
  EXPECT_EQ(s->name, "hover-push-left");
  EXPECT_DOUBLE_EQ(s->radio_link.faults.byte_drop_rate, 1.0);
  EXPECT_DOUBLE_EQ(s->detector_link.faults.byte_drop_rate, 0.0);
}

TEST_F(TrialScenario, RefusedValueNamesPlanLineAndSchemaError) {
  const auto p = plan("  links.radio.faults.byte_drop_rate: [0, 2]\n  links.radio.faults.bit_eror_rate: [0]\n");
  const auto trials = rig::campaign::expand(p);
  ASSERT_EQ(trials.size(), 2u);
  std::string error;
  EXPECT_FALSE(rig::campaign::write_trial_scenario(p, trials[1], (dir_ / "t.yaml").string(), RIG_FIXTURES_DIR,
                                                   error));
  EXPECT_NE(error.find("links.radio.faults.byte_drop_rate: 2 is outside [0, 1]"), std::string::npos) << error;
  EXPECT_NE(error.find("links.radio.faults.bit_eror_rate: unknown field"), std::string::npos) << error;
  EXPECT_NE(error.find((dir_ / "plan.yaml").string() + ":4: links.radio.faults.byte_drop_rate"), std::string::npos)
      << error;
}

// The shipped bus-faults plan: every trial's scenario loads with its
// sensor_bus.faults set (the plan loader checks the matrix keys only then).
TEST_F(TrialScenario, BusFaultsPlanTrialsLoad) {
  rig::scenario::Diagnostics plan_diag;
  const auto p = rig::campaign::load_plan(std::string(RIG_FIXTURES_DIR) + "/campaigns/bus-faults.yaml",
                                          RIG_FIXTURES_DIR, plan_diag);
  ASSERT_TRUE(p) << plan_diag.joined();
  const auto trials = rig::campaign::expand(*p);
  ASSERT_EQ(trials.size(), 12u);
  double loss_sum = 0;
  for (const auto& t : trials) {
    std::string error;
    const std::string file = (dir_ / ("t" + std::to_string(t.index) + ".yaml")).string();
    ASSERT_TRUE(rig::campaign::write_trial_scenario(*p, t, file, RIG_FIXTURES_DIR, error)) << error;
    rig::scenario::Diagnostics diag;
    const auto s = rig::scenario::load_scenario(file, RIG_FIXTURES_DIR, diag);
    ASSERT_TRUE(s) << diag.joined();
    loss_sum += s->sensor_bus_faults.frame_loss_rate;
  }
  EXPECT_NEAR(loss_sum, 4 * (0.001 + 0.01), 1e-12);  // each level, 2 corruption levels x 2 seeds
}

}  // namespace
