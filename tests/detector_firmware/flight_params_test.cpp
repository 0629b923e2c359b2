// The detector's compiled-in flight parameters and the fixture file that
// lets lgmd-replay / lgmd-openloop users run the same model.
#include "detector/flight_params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "detector/detector_params.hpp"
#include "lgmd/yaml/params_yaml.hpp"

namespace {

TEST(DetectorFlightParams, TheFixtureFileEqualsTheCompiledInTable) {
  const std::string path = std::string(RIG_FIXTURES_DIR) + "/lgmd/detector-flight.yaml";
  lgmd::Params from_file;
  std::string error;
  ASSERT_TRUE(lgmd::load_params_yaml(path, from_file, error)) << error;
  EXPECT_EQ(lgmd::params_to_yaml(from_file), lgmd::params_to_yaml(detector::flight_model_params()));
}

TEST(DetectorFlightParams, TheFirmwareRunsThemAndTheyAreValid) {
  EXPECT_EQ(lgmd::params_to_yaml(detector::DetectorParams{}.model),
            lgmd::params_to_yaml(detector::flight_model_params()));
  EXPECT_EQ(lgmd::check_params(detector::flight_model_params()), nullptr);
}

}  // namespace
