// The scenario loader: a good file reads back field by field; every kind of
// mistake is reported with the file, the line and the field path.
#include "rig/scenario/load.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "detector/flight_params.hpp"

namespace fs = std::filesystem;
using rig::scenario::Diagnostics;
using rig::scenario::load_scenario;

namespace {

class ScenarioLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("scenario_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "vehicles");
    std::ofstream(dir_ / "vehicles" / "quad330.yaml") << "mass_kg: 1.0\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write_path() const { return (dir_ / "s.yaml").string(); }
  std::string write(const std::string& text) {
    const fs::path p = dir_ / "s.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::optional<rig::scenario::Scenario> load(const std::string& text, Diagnostics& diag) {
    return load_scenario(write(text), dir_.string(), diag);
  }
  fs::path dir_;
};

const char* kGood = R"(name: left-box
description: a box to the left of the route
seed: 7
duration_s: 12.5
vehicle: quad330
arena: {size_m: [10, 6, 3], floor_texture: noise, wall_texture: stripes}
obstacles:
  - {name: pole, shape: cylinder, center_m: [3, 0.5, 1.5], size_m: [0.2, 0.2, 3]}
intruders:
  - name: ball
    size_m: [0.3, 0.3, 0.3]
    path:
      - {t_s: 0, position_m: [3, 2, 1]}
      - {t_s: 4, position_m: [0.5, 0, 1]}
mission: {kind: forward, altitude_m: 1.2, forward_speed_mps: 0.5, forward_start_s: 3}
camera: {width_px: 99, height_px: 72, horizontal_fov_deg: 70}
links:
  detector_fc:
    baud: 57600
    faults: {bit_error_rate: 1e-5, silent_windows: [{from_s: 2, to_s: 3}],
             stall_windows: [{from_s: 5, to_s: 5.5}], burst_rate: 0.001, burst_length_bytes: 4,
             jitter_max_s: 0.002, baud_mismatch_pct: -2.5}
lgmd: {avoidance: false}
pass: {collision: required, min_clearance_m: 0.05, escape_allowed: [right, up]}
)";

TEST_F(ScenarioLoad, GoodFileReadsBackEveryField) {
  Diagnostics diag;
  auto s = load(kGood, diag);
  ASSERT_TRUE(s.has_value()) << diag.joined();
  EXPECT_EQ(s->name, "left-box");
  EXPECT_EQ(s->seed, 7u);
  EXPECT_DOUBLE_EQ(s->duration_s, 12.5);
  EXPECT_EQ(s->vehicle_file, (dir_ / "vehicles" / "quad330.yaml").string());
  EXPECT_EQ(s->arena.wall_texture, "stripes");
  ASSERT_EQ(s->obstacles.size(), 1u);
  EXPECT_EQ(s->obstacles[0].shape, rig::scenario::ObstacleShape::cylinder);
  EXPECT_DOUBLE_EQ(s->obstacles[0].center_m[1], 0.5);
  ASSERT_EQ(s->intruders.size(), 1u);
  ASSERT_EQ(s->intruders[0].path.size(), 2u);
  EXPECT_DOUBLE_EQ(s->intruders[0].path[1].t_s, 4.0);
  EXPECT_EQ(s->mission.kind, rig::scenario::MissionKind::forward);
  EXPECT_DOUBLE_EQ(s->mission.forward_speed_mps, 0.5);
  EXPECT_EQ(s->camera.width_px, 99);
  EXPECT_DOUBLE_EQ(s->camera.horizontal_fov_deg, 70.0);
  EXPECT_EQ(s->detector_link.baud, 57600u);
  EXPECT_DOUBLE_EQ(s->detector_link.faults.bit_error_rate, 1e-5);
  ASSERT_EQ(s->detector_link.faults.silent_windows_s.size(), 1u);
  ASSERT_EQ(s->detector_link.faults.stall_windows_s.size(), 1u);
  EXPECT_DOUBLE_EQ(s->detector_link.faults.stall_windows_s[0][1], 5.5);
  EXPECT_DOUBLE_EQ(s->detector_link.faults.burst_rate, 0.001);
  EXPECT_EQ(s->detector_link.faults.burst_length_bytes, 4u);
  EXPECT_DOUBLE_EQ(s->detector_link.faults.jitter_max_s, 0.002);
  EXPECT_DOUBLE_EQ(s->detector_link.faults.baud_mismatch_pct, -2.5);
  EXPECT_FALSE(s->lgmd.avoidance);
  EXPECT_EQ(s->pass.collision, rig::scenario::CollisionRule::required);
  EXPECT_EQ(s->pass.escape_allowed, (std::vector<protocols::EscapeCommand>{protocols::EscapeCommand::right, protocols::EscapeCommand::up}));
}

