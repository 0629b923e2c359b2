// rig/lockstep/grant_ledger.hpp: grant sequences, grant-ahead and its
// collection, the checks on each Done, and wall deadlines on a hand clock.
#include "rig/lockstep/grant_ledger.hpp"

#include <gtest/gtest.h>

namespace {

namespace ls = protocols::lockstep;
using rig::lockstep::Deadline;
using rig::lockstep::GrantLedger;

ls::Done done_for(uint32_t seq, uint8_t flags = 0) {
  ls::Done d;
  d.sequence = seq;
  d.flags = flags;
  return d;
}

TEST(GrantLedger, SequencesCountFromOneAndEachDoneClosesItsGrant) {
  GrantLedger g;
  std::string error;
  EXPECT_EQ(g.grant(2000, error), 1u);
  EXPECT_TRUE(g.awaiting_done());
  EXPECT_TRUE(g.done(done_for(1), error)) << error;
  EXPECT_FALSE(g.awaiting_done());
  EXPECT_EQ(g.grant(4000, error), 2u);
  EXPECT_EQ(g.granted_to_us(), 4000u);
  EXPECT_TRUE(g.done(done_for(2), error)) << error;
  EXPECT_EQ(g.state(), GrantLedger::State::idle);
}

TEST(GrantLedger, RefusesASecondGrantWhileOneIsOpenAndTimeGoingBack) {
  GrantLedger g;
  std::string error;
  ASSERT_EQ(g.grant(2000, error), 1u);
  EXPECT_EQ(g.grant(4000, error), 0u);
  EXPECT_NE(error.find("grant #1 (to 2000 us) is still open"), std::string::npos) << error;
  ASSERT_TRUE(g.done(done_for(1), error));
  EXPECT_EQ(g.grant(2000, error), 0u);
  EXPECT_NE(error.find("does not move past"), std::string::npos) << error;
}

TEST(GrantLedger, ADoneOfAnotherSequenceOrOneThatOverflowedIsAProtocolError) {
  GrantLedger g;
  std::string error;
  ASSERT_EQ(g.grant(2000, error), 1u);
  EXPECT_FALSE(g.done(done_for(7), error));
  EXPECT_EQ(error, "answered grant #1 with Done #7");
  EXPECT_FALSE(g.done(done_for(1, ls::kDonePwmOverflow), error));
  EXPECT_NE(error.find("than a Done carries"), std::string::npos) << error;
  EXPECT_TRUE(g.awaiting_done());  // still open: neither closed it
  GrantLedger idle;
  EXPECT_FALSE(idle.done(done_for(1), error));
  EXPECT_NE(error.find("no grant open"), std::string::npos) << error;
}

TEST(GrantLedger, AGrantAheadIsCollectedForExactlyItsQuantum) {
  GrantLedger g;
  std::string error;
  ASSERT_EQ(g.grant(2000, error), 1u);
  ASSERT_TRUE(g.done(done_for(1), error));
  ASSERT_EQ(g.grant_ahead(4000, error), 2u);
  EXPECT_EQ(g.state(), GrantLedger::State::granted_ahead);
  EXPECT_EQ(g.grant_ahead(6000, error), 0u);
  EXPECT_NE(error.find("granted ahead twice (to 4000 and 6000 us)"), std::string::npos) << error;
  EXPECT_TRUE(g.collect_ahead(4000, error)) << error;
  EXPECT_EQ(g.state(), GrantLedger::State::granted);
  EXPECT_TRUE(g.done(done_for(2), error)) << error;
  EXPECT_EQ(g.state(), GrantLedger::State::idle);
}

TEST(GrantLedger, ADoneBeforeItsGrantAheadIsCollectedLeavesItToCollect) {
  GrantLedger g;
  std::string error;
  ASSERT_EQ(g.grant_ahead(2000, error), 1u);
  ASSERT_TRUE(g.done(done_for(1), error));
  EXPECT_EQ(g.state(), GrantLedger::State::granted_ahead);
  EXPECT_TRUE(g.collect_ahead(2000, error));
  EXPECT_EQ(g.state(), GrantLedger::State::idle);
  EXPECT_EQ(g.grant(4000, error), 2u);
}

TEST(GrantLedger, CollectingAheadForAnotherQuantumIsNamed) {
  GrantLedger g;
  std::string error;
  ASSERT_EQ(g.grant_ahead(4000, error), 1u);
  EXPECT_FALSE(g.collect_ahead(2000, error));
  EXPECT_EQ(error, "was granted ahead to 4000 us but run to 2000 us");
  GrantLedger none;
  EXPECT_FALSE(none.collect_ahead(2000, error));
}

TEST(Deadline, ExpiresAtItsTimeAndSaysWhatIsLeft) {
  const Deadline d(1000, 5000);
  EXPECT_FALSE(d.expired(1000));
  EXPECT_EQ(d.remaining_ms(1000), 5000);
  EXPECT_EQ(d.remaining_ms(5999), 1);
  EXPECT_TRUE(d.expired(6000));
  EXPECT_EQ(d.remaining_ms(6000), 0);
  EXPECT_EQ(d.remaining_ms(9000), 0);
}

}  // namespace
