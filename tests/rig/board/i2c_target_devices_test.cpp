// I2cTargetDevices against the rig's MPU6050 emulator: the byte-level
// phases an I2C master puts on the wire give the same bytes and leave the
// device in the same state as one transfer() of the whole transaction (the
// sensor bus's view), and what the device refuses is NACKed.
#include "rig/board/i2c_target_devices.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "emulators/camera/ov7670.hpp"
#include "emulators/mpu6050/mpu6050_emulator.hpp"

namespace {

using emulators::bus::Reply;
using emulators::mpu6050::Mpu6050Emulator;
using emulators::mpu6050::Reg;
using rig::board::I2cTargetDevices;

constexpr uint64_t kPsPerUs = 1'000'000;

// A write of `reg` then a repeated START and a read of n bytes, as the STM32
// master drives it, starting at t_us.
std::vector<uint8_t> read_registers(I2cTargetDevices& bus, uint8_t addr, uint8_t reg, size_t n, uint64_t t_us) {
  uint64_t t = t_us * kPsPerUs;
  EXPECT_TRUE(bus.address(addr, false, t));
  EXPECT_TRUE(bus.write(reg, t += 20 * kPsPerUs));
  EXPECT_TRUE(bus.address(addr, true, t += 20 * kPsPerUs));
  std::vector<uint8_t> out;
  for (size_t i = 0; i < n; ++i) {
    out.push_back(bus.read(t += 20 * kPsPerUs));
    bus.read_acked(i + 1 < n, t);
  }
  bus.stop(t += 3 * kPsPerUs);
  return out;
}

void write_register(I2cTargetDevices& bus, uint8_t addr, uint8_t reg, uint8_t value, uint64_t t_us) {
  uint64_t t = t_us * kPsPerUs;
  EXPECT_TRUE(bus.address(addr, false, t));
  EXPECT_TRUE(bus.write(reg, t += 20 * kPsPerUs));
  EXPECT_TRUE(bus.write(value, t += 20 * kPsPerUs));
  bus.stop(t += 3 * kPsPerUs);
}

TEST(I2cTargetDevices, ByteLevelReadsEqualOneTransferAndLeaveTheSameState) {
  Mpu6050Emulator device(7), twin(7);
  device.reset_time_us = twin.reset_time_us = 0;
  I2cTargetDevices bus;
  ASSERT_TRUE(bus.attach(device));
  uint8_t wake[2] = {0x6B, 0x01};
  write_register(bus, 0x68, 0x6B, 0x01, 100);
  ASSERT_EQ(twin.transfer(100, wake, 2, nullptr, 0), Reply::ack);
  EXPECT_EQ(device.register_value(Reg::pwr_mgmt_1), 0x01);

  EXPECT_EQ(read_registers(bus, 0x68, 0x75, 1, 200), std::vector<uint8_t>{0x68});
  const uint8_t who_am_i = 0x75;
  uint8_t id = 0;
  ASSERT_EQ(twin.transfer(200, &who_am_i, 1, &id, 1), Reply::ack);
  // Three sample bursts a millisecond apart: each equals the twin's
  // transfer at the START time, noise (the devices' random streams) included.
  for (uint64_t k = 0; k < 3; ++k) {
    const uint64_t t_us = 1000 + 1000 * k;
    const std::vector<uint8_t> got = read_registers(bus, 0x68, 0x3B, 14, t_us);
    const uint8_t reg = 0x3B;
    std::vector<uint8_t> want(14);
    ASSERT_EQ(twin.transfer(t_us, &reg, 1, want.data(), want.size()), Reply::ack);
    EXPECT_EQ(got, want) << "burst " << k;
  }
  // INT_STATUS clears when read: a device that saw the read more than once
  // (the byte served, then the transaction) would answer 0.
  EXPECT_EQ(read_registers(bus, 0x68, 0x3A, 1, 5000), std::vector<uint8_t>{0x01});
  EXPECT_EQ(device.register_value(Reg::int_status), 0x00);
  EXPECT_EQ(bus.transactions(), 6u);
  EXPECT_EQ(bus.mismatches(), 0u);
}

TEST(I2cTargetDevices, AbsentAndResettingDevicesAreNacked) {
  Mpu6050Emulator device(1);
  device.reset_time_us = 1000;
  I2cTargetDevices bus;
  ASSERT_TRUE(bus.attach(device));
  EXPECT_FALSE(bus.attach(device));  // the address is taken
  EXPECT_FALSE(bus.address(0x69, false, 0));
  bus.stop(kPsPerUs);
  write_register(bus, 0x68, 0x6B, 0x80, 10);  // DEVICE_RESET: refuses access for 1 ms
  EXPECT_FALSE(bus.address(0x68, true, 500 * kPsPerUs));
  bus.stop(501 * kPsPerUs);
  EXPECT_TRUE(bus.address(0x68, true, 1100 * kPsPerUs));
  bus.stop(1101 * kPsPerUs);
  device.faults().bus_stuck = true;
  EXPECT_FALSE(bus.address(0x68, false, 2000 * kPsPerUs));
  EXPECT_EQ(bus.stuck_replies(), 1u);
}

// A device whose byte k depends on how many bytes the master reads: the
// byte-level view cannot serve it exactly, and says so.
class LengthDependent final : public emulators::bus::I2cTarget {
 public:
  uint8_t address7() const override { return 0x10; }
  Reply transfer(emulators::bus::TimeUs, const uint8_t*, size_t, uint8_t* rx, size_t n_rx) override {
    for (size_t i = 0; i < n_rx; ++i) rx[i] = static_cast<uint8_t>(n_rx);
    return Reply::ack;
  }
};

TEST(I2cTargetDevices, AnswersThatDependOnTheReadLengthAreCountedAsMismatches) {
  LengthDependent device;
  I2cTargetDevices bus;
  ASSERT_TRUE(bus.attach(device));
  uint64_t t = 0;
  ASSERT_TRUE(bus.address(0x10, true, t));
  EXPECT_EQ(bus.read(t += kPsPerUs), 1);
  bus.read_acked(true, t);
  EXPECT_EQ(bus.read(t += kPsPerUs), 2);
  bus.read_acked(false, t);
  bus.stop(t + kPsPerUs);
  EXPECT_EQ(bus.mismatches(), 1u);
}

}  // namespace