TEST_F(ScenarioLoad, LinkFaultOutOfRangeAndBackwardStallAreNamed) {
  Diagnostics diag;
  auto s = load(
      "name: x\nduration_s: 5\nmission: {kind: hover}\n"
      "links:\n  detector_fc:\n    faults:\n      baud_mismatch_pct: 30\n"
      "      stall_windows: [{from_s: 3, to_s: 2}]\n",
      diag);
  EXPECT_FALSE(s.has_value());
  ASSERT_EQ(diag.errors.size(), 2u) << diag.joined();
  EXPECT_NE(diag.joined().find("baud_mismatch_pct"), std::string::npos) << diag.joined();
  EXPECT_NE(diag.joined().find("stall_windows"), std::string::npos) << diag.joined();
}

TEST_F(ScenarioLoad, UnknownFieldIsNamedWithItsLine) {
  Diagnostics diag;
  auto s = load("name: x\nduration_s: 5\nduraton_s: 6\nmission: {kind: hover}\n", diag);
  EXPECT_FALSE(s.has_value());
  ASSERT_EQ(diag.errors.size(), 1u) << diag.joined();
  EXPECT_NE(diag.errors[0].find("s.yaml:3: duraton_s: unknown field"), std::string::npos)
      << diag.errors[0];
}

TEST_F(ScenarioLoad, OutOfRangeNestedFieldIsNamedWithPathAndLine) {
  Diagnostics diag;
  auto s = load(
      "name: x\nduration_s: 5\nmission: {kind: hover}\nobstacles:\n"
      "  - {center_m: [1, 0, 1], size_m: [0.2, 0.2, 0.2]}\n"
      "  - {center_m: [1, 0, 1], size_m: [0.2, -1, 0.2]}\n",
      diag);
  EXPECT_FALSE(s.has_value());
  ASSERT_EQ(diag.errors.size(), 1u) << diag.joined();
  EXPECT_NE(diag.errors[0].find(":6: obstacles[1].size_m: component 1 (y) = -1 is outside"),
            std::string::npos)
      << diag.errors[0];
}

