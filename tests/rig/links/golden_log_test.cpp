// A short run with every fault at a high rate, compared with the log kept in
// golden/: the same scenario and seed give these exact bytes on any machine
// and build (it pins the random streams, the timing arithmetic and the
// format). After an intended change, regenerate with
//   RIG_LINKS_WRITE_GOLDEN=1 rig_links_test --gtest_filter='GoldenLog.*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "rig/links/link.hpp"

namespace rig::links {
namespace {

std::string every_fault_log() {
  LinkConfig c;
  c.name = "golden";
  c.end_a = "detector";
  c.end_b = "fc";
  c.seed = 2026;
  c.line.latency_ns = 5'000;
  FaultConfig& f = c.a_to_b;
  f.bit_error_rate = 0.01;
  f.byte_drop_rate = 0.05;
  f.garbage_rate = 0.05;
  f.burst_rate = 0.02;
  f.burst_length_bytes = 3;
  f.duplicate_rate = 0.2;
  f.jitter_max_ns = 40'000;
  f.outage_rate_hz = 50.0;
  f.outage_duration_ns = 3'000'000;
  c.b_to_a.baud_mismatch_pct = -7.0;
  c.b_to_a.outage_windows.push_back({50'000'000, 10'000'000, OutageKind::stall});
  std::ostringstream log;
  Link link(c, &log);
  for (TimeNs i = 0; i < 40; ++i) {
    std::vector<uint8_t> bytes(8);
    for (size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<uint8_t>(i * 31 + k * 7);
    link.send(i % 3 == 0 ? Direction::b_to_a : Direction::a_to_b, i * 2'500'000, bytes);
  }
  return log.str();
}

TEST(GoldenLog, AFixedScenarioGivesTheKeptLogByteForByte) {
  const std::string path = std::string(RIG_LINKS_GOLDEN_DIR) + "/every_fault.log";
  const std::string actual = every_fault_log();
  if (std::getenv("RIG_LINKS_WRITE_GOLDEN") != nullptr) {
    std::ofstream(path) << actual;
    GTEST_SKIP() << "wrote " << path;
  }
  std::ifstream file(path);
  ASSERT_TRUE(file) << "missing golden log " << path;
  std::stringstream expected;
  expected << file.rdbuf();
  EXPECT_EQ(actual, expected.str()) << "the link log changed; if intended, regenerate (see the file's header)";
}

}  // namespace
}  // namespace rig::links
