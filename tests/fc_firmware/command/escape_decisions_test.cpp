// The FC's escape decision log: the order in which a result's decision is
// made, how results group into entries, the sending order and what is
// counted when the log overflows.
#include "fc/command/escape_decisions.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using fc::command::EscapeDecisionEntry;
using fc::command::EscapeDecisionLog;
using fc::command::EscapeDemand;
using fc::command::ReceivedEscape;
using protocols::EscapeCommand;
using protocols::EscapeDecision;

// A result that arrived right after the one with the seq before it.
ReceivedEscape got(uint32_t seq, EscapeCommand c, EscapeDecision link = EscapeDecision::accepted,
                   uint64_t t_us = 1000000) {
  return {seq, 5000u + seq, c, link, t_us, seq};
}

TEST(EscapeDecisionLog, TheLinksRejectionComesFirstThenTheSequencerThenTheDirection) {
  const EscapeDemand none{};
  struct Case { EscapeDecision link, gate, want; };
  const Case cases[] = {
      {EscapeDecision::ignored_duplicate, EscapeDecision::ignored_not_flying, EscapeDecision::ignored_duplicate},
      {EscapeDecision::ignored_stale_seq, EscapeDecision::accepted, EscapeDecision::ignored_stale_seq},
      {EscapeDecision::ignored_stale_age, EscapeDecision::ignored_refractory, EscapeDecision::ignored_stale_age},
      {EscapeDecision::ignored_inconsistent, EscapeDecision::accepted, EscapeDecision::ignored_inconsistent},
      {EscapeDecision::accepted, EscapeDecision::ignored_not_flying, EscapeDecision::ignored_not_flying},
      {EscapeDecision::accepted, EscapeDecision::ignored_failsafe, EscapeDecision::ignored_failsafe},
      {EscapeDecision::accepted, EscapeDecision::ignored_avoidance_off, EscapeDecision::ignored_avoidance_off},
      {EscapeDecision::accepted, EscapeDecision::ignored_refractory, EscapeDecision::ignored_refractory},
      {EscapeDecision::ignored_other_direction, EscapeDecision::ignored_refractory, EscapeDecision::ignored_refractory},
      {EscapeDecision::ignored_other_direction, EscapeDecision::accepted, EscapeDecision::ignored_other_direction},
      {EscapeDecision::accepted, EscapeDecision::accepted, EscapeDecision::accepted},
  };
  for (const Case& c : cases) {
    EscapeDecisionLog log;
    const ReceivedEscape r = got(9, EscapeCommand::left, c.link);
    log.record(&r, 1, c.gate, none, false, 2000000);
    ASSERT_EQ(log.size(), 1u);
    EXPECT_EQ(log.entry(0).decision, c.want)
        << protocols::to_string(c.link) << " + " << protocols::to_string(c.gate);
    EXPECT_EQ(log.entry(0).first_seq, 9u);
    EXPECT_EQ(log.entry(0).capture_time_us, 5009u);
    EXPECT_EQ(log.entry(0).decided_us, 1000000u) << "the time the result arrived";
  }
}

TEST(EscapeDecisionLog, ConsecutiveResultsWithOneDecisionAreOneEntry) {
  EscapeDecisionLog log;
  const EscapeDemand none{};
  const std::vector<ReceivedEscape> rs = {got(1, EscapeCommand::up), got(2, EscapeCommand::up),
                                          got(3, EscapeCommand::left, EscapeDecision::ignored_other_direction),
                                          got(4, EscapeCommand::up), got(5, EscapeCommand::up)};
  log.record(rs.data(), rs.size(), EscapeDecision::accepted, none, true, 1000000);
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log.entry(0).index, 0);
  EXPECT_EQ(log.entry(0).first_seq, 1u);
  EXPECT_EQ(log.entry(0).last_seq, 2u);
  EXPECT_EQ(log.entry(0).results, 2u);
  EXPECT_EQ(log.entry(1).index, 1);
  EXPECT_EQ(log.entry(1).command, EscapeCommand::left);
  EXPECT_EQ(log.entry(2).index, 2);
  EXPECT_EQ(log.entry(2).first_seq, 4u);
  EXPECT_EQ(log.entry(2).last_seq, 5u);
  // The same command with another decision is another entry too.
  const ReceivedEscape late = got(6, EscapeCommand::up, EscapeDecision::ignored_stale_age);
  log.record(&late, 1, EscapeDecision::accepted, none, true, 1100000);
  ASSERT_EQ(log.size(), 4u);
  EXPECT_EQ(log.entry(3).decision, EscapeDecision::ignored_stale_age);
  EXPECT_EQ(log.stats().decisions, 6u);
  EXPECT_EQ(log.stats().accepted, 4u);
}

// A result that asked for nothing in between (the detector's command ended
// and came back) ends the entry: each entry is one stretch of the command.
TEST(EscapeDecisionLog, AResultAskingForNothingInBetweenStartsTheNextEntry) {
  EscapeDecisionLog log;
  const EscapeDemand none{};
  const ReceivedEscape a = got(10, EscapeCommand::up, EscapeDecision::accepted, 1000000);
  const ReceivedEscape b = got(12, EscapeCommand::up, EscapeDecision::accepted, 1066000);  // 11 said nothing
  log.record(&a, 1, EscapeDecision::accepted, none, true, 1000000);
  log.record(&b, 1, EscapeDecision::accepted, none, true, 1066000);
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log.entry(0).last_seq, 10u);
  EXPECT_EQ(log.entry(1).first_seq, 12u);
  EXPECT_EQ(log.entry(1).decided_us, 1066000u) << "dated by its own first decision";
}

