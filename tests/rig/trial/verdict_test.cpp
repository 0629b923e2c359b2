// Verdicts: each pass criterion can fail a trial on its own, every reason is
// listed, and verdict.json carries the fields CI and users read.
#include "rig/trial/verdict.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using rig::scenario::CollisionRule;
using rig::scenario::PassCriteria;
using rig::trial::judge;
using rig::trial::EscapeEvent;
using rig::trial::TrialOutcome;
using protocols::EscapeDecision;

namespace {

// An escape the FC reported on: accepted (acted) or ignored for `why`.
EscapeEvent reported(double t_s, protocols::EscapeCommand c, uint32_t seq, bool acted,
                     EscapeDecision why = EscapeDecision::ignored_refractory) {
  EscapeEvent e;
  e.t_s = t_s;
  e.command = c;
  e.detector_seq = seq;
  e.reported = true;
  e.acted = acted;
  e.fc_decision = acted ? EscapeDecision::accepted : why;
  e.fc_decided_ms = static_cast<uint32_t>(t_s * 1000.0) + 40;
  return e;
}

// An escape no report of the FC's covers.
EscapeEvent unreported(double t_s, protocols::EscapeCommand c, uint32_t seq) {
  EscapeEvent e;
  e.t_s = t_s;
  e.command = c;
  e.detector_seq = seq;
  return e;
}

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
  o.escapes.push_back(reported(4.0, protocols::EscapeCommand::right, 120, true));
  o.escapes.push_back(reported(5.0, protocols::EscapeCommand::left, 150, true));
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
  o.escapes.push_back(reported(3.2, protocols::EscapeCommand::up, 90, false, EscapeDecision::ignored_not_flying));
  o.escapes.push_back(reported(9.0, protocols::EscapeCommand::right, 270, true));
  PassCriteria p;
  p.escape_required = true;
  p.escape_allowed = {protocols::EscapeCommand::right};
  EXPECT_TRUE(judge(p, o).passed);

  o.escapes[1].acted = false;
  o.escapes[1].fc_decision = EscapeDecision::ignored_refractory;
  const auto v = judge(p, o);
  EXPECT_FALSE(v.passed);
  ASSERT_EQ(v.reasons.size(), 1u);
  EXPECT_NE(v.reasons[0].find("acted on none"), std::string::npos) << v.reasons[0];
  EXPECT_NE(v.reasons[0].find("(ignored_not_flying 1, ignored_refractory 1)"), std::string::npos) << v.reasons[0];
}

