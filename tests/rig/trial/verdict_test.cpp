// Verdicts: each pass criterion can fail a trial on its own, every reason is
// listed, and verdict.json carries the fields CI and users read.
#include "rig/trial/verdict.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using rig::scenario::CollisionRule;
using rig::scenario::PassCriteria;
using rig::trial::judge;
using rig::trial::TrialOutcome;

namespace {

TrialOutcome clean_run() {
  TrialOutcome o;
  o.scenario = "s";
  o.completed = true;
  o.sim_time_s = 10;
  o.wall_time_s = 0.5;
  o.min_clearance_m = 0.4;
  o.min_clearance_to = "box";
  return o;
}

TEST(Verdict, CleanRunPasses) {
  const auto v = judge(PassCriteria{}, clean_run());
  EXPECT_TRUE(v.passed);
  EXPECT_TRUE(v.reasons.empty());
}

TEST(Verdict, CollisionFailsUnlessRequiredOrIgnored) {
  TrialOutcome o = clean_run();
  o.collisions.push_back({3.25, "box-left"});
  PassCriteria p;
  auto v = judge(p, o);
  EXPECT_FALSE(v.passed);
  ASSERT_EQ(v.reasons.size(), 1u);
  EXPECT_EQ(v.reasons[0], "collided with box-left at t=3.250 s");

  p.collision = CollisionRule::required;
  EXPECT_TRUE(judge(p, o).passed);
  p.collision = CollisionRule::ignored;
  EXPECT_TRUE(judge(p, o).passed);

  p.collision = CollisionRule::required;
  EXPECT_FALSE(judge(p, clean_run()).passed);  // a control run that did not collide
}

TEST(Verdict, EscapeTowardTheThreatFails) {
  TrialOutcome o = clean_run();
  o.escapes.push_back({4.0, protocols::EscapeCommand::right, 120, true});
  o.escapes.push_back({5.0, protocols::EscapeCommand::left, 150, true});
  PassCriteria p;
  p.escape_allowed = {protocols::EscapeCommand::right};
  const auto v = judge(p, o);
  EXPECT_FALSE(v.passed);
  ASSERT_EQ(v.reasons.size(), 1u);
  EXPECT_NE(v.reasons[0].find("'left' at t=5.000 s"), std::string::npos);
}

// The FC ignores escapes while taking off or in its refractory time: only
// the commands it acted on are judged, and one of them must exist.
TEST(Verdict, OnlyEscapesTheFcActedOnAreJudged) {
  TrialOutcome o = clean_run();
  o.escapes.push_back({3.2, protocols::EscapeCommand::up, 90, false});  // during take-off
  o.escapes.push_back({9.0, protocols::EscapeCommand::right, 270, true});
  PassCriteria p;
  p.escape_required = true;
  p.escape_allowed = {protocols::EscapeCommand::right};
  EXPECT_TRUE(judge(p, o).passed);

  o.escapes[1].acted = false;
  const auto v = judge(p, o);
  EXPECT_FALSE(v.passed);
  ASSERT_EQ(v.reasons.size(), 1u);
  EXPECT_NE(v.reasons[0].find("acted on none"), std::string::npos) << v.reasons[0];
}

TEST(Verdict, MissingEscapeClearanceFirmwareAndEarlyStopAllListed) {
  TrialOutcome o = clean_run();
  o.completed = false;
  o.sim_time_s = 2.5;
  o.firmware_failure = "fc-firmware: killed by signal 11 (SIGSEGV)";
  o.min_clearance_m = 0.05;
  PassCriteria p;
  p.escape_required = true;
  p.min_clearance_m = 0.1;
  const auto v = judge(p, o);
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.reasons.size(), 4u);
}

TEST(Verdict, JsonCarriesTheRequiredFields) {
  TrialOutcome o = clean_run();
  o.escapes.push_back({4.0, protocols::EscapeCommand::right, 120, true});
  o.firmware_failure = "say \"hi\"";
  const std::string j = rig::trial::verdict_json(judge(PassCriteria{}, o), o);
  for (const char* key : {"\"result\": \"fail\"", "\"collided\": false",
                          "\"min_clearance_m\": 0.4000", "\"sim_time_s\": 10.0000",
                          "\"wall_time_s\": 0.500", "\"real_time_factor\": 20.00",
                          "{\"t_s\": 4.0000, \"command\": \"right\", \"detector_seq\": 120, \"acted\": true}",
                          "say \\\"hi\\\""}) {
    EXPECT_NE(j.find(key), std::string::npos) << key << "\n" << j;
  }
}

