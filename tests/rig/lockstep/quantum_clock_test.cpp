// rig/lockstep/quantum_clock.hpp: quanta over physics steps, a stop brought
// forward by a collision, the grant-ahead rule and when timed events apply.
#include "rig/lockstep/quantum_clock.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using rig::lockstep::QuantumClock;
using rig::lockstep::TimeUs;

QuantumClock clock_of(TimeUs q, TimeUs step, TimeUs end) {
  std::string error;
  auto c = QuantumClock::make(q, step, end, error);
  EXPECT_TRUE(c.has_value()) << error;
  return *c;
}

TEST(QuantumClock, RefusesAQuantumThatIsNotAMultipleOfThePhysicsStep) {
  std::string error;
  EXPECT_FALSE(QuantumClock::make(1500, 1000, 10'000, error));
  EXPECT_NE(error.find("1500 us"), std::string::npos) << error;
  EXPECT_NE(error.find("1000 us"), std::string::npos) << error;
  EXPECT_FALSE(QuantumClock::make(2000, 0, 10'000, error));
  EXPECT_FALSE(QuantumClock::make(0, 1000, 10'000, error));
}

TEST(QuantumClock, QuantaCoverTheRunAndEachCutsIntoItsSteps) {
  QuantumClock c = clock_of(2000, 1000, 7000);
  EXPECT_EQ(c.steps_per_quantum(), 2u);
  std::vector<TimeUs> ends, steps;
  while (c.running()) {
    ends.push_back(c.next_us());
    for (TimeUs k = 0; k < c.steps_per_quantum(); ++k) steps.push_back(c.step_start_us(k));
    c.advance();
  }
  // The last quantum runs past a scenario end inside it, as the loop always has.
  EXPECT_EQ(ends, (std::vector<TimeUs>{2000, 4000, 6000, 8000}));
  EXPECT_EQ(steps, (std::vector<TimeUs>{0, 1000, 2000, 3000, 4000, 5000, 6000, 7000}));
  EXPECT_TRUE(c.reached_end());
}

TEST(QuantumClock, AStopComesForwardButNeverMovesBack) {
  QuantumClock c = clock_of(2000, 1000, 10'000);
  c.advance();  // now 2000
  c.stop_no_later_than(5000);
  EXPECT_EQ(c.stop_us(), 5000u);
  c.stop_no_later_than(9000);
  EXPECT_EQ(c.stop_us(), 5000u);
  c.advance();
  c.advance();  // now 6000
  EXPECT_FALSE(c.running());
  EXPECT_FALSE(c.reached_end());
}

TEST(QuantumClock, GrantAheadOnlyWhenNoFrameFallsInTheFollowingQuantumAndItRuns) {
  QuantumClock c = clock_of(2000, 1000, 10'000);  // now 0, quantum (0, 2000]
  // The following quantum is (2000, 4000].
  EXPECT_TRUE(rig::lockstep::may_grant_ahead(c, true, 4001));
  EXPECT_FALSE(rig::lockstep::may_grant_ahead(c, true, 4000));  // a VSYNC at its very end
  EXPECT_FALSE(rig::lockstep::may_grant_ahead(c, true, 3000));
  EXPECT_FALSE(rig::lockstep::may_grant_ahead(c, false, 99'000));  // not streaming yet
  c.stop_no_later_than(3000);  // the following quantum would pass the stop
  EXPECT_FALSE(rig::lockstep::may_grant_ahead(c, true, 99'000));
}

TEST(QuantumClock, TimedEventsApplyAtTheFirstStepStartingAtOrAfterThem) {
  const std::vector<TimeUs> at = {0, 999, 1000, 1001, 1999};
  std::vector<size_t> applied_at_0, applied_at_1000;
  auto time_of = [&](size_t i) { return at[i]; };
  size_t next = rig::lockstep::apply_due(0, at.size(), 0, time_of, [&](size_t i) { applied_at_0.push_back(i); });
  next = rig::lockstep::apply_due(next, at.size(), 1000, time_of, [&](size_t i) { applied_at_1000.push_back(i); });
  EXPECT_EQ(applied_at_0, (std::vector<size_t>{0}));
  EXPECT_EQ(applied_at_1000, (std::vector<size_t>{1, 2}));
  EXPECT_EQ(next, 3u);  // 1001 and 1999 wait for the step at 2000
}

}  // namespace