TEST_F(ScenarioLoad, EveryMistakeIsReportedAtOnce) {
  Diagnostics diag;
  auto s = load("duration_s: fast\nmission: {kind: orbit}\ncamera: {fps: 0}\n", diag);
  EXPECT_FALSE(s.has_value());
  const std::string all = diag.joined();
  EXPECT_NE(all.find("name: missing"), std::string::npos) << all;
  EXPECT_NE(all.find(":1: duration_s: expected a number, got 'fast'"), std::string::npos) << all;
  EXPECT_NE(all.find(":2: mission.kind: 'orbit' is not one of: hover, forward, waypoints"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find(":3: camera.fps: 0 is outside"), std::string::npos) << all;
}

TEST_F(ScenarioLoad, SyntaxErrorGivesTheLine) {
  Diagnostics diag;
  auto s = load("name: x\nmission: {kind: hover\nduration_s: 3\n", diag);
  EXPECT_FALSE(s.has_value());
  ASSERT_FALSE(diag.errors.empty());
  EXPECT_NE(diag.errors[0].find("YAML syntax"), std::string::npos) << diag.errors[0];
}

TEST_F(ScenarioLoad, MissingFileAndMissingVehicleAreErrors) {
  Diagnostics diag;
  EXPECT_FALSE(load_scenario((dir_ / "nope.yaml").string(), dir_.string(), diag).has_value());
  EXPECT_NE(diag.joined().find("nope.yaml: cannot open"), std::string::npos);

  Diagnostics diag2;
  EXPECT_FALSE(load("name: x\nduration_s: 2\nvehicle: quad999\nmission: {kind: hover}\n", diag2)
                   .has_value());
  EXPECT_NE(diag2.joined().find("vehicle: no vehicle file at"), std::string::npos)
      << diag2.joined();
}

TEST_F(ScenarioLoad, AFolderIsNotAScenario) {
  Diagnostics diag;
  EXPECT_FALSE(load_scenario(dir_.string(), dir_.string(), diag).has_value());
  EXPECT_NE(diag.joined().find("is a folder, not a YAML file"), std::string::npos)
      << diag.joined();
}

TEST_F(ScenarioLoad, CrossFieldChecks) {
  Diagnostics diag;
  auto s = load(
      "name: x\nduration_s: 2\narena: {size_m: [4, 4, 2]}\n"
      "mission: {kind: hover, altitude_m: 2.5}\n"
      "obstacles: [{name: far, center_m: [9, 0, 1], size_m: [1, 1, 1]}]\n"
      "intruders: [{size_m: [1,1,1], path: [{t_s: 2, position_m: [0,0,1]}, "
      "{t_s: 1, position_m: [0,0,1]}]}]\n",
      diag);
  EXPECT_FALSE(s.has_value());
  const std::string all = diag.joined();
  EXPECT_NE(all.find("altitude_m is above the arena ceiling"), std::string::npos) << all;
  EXPECT_NE(all.find("far: center_m lies outside the arena"), std::string::npos) << all;
  EXPECT_NE(all.find("intruders[0].path[1].t_s: times along a path must increase"),
            std::string::npos)
      << all;
}

constexpr const char* kMinimal = "duration_s: 2\nmission: {kind: hover}\n";

// The name is the output folder out/NAME: it may not climb out of out/ or be empty.
TEST_F(ScenarioLoad, ANameThatIsNotOneFolderNameIsRefused) {
  for (const char* bad : {"\"../../x\"", "\"\"", "a/b", "..", ".hidden", "\"x\\u0000y\""}) {
    Diagnostics diag;
    EXPECT_FALSE(load(std::string("name: ") + bad + "\n" + kMinimal, diag).has_value()) << bad;
    EXPECT_NE(diag.joined().find("s.yaml:1: name: must be 1 to 64 letters"), std::string::npos)
        << bad << ": " << diag.joined();
  }
  Diagnostics ok;
  EXPECT_TRUE(load(std::string("name: hover_2.b-c\n") + kMinimal, ok).has_value()) << ok.joined();
}

TEST_F(ScenarioLoad, DuplicateKeysAreErrorsWithTheirLine) {
  Diagnostics diag;
  EXPECT_FALSE(load(std::string("name: x\n") + kMinimal + "duration_s: 9\n", diag).has_value());
  EXPECT_NE(diag.joined().find("s.yaml:4: key 'duration_s': given twice"), std::string::npos) << diag.joined();
  Diagnostics nested;
  EXPECT_FALSE(load("name: x\nduration_s: 2\nmission: {kind: hover, kind: forward}\n", nested).has_value());
  EXPECT_NE(nested.joined().find("s.yaml:3: key 'kind': given twice"), std::string::npos) << nested.joined();
}

TEST_F(ScenarioLoad, DeepNestingIsAClearError) {
  Diagnostics diag;
  EXPECT_FALSE(load("name: x\n" + std::string(kMinimal) + "description: " + std::string(200000, '[') +
                        std::string(200000, ']') + "\n",
                    diag)
                   .has_value());
  EXPECT_NE(diag.joined().find("s.yaml:4: nested deeper than 32 levels"), std::string::npos) << diag.joined();
  Diagnostics block;
  std::string dashes;
  for (int i = 0; i < 5000; ++i) dashes += "- ";
  EXPECT_FALSE(load("name: x\n" + std::string(kMinimal) + "obstacles:\n  " + dashes + "x\n", block).has_value());
  EXPECT_NE(block.joined().find("s.yaml:5: nested deeper"), std::string::npos) << block.joined();
}

TEST_F(ScenarioLoad, SizeAndCountLimitsAreClearErrors) {
  std::string many = "name: x\n" + std::string(kMinimal) + "obstacles:\n";
  for (int i = 0; i < 257; ++i) many += "  - {center_m: [1, 0, 1], size_m: [0.1, 0.1, 0.1]}\n";
  Diagnostics diag;
  EXPECT_FALSE(load(many, diag).has_value());
  EXPECT_NE(diag.joined().find("obstacles: 257 items, more than the 256"), std::string::npos) << diag.joined();

  std::string path = "name: x\n" + std::string(kMinimal) + "intruders:\n  - size_m: [0.1, 0.1, 0.1]\n    path:\n";
  for (int i = 0; i < 1001; ++i) path += "      - {t_s: " + std::to_string(i) + ", position_m: [1, 0, 1]}\n";
  Diagnostics diag2;
  EXPECT_FALSE(load(path, diag2).has_value());
  EXPECT_NE(diag2.joined().find("intruders[0].path: 1001 items, more than the 1000"), std::string::npos)
      << diag2.joined();

  std::string big = "name: x\n" + std::string(kMinimal) + "description: \"" + std::string(2 * 1024 * 1024, 'a') + "\"\n";
  Diagnostics diag3;
  EXPECT_FALSE(load(big, diag3).has_value());
  EXPECT_NE(diag3.joined().find("more than the 1048576 this file may have"), std::string::npos) << diag3.joined();

  Diagnostics diag4;
  EXPECT_FALSE(load_scenario("/dev/zero", dir_.string(), diag4).has_value());
  EXPECT_NE(diag4.joined().find("/dev/zero: is not a regular file"), std::string::npos) << diag4.joined();
}

TEST_F(ScenarioLoad, EveryNonFiniteComponentIsNamed) {
  Diagnostics diag;
  EXPECT_FALSE(load("name: x\nduration_s: 2\nmission: {kind: hover, start_m: [.nan, 0, .inf]}\n", diag).has_value());
  const std::string all = diag.joined();
  EXPECT_NE(all.find("mission.start_m: component 0 (x) = .nan is not a finite number"), std::string::npos) << all;
  EXPECT_NE(all.find("mission.start_m: component 2 (z) = .inf is not a finite number"), std::string::npos) << all;
  EXPECT_EQ(all.find("component 1"), std::string::npos) << all;
}

// The scenario's seed takes every value --seed does: 0 to 2^64-1.
TEST_F(ScenarioLoad, SeedTakesTheWholeRangeOfTheCommandLine) {
  Diagnostics diag;
  auto s = load(std::string("name: x\nseed: 18446744073709551615\n") + kMinimal, diag);
  ASSERT_TRUE(s.has_value()) << diag.joined();
  EXPECT_EQ(s->seed, 18446744073709551615ull);
  for (const char* bad : {"-1", "18446744073709551616", "1.5", "0x10"}) {
    Diagnostics d;
    EXPECT_FALSE(load(std::string("name: x\nseed: ") + bad + "\n" + kMinimal, d).has_value()) << bad;
    EXPECT_NE(d.joined().find("seed: expected an integer in [0, 18446744073709551615]"), std::string::npos) << d.joined();
  }
}

TEST_F(ScenarioLoad, AVehicleThatIsNotARegularFileIsRefused) {
  Diagnostics diag;
  EXPECT_FALSE(load(std::string("name: x\nvehicle: /dev/zero\n") + kMinimal, diag).has_value());
  EXPECT_NE(diag.joined().find("vehicle: /dev/zero is not a regular file"), std::string::npos) << diag.joined();
}

}  // namespace

