// fc-firmware.elf in a BoardEndpoint with the rig's MPU6050, PX4Flow and
// SRF02 emulators on I2C1, run in 1 ms lockstep quanta: it boots with
// "imu=ok" on its console USART, answers "arm" typed into the console,
// and its TIM1 channels put out ESC pulses in the 1000-2000 us range; two
// runs give the same Done stream.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "emulators/mpu6050/mpu6050_emulator.hpp"
#include "emulators/px4flow/px4flow_emulator.hpp"
#include "emulators/ranger/srf02_emulator.hpp"
#include "rig/board/board_endpoint.hpp"
#include "rig/board/i2c_target_devices.hpp"
#include "rig/endpoint/lockstep.hpp"

namespace {

namespace ls = protocols::lockstep;

std::string image(const char* name) {
  const char* env = std::getenv("RIG_BOARD_IMAGES_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : RIG_BOARD_IMAGES_DIR_DEFAULT;
  return dir + "/" + name;
}

constexpr uint8_t kConsoleUsart = 3;  // fc::pinout::kDebugUsart

struct FcRun {
  std::string console;
  std::vector<ls::PwmEvent> pwm;
  std::vector<ls::ByteRun> console_runs;
  uint64_t instructions = 0;
  uint64_t i2c_transactions = 0, i2c_mismatches = 0;
  std::string failure;
};

FcRun run_fc(uint64_t until_us, uint64_t type_at_us) {
  FcRun r;
  emulators::mpu6050::Mpu6050Emulator imu(11);
  emulators::px4flow::Px4FlowEmulator flow(12);
  emulators::ranger::Srf02Emulator ranger(13);
  rig::board::I2cTargetDevices i2c1;
  EXPECT_TRUE(i2c1.attach(imu));
  EXPECT_TRUE(i2c1.attach(flow));
  EXPECT_TRUE(i2c1.attach(ranger));
  rig::board::BoardEndpoint fc({"fc", image("fc-firmware.elf"), {}});
  fc.machine().i2c(1).attach(&i2c1);
  for (uint64_t t = 1000; t <= until_us; t += 1000) {
    if (t == type_at_us) {
      const std::string line = "arm\n";
      std::string error;
      // 115200 baud 8N1: a character every 86.8 us, the first due 200 us on.
      EXPECT_TRUE(fc.deliver_usart(kConsoleUsart, reinterpret_cast<const uint8_t*>(line.data()), line.size(),
                                   t + 200, 86806, error))
          << error;
    }
    const rig::endpoint::QuantumResult q = rig::endpoint::run_until(fc, t);
    if (!q.ok()) {
      r.failure = q.message;
      break;
    }
    EXPECT_EQ(q.done.now_us, t);
    EXPECT_EQ(q.done.flags, 0);
    const auto& bytes = q.tx[kConsoleUsart - 1];
    r.console.append(bytes.begin(), bytes.end());
    for (uint8_t i = 0; i < q.done.n_tx_runs; ++i)
      if (q.done.tx_runs[i].usart == kConsoleUsart) r.console_runs.push_back(q.done.tx_runs[i]);
    for (uint16_t i = 0; i < q.done.n_pwm_events; ++i) r.pwm.push_back(q.done.pwm_events[i]);
    EXPECT_EQ(q.done.can_tx[0], 0);
  }
  r.instructions = fc.machine().instructions();
  r.i2c_transactions = i2c1.transactions();
  r.i2c_mismatches = i2c1.mismatches();
  return r;
}

TEST(BoardEndpointImages, FcBootsWithTheRigsSensorsAndDrivesItsEscs) {
  const std::string path = image("fc-firmware.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const FcRun a = run_fc(400'000, 300'000);
  ASSERT_TRUE(a.failure.empty()) << a.failure << "\nconsole: " << a.console;
  EXPECT_NE(a.console.find("fc: boot imu=ok flow=ok ranger=ok"), std::string::npos) << a.console;
  // The typed command reached the console's receiver, one byte at a time.
  EXPECT_NE(a.console.find("ok arm"), std::string::npos) << a.console;
  EXPECT_GT(a.i2c_transactions, 100u);
  EXPECT_EQ(a.i2c_mismatches, 0u);

  // Every console byte's time as its run gives it, strictly increasing.
  uint64_t last_us = 0;
  for (const auto& run : a.console_runs)
    for (uint16_t i = 0; i < run.count; ++i) {
      EXPECT_GT(ls::byte_time_us(run, i), last_us);
      last_us = ls::byte_time_us(run, i);
    }

  // All four ESC channels driven within the ESC range.
  bool seen[4] = {};
  for (const auto& e : a.pwm) {
    ASSERT_LT(e.channel, 4);
    if (e.pulse_us == 0) continue;  // not yet driven
    EXPECT_GE(e.pulse_us, 1000) << "channel " << int{e.channel} << " at " << e.time_us;
    EXPECT_LE(e.pulse_us, 2000) << "channel " << int{e.channel} << " at " << e.time_us;
    seen[e.channel] = true;
  }
  for (int c = 0; c < 4; ++c) EXPECT_TRUE(seen[c]) << "channel " << c << " never driven";

  const FcRun b = run_fc(400'000, 300'000);
  EXPECT_EQ(a.console, b.console);
  EXPECT_EQ(a.instructions, b.instructions);
  ASSERT_EQ(a.pwm.size(), b.pwm.size());
  for (size_t i = 0; i < a.pwm.size(); ++i) {
    EXPECT_EQ(a.pwm[i].channel, b.pwm[i].channel);
    EXPECT_EQ(a.pwm[i].pulse_us, b.pwm[i].pulse_us);
    EXPECT_EQ(a.pwm[i].time_us, b.pwm[i].time_us);
  }
}

}  // namespace
