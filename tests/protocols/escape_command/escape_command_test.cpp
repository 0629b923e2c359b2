// protocols/escape_command.hpp: the wire values, the name table both ways,
// and the body-frame direction of each command (Algorithm 1).
#include "protocols/escape_command.hpp"

#include <gtest/gtest.h>

#include <string_view>

namespace {

using protocols::EscapeCommand;

constexpr EscapeCommand kAll[] = {EscapeCommand::none, EscapeCommand::up, EscapeCommand::down,
                                  EscapeCommand::left, EscapeCommand::right};

TEST(EscapeCommand, WireValuesAreTheDetectorLinks) {
  EXPECT_EQ(static_cast<int>(EscapeCommand::none), 0);
  EXPECT_EQ(static_cast<int>(EscapeCommand::up), 1);
  EXPECT_EQ(static_cast<int>(EscapeCommand::down), 2);
  EXPECT_EQ(static_cast<int>(EscapeCommand::left), 3);
  EXPECT_EQ(static_cast<int>(EscapeCommand::right), 4);
  EXPECT_FALSE(protocols::is_valid(static_cast<EscapeCommand>(5)));
}

TEST(EscapeCommand, NamesRoundTripAndUnknownNamesAreRefused) {
  for (const EscapeCommand c : kAll) {
    EscapeCommand back = c == EscapeCommand::none ? EscapeCommand::up : EscapeCommand::none;
    ASSERT_TRUE(protocols::escape_command_from_string(protocols::to_string(c), back)) << protocols::to_string(c);
    EXPECT_EQ(back, c);
  }
  static_assert(std::string_view(protocols::to_string(EscapeCommand::right)) == "right");
  EscapeCommand out = EscapeCommand::up;
  EXPECT_FALSE(protocols::escape_command_from_string("Up", out));
  EXPECT_FALSE(protocols::escape_command_from_string("", out));
  EXPECT_EQ(out, EscapeCommand::up);  // untouched on refusal
}

TEST(EscapeCommand, BodyDirectionsFollowAlgorithm1) {
  // Body frame x forward, y left, z up.
  static_assert(protocols::body_direction(EscapeCommand::up).z == 1);
  EXPECT_EQ(protocols::body_direction(EscapeCommand::up).y, 0);
  EXPECT_EQ(protocols::body_direction(EscapeCommand::down).z, -1);
  EXPECT_EQ(protocols::body_direction(EscapeCommand::down).y, 0);
  EXPECT_EQ(protocols::body_direction(EscapeCommand::left).y, 1);
  EXPECT_EQ(protocols::body_direction(EscapeCommand::left).z, 0);
  EXPECT_EQ(protocols::body_direction(EscapeCommand::right).y, -1);
  EXPECT_EQ(protocols::body_direction(EscapeCommand::right).z, 0);
  EXPECT_EQ(protocols::body_direction(EscapeCommand::none).y, 0);
  EXPECT_EQ(protocols::body_direction(EscapeCommand::none).z, 0);
}

}  // namespace