// A trial with nothing to keep clear of (no obstacle, no intruder: the
// clearance is infinite) and text that is not UTF-8 still give JSON.
TEST(Verdict, JsonHasNoNonFiniteNumberAndOnlyValidText) {
  TrialOutcome o = clean_run();
  o.min_clearance_m = std::numeric_limits<double>::infinity();
  o.min_clearance_to = "";
  o.min_clearance_t_s = std::nan("");
  o.firmware_failure = "stderr ends: \xff\xfe\x01";
  const std::string j = rig::trial::verdict_json(judge(PassCriteria{}, o), o);
  EXPECT_NE(j.find("\"min_clearance_m\": null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"min_clearance_t_s\": null"), std::string::npos) << j;
  EXPECT_EQ(j.find("inf"), std::string::npos) << j;
  EXPECT_EQ(j.find("nan"), std::string::npos) << j;
  EXPECT_NE(j.find("stderr ends: \\ufffd\\ufffd\\u0001"), std::string::npos) << j;
}

TEST(Verdict, JsonNamesWhatRanEachFirmware) {
  TrialOutcome o = clean_run();
  o.firmwares = {{"fc-firmware", "board", "build-arm/bin/fc-firmware.elf", "ab12"},
                 {"lgmd-detector", "host", "build/bin/lgmd-detector", ""}};
  const std::string j = rig::trial::verdict_json(judge(PassCriteria{}, o), o);
  const std::string want =
      "\"firmwares\": [{\"name\": \"fc-firmware\", \"kind\": \"board\", \"image\": "
      "\"build-arm/bin/fc-firmware.elf\", \"sha256\": \"ab12\"}, {\"name\": \"lgmd-detector\", \"kind\": "
      "\"host\", \"image\": \"build/bin/lgmd-detector\"}]";
  EXPECT_NE(j.find(want), std::string::npos) << j;
}

// lgmd.params: accepted with the CRC of what was sent passes; a rejection,
// no ack or another CRC fails the trial, saying which.
rig::trial::ParamUploadRecord sent_params() {
  rig::trial::ParamUploadRecord r;
  r.requested = true;
  r.source = "p.yaml";
  r.seq = 1;
  r.sent_crc = 0xC772;
  r.attempts = 1;
  r.retry_ms = 100;
  r.acked = true;
  r.acked_t_s = 0.0112;
  r.ack.seq = 1;
  r.ack.result = protocols::ParamAckResult::accepted;
  r.ack.params_crc = 0xC772;
  r.ack.applied_seq = 1;
  r.field = "none";
  r.parameters = {{"t_s", "35.5"}, {"n_sp", "5"}};
  return r;
}

TEST(Verdict, AcknowledgedParametersPassAndAreNamed) {
  TrialOutcome o = clean_run();
  o.lgmd_params = sent_params();
  const auto v = judge(PassCriteria{}, o);
  EXPECT_TRUE(v.passed);
  const std::string j = rig::trial::verdict_json(v, o);
  EXPECT_NE(j.find("\"lgmd_params\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"t_s\": \"35.5\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"crc\": \"0xC772\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"accepted\": true"), std::string::npos) << j;
  // Without lgmd.params: null.
  const std::string none = rig::trial::verdict_json(judge(PassCriteria{}, clean_run()), clean_run());
  EXPECT_NE(none.find("\"lgmd_params\": null"), std::string::npos) << none;
}

TEST(Verdict, RejectedUnackedOrOtherParametersFail) {
  struct Case {
    void (*spoil)(rig::trial::ParamUploadRecord&);
    const char* says;
  } cases[] = {
      {[](rig::trial::ParamUploadRecord& r) {
         r.ack.result = protocols::ParamAckResult::out_of_range;
         r.ack.applied_seq = 0;
         r.field = "c2";
       },
       "rejected it: out_of_range, field c2"},
      {[](rig::trial::ParamUploadRecord& r) {
         r.acked = false;
         r.attempts = 5;
       },
       "never acknowledged it (5 sends, 100 ms apart)"},
      {[](rig::trial::ParamUploadRecord& r) { r.ack.params_crc = 0x1234; }, "CRC 0x1234, sent 0xC772"},
  };
  for (const auto& c : cases) {
    TrialOutcome o = clean_run();
    o.lgmd_params = sent_params();
    c.spoil(o.lgmd_params);
    const auto v = judge(PassCriteria{}, o);
    EXPECT_FALSE(v.passed) << c.says;
    ASSERT_EQ(v.reasons.size(), 1u);
    EXPECT_NE(v.reasons[0].find(c.says), std::string::npos) << v.reasons[0];
    EXPECT_NE(v.reasons[0].find("lgmd.params (p.yaml), set seq 1"), std::string::npos) << v.reasons[0];
  }
}

}  // namespace