TEST(EscapeDecisionLog, AnEscapeThatStartsWhenTheGateOpensIsAcceptedForTheResultHoldingIt) {
  EscapeDecisionLog log;
  EscapeDemand held;
  held.active = true;
  held.command = EscapeCommand::right;
  held.seq = 41;
  held.capture_time_us = 777;
  const ReceivedEscape r = got(41, EscapeCommand::right);
  log.record(&r, 1, EscapeDecision::ignored_refractory, held, false, 1000000);
  log.record(nullptr, 0, EscapeDecision::ignored_refractory, held, false, 1002000);
  log.record(nullptr, 0, EscapeDecision::accepted, held, true, 1500000);  // refractory over
  log.record(nullptr, 0, EscapeDecision::accepted, held, true, 1502000);  // still escaping: nothing new
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log.entry(0).decision, EscapeDecision::ignored_refractory);
  EXPECT_EQ(log.entry(1).decision, EscapeDecision::accepted);
  EXPECT_EQ(log.entry(1).first_seq, 41u);
  EXPECT_EQ(log.entry(1).capture_time_us, 777u);
  EXPECT_EQ(log.entry(1).decided_us, 1500000u);
  // An escape started by a result of this cycle is not entered twice.
  EscapeDecisionLog fresh;
  fresh.record(&r, 1, EscapeDecision::accepted, held, true, 1000000);
  EXPECT_EQ(fresh.size(), 1u);
}

TEST(EscapeDecisionLog, SendsTheLeastSentEntryAndAGrownOneAgain) {
  EscapeDecisionLog log;
  const EscapeDemand none{};
  EscapeDecisionEntry e;
  EXPECT_FALSE(log.next(e)) << "nothing to send yet";
  const ReceivedEscape a = got(1, EscapeCommand::up), b = got(2, EscapeCommand::down);
  log.record(&a, 1, EscapeDecision::ignored_not_flying, none, false, 1000000);
  log.record(&b, 1, EscapeDecision::ignored_not_flying, none, false, 1000000);
  std::vector<uint16_t> order;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(log.next(e));
    order.push_back(e.index);
  }
  EXPECT_EQ(order, (std::vector<uint16_t>{0, 1, 0, 1}));
  const ReceivedEscape b2 = got(3, EscapeCommand::down);
  log.record(&b2, 1, EscapeDecision::ignored_not_flying, none, false, 1000000);  // entry 1 grows
  ASSERT_TRUE(log.next(e));
  EXPECT_EQ(e.index, 1);
  EXPECT_EQ(e.last_seq, 3u);
}

TEST(EscapeDecisionLog, EntriesPushedOutUnsentAreCounted) {
  EscapeDecisionLog log;
  const EscapeDemand none{};
  const EscapeCommand cs[] = {EscapeCommand::up, EscapeCommand::down};
  for (uint32_t s = 0; s < EscapeDecisionLog::kEntries + 5; ++s) {
    const ReceivedEscape r = got(s, cs[s % 2]);  // alternating: one entry each
    log.record(&r, 1, EscapeDecision::ignored_not_flying, none, false, 1000000);
  }
  EXPECT_EQ(log.size(), EscapeDecisionLog::kEntries);
  EXPECT_EQ(log.stats().entries, EscapeDecisionLog::kEntries + 5);
  EXPECT_EQ(log.stats().overwritten_unsent, 5u);
  EXPECT_EQ(log.entry(0).index, 5) << "the oldest kept";
}

TEST(EscapeDecisionLog, TelemetryCarriesTheEntryAndItsAgeSaturated) {
  EscapeDecisionEntry e;
  e.index = 3;
  e.command = EscapeCommand::left;
  e.decision = EscapeDecision::ignored_refractory;
  e.first_seq = 100;
  e.last_seq = 104;
  e.capture_time_us = 0x1'2345'6789ull;
  e.results = 70000;
  e.decided_us = 2'500'000;
  auto m = EscapeDecisionLog::to_telemetry(e, 2800);
  EXPECT_EQ(m.time_ms, 2800u);
  EXPECT_EQ(m.decision_index, 3);
  EXPECT_EQ(m.command, EscapeCommand::left);
  EXPECT_EQ(m.decision, EscapeDecision::ignored_refractory);
  EXPECT_EQ(m.first_seq, 100u);
  EXPECT_EQ(m.last_seq, 104u);
  EXPECT_EQ(m.capture_time_us, 0x2345'6789u) << "low 32 bits";
  EXPECT_EQ(m.results, 65535) << "saturated";
  EXPECT_EQ(m.decided_age_ms, 300);
  m = EscapeDecisionLog::to_telemetry(e, 2500 + 70000);
  EXPECT_EQ(m.decided_age_ms, 65535);
}

}  // namespace
