// Seed Algorithm 1 (and the "opposite of strongest" policy).
#include <gtest/gtest.h>

#include <string_view>
#include <type_traits>

#include "lgmd/model.hpp"

namespace {

using lgmd::choose_escape;
using lgmd::EscapeCommand;
using lgmd::EscapePolicy;
constexpr auto kAlg1 = EscapePolicy::algorithm1_least;
constexpr auto kOpp = EscapePolicy::opposite_of_strongest;

TEST(LgmdEscape, Algorithm1FliesTowardTheLeastExcited) {
  EXPECT_EQ(choose_escape(kAlg1, 1, 5, 5, 5), EscapeCommand::up);
  EXPECT_EQ(choose_escape(kAlg1, 5, 1, 5, 5), EscapeCommand::down);
  EXPECT_EQ(choose_escape(kAlg1, 5, 5, 1, 5), EscapeCommand::left);
  EXPECT_EQ(choose_escape(kAlg1, 5, 5, 5, 1), EscapeCommand::right);
  // An object on the left: L strongest, R least -> shift right.
  EXPECT_EQ(choose_escape(kAlg1, 3, 3, 90, 0.5f), EscapeCommand::right);
}

TEST(LgmdEscape, Algorithm1TiesGoToTheLaterOne) {
  EXPECT_EQ(choose_escape(kAlg1, 0, 0, 0, 0), EscapeCommand::right);
  EXPECT_EQ(choose_escape(kAlg1, 2, 2, 9, 9), EscapeCommand::down);
  EXPECT_EQ(choose_escape(kAlg1, 2, 9, 2, 9), EscapeCommand::left);
  EXPECT_EQ(choose_escape(kAlg1, 0, 0, 0, 7), EscapeCommand::left);  // left object absent, right object
}

TEST(LgmdEscape, OppositeOfStrongest) {
  EXPECT_EQ(choose_escape(kOpp, 9, 1, 1, 1), EscapeCommand::down);
  EXPECT_EQ(choose_escape(kOpp, 1, 9, 1, 1), EscapeCommand::up);
  EXPECT_EQ(choose_escape(kOpp, 1, 1, 9, 1), EscapeCommand::right);
  EXPECT_EQ(choose_escape(kOpp, 1, 1, 1, 9), EscapeCommand::left);
  EXPECT_EQ(choose_escape(kOpp, 4, 4, 4, 4), EscapeCommand::down);  // ties: the earlier (U)
}

TEST(LgmdEscape, TheModelFliesTheProtocolsCommandType) {
  static_assert(std::is_same_v<lgmd::EscapeCommand, protocols::EscapeCommand>);
  static_assert(std::string_view(lgmd::to_string(EscapeCommand::right)) == "right");
}

}  // namespace
