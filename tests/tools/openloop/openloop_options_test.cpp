#include "tools/openloop/openloop_options.hpp"

#include <gtest/gtest.h>

namespace tools::openloop {
namespace {

bool parse(std::vector<const char*> args, OpenloopOptions& o, std::string& error) {
  args.insert(args.begin(), "lgmd-openloop");
  return parse_openloop_options(static_cast<int>(args.size()), args.data(), o, error);
}

TEST(OpenloopOptions, FullCommandLine) {
  OpenloopOptions o;
  std::string e;
  ASSERT_TRUE(parse({"v.avi", "--csv", "o.csv", "--size", "99x72", "--params", "p.yaml", "--plot",
                     "o.png", "--loop", "3"},
                    o, e))
      << e;
  EXPECT_EQ(o.video, "v.avi");
  EXPECT_EQ(o.csv_path, "o.csv");
  EXPECT_EQ(o.params_path, "p.yaml");
  EXPECT_EQ(o.plot_path, "o.png");
  EXPECT_EQ(o.loops, 3u);
  EXPECT_EQ(o.width, 99);
  EXPECT_EQ(o.height, 72);
}

TEST(OpenloopOptions, ErrorsNameTheArgument) {
  OpenloopOptions o;
  std::string e;
  EXPECT_FALSE(parse({"v.avi"}, o, e));
  EXPECT_NE(e.find("--csv"), std::string::npos);
  EXPECT_FALSE(parse({"--csv", "o.csv"}, o, e));
  EXPECT_NE(e.find("VIDEO"), std::string::npos);
  EXPECT_FALSE(parse({"v.avi", "--csv", "o.csv", "--loop", "0"}, o, e));
  EXPECT_NE(e.find("--loop 0"), std::string::npos);
  EXPECT_FALSE(parse({"v.avi", "--csv", "o.csv", "--size", "320x240"}, o, e));
  EXPECT_NE(e.find("--size 320x240"), std::string::npos);
  EXPECT_FALSE(parse({"v.avi", "--csv", "o.csv", "--frobnicate"}, o, e));
  EXPECT_NE(e.find("--frobnicate"), std::string::npos);
  EXPECT_FALSE(parse({"v.avi", "w.avi", "--csv", "o.csv"}, o, e));
  EXPECT_NE(e.find("w.avi"), std::string::npos);
  EXPECT_FALSE(parse({"v.avi", "--csv"}, o, e));
  EXPECT_NE(e.find("needs a value"), std::string::npos);
}

TEST(OpenloopOptions, FirmwareIsHostBoardOrAHostBuild) {
  OpenloopOptions o;
  std::string e;
  ASSERT_TRUE(parse({"v.avi", "--csv", "o.csv"}, o, e)) << e;
  EXPECT_EQ(o.firmware_kind, OpenloopOptions::FirmwareKind::host);
  EXPECT_EQ(o.firmware, "");
  EXPECT_EQ(o.board_image, "build-arm/bin/lgmd-detector.elf");
  ASSERT_TRUE(parse({"v.avi", "--csv", "o.csv", "--firmware", "board"}, o, e)) << e;
  EXPECT_EQ(o.firmware_kind, OpenloopOptions::FirmwareKind::board);
  EXPECT_EQ(o.board_image, "build-arm/bin/lgmd-detector.elf");
  ASSERT_TRUE(parse({"v.avi", "--csv", "o.csv", "--firmware", "board", "--board-image", "x/det.elf"}, o, e)) << e;
  EXPECT_EQ(o.board_image, "x/det.elf");
  ASSERT_TRUE(parse({"v.avi", "--csv", "o.csv", "--firmware", "host"}, o, e)) << e;
  EXPECT_EQ(o.firmware_kind, OpenloopOptions::FirmwareKind::host);
  EXPECT_EQ(o.firmware, "");
  ASSERT_TRUE(parse({"v.avi", "--csv", "o.csv", "--firmware", "./my-detector"}, o, e)) << e;
  EXPECT_EQ(o.firmware_kind, OpenloopOptions::FirmwareKind::host);
  EXPECT_EQ(o.firmware, "./my-detector");
}

TEST(OpenloopOptions, BoardImageWithoutABoardIsRefused) {
  OpenloopOptions o;
  std::string e;
  EXPECT_FALSE(parse({"v.avi", "--csv", "o.csv", "--board-image", "x/det.elf"}, o, e));
  EXPECT_NE(e.find("--board-image x/det.elf needs --firmware board"), std::string::npos) << e;
  EXPECT_FALSE(parse({"v.avi", "--csv", "o.csv", "--firmware", ""}, o, e));
  EXPECT_NE(e.find("--firmware needs"), std::string::npos) << e;
}

}  // namespace
}  // namespace tools::openloop
