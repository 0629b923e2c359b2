// Telemetry as the ground station receives it: packets from the nRF24L01
// emulator's sink, decoded with the protocol's own decoder.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "fc/failsafe/failsafe.hpp"
#include "helpers/sim_vehicle.hpp"
#include "protocols/telemetry.hpp"

namespace {

using fc::mission::LegKind;
using fc_test::SimVehicle;
using protocols::TelemetryId;

struct Received {
  std::map<TelemetryId, int> count;
  std::map<TelemetryId, protocols::TelemetryMessage> last;
  int rejected = 0;
};

Received decode_from(const SimVehicle& v, uint64_t from_us, uint64_t to_us) {
  Received r;
  for (const auto& pkt : v.radio.received()) {
    if (pkt.received_us < from_us || pkt.received_us >= to_us) continue;
    protocols::TelemetryMessage m;
    if (protocols::decode_telemetry_packet(pkt.payload.data(), pkt.payload.size(), m) != protocols::FrameError::ok) {
      ++r.rejected;
      continue;
    }
    ++r.count[m.id];
    r.last[m.id] = m;
  }
  return r;
}

TEST(Telemetry, EveryMessageArrivesAtItsRateAndTellsTheTruth) {
  fc::Params p;
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 30.0f});
  SimVehicle v(p, m);
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == protocols::FlightMode::hover; }, 20.0));
  v.run_for_s(2.0);
  const uint64_t t0 = v.clock.now_us();
  v.run_for_s(5.0);
  const Received r = decode_from(v, t0, v.clock.now_us());
  EXPECT_EQ(r.rejected, 0);
  int total = 0;
  for (const auto& [id, n] : r.count) total += n;
  EXPECT_NEAR(total, 5.0 * p.telemetry_rate_hz, 3.0);
  for (TelemetryId id : {TelemetryId::attitude, TelemetryId::position, TelemetryId::motors, TelemetryId::status,
                         TelemetryId::lgmd, TelemetryId::faults})
    EXPECT_NEAR(r.count.count(id) ? r.count.at(id) : 0, 5.0 * p.telemetry_rate_hz / 6.0, 2.0)
        << "message 0x" << std::hex << static_cast<int>(id);

  const auto& st = r.last.at(TelemetryId::status).status;
  EXPECT_EQ(st.mode, protocols::FlightMode::hover);
  EXPECT_TRUE(st.armed);
  EXPECT_EQ(st.failsafe_flags, 0);
  const auto& pos = r.last.at(TelemetryId::position).position;
  EXPECT_NEAR(pos.z_mm, 1000, 50);
  EXPECT_NEAR(pos.z_mm, v.quad.position.z * 1000.0, 50);
  const auto& mot = r.last.at(TelemetryId::motors).motors;
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT(mot.motor_us[i], 1500);
    EXPECT_LT(mot.motor_us[i], 1800);
  }
  EXPECT_NEAR(mot.throttle_permille, 1000.0 * 1.05 * 9.80665 / (4 * p.motor_thrust_max_n), 60.0);
  EXPECT_EQ(v.fc->radio_stats().lost, 0u);
}

TEST(Telemetry, FaultsAndFailsafesAreReported) {
  fc::Params p;
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 30.0f});
  SimVehicle v(p, m);
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == protocols::FlightMode::hover; }, 20.0));
  // every third detector frame has a flipped payload bit
  int n = 0;
  v.detector.mangle = [&n](std::vector<uint8_t>& bytes) {
    if (++n % 3 == 0) bytes[10] ^= 0x01;
  };
  v.run_for_s(2.0);
  v.detector.enabled = false;  // then it goes silent
  v.run_for_s(2.0);
  const uint64_t t0 = v.clock.now_us();
  v.run_for_s(1.0);
  const Received r = decode_from(v, t0, v.clock.now_us());
  const auto& f = r.last.at(TelemetryId::faults).faults;
  EXPECT_NEAR(f.link_crc_errors, 2.0 * 30.0 / 3.0, 2.0);
  EXPECT_EQ(f.link_timeouts, 1);
  EXPECT_EQ(f.escape_commands, 0);
  const auto& st = r.last.at(TelemetryId::status).status;
  EXPECT_EQ(st.mode, protocols::FlightMode::failsafe);
  EXPECT_TRUE(st.failsafe_flags & fc::failsafe::flags::detector_link_lost);
}

TEST(Telemetry, RadioOutOfRangeIsCountedAndFlyingGoesOn) {
  fc::Params p;
  fc::mission::Mission m;
  m.add({LegKind::hover, 0.0f, 0.0f, 30.0f});
  SimVehicle v(p, m);
  ASSERT_TRUE(v.run_until([&] { return v.fc->mode() == protocols::FlightMode::hover; }, 20.0));
  auto station = v.radio.station();
  station.in_range = false;
  v.radio.set_station(v.clock.now_us(), station);
  v.run_for_s(2.0);
  EXPECT_GE(v.fc->radio_stats().lost, static_cast<uint32_t>(2 * p.telemetry_rate_hz - 2));
  EXPECT_EQ(v.fc->mode(), protocols::FlightMode::hover);  // telemetry loss is no reason to stop
  EXPECT_NEAR(v.quad.position.z, p.takeoff_height_m, 0.05);
}

}  // namespace