// An escape the FC never reported on (its telemetry lost on the radio, or
// the command lost on the link) is unknown: never acted on, not judged
// against escape_allowed, and a required escape fails naming the unknowns.
TEST(Verdict, EscapesWithNoReportAreUnknownNotActedOn) {
  TrialOutcome o = clean_run();
  o.escapes.push_back(unreported(4.0, protocols::EscapeCommand::left, 120));
  PassCriteria p;
  p.escape_allowed = {protocols::EscapeCommand::right};
  EXPECT_TRUE(judge(p, o).passed) << "an unknown escape is not judged toward the threat";
  p.escape_required = true;
  auto v = judge(p, o);
  EXPECT_FALSE(v.passed);
  ASSERT_EQ(v.reasons.size(), 1u);
  EXPECT_NE(v.reasons[0].find("1 of 1 unknown: no report received"), std::string::npos) << v.reasons[0];
  o.escapes.push_back(reported(5.0, protocols::EscapeCommand::right, 150, true));
  EXPECT_TRUE(judge(p, o).passed);

  const std::string j = rig::trial::verdict_json(judge(p, o), o);
  for (const char* key : {"{\"t_s\": 4.0000, \"command\": \"left\", \"detector_seq\": 120, \"acted\": null, "
                          "\"fc_decision\": \"unknown (no report received)\", \"fc_decided_ms\": null}",
                          "{\"t_s\": 5.0000, \"command\": \"right\", \"detector_seq\": 150, \"acted\": true, "
                          "\"fc_decision\": \"accepted\", \"fc_decided_ms\": 5040}"}) {
    EXPECT_NE(j.find(key), std::string::npos) << key << "\n" << j;
  }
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
  o.escapes.push_back(reported(4.0, protocols::EscapeCommand::right, 120, true));
  o.firmware_failure = "say \"hi\"";
  const std::string j = rig::trial::verdict_json(judge(PassCriteria{}, o), o);
  for (const char* key : {"\"result\": \"fail\"", "\"collided\": false",
                          "\"min_clearance_m\": 0.4000", "\"sim_time_s\": 10.0000",
                          "\"wall_time_s\": 0.500", "\"real_time_factor\": 20.00",
                          "{\"t_s\": 4.0000, \"command\": \"right\", \"detector_seq\": 120, \"acted\": true, "
                          "\"fc_decision\": \"accepted\", \"fc_decided_ms\": 4040}",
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
rig::trial::ParamUploadAttempt acked_upload(uint32_t seq, double acked_t_s) {
  rig::trial::ParamUploadAttempt u;
  u.reason = "start";
  u.seq = seq;
  u.first_sent_t_s = 0;
  u.attempts = 1;
  u.acked = true;
  u.acked_t_s = acked_t_s;
  u.ack.seq = seq;
  u.ack.result = protocols::ParamAckResult::accepted;
  u.ack.params_crc = 0xC772;
  u.ack.applied_seq = seq;
  u.field = "none";
  return u;
}

rig::trial::ParamUploadRecord sent_params() {
  rig::trial::ParamUploadRecord r;
  r.requested = true;
  r.source = "p.yaml";
  r.sent_crc = 0xC772;
  r.retry_ms = 100;
  r.uploads = {acked_upload(1, 0.0112)};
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
         r.uploads[0].ack.result = protocols::ParamAckResult::out_of_range;
         r.uploads[0].ack.applied_seq = 0;
         r.uploads[0].field = "c2";
       },
       "rejected it: out_of_range, field c2"},
      {[](rig::trial::ParamUploadRecord& r) {
         r.uploads[0].acked = false;
         r.uploads[0].attempts = 5;
         r.uploads[0].gave_up = true;
       },
       "never acknowledged it (5 sends, 100 ms apart)"},
      {[](rig::trial::ParamUploadRecord& r) { r.uploads[0].ack.params_crc = 0x1234; }, "CRC 0x1234, sent 0xC772"},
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


// A detector reboot seen at 6.0012 s (it booted at 6.0 s by its uptime): the
// second upload is in the verdict with how long the detector flew without it.
TEST(Verdict, AReuploadAfterADetectorRebootIsRecorded) {
  TrialOutcome o = clean_run();
  o.lgmd_params = sent_params();
  rig::trial::ParamUploadAttempt again = acked_upload(2, 6.0143);
  again.reason = "detector reboot";
  again.reboot_seen_t_s = 6.0012;
  again.detector_boot_t_s = 6.0;
  again.first_sent_t_s = 6.002;
  o.lgmd_params.uploads.push_back(again);
  EXPECT_TRUE(judge(PassCriteria{}, o).passed);
  EXPECT_NEAR(again.without_set_s(), 0.0143, 1e-9);
  const std::string j = rig::trial::verdict_json(judge(PassCriteria{}, o), o);
  EXPECT_NE(j.find("\"reason\": \"detector reboot\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"detector_boot_t_s\": 6.0000"), std::string::npos) << j;
  EXPECT_NE(j.find("\"without_set_s\": 0.0143"), std::string::npos) << j;

  // Still within its retries when the trial ended: reported, not a failure.
  TrialOutcome pending = o;
  pending.lgmd_params.uploads.back().acked = false;
  EXPECT_TRUE(judge(PassCriteria{}, pending).passed);
  // Rejected after the reboot: the failure names the second upload.
  TrialOutcome rejected = o;
  rejected.lgmd_params.uploads.back().ack.params_crc = 0x0BAD;
  const auto v = judge(PassCriteria{}, rejected);
  ASSERT_FALSE(v.passed);
  EXPECT_NE(v.reasons[0].find("set seq 2 (sent after a detector reboot): the detector acknowledged other parameters"),
            std::string::npos)
      << v.reasons[0];
}

}  // namespace

namespace {

using protocols::FlightMode;

// A detector crash at 5 s; the FC's status reports: hover, then failsafe at `failsafe_s`.
TrialOutcome faulted_run(double failsafe_s) {
  TrialOutcome o = clean_run();
  o.process_faults.push_back({"detector", "crash", 5.0, 5.0, -1, "crashed"});
  o.fc_modes = {{0.25, FlightMode::disarmed}, {2.3, FlightMode::takeoff}, {4.8, FlightMode::hover}};
  if (failsafe_s > 0) o.fc_modes.push_back({failsafe_s, FlightMode::failsafe});
  o.last_fc_status_t_s = 9.95;
  return o;
}

TEST(Verdict, FailsafeWithinIsJudgedFromTheFirstProcessFault) {
  PassCriteria p;
  p.failsafe_within_s = 0.6;
  EXPECT_TRUE(judge(p, faulted_run(5.556)).passed);
  EXPECT_NEAR(rig::trial::failsafe_after_fault_s(faulted_run(5.556)), 0.556, 1e-9);
  const auto late = judge(p, faulted_run(5.9));
  ASSERT_FALSE(late.passed);
  EXPECT_NE(late.reasons[0].find("0.900 s after the process fault at t=5.000 s"), std::string::npos) << late.reasons[0];
  const auto never = judge(p, faulted_run(-1));
  ASSERT_FALSE(never.passed);
  EXPECT_NE(never.reasons[0].find("neither failsafe nor land"), std::string::npos) << never.reasons[0];
  // Already in failsafe when the fault struck: at once.
  TrialOutcome already = faulted_run(4.9);
  EXPECT_EQ(rig::trial::failsafe_after_fault_s(already), 0.0);
  EXPECT_TRUE(judge(p, already).passed);
}

TEST(Verdict, FailsafeWithinIsJudgedFromASensorBusOutageToo) {
  PassCriteria p;
  p.failsafe_within_s = 0.3;
  TrialOutcome o = faulted_run(5.25);
  o.process_faults.clear();
  o.bus_outage_s = 5.1;  // a bus-off window's first lost frame
  EXPECT_NEAR(rig::trial::failsafe_after_fault_s(o), 0.15, 1e-9);
  EXPECT_TRUE(judge(p, o).passed);
  o.bus_outage_s = 4.85;
  const auto late = judge(p, o);
  ASSERT_FALSE(late.passed);
  EXPECT_NE(late.reasons[0].find("after the sensor-bus outage at t=4.850 s"), std::string::npos) << late.reasons[0];
  // With both, the earlier one counts.
  TrialOutcome both = faulted_run(5.556);
  both.bus_outage_s = 5.5;
  EXPECT_NEAR(rig::trial::first_fault_s(both), 5.0, 1e-9);
}

TEST(Verdict, ModeAfterFaultIsTheLastStatusReportAfterIt) {
  PassCriteria p;
  p.mode_after_fault = FlightMode::failsafe;
  EXPECT_TRUE(judge(p, faulted_run(5.556)).passed);
  p.mode_after_fault = FlightMode::hover;
  const auto v = judge(p, faulted_run(5.556));
  ASSERT_FALSE(v.passed);
  EXPECT_NE(v.reasons[0].find("was failsafe"), std::string::npos) << v.reasons[0];
  // No report after the fault (an FC that crashed): cannot be judged, fails.
  TrialOutcome silent = faulted_run(-1);
  silent.last_fc_status_t_s = 4.9;
  const auto s = judge(p, silent);
  ASSERT_FALSE(s.passed);
  EXPECT_NE(s.reasons[0].find("no FC status telemetry after"), std::string::npos) << s.reasons[0];
}

TEST(Verdict, FaultCriteriaWithoutAStruckFaultFail) {
  PassCriteria p;
  p.failsafe_within_s = 1.0;
  p.mode_after_fault = FlightMode::failsafe;
  TrialOutcome o = faulted_run(5.5);
  o.process_faults[0].applied_s = -1;  // scheduled after the end
  const auto v = judge(p, o);
  ASSERT_EQ(v.reasons.size(), 2u);
  EXPECT_NE(v.reasons[0].find("no process fault struck"), std::string::npos);
  EXPECT_NE(v.reasons[1].find("no process fault struck"), std::string::npos);
  const std::string json = rig::trial::verdict_json(v, faulted_run(5.556));
  EXPECT_NE(json.find("\"process_faults\": [{\"firmware\": \"detector\", \"fault\": \"crash\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"fc_failsafe_after_fault_s\": 0.5560"), std::string::npos) << json;
}

}  // namespace

// A lockstep trial says it is deterministic; a wall-clock one says it is not
// and carries its lateness record.
TEST(Verdict, JsonSaysWhichClockRanTheTrial) {
  TrialOutcome o = clean_run();
  const std::string lockstep = rig::trial::verdict_json(judge(PassCriteria{}, o), o);
  for (const char* key : {"\"clock\": \"lockstep\"", "\"deterministic\": true", "\"realtime\": null"})
    EXPECT_NE(lockstep.find(key), std::string::npos) << key << "\n" << lockstep;
  o.realtime.on = true;
  o.realtime.max_behind_us = 100000;
  o.realtime.steps = 6000;
  o.realtime.late_steps = 12;
  o.realtime.worst_late_us = 4321;
  o.realtime.total_late_us = 20000;
  const auto v = judge(PassCriteria{}, o);
  EXPECT_TRUE(v.passed) << (v.reasons.empty() ? "" : v.reasons[0]);
  const std::string j = rig::trial::verdict_json(v, o);
  for (const char* key : {"\"clock\": \"realtime\"", "\"deterministic\": false",
                          "\"realtime\": {\"max_behind_ms\": 100.000, \"world_steps\": 6000, \"late_steps\": 12, "
                          "\"worst_late_ms\": 4.321, \"total_late_ms\": 20.000, \"fell_behind\": null}"})
    EXPECT_NE(j.find(key), std::string::npos) << key << "\n" << j;
}

// A wall-clock trial that fell behind is not judged: one reason, that one,
// whatever else went wrong in the flight.
TEST(Verdict, FallingBehindIsTheOnlyReason) {
  TrialOutcome o = clean_run();
  o.realtime.on = true;
  o.realtime.fell_behind = "the world step ending at t=7.000 ms started 151.000 ms late";
  o.completed = false;
  o.collisions.push_back({1.0, "box"});
  o.min_clearance_m = 0.0;
  PassCriteria p;
  p.escape_required = true;
  p.min_clearance_m = 0.1;
  const auto v = judge(p, o);
  EXPECT_FALSE(v.passed);
  ASSERT_EQ(v.reasons.size(), 1u);
  EXPECT_NE(v.reasons[0].find("fell behind the wall clock: the world step ending at t=7.000 ms"), std::string::npos)
      << v.reasons[0];
  EXPECT_NE(v.reasons[0].find("not judged"), std::string::npos) << v.reasons[0];
  EXPECT_NE(rig::trial::verdict_json(v, o).find("\"fell_behind\": \"the world step"), std::string::npos);
}
