#include "emulators/mpu6050/mpu6050_emulator.hpp"

#include <gtest/gtest.h>

#include <array>

namespace {

using emulators::bus::Reply;
using emulators::mpu6050::Mpu6050Emulator;
using emulators::mpu6050::Reg;

uint8_t read1(Mpu6050Emulator& e, uint64_t t, uint8_t reg) {
  uint8_t v = 0;
  EXPECT_EQ(e.transfer(t, &reg, 1, &v, 1), Reply::ack);
  return v;
}

void write1(Mpu6050Emulator& e, uint64_t t, uint8_t reg, uint8_t value) {
  const uint8_t tx[2] = {reg, value};
  EXPECT_EQ(e.transfer(t, tx, 2, nullptr, 0), Reply::ack);
}

TEST(Mpu6050Emulator, ResetValuesOfTheRegisterMap) {
  Mpu6050Emulator e(1);
  EXPECT_EQ(read1(e, 0, 0x75), 0x68);  // WHO_AM_I
  EXPECT_EQ(read1(e, 0, 0x6B), 0x40);  // PWR_MGMT_1: asleep
  EXPECT_EQ(read1(e, 0, 0x1B), 0x00);
}

TEST(Mpu6050Emulator, DeviceResetRefusesAccessForTheStartUpTime) {
  Mpu6050Emulator e(1);
  write1(e, 0, 0x1B, 0x18);
  write1(e, 10, 0x6B, 0x80);
  uint8_t reg = 0x1B, v = 0;
  EXPECT_EQ(e.transfer(50000, &reg, 1, &v, 1), Reply::nack_address);
  EXPECT_EQ(read1(e, 100010, 0x1B), 0x00);  // back to its reset value
  EXPECT_EQ(read1(e, 100010, 0x6B), 0x40);
}

TEST(Mpu6050Emulator, SampleRateFollowsDividerAndDlpf) {
  Mpu6050Emulator e(1);
  EXPECT_EQ(e.sample_rate_hz(), 8000u);  // DLPF off: 8 kHz gyro output
  write1(e, 0, 0x1A, 3);
  EXPECT_EQ(e.sample_rate_hz(), 1000u);
  write1(e, 0, 0x19, 4);
  EXPECT_EQ(e.sample_rate_hz(), 200u);
}

TEST(Mpu6050Emulator, AsleepTheDataRegistersDoNotUpdate) {
  Mpu6050Emulator e(1);
  std::array<uint8_t, 14> d{};
  const uint8_t reg = 0x3B;
  e.transfer(0, &reg, 1, d.data(), d.size());
  for (uint8_t b : d) EXPECT_EQ(b, 0);
  write1(e, 0, 0x6B, 0x01);
  e.transfer(1000, &reg, 1, d.data(), d.size());
  const int z = static_cast<int16_t>(static_cast<uint16_t>(d[4] << 8 | d[5]));
  EXPECT_NEAR(z, 16384, 300);  // +1 g on z at +-2 g (AFS_SEL 0); noise 0.03 m/s^2 is ~50 LSB
}

TEST(Mpu6050Emulator, SameSeedSameBytes) {
  auto run = [](uint64_t seed) {
    Mpu6050Emulator e(seed);
    write1(e, 0, 0x6B, 0x01);
    write1(e, 0, 0x1A, 0x03);
    std::array<uint8_t, 14 * 50> all{};
    for (int i = 0; i < 50; ++i) {
      const uint8_t reg = 0x3B;
      e.transfer(static_cast<uint64_t>(i) * 1000, &reg, 1, all.data() + 14 * i, 14);
    }
    return all;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(Mpu6050Emulator, IntStatusDataReadyClearsOnRead) {
  Mpu6050Emulator e(1);
  write1(e, 0, 0x6B, 0x01);
  std::array<uint8_t, 14> d{};
  const uint8_t reg = 0x3B;
  e.transfer(0, &reg, 1, d.data(), d.size());
  EXPECT_EQ(read1(e, 0, 0x3A) & 1, 1);
  EXPECT_EQ(read1(e, 0, 0x3A) & 1, 0);
}

}  // namespace
