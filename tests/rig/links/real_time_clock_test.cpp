// Pass-through timing from a caller's wall clock (a counter here, never sleeps).
#include <gtest/gtest.h>

#include <stdexcept>

#include "rig/links/real_time_clock.hpp"

namespace rig::links {
namespace {

TEST(RealTimeClock, SimulatedTimeRunsAtTheSpeedFactorFromTheOrigin) {
  TimeNs wall = 1'000'000;
  const RealTimeClock clock([&] { return wall; }, 2.0, 500);
  EXPECT_EQ(clock.now_sim_ns(), 500u);
  wall += 1'000;
  EXPECT_EQ(clock.now_sim_ns(), 2'500u);
  EXPECT_EQ(clock.wall_ns_at(2'500), 1'001'000u);
  EXPECT_EQ(clock.wall_ns_at(0), 1'000'000u);
}

TEST(RealTimeClock, RejectsASpeedFactorOutOfRange) {
  EXPECT_THROW(RealTimeClock([] { return TimeNs{0}; }, 0.0), std::invalid_argument);
  EXPECT_THROW(RealTimeClock([] { return TimeNs{0}; }, -1.0), std::invalid_argument);
  EXPECT_THROW(RealTimeClock(nullptr, 1.0), std::invalid_argument);
}

TEST(RealTimeLink, StampsWritesWithTheClockAndDeliversWhatIsDueNow) {
  TimeNs wall = 0;
  const RealTimeClock clock([&] { return wall; }, 1.0);
  Link link(LinkConfig{});
  RealTimeLink relay(link, clock);
  wall = 10'000'000;
  const WriteRecord& w = relay.send(Direction::a_to_b, std::vector<uint8_t>{7, 8});
  EXPECT_EQ(w.sent_ns, 10'000'000u);
  ASSERT_TRUE(relay.wake_wall_ns(Direction::a_to_b));
  EXPECT_EQ(*relay.wake_wall_ns(Direction::a_to_b), 10'086'806u);
  wall = 10'100'000;
  const std::vector<Delivery> due = relay.take_due(Direction::a_to_b);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].value, 7);
  EXPECT_FALSE(relay.wake_wall_ns(Direction::b_to_a));
}

}  // namespace
}  // namespace rig::links