// --- lgmd.params --------------------------------------------------------------

namespace lgmd_params {

const char* kHead = "name: x\nduration_s: 5\nmission: {kind: hover}\n";

class ScenarioLgmdParams : public ScenarioLoad {};

TEST_F(ScenarioLgmdParams, InlineKeysChangeOnlyThemselvesOnTheFlightSet) {
  Diagnostics diag;
  auto s = load(std::string(kHead) + "lgmd:\n  params:\n    t_s: 42\n    n_sp: 5\n    selectivity: rising_potential\n",
                diag);
  ASSERT_TRUE(s.has_value()) << diag.joined();
  ASSERT_TRUE(s->lgmd.params.has_value());
  EXPECT_EQ(s->lgmd.params->t_s, 42.0f);
  EXPECT_EQ(s->lgmd.params->n_sp, 5);
  EXPECT_EQ(s->lgmd.params->selectivity, lgmd::Selectivity::rising_potential);
  // A key not given keeps the detector's compiled-in flight value.
  EXPECT_EQ(s->lgmd.params->rise_smoothing, detector::flight_model_params().rise_smoothing);
  EXPECT_EQ(s->lgmd.params_source.rfind("inline in " + write_path() + ":", 0), 0u) << s->lgmd.params_source;
}

TEST_F(ScenarioLgmdParams, AFileRelativeToTheScenarioIsRead) {
  std::ofstream(dir_ / "p.yaml") << "# tuned\nt_s: 50\nc2: 3.5\n";
  Diagnostics diag;
  auto s = load(std::string(kHead) + "lgmd: {params: p.yaml}\n", diag);
  ASSERT_TRUE(s.has_value()) << diag.joined();
  ASSERT_TRUE(s->lgmd.params.has_value());
  EXPECT_EQ(s->lgmd.params->t_s, 50.0f);
  EXPECT_EQ(s->lgmd.params->c2, 3.5f);
  EXPECT_EQ(s->lgmd.params_source, (dir_ / "p.yaml").string());
}

TEST_F(ScenarioLgmdParams, AbsentMeansNothingIsSent) {
  Diagnostics diag;
  auto s = load(std::string(kHead) + "lgmd: {avoidance: true}\n", diag);
  ASSERT_TRUE(s.has_value()) << diag.joined();
  EXPECT_FALSE(s->lgmd.params.has_value());
}

TEST_F(ScenarioLgmdParams, AnInlineValueOutOfRangeNamesTheScenarioLineAndKey) {
  Diagnostics diag;
  auto s = load(std::string(kHead) + "lgmd:\n  params:\n    t_s: 40\n    c2: 0\n", diag);
  EXPECT_FALSE(s.has_value());
  ASSERT_EQ(diag.errors.size(), 1u) << diag.joined();
  EXPECT_NE(diag.errors[0].find("s.yaml:7"), std::string::npos) << diag.errors[0];
  EXPECT_NE(diag.errors[0].find("c2"), std::string::npos) << diag.errors[0];
  EXPECT_NE(diag.errors[0].find("0.001"), std::string::npos) << "the range: " << diag.errors[0];
  // The location once, at the key's own line, then the field and the key.
  EXPECT_EQ(diag.errors[0].rfind(write_path() + ":7: lgmd.params: key 'c2': 0 out of range", 0), 0u)
      << diag.errors[0];
  EXPECT_EQ(diag.errors[0].find("s.yaml"), diag.errors[0].rfind("s.yaml")) << diag.errors[0];
}

TEST_F(ScenarioLgmdParams, AnInlineValueIsReadAsItsTextNotReparsed) {
  // A quoted value holding YAML syntax is one bad number, not a syntax error.
  Diagnostics diag;
  EXPECT_FALSE(load(std::string(kHead) + "lgmd:\n  params:\n    t_s: \"4: [0\"\n", diag).has_value());
  ASSERT_EQ(diag.errors.size(), 1u) << diag.joined();
  const std::string want =
      write_path() + ":6: lgmd.params: key 't_s': (a 5-character text, not shown) is not a finite number";
  EXPECT_EQ(diag.errors[0], want);
}

TEST_F(ScenarioLgmdParams, ABadFileNamesItsOwnLine) {
  std::ofstream(dir_ / "p.yaml") << "t_s: 40\nn_sp: 99\n";
  Diagnostics diag;
  EXPECT_FALSE(load(std::string(kHead) + "lgmd: {params: p.yaml}\n", diag).has_value());
  ASSERT_EQ(diag.errors.size(), 1u) << diag.joined();
  EXPECT_NE(diag.errors[0].find("p.yaml:2"), std::string::npos) << diag.errors[0];
  EXPECT_NE(diag.errors[0].find("n_sp"), std::string::npos) << diag.errors[0];
}

TEST_F(ScenarioLgmdParams, UnknownKeysMissingFilesAndOtherShapesAreErrors) {
  for (const std::string& lgmd : {std::string("lgmd:\n  params:\n    t_z: 40\n"), std::string("lgmd: {params: nowhere.yaml}\n"),
                                  std::string("lgmd: {params: [1, 2]}\n"),
                                  std::string("lgmd:\n  params:\n    t_s: [1, 2]\n"),
                                  std::string("lgmd:\n  params:\n    selectivity: sometimes\n")}) {
    Diagnostics diag;
    EXPECT_FALSE(load(std::string(kHead) + lgmd, diag).has_value()) << lgmd;
    ASSERT_EQ(diag.errors.size(), 1u) << diag.joined();
    EXPECT_NE(diag.errors[0].find("lgmd.params"), std::string::npos) << diag.errors[0];
    EXPECT_NE(diag.errors[0].find("s.yaml"), std::string::npos) << diag.errors[0];
  }
}

}  // namespace lgmd_params
