// The radio link's fault model between the nRF24 and the ground station,
// and the check that names configured faults that never struck.
#include "rig/trial/link_faults.hpp"

#include <gtest/gtest.h>

#include "rig/trial/radio_air_path.hpp"

namespace {

using rig::trial::RadioAirPath;

const std::vector<uint8_t> kPayload(32, 0x5A);

TEST(RadioAirPath, CleanChannelCarriesEveryAttempt) {
  RadioAirPath air({}, 1);
  for (uint64_t k = 0; k < 100; ++k) EXPECT_TRUE(air.carries(k * 1000, k * 1000 + 400, kPayload));
  EXPECT_EQ(air.attempts(), 100u);
  EXPECT_EQ(air.attempts_spoilt(), 0u);
  EXPECT_EQ(air.counts().chars_delivered, 3200u);
}

TEST(RadioAirPath, DroppingEveryByteSpoilsEveryAttempt) {
  rig::scenario::LinkFaults f;
  f.byte_drop_rate = 1.0;
  RadioAirPath air(f, 1);
  for (uint64_t k = 0; k < 50; ++k) EXPECT_FALSE(air.carries(k * 1000, k * 1000 + 400, kPayload));
  EXPECT_EQ(air.attempts_spoilt(), 50u);
  EXPECT_EQ(air.counts().chars_dropped, 1600u);
}

TEST(RadioAirPath, SilentWindowSpoilsOnlyTheAttemptsInside) {
  rig::scenario::LinkFaults f;
  f.silent_windows_s = {{0.010, 0.020}};
  RadioAirPath air(f, 1);
  for (uint64_t t_us = 1000; t_us < 30000; t_us += 1000) {
    const bool inside = t_us >= 10000 && t_us < 20000;
    EXPECT_EQ(air.carries(t_us - 400, t_us, kPayload), !inside) << t_us;
  }
  EXPECT_GT(air.counts().chars_lost_in_outage, 0u);
}

TEST(RadioAirPath, StallPastTheAckWaitIsALoss) {
  rig::scenario::LinkFaults f;
  f.stall_windows_s = {{0.010, 0.012}};
  RadioAirPath air(f, 1);
  EXPECT_TRUE(air.carries(5000, 5400, kPayload));
  EXPECT_FALSE(air.carries(10600, 11000, kPayload));  // held until 12 ms: no ACK in time
  EXPECT_TRUE(air.carries(14600, 15000, kPayload));
  EXPECT_GT(air.counts().chars_held_by_stall, 0u);
}

TEST(RadioAirPath, BitErrorsSpoilAboutTheExpectedShare) {
  rig::scenario::LinkFaults f;
  f.bit_error_rate = 1e-3;  // 256 bits a packet: 1 - (1 - 1e-3)^256 = 22.6 % spoilt
  RadioAirPath air(f, 7);
  const int n = 4000;
  for (int k = 0; k < n; ++k) air.carries(static_cast<uint64_t>(k) * 1000, static_cast<uint64_t>(k) * 1000 + 400, kPayload);
  const double share = static_cast<double>(air.attempts_spoilt()) / n;
  EXPECT_GT(share, 0.19);
  EXPECT_LT(share, 0.26);
}

TEST(FaultsNotApplied, NamesEveryConfiguredFaultWhoseCountStayedZero) {
  rig::scenario::LinkFaults f;
  f.bit_error_rate = 1e-9;
  f.byte_drop_rate = 0.5;
  f.jitter_max_s = 0.001;
  f.baud_mismatch_pct = 3;
  f.silent_windows_s = {{100, 200}};
  rig::links::FaultCounts c;
  c.chars_dropped = 4;
  c.framing_errors = 1;
  EXPECT_EQ(rig::trial::faults_not_applied(f, c, "links.radio.faults."),
            (std::vector<std::string>{"links.radio.faults.bit_error_rate", "links.radio.faults.jitter_max_s",
                                      "links.radio.faults.silent_windows"}));
  EXPECT_TRUE(rig::trial::faults_not_applied({}, {}, "x.").empty());  // nothing set, nothing to report
}

}  // namespace
