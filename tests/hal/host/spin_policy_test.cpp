// SpinPolicy: when to spin before blocking (hal/host/spin_policy.hpp).
#include "hal/host/spin_policy.hpp"

#include <gtest/gtest.h>

namespace {

using hal::host::SpinPolicy;

// Spins until budget_ns() says stop; returns how many spins it granted.
int spins_until_stop(SpinPolicy& policy, bool caught, uint64_t spent_ns) {
  int spins = 0;
  while (policy.budget_ns() > 0 && spins < 1000) {
    policy.record(caught, spent_ns);
    ++spins;
  }
  return spins;
}

TEST(SpinPolicy, KeepsSpinningWhileRepliesComeWithinTheBudget) {
  SpinPolicy policy;
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(policy.budget_ns(), SpinPolicy::kReplySpinNs) << "wait " << i;
    policy.record(true, SpinPolicy::kReplySpinNs / 3);
  }
}

TEST(SpinPolicy, StopsAfterMaxMissesWhenRepliesDoNotCome) {
  SpinPolicy policy;
  EXPECT_EQ(spins_until_stop(policy, false, SpinPolicy::kReplySpinNs), SpinPolicy::kMaxMisses);
}

// On a loaded machine the spin's yield lets a CPU-bound process run a whole
// slice, after which the reply is there: caught, but late. Such catches must
// stop the spinning just as misses do, or every wait costs a time slice.
TEST(SpinPolicy, ALateCatchCountsAsAMiss) {
  SpinPolicy policy;
  EXPECT_EQ(spins_until_stop(policy, true, 3'000'000), SpinPolicy::kMaxMisses);
}

TEST(SpinPolicy, ACatchAtTheLateBoundStillPays) {
  SpinPolicy policy;
  for (int i = 0; i < 100; ++i) {
    ASSERT_GT(policy.budget_ns(), 0u);
    policy.record(true, SpinPolicy::kLateAfterNs);
  }
}

TEST(SpinPolicy, SpinsAgainOnEveryRetryAfterthWait) {
  SpinPolicy policy;
  spins_until_stop(policy, false, 0);
  int blocked = 1;  // the budget_ns() == 0 that ended spins_until_stop
  while (policy.budget_ns() == 0) ++blocked;
  EXPECT_EQ(blocked + 1, SpinPolicy::kRetryAfter);  // the last of the kRetryAfter waits spins
  // That one try missing stops the spinning again at once.
  policy.record(false, SpinPolicy::kReplySpinNs);
  EXPECT_EQ(policy.budget_ns(), 0u);
}

}  // namespace
