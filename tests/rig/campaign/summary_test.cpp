// summary.json: written, read back and written again gives the same bytes
// (what merge relies on); merge joins shards into the whole plan's summary
// and refuses shards of another plan, a trial twice, or a trial missing.
#include "rig/campaign/summary.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace rig::campaign;

namespace {

TrialRecord record(size_t index, const std::string& result) {
  TrialRecord r;
  r.index = index;
  r.id = "t000" + std::to_string(index) + "-s";
  r.scenario = "hover-push-left";
  r.seed = index + 1;
  r.parameters = {{"links.radio.faults.byte_drop_rate", index % 2 ? "1e-4" : "0"}};
  r.result = result;
  r.collided = result == "fail";
  r.min_clearance_m = index % 2 ? "0.0350" : "0.2100";
  r.min_clearance_to = "pushed \"object\"";
  r.sim_time_s = "12.0000";
  r.escapes = {{"9.4129", "right", "true", "accepted"}, {"9.9000", "up", "null", "unknown (no report received)"}};
  r.counters = {{"telemetry_packets", "708"}, {"link_radio_chars_dropped", "0"}};
  if (result != "pass") r.reasons = {"collided with pushed-object at t=10.2 s\nsecond line"};
  if (index == 1) r.faults_not_applied = {"links.radio.faults.bit_error_rate"};
  return r;
}

Summary summary(std::vector<size_t> indices, uint32_t shard = 1, uint32_t of = 1) {
  Summary s;
  s.plan = "p";
  s.digest = "0123456789abcdef";
  s.trials_total = 4;
  s.shard_index = shard;
  s.shard_count = of;
  s.matrix_keys = {"links.radio.faults.byte_drop_rate"};
  for (const auto i : indices) s.trials.push_back(record(i, i == 3 ? "fail" : i == 2 ? "error" : "pass"));
  return s;
}

std::string write_temp(const std::string& text) {
  static int n = 0;
  const fs::path p = fs::temp_directory_path() / ("summary_test_" + std::to_string(::getpid()) + "_" +
                                                  std::to_string(n++) + ".json");
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

TEST(Summary, RoundTripIsByteIdentical) {
  const std::string text = summary_json(summary({0, 1, 2, 3}));
  std::string error;
  const std::string path = write_temp(text);
  const auto back = parse_summary(path, error);
  fs::remove(path);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(summary_json(*back), text);
  EXPECT_NE(text.find("\"passed\": 2,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"value\": 1e-4, \"trials\": 2, \"passed\": 1, \"pass_rate\": 0.5000, \"min_clearance_m\": 0.0350"),
            std::string::npos)
      << text;
}

TEST(Summary, MergedShardsEqualTheWholeRun) {
  std::string error;
  std::vector<Summary> shards;
  for (const auto& [indices, k] : std::vector<std::pair<std::vector<size_t>, uint32_t>>{{{1, 3}, 2}, {{0, 2}, 1}}) {
    const std::string path = write_temp(summary_json(summary(indices, k, 2)));
    auto s = parse_summary(path, error);
    fs::remove(path);
    ASSERT_TRUE(s) << error;
    EXPECT_EQ(s->shard_count, 2u);
    shards.push_back(*s);
  }
  const auto merged = merge(shards, error);
  ASSERT_TRUE(merged) << error;
  EXPECT_EQ(summary_json(*merged), summary_json(summary({0, 1, 2, 3})));
}

TEST(Summary, MergeRefusesOtherPlansDuplicatesAndGaps) {
  std::string error;
  Summary other = summary({2, 3});
  other.digest = "ffffffffffffffff";
  EXPECT_FALSE(merge({summary({0, 1}), other}, error));
  EXPECT_NE(error.find("another plan"), std::string::npos) << error;
  EXPECT_FALSE(merge({summary({0, 1}), summary({1, 2, 3})}, error));
  EXPECT_NE(error.find("t0001-s is in more than one shard"), std::string::npos) << error;
  EXPECT_FALSE(merge({summary({0, 1}), summary({3})}, error));
  EXPECT_NE(error.find("1 of the plan's 4 trials are in no shard (indices 2)"), std::string::npos) << error;
}

TEST(Summary, NotASummaryIsRefused) {
  std::string error;
  const std::string path = write_temp("{\"result\": \"pass\"}\n");
  EXPECT_FALSE(parse_summary(path, error));
  fs::remove(path);
  EXPECT_NE(error.find("not a campaign summary"), std::string::npos) << error;
}

}  // namespace
