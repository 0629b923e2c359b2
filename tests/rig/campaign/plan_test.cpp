// The plan loader: a good plan expands into trials in the documented order;
// every kind of mistake is reported with the file, the line and the field.
#include "rig/campaign/plan.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;
using rig::campaign::load_plan;
using rig::scenario::Diagnostics;

namespace {

class PlanLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("plan_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::optional<rig::campaign::Plan> load(const std::string& text, Diagnostics& diag) {
    const fs::path p = dir_ / "plan.yaml";
    std::ofstream(p) << text;
    return load_plan(p.string(), RIG_FIXTURES_DIR, diag);
  }
  std::string path() const { return (dir_ / "plan.yaml").string(); }
  fs::path dir_;
};

bool has_error(const Diagnostics& d, const std::string& text) {
  for (const auto& e : d.errors)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

std::string all(const Diagnostics& d) { return d.joined(); }

TEST_F(PlanLoad, GoodPlanExpandsScenarioThenMatrixThenSeed) {
  Diagnostics diag;
  const auto plan = load(R"(name: p
scenarios: [hover-push-left, hover-push-right]
seeds: {first: 3, count: 2}
duration_s: 5
matrix:
  links.detector_fc.faults.bit_error_rate: [0, 1e-4]
  links.radio.faults.byte_drop_rate: [0, 0.5, 1]
)", diag);
  ASSERT_TRUE(plan) << all(diag);
  EXPECT_EQ(plan->seeds, (std::vector<uint64_t>{3, 4}));
  ASSERT_EQ(plan->matrix.size(), 2u);
  EXPECT_EQ(plan->matrix[0].labels, (std::vector<std::string>{"0", "1e-4"}));
  ASSERT_TRUE(plan->duration_s);
  EXPECT_DOUBLE_EQ(*plan->duration_s, 5.0);
  const auto trials = rig::campaign::expand(*plan);
  ASSERT_EQ(trials.size(), 2u * 2u * 3u * 2u);
  // Seed fastest, then the last matrix key, then the first, then the scenario.
  EXPECT_EQ(trials[0].id, "t0000-hover-push-left-c0-s3");
  EXPECT_EQ(trials[1].id, "t0001-hover-push-left-c0-s4");
  EXPECT_EQ(trials[2].level, (std::vector<size_t>{0, 1}));
  EXPECT_EQ(trials[6].level, (std::vector<size_t>{1, 0}));
  EXPECT_EQ(trials[12].scenario->name, "hover-push-right");
  EXPECT_EQ(trials[23].id, "t0023-hover-push-right-c5-s4");
}

TEST_F(PlanLoad, ShardsPartitionTheTrials) {
  Diagnostics diag;
  const auto plan = load("name: p\nscenarios: [hover-push-left]\nseeds: {count: 7}\n", diag);
  ASSERT_TRUE(plan) << all(diag);
  const auto trials = rig::campaign::expand(*plan);
  std::multiset<size_t> seen;
  for (uint32_t i = 1; i <= 3; ++i)
    for (const auto& t : trials)
      if (rig::campaign::in_shard(t, i, 3)) seen.insert(t.index);
  EXPECT_EQ(seen.size(), 7u);
  for (size_t k = 0; k < 7; ++k) EXPECT_EQ(seen.count(k), 1u) << k;
}

TEST_F(PlanLoad, EveryMistakeNamesFileLineAndField) {
  Diagnostics diag;
  const auto plan = load(R"(name: p
scenarios: [hover-push-left, no-such-scenario]
seeds: [1, 1, -2]
duraton_s: 5
matrix:
  links.radio.faults.byte_drop_rate: [0, 0]
  links..x: []
)", diag);
  EXPECT_FALSE(plan);
  const std::string p = path();
  EXPECT_TRUE(has_error(diag, p + ":3: seeds[1]: seed 1 is listed twice")) << all(diag);
  EXPECT_TRUE(has_error(diag, p + ":3: seeds[2]: expected a non-negative integer")) << all(diag);
  EXPECT_TRUE(has_error(diag, p + ":4: duraton_s: unknown field")) << all(diag);
  EXPECT_TRUE(has_error(diag, p + ":6: matrix.links.radio.faults.byte_drop_rate[1]: value 0 is listed twice"))
      << all(diag);
  EXPECT_TRUE(has_error(diag, p + ":7: matrix.links..x: expected a field path")) << all(diag);
  EXPECT_TRUE(has_error(diag, p + ":7: matrix.links..x: expected a non-empty list of values")) << all(diag);
  EXPECT_TRUE(has_error(diag, "no-such-scenario: cannot open")) << all(diag);
}

TEST_F(PlanLoad, MissingNameAndScenarios) {
  Diagnostics diag;
  EXPECT_FALSE(load("seeds: {count: 0}\n", diag));
  EXPECT_TRUE(has_error(diag, path() + ":1: name: missing")) << all(diag);
  EXPECT_TRUE(has_error(diag, "scenarios: missing")) << all(diag);
  EXPECT_TRUE(has_error(diag, path() + ":1: seeds.count: 0 is outside")) << all(diag);
}

TEST_F(PlanLoad, DigestFollowsThePlansMeaning) {
  Diagnostics diag;
  const auto a = load("name: p\nscenarios: [hover-push-left]\nseeds: [1, 2]\n", diag);
  const auto b = load("name: p\nscenarios: [hover-push-left]\nseeds: [1, 2]   # same\n", diag);
  const auto c = load("name: p\nscenarios: [hover-push-left]\nseeds: [1, 3]\n", diag);
  ASSERT_TRUE(a && b && c) << all(diag);
  EXPECT_EQ(a->digest, b->digest);
  EXPECT_NE(a->digest, c->digest);
}

// firmware: the trials' --firmware and --board-image words, the images by
// absolute path; their bytes (not their names) are in the digest.
TEST_F(PlanLoad, FirmwareBoardImagesGoToEveryTrialAndIntoTheDigest) {
  std::ofstream(dir_ / "fc-a.elf") << "image a";
  std::ofstream(dir_ / "fc-b.elf") << "image b";
  std::ofstream(dir_ / "fc-a-copy.elf") << "image a";
  const std::string base = "name: p\nscenarios: [hover-push-left]\nseeds: [1]\n";
  Diagnostics diag;
  const auto host = load(base, diag);
  const auto a = load(base + "firmware: {fc: board, fc_image: " + (dir_ / "fc-a.elf").string() + "}\n", diag);
  const auto b = load(base + "firmware: {fc: board, fc_image: " + (dir_ / "fc-b.elf").string() + "}\n", diag);
  const auto a2 = load(base + "firmware: {fc: board, fc_image: " + (dir_ / "fc-a-copy.elf").string() + "}\n", diag);
  const auto both_host = load(base + "firmware: {fc: host, detector: host}\n", diag);
  ASSERT_TRUE(host && a && b && a2 && both_host) << all(diag);
  EXPECT_TRUE(host->firmware.trial_args().empty());
  EXPECT_TRUE(both_host->firmware.trial_args().empty());
  EXPECT_EQ(host->digest, both_host->digest);
  EXPECT_EQ(a->firmware.trial_args(),
            (std::vector<std::string>{"--firmware", "fc=board,detector=host", "--board-image",
                                      "fc=" + (dir_ / "fc-a.elf").string()}));
  EXPECT_NE(host->digest, a->digest);
  EXPECT_NE(a->digest, b->digest);
  EXPECT_EQ(a->digest, a2->digest);
  // Both images: each trial keeps its board emulation in one thread (the
  // campaign's trials at once fill the cores).
  const auto both = load(base + "firmware: {fc: board, detector: board, fc_image: " + (dir_ / "fc-a.elf").string() +
                             ", detector_image: " + (dir_ / "fc-b.elf").string() + "}\n", diag);
  ASSERT_TRUE(both) << all(diag);
  EXPECT_EQ(both->firmware.trial_args(),
            (std::vector<std::string>{"--firmware", "fc=board,detector=board", "--board-image",
                                      "fc=" + (dir_ / "fc-a.elf").string(), "--board-image",
                                      "detector=" + (dir_ / "fc-b.elf").string(), "--board-threads", "1"}));
}

TEST_F(PlanLoad, FirmwareMistakesNameTheField) {
  const std::string base = "name: p\nscenarios: [hover-push-left]\nseeds: [1]\n";
  Diagnostics diag;
  EXPECT_FALSE(load(base + "firmware: {fc: boards}\n", diag));
  EXPECT_TRUE(has_error(diag, path() + ":4: firmware.fc:")) << all(diag);
  diag = {};
  EXPECT_FALSE(load(base + "firmware: {detector: board, detector_image: /no/such.elf}\n", diag));
  EXPECT_TRUE(has_error(diag, path() + ":4: firmware.detector_image: /no/such.elf: no such file")) << all(diag);
  diag = {};
  EXPECT_FALSE(load(base + "firmware: {fc_image: /no/such.elf}\n", diag));
  EXPECT_TRUE(has_error(diag, "firmware.fc_image: names an image, but fc is not board")) << all(diag);
  diag = {};
  EXPECT_FALSE(load(base + "firmware: {fc: board, radio: board}\n", diag));
  EXPECT_TRUE(has_error(diag, "firmware.radio: unknown field")) << all(diag);
}

TEST(ShippedPlan, Loads) {
  const char* plan = std::getenv("RIG_PLAN");
  ASSERT_NE(plan, nullptr) << "RIG_PLAN must name a shipped plan (CTest sets it: fixtures_campaign_*_loads)";
  Diagnostics diag;
  EXPECT_TRUE(load_plan(plan, RIG_FIXTURES_DIR, diag)) << diag.joined();
}

}  // namespace