// The OV7670 takes one register per SCCB transaction and refuses a
// transaction with no bytes (nack_data), which the address phase alone is:
// its address must still be ACKed. The detector's set-up as SCCB does it:
// the product id read as a pointer write, STOP, then a one-byte read.
TEST(I2cTargetDevices, AnOv7670AnswersItsAddressAndOneRegisterPerTransaction) {
  emulators::camera::Ov7670 sensor;
  I2cTargetDevices bus;
  ASSERT_TRUE(bus.attach(sensor));
  uint64_t t = 100 * kPsPerUs;
  ASSERT_TRUE(bus.address(0x21, false, t));
  ASSERT_TRUE(bus.write(0x0A, t += 20 * kPsPerUs));  // PID
  bus.stop(t += 3 * kPsPerUs);
  ASSERT_TRUE(bus.address(0x21, true, t += 20 * kPsPerUs));
  EXPECT_EQ(bus.read(t += 20 * kPsPerUs), 0x76);
  bus.read_acked(false, t);
  bus.stop(t += 3 * kPsPerUs);
  write_register(bus, 0x21, 0x11, 0x01, 300);  // CLKRC
  EXPECT_EQ(sensor.peek(0x11), 0x01);
  EXPECT_EQ(sensor.stats().writes, 1u);
  EXPECT_EQ(sensor.stats().reads, 1u);
  EXPECT_EQ(bus.transactions(), 3u);
  EXPECT_EQ(bus.mismatches(), 0u);
  EXPECT_FALSE(bus.address(0x22, false, 400 * kPsPerUs));  // nobody there
}
