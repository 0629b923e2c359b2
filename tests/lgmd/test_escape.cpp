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
constexpr auto kTiesAway = EscapePolicy::algorithm1_ties_away;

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

// hover-push-down seed 5's confirming frame: the object grows in D, U and L
// are both exactly 0. Algorithm 1's order sends the tie to L (a side-step
// that must clear the whole box); away from D is U.
TEST(LgmdEscape, TiesAwayBreaksATieForTheLeastAwayFromTheStrongest) {
  EXPECT_EQ(choose_escape(kAlg1, 0, 46.0f, 0, 1.85f), EscapeCommand::left);
  EXPECT_EQ(choose_escape(kTiesAway, 0, 46.0f, 0, 1.85f), EscapeCommand::up);
  EXPECT_EQ(choose_escape(kTiesAway, 0, 0, 0, 9), EscapeCommand::left);      // R strongest: left (Alg1 too)
  EXPECT_EQ(choose_escape(kTiesAway, 7, 0, 0, 0), EscapeCommand::down);      // U strongest: down, not right
  EXPECT_EQ(choose_escape(kTiesAway, 0, 0, 44, 0), EscapeCommand::right);    // L strongest: right either way
  EXPECT_EQ(choose_escape(kTiesAway, 0, 5, 70, 0), EscapeCommand::right);
}

TEST(LgmdEscape, TiesAwayIsAlgorithm1Otherwise) {
  // No tie for the least: the least excited, as Algorithm 1.
  EXPECT_EQ(choose_escape(kTiesAway, 3, 3, 90, 0.5f), EscapeCommand::right);
  EXPECT_EQ(choose_escape(kTiesAway, 13.4f, 33.6f, 20.7f, 0), EscapeCommand::right);  // not "up" (away from D)
  EXPECT_EQ(choose_escape(kTiesAway, 1, 5, 5, 5), EscapeCommand::up);
  // A tie the away direction is not part of: Algorithm 1's order among the tied.
  EXPECT_EQ(choose_escape(kTiesAway, 5, 9, 0, 0), EscapeCommand::right);
  // The strongest tied: no direction is "away", Algorithm 1's order.
  EXPECT_EQ(choose_escape(kTiesAway, 0, 9, 9, 0), EscapeCommand::right);
  EXPECT_EQ(choose_escape(kTiesAway, 0, 0, 0, 0), EscapeCommand::right);
  EXPECT_EQ(choose_escape(kTiesAway, 2, 2, 9, 9), EscapeCommand::down);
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
