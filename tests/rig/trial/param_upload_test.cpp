// The parameter uploader's schedule and its reading of the detector's
// heartbeats (rig/trial/param_upload.hpp), in simulated time.
#include "rig/trial/param_upload.hpp"

#include <gtest/gtest.h>

#include "detector/param_message.hpp"

namespace {

using rig::trial::ParamUpload;

lgmd::Params tuned() {
  lgmd::Params p;
  p.t_s = 35.5f;
  return p;
}

protocols::Heartbeat heartbeat(uint64_t uptime_us) {
  protocols::Heartbeat hb;
  hb.uptime_us = uptime_us;
  return hb;
}

// What the detector answers to the frame it was sent: accepted, this CRC.
protocols::LgmdParamAck ack_of(const std::vector<uint8_t>& frame) {
  protocols::DetectorLinkDecoder rx;
  for (uint8_t b : frame) rx.push(b);
  const protocols::LgmdParamSet& set = rx.param_set();
  protocols::LgmdParamAck a;
  a.seq = set.seq;
  a.params_crc = protocols::lgmd_param_set_crc(set);
  a.applied_seq = set.seq;
  return a;
}

TEST(ParamUpload, ResendsUntilAckedThenStops) {
  ParamUpload up(tuned(), "p.yaml");
  auto f = up.due(0);
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(up.due(50'000).has_value());
  ASSERT_TRUE(up.due(100'000).has_value());
  up.on_ack(ack_of(*f), 0.11);
  EXPECT_FALSE(up.due(200'000).has_value());
  ASSERT_EQ(up.record().uploads.size(), 1u);
  EXPECT_EQ(up.record().last().attempts, 2u);
  EXPECT_TRUE(up.record().accepted());
}

TEST(ParamUpload, ADetectorRebootStartsASecondUploadUnderTheNextSeq) {
  ParamUpload up(tuned(), "p.yaml");
  up.on_heartbeat(heartbeat(0), 0.003);  // the boot announcement
  auto first = up.due(0);
  up.on_ack(ack_of(*first), 0.012);
  for (uint64_t k = 1; k <= 5; ++k) up.on_heartbeat(heartbeat(k * 1'000'000), static_cast<double>(k) + 0.003);
  EXPECT_FALSE(up.due(5'500'000).has_value());
  // Killed after 5 s, back at 6 s: its boot heartbeat says 0.
  up.on_heartbeat(heartbeat(0), 6.003);
  ASSERT_EQ(up.record().uploads.size(), 2u);
  const auto& again = up.record().last();
  EXPECT_EQ(again.reason, "detector reboot");
  EXPECT_EQ(again.seq, 2u);
  EXPECT_DOUBLE_EQ(again.reboot_seen_t_s, 6.003);
  EXPECT_DOUBLE_EQ(again.detector_boot_t_s, 6.003);
  EXPECT_FALSE(up.due(6'002'000).has_value());  // not before the heartbeat arrived
  auto second = up.due(6'004'000);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(ack_of(*second).seq, 2u);
  EXPECT_EQ(ack_of(*second).params_crc, ack_of(*first).params_crc);  // the same parameters
  up.on_ack(ack_of(*first), 6.01);  // a late ack of the first upload answers nothing now
  EXPECT_FALSE(up.record().last().acked);
  up.on_ack(ack_of(*second), 6.02);
  EXPECT_TRUE(up.record().last().acked);
  EXPECT_NEAR(up.record().last().without_set_s(), 0.017, 1e-9);
  EXPECT_TRUE(up.record().accepted());
  // Its next heartbeat counts on from the new boot: no third upload.
  up.on_heartbeat(heartbeat(1'000'000), 7.003);
  EXPECT_EQ(up.record().uploads.size(), 2u);
}

TEST(ParamUpload, ALateOrRepeatedHeartbeatIsNotAReboot) {
  ParamUpload up(tuned(), "p.yaml");
  up.on_ack(ack_of(*up.due(0)), 0.012);
  up.on_heartbeat(heartbeat(3'000'000), 3.003);
  up.on_heartbeat(heartbeat(3'000'000), 3.004);  // repeated
  up.on_heartbeat(heartbeat(2'000'000), 3.2);    // delayed past the next one
  up.on_heartbeat(heartbeat(4'000'000), 4.003);
  EXPECT_EQ(up.record().uploads.size(), 1u);
  // The boot heartbeat lost: the next one, 1 s after the boot, still shows it.
  up.on_heartbeat(heartbeat(1'000'000), 6.5);
  EXPECT_EQ(up.record().uploads.size(), 2u);
  EXPECT_DOUBLE_EQ(up.record().last().detector_boot_t_s, 5.5);
}

TEST(ParamUpload, ARebootUploadThatIsNeverAckedFailsNamingIt) {
  ParamUpload up(tuned(), "p.yaml");
  up.on_heartbeat(heartbeat(0), 0.003);
  up.on_ack(ack_of(*up.due(0)), 0.012);
  up.on_heartbeat(heartbeat(2'000'000), 2.003);
  up.on_heartbeat(heartbeat(0), 3.003);
  uint64_t t = 3'010'000;
  for (uint32_t k = 0; k < ParamUpload::kMaxAttempts; ++k, t += ParamUpload::kRetryUs) ASSERT_TRUE(up.due(t));
  EXPECT_TRUE(up.record().accepted());  // still within its retries
  EXPECT_FALSE(up.due(t).has_value());
  EXPECT_TRUE(up.record().last().gave_up);
  EXPECT_FALSE(up.record().accepted());
  EXPECT_NE(up.record().failure().find("set seq 2 (sent after a detector reboot): the detector never acknowledged it"),
            std::string::npos)
      << up.record().failure();
}

}  // namespace
