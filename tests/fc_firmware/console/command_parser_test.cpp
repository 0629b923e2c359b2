#include "fc/console/command_parser.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace {

using fc::console::CommandKind;
using fc::console::parse_command;

fc::console::Command parse(const char* s) { return parse_command(s, std::strlen(s)); }

TEST(ConsoleCommands, TheRigsMissionLinesParse) {
  auto c = parse("mission forward 1.20 0.45 12.50");
  ASSERT_EQ(c.kind, CommandKind::mission_forward);
  EXPECT_FLOAT_EQ(c.value[0], 1.2f);
  EXPECT_FLOAT_EQ(c.value[1], 0.45f);
  EXPECT_FLOAT_EQ(c.value[2], 12.5f);
  c = parse("mission hover 1.00");
  ASSERT_EQ(c.kind, CommandKind::mission_hover);
  EXPECT_FLOAT_EQ(c.value[0], 1.0f);
  c = parse("waypoint -2.50 0.75 0.00");
  ASSERT_EQ(c.kind, CommandKind::waypoint);
  EXPECT_FLOAT_EQ(c.value[0], -2.5f);
  EXPECT_FLOAT_EQ(c.value[1], 0.75f);
  EXPECT_EQ(parse("avoid off").kind, CommandKind::avoid);
  EXPECT_FALSE(parse("avoid off").on);
  EXPECT_TRUE(parse("  avoid   on ").on);
  EXPECT_EQ(parse("arm").kind, CommandKind::arm);
  EXPECT_EQ(parse("").kind, CommandKind::empty);
}

TEST(ConsoleCommands, MistakesAreNamed) {
  EXPECT_STREQ(parse("fly").error, "unknown command (arm, avoid, mission, waypoint, param)");
  EXPECT_STREQ(parse("mission hover").error, "usage: mission hover ALT_M");
  EXPECT_STREQ(parse("mission hover 1.0 2.0").error, "usage: mission hover ALT_M");
  EXPECT_STREQ(parse("mission hover 1x").error, "usage: mission hover ALT_M");
  EXPECT_STREQ(parse("mission orbit 1").error, "unknown mission kind (hover, forward, waypoints)");
  EXPECT_STREQ(parse("avoid maybe").error, "usage: avoid on|off");
  EXPECT_STREQ(parse("arm now").error, "arm takes no arguments");
  EXPECT_EQ(parse("waypoint 1 2").kind, CommandKind::invalid);
}

TEST(ConsoleCommands, ParamCommandsParse) {
  EXPECT_EQ(parse("param list").kind, CommandKind::param_list);
  auto c = parse("param get vel_kp");
  ASSERT_EQ(c.kind, CommandKind::param_get);
  EXPECT_EQ(std::string(c.name, c.name_len), "vel_kp");
  c = parse("  param set  escape_vel_kp  -2.25 ");
  ASSERT_EQ(c.kind, CommandKind::param_set);
  EXPECT_EQ(std::string(c.name, c.name_len), "escape_vel_kp");
  EXPECT_FLOAT_EQ(c.value[0], -2.25f);
  for (const char* bad : {"param", "param list all", "param get", "param get a b", "param set vel_kp",
                          "param set vel_kp 1 2", "param put vel_kp 1"}) {
    c = parse(bad);
    EXPECT_EQ(c.kind, CommandKind::invalid) << bad;
    EXPECT_NE(std::string(c.error).find("usage: param"), std::string::npos) << bad << ": " << c.error;
  }
}

TEST(ConsoleCommands, ParamSetTakesExponentsAndNamesABadValue) {
  auto c = parse("param set vel_kp 2.5E-1");
  ASSERT_EQ(c.kind, CommandKind::param_set);
  EXPECT_EQ(c.value[0], 0.25f);
  EXPECT_EQ(parse("param set vel_kp 1e3").value[0], 1000.0f);
  EXPECT_EQ(parse("mission hover 1.2e0").value[0], 1.2f);
  struct Case {
    const char* line;
    const char* says;
    const char* word;
  } cases[] = {
      {"param set vel_kp nan", "not a decimal number", "nan"},
      {"param set vel_kp inf", "not a decimal number", "inf"},
      {"param set vel_kp 0x10", "not a decimal number", "0x10"},
      {"param set vel_kp 1.5abc", "not a decimal number", "1.5abc"},
      {"param set vel_kp 1e39", "beyond the float range", "1e39"},
      {"param set vel_kp -1e-40", "too small for a float", "-1e-40"},
  };
  for (const auto& k : cases) {
    c = parse(k.line);
    ASSERT_EQ(c.kind, CommandKind::invalid) << k.line;
    EXPECT_NE(std::string(c.error).find(k.says), std::string::npos) << k.line << ": " << c.error;
    EXPECT_EQ(std::string(c.arg, c.arg_len), k.word) << k.line;
  }
}

}  // namespace
