// Bad link and fault settings are reported by field, all at once.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rig/links/link.hpp"

namespace rig::links {
namespace {

bool names(const std::vector<ConfigError>& errors, const std::string& field) {
  for (const ConfigError& e : errors)
    if (e.field == field) return true;
  return false;
}

TEST(FaultConfigValidation, ADefaultConfigIsValid) {
  EXPECT_TRUE(validate(FaultConfig{}).empty());
  EXPECT_TRUE(validate(LinkConfig{}).empty());
}

TEST(FaultConfigValidation, EachOutOfRangeFieldIsNamedWithThePrefix) {
  FaultConfig f;
  f.bit_error_rate = 0.7;
  f.byte_drop_rate = -0.1;
  f.burst_length_bytes = 0;
  f.outage_rate_hz = 3.0;  // without a duration
  f.baud_mismatch_pct = 50.0;
  f.outage_windows.push_back({5, 0, OutageKind::stall});
  const std::vector<ConfigError> errors = validate(f, "links.radio.faults.");
  EXPECT_EQ(errors.size(), 6u);
  EXPECT_TRUE(names(errors, "links.radio.faults.bit_error_rate"));
  EXPECT_TRUE(names(errors, "links.radio.faults.byte_drop_rate"));
  EXPECT_TRUE(names(errors, "links.radio.faults.burst_length_bytes"));
  EXPECT_TRUE(names(errors, "links.radio.faults.outage_duration_ns"));
  EXPECT_TRUE(names(errors, "links.radio.faults.baud_mismatch_pct"));
  EXPECT_TRUE(names(errors, "links.radio.faults.outage_windows[0].duration_ns"));
}

TEST(FaultConfigValidation, NotANumberIsRejected) {
  FaultConfig f;
  f.garbage_rate = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(names(validate(f), "garbage_rate"));
}

TEST(LinkConfigValidation, TheLinkRefusesToBuildAndSaysWhy) {
  LinkConfig c;
  c.end_b = "f c";
  c.line.baud = 10;
  c.b_to_a.duplicate_rate = 2.0;
  try {
    Link link(c);
    FAIL() << "an invalid config was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("end_b"), std::string::npos) << what;
    EXPECT_NE(what.find("line.baud"), std::string::npos) << what;
    EXPECT_NE(what.find("b_to_a.duplicate_rate"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rig::links
