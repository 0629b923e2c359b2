// Closed loop: the FC's report of what it did with each escape command
// (fc/command/escape_decisions.hpp), for every reason its sequencer has,
// as the log holds it and as the ground station receives it.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "helpers/sim_vehicle.hpp"

namespace {

using fc::mission::LegKind;
using fc_test::SimVehicle;
using protocols::EscapeCommand;
using protocols::EscapeDecision;
using protocols::FlightMode;

void say(SimVehicle& v, EscapeCommand c, double for_s) {
  v.detector.collision = true;
  v.detector.escape = c;
  v.run_for_s(for_s);
  v.detector.collision = false;
  v.detector.escape = EscapeCommand::none;
}

void type(SimVehicle& v, const std::string& line) {
  v.console_uart.inject(reinterpret_cast<const uint8_t*>(line.data()), line.size(), v.clock.now_us());
}

std::vector<fc::command::EscapeDecisionEntry> entries(const SimVehicle& v) {
  std::vector<fc::command::EscapeDecisionEntry> out;
  const auto& log = v.fc->escape_decisions();
  for (size_t i = 0; i < log.size(); ++i) out.push_back(log.entry(i));
  return out;
}

std::string describe(const std::vector<fc::command::EscapeDecisionEntry>& es) {
  std::string s;
  for (const auto& e : es)
    s += std::string(protocols::to_string(e.command)) + ":" + protocols::to_string(e.decision) + "[" +
         std::to_string(e.first_seq) + ".." + std::to_string(e.last_seq) + "] ";
  return s;
}

TEST(EscapeDecisionReport, EveryReasonOfTheSequencerInOneFlightAndOnTheRadio) {
  fc::Params p;
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 60.0f});
  SimVehicle v(p, m);

  // Take-off: not flying the mission's legs yet.
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::takeoff; }, 10.0));
  v.run_for_s(0.3);
  say(v, EscapeCommand::up, 0.1);
  auto es = entries(v);
  ASSERT_EQ(es.size(), 1u) << describe(es);
  EXPECT_EQ(es[0].command, EscapeCommand::up);
  EXPECT_EQ(es[0].decision, EscapeDecision::ignored_not_flying);
  EXPECT_EQ(es[0].last_seq - es[0].first_seq + 1, es[0].results) << "consecutive results of one decision";
  EXPECT_EQ(v.fc->mode(), FlightMode::takeoff);

  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == FlightMode::hover; }, 20.0));
  v.run_for_s(3.0);

  // The console's "avoid off".
  type(v, "avoid off\n");
  v.run_for_s(0.1);
  say(v, EscapeCommand::left, 0.1);
  es = entries(v);
  ASSERT_GE(es.size(), 2u) << describe(es);
  EXPECT_EQ(es.back().command, EscapeCommand::left);
  EXPECT_EQ(es.back().decision, EscapeDecision::ignored_avoidance_off);
  EXPECT_EQ(v.fc->mode(), FlightMode::hover);
  v.run_for_s(p.escape_min_hold_ms * 1e-3 + 0.2);  // the held demand runs out while avoidance is off
  type(v, "avoid on\n");
  v.run_for_s(0.1);
  EXPECT_EQ(entries(v).size(), es.size()) << describe(entries(v));

  // Flown: accepted. A turn during it: ignored_other_direction.
  say(v, EscapeCommand::up, 0.2);
  EXPECT_EQ(v.fc->mode(), FlightMode::escape);
  say(v, EscapeCommand::left, 0.1);
  es = entries(v);
  ASSERT_GE(es.size(), 4u) << describe(es);
  const auto flown = es[es.size() - 2];
  EXPECT_EQ(flown.command, EscapeCommand::up);
  EXPECT_EQ(flown.decision, EscapeDecision::accepted);
  EXPECT_GE(flown.results, 5u);
  EXPECT_EQ(es.back().command, EscapeCommand::left);
  EXPECT_EQ(es.back().decision, EscapeDecision::ignored_other_direction);

  // Right after the escape: refractory. The demand it leaves outlives the
  // refractory time, but a detection made in that time is not flown after it
  // either: the escape waits for a result that confirms it again, and that
  // result is the one reported accepted.
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() != FlightMode::escape; }, 2.0));
  const size_t before = entries(v).size();
  say(v, EscapeCommand::right, 0.1);
  es = entries(v);
  ASSERT_EQ(es.size(), before + 1) << describe(es);
  EXPECT_EQ(es.back().command, EscapeCommand::right);
  EXPECT_EQ(es.back().decision, EscapeDecision::ignored_refractory);
  const uint32_t refused = es.back().last_seq;
  // Past the refractory time, the refused demand still held (escape_min_hold_ms).
  v.run_for_s(p.escape_refractory_ms * 1e-3 - 0.05);
  ASSERT_LT(p.escape_refractory_ms * 1e-3 - 0.05, p.escape_min_hold_ms * 1e-3);  // since the last confirmation
  EXPECT_NE(v.fc->mode(), FlightMode::escape);
  ASSERT_EQ(entries(v).size(), before + 1) << describe(entries(v));
  say(v, EscapeCommand::right, 0.1);
  EXPECT_EQ(v.fc->mode(), FlightMode::escape);
  es = entries(v);
  ASSERT_EQ(es.size(), before + 2) << describe(es);
  EXPECT_EQ(es.back().command, EscapeCommand::right);
  EXPECT_EQ(es.back().decision, EscapeDecision::accepted);
  EXPECT_GT(es.back().first_seq, refused);
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() != FlightMode::escape; }, 2.0));

  // Disarmed by the failsafe.
  v.imu.faults().no_answer = true;
  ASSERT_TRUE(v.run_until([&] { return !v.fc->armed(); }, 0.2));
  say(v, EscapeCommand::down, 0.1);
  es = entries(v);
  EXPECT_EQ(es.back().command, EscapeCommand::down);
  EXPECT_EQ(es.back().decision, EscapeDecision::ignored_failsafe);
  v.run_for_s(1.0);  // every entry goes out again while the log is quiet

  // The ground station has every entry, as the FC holds it.
  std::map<uint16_t, protocols::EscapeDecisionTelemetry> got;
  for (const auto& pkt : v.radio.received()) {
    protocols::TelemetryMessage msg;
    if (protocols::decode_telemetry_packet(pkt.payload.data(), pkt.payload.size(), msg) != protocols::FrameError::ok)
      continue;
    if (msg.id == protocols::TelemetryId::escape_decision) got[msg.escape_decision.decision_index] = msg.escape_decision;
  }
  es = entries(v);
  ASSERT_EQ(got.size(), es.size());
  for (const auto& e : es) {
    ASSERT_TRUE(got.count(e.index)) << e.index;
    const auto& g = got.at(e.index);
    EXPECT_EQ(g.command, e.command);
    EXPECT_EQ(g.decision, e.decision);
    EXPECT_EQ(g.first_seq, e.first_seq);
    EXPECT_EQ(g.last_seq, e.last_seq);
    EXPECT_EQ(g.results, e.results);
    EXPECT_EQ(g.time_ms - g.decided_age_ms, static_cast<uint32_t>(e.decided_us / 1000u));
  }
  EXPECT_EQ(v.fc->escape_decisions().stats().overwritten_unsent, 0u);
  std::printf("%s\n", describe(es).c_str());
}

}  // namespace
