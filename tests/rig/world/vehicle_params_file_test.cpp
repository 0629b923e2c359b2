// Reading fixtures/vehicles/*.yaml, and refusing bad files precisely.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "rig/world/vehicle_params_file.hpp"

namespace rig::world {
namespace {

const std::string kQuad330 = std::string(RIG_FIXTURES_DIR) + "/vehicles/quad330.yaml";

std::string read_all(const std::string& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), {}};
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("rig_world_test_" + name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& path) {
  try {
    load_vehicle_params(path);
  } catch (const VehicleFileError& e) {
    return e.what();
  }
  return "";
}

TEST(VehicleParamsFile, Quad330LoadsWithItsValues) {
  const VehicleParams p = load_vehicle_params(kQuad330);
  EXPECT_NEAR(p.mass_kg, 1.0, 1e-12);
  EXPECT_NEAR(p.inertia_kg_m2.z(), 0.0125, 1e-12);
  EXPECT_NEAR(p.hull_size_m.x(), 0.44, 1e-12);
  EXPECT_NEAR(p.thrust_coefficient_n_per_rad2_s2, 5.82e-6, 1e-15);
  EXPECT_NEAR(p.motor_time_constant_s, 0.04, 1e-12);
  // 33 cm motor to motor across the diagonal.
  EXPECT_NEAR((p.rotors[0].position_m - p.rotors[1].position_m).norm(), 0.33, 1e-4);
  EXPECT_NEAR((p.rotors[2].position_m - p.rotors[3].position_m).norm(), 0.33, 1e-4);
  EXPECT_EQ(p.rotors[0].spin, RotorSpin::ccw);
  EXPECT_EQ(p.rotors[2].spin, RotorSpin::cw);
  // The file and the built-in defaults are the same vehicle.
  const VehicleParams d;
  EXPECT_NEAR(p.mass_kg, d.mass_kg, 1e-12);
  EXPECT_NEAR(p.torque_coefficient_nm_per_rad2_s2, d.torque_coefficient_nm_per_rad2_s2, 1e-15);
  EXPECT_NEAR((p.linear_drag_n_s_per_m - d.linear_drag_n_s_per_m).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.rotors[3].position_m - d.rotors[3].position_m).norm(), 0.0, 1e-12);
}

TEST(VehicleParamsFile, WrongUnitNamesFileLineAndField) {
  std::string text = read_all(kQuad330);
  text = std::regex_replace(text, std::regex("unit: kg\n"), "unit: g\n");
  const std::string path = write_temp("wrong_unit", text);
  const std::string err = error_of(path);
  // mass_kg's unit is on line 12 of the fixture.
  EXPECT_NE(err.find(path + ":12: mass_kg.unit: is 'g', expected 'kg'"), std::string::npos) << err;
}

TEST(VehicleParamsFile, OutOfRangeMissingAndUnknownAreAllReported) {
  std::string text = read_all(kQuad330);
  text = std::regex_replace(text, std::regex("value: 0.04\n"), "value: 4.0\n");
  text = std::regex_replace(text, std::regex("restitution:"), "restitutoin:");
  const std::string path = write_temp("several", text);
  const std::string err = error_of(path);
  EXPECT_NE(err.find("motor_time_constant_s.value: 4 is outside [0, 1]"), std::string::npos) << err;
  EXPECT_NE(err.find("restitution: missing"), std::string::npos) << err;
  EXPECT_NE(err.find("restitutoin: unknown vehicle parameter"), std::string::npos) << err;
}

TEST(VehicleParamsFile, SyntaxErrorAndMissingFile) {
  const std::string path = write_temp("syntax", "mass_kg:\n  value: [1.0\n");
  EXPECT_NE(error_of(path).find(path + ":"), std::string::npos);
  EXPECT_NE(error_of(path).find("YAML syntax"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/quad.yaml").find("/nonexistent/quad.yaml:0: cannot open"), std::string::npos);
}

TEST(VehicleParamsFile, RotorSpinMustBeCwOrCcw) {
  std::string text = read_all(kQuad330);
  text = std::regex_replace(text, std::regex("spin: cw\\}     # 3"), "spin: left}     # 3");
  const std::string path = write_temp("spin", text);
  EXPECT_NE(error_of(path).find("rotors.value[2].spin: expected 'ccw' or 'cw'"), std::string::npos)
      << error_of(path);
}

// A scenario names the vehicle file, so it may name any file: the loader
// reads only a small regular file and never quotes a line of it.
TEST(VehicleParamsFile, AnotherFilesLinesAreNeverEchoed) {
  const std::string path = write_temp("shadow", "root:$6$saltsalt$hashhashhash:19000:0:99999:7::: x\n"
                                                "daemon: '*:19000:0:99999:7:::'\n");
  const std::string err = error_of(path);
  EXPECT_FALSE(err.empty());
  for (const char* secret : {"saltsalt", "hashhash", "19000"}) EXPECT_EQ(err.find(secret), std::string::npos) << err;
}

TEST(VehicleParamsFile, DevicesFoldersAndHugeFilesAreRefusedUnread) {
  EXPECT_NE(error_of("/dev/zero").find("/dev/zero:0: is not a regular file"), std::string::npos) << error_of("/dev/zero");
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_NE(error_of(dir).find("is a folder"), std::string::npos) << error_of(dir);
  const std::string big = write_temp("big", std::string(70 * 1024, '#'));
  EXPECT_NE(error_of(big).find("more than the 65536 this file may have"), std::string::npos) << error_of(big);
}

TEST(VehicleParamsFile, DuplicateKeysAndDeepNestingAreErrors) {
  std::string text = read_all(kQuad330);
  text += "mass_kg: {value: 5.0, unit: kg, source: a second mass}\n";
  const std::string dup = write_temp("dup", text);
  EXPECT_NE(error_of(dup).find("key 'mass_kg': given twice"), std::string::npos) << error_of(dup);
  const std::string deep = write_temp("deep", "mass_kg: " + std::string(10000, '[') + std::string(10000, ']') + "\n");
  EXPECT_NE(error_of(deep).find(deep + ":1: nested deeper than 32 levels"), std::string::npos) << error_of(deep);
}

}  // namespace
}  // namespace rig::world
