// The EscapeJudge: each escape command's fate from the FC's own reports
// (escape_decision telemetry), matched by detector seq, never by a window of
// time around the command.
#include "rig/trial/observers.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using protocols::EscapeCommand;
using protocols::EscapeDecision;
using rig::trial::EscapeEvent;
using rig::trial::EscapeJudge;
using rig::trial::FcEstimate;

void report(FcEstimate& fc, uint64_t index, EscapeCommand c, EscapeDecision d, uint32_t first, uint32_t last,
            uint32_t sent_ms, uint16_t age_ms) {
  protocols::EscapeDecisionTelemetry m;
  m.time_ms = sent_ms;
  m.decision_index = static_cast<uint16_t>(index);
  m.command = c;
  m.decision = d;
  m.first_seq = first;
  m.last_seq = last;
  m.results = static_cast<uint16_t>(last - first + 1);
  m.decided_age_ms = age_ms;
  fc.escape_decisions[index] = m;
  ++fc.escape_decision_reports;
}

void status(FcEstimate& fc, protocols::FlightMode mode, EscapeCommand flying) {
  fc.have_status = true;
  fc.status.mode = mode;
  ++fc.status_reports;
  fc.lgmd.last_command = flying;
  ++fc.lgmd_reports;
}

// The run of issue "acted on is judged wrong": the FC entered escape mode
// 0.58 s after an "up" command (it had been in its refractory time, and the
// demand it held for escape_min_hold_ms started the escape when that ended)
// and climbed. A window of 0.5 s called it not acted on.
TEST(EscapeJudge, AnEscapeTheFcReportsFlyingIsActedOnHoweverLateItStarted) {
  FcEstimate fc;
  EscapeJudge judge;
  std::vector<EscapeEvent> escapes = {{5.00, EscapeCommand::up, 150}};
  status(fc, protocols::FlightMode::hover, EscapeCommand::none);
  report(fc, 0, EscapeCommand::up, EscapeDecision::ignored_refractory, 150, 152, 5100, 90);
  judge.update(fc, 5100000, escapes);
  EXPECT_FALSE(escapes[0].acted);
  status(fc, protocols::FlightMode::escape, EscapeCommand::up);  // 0.58 s after the command
  report(fc, 1, EscapeCommand::up, EscapeDecision::accepted, 152, 152, 5600, 20);
  judge.update(fc, 5600000, escapes);
  for (int i = 0; i < 50; ++i) {  // still escaping, climbing, for the hold time
    status(fc, protocols::FlightMode::escape, EscapeCommand::up);
    judge.update(fc, 5600000 + 20000 * static_cast<uint64_t>(i), escapes);
  }
  ASSERT_EQ(escapes.size(), 1u);
  EXPECT_TRUE(escapes[0].reported);
  EXPECT_TRUE(escapes[0].acted) << "the FC reported it flew this command";
  EXPECT_EQ(escapes[0].fc_decision, EscapeDecision::accepted);
  EXPECT_EQ(escapes[0].fc_decided_ms, 5580u);
}

// The other way round: escape mode within the window does not make a
// command acted on when the FC says it ignored it.
TEST(EscapeJudge, EscapeModeInTheWindowIsNotActingOnACommandTheFcIgnored) {
  FcEstimate fc;
  EscapeJudge judge;
  std::vector<EscapeEvent> escapes = {{5.00, EscapeCommand::up, 150}, {5.20, EscapeCommand::left, 156},
                                      {5.30, EscapeCommand::up, 159}};
  report(fc, 0, EscapeCommand::up, EscapeDecision::accepted, 150, 155, 5300, 300);
  report(fc, 1, EscapeCommand::left, EscapeDecision::ignored_other_direction, 156, 158, 5300, 100);
  status(fc, protocols::FlightMode::escape, EscapeCommand::up);
  judge.update(fc, 5300000, escapes);
  EXPECT_TRUE(escapes[0].acted);
  EXPECT_FALSE(escapes[1].acted);
  EXPECT_TRUE(escapes[1].reported);
  EXPECT_EQ(escapes[1].fc_decision, EscapeDecision::ignored_other_direction);
  EXPECT_FALSE(escapes[2].reported) << "no report covers seq 159 yet";
  EXPECT_STREQ(rig::trial::fc_decision_text(escapes[2]), "unknown (no report received)");
  // Its next entry: "up" again, flown (the escape it keeps flying).
  report(fc, 2, EscapeCommand::up, EscapeDecision::accepted, 159, 161, 5400, 30);
  judge.update(fc, 5400000, escapes);
  EXPECT_TRUE(escapes[2].acted);
}

// Matching is by the command's seq range: from its first result to the
// detector's next command. A report of the same command outside it, or of
// another command inside it, says nothing about it.
TEST(EscapeJudge, ReportsMatchByCommandAndSeqRangeOnly) {
  FcEstimate fc;
  EscapeJudge judge;
  std::vector<EscapeEvent> escapes = {{2.0, EscapeCommand::right, 60}, {4.0, EscapeCommand::right, 120},
                                      {6.0, EscapeCommand::down, 180}};
  report(fc, 0, EscapeCommand::right, EscapeDecision::ignored_not_flying, 60, 64, 2200, 190);
  report(fc, 1, EscapeCommand::down, EscapeDecision::accepted, 130, 131, 4400, 10);  // not the 2nd's command
  report(fc, 2, EscapeCommand::right, EscapeDecision::ignored_stale_seq, 64, 64, 4400, 10);  // a late dup of the 1st's
  report(fc, 3, EscapeCommand::down, EscapeDecision::ignored_duplicate, 181, 181, 6100, 5);
  report(fc, 4, EscapeCommand::down, EscapeDecision::accepted, 182, 190, 6400, 300);
  judge.update(fc, 6400000, escapes);
  EXPECT_TRUE(escapes[0].reported);
  EXPECT_FALSE(escapes[0].acted);
  EXPECT_EQ(escapes[0].fc_decision, EscapeDecision::ignored_not_flying) << "the first report's reason";
  EXPECT_FALSE(escapes[1].reported);
  EXPECT_FALSE(escapes[1].acted);
  EXPECT_TRUE(escapes[2].acted) << "accepted wins over a duplicate ignored";
  EXPECT_EQ(escapes[2].fc_decision, EscapeDecision::accepted);
  EXPECT_EQ(escapes[2].fc_decided_ms, 6100u);
}

}  // namespace
