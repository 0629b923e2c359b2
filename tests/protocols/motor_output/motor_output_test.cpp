// Motor-output frames (protocols/motor_output.hpp): the id and bytes as
// documented, a round trip for every channel, and every malformed frame refused.
#include "protocols/motor_output.hpp"

#include <gtest/gtest.h>

#include "protocols/sensor_bus.hpp"

using protocols::CanFrame;
using protocols::MotorOutput;

TEST(MotorOutput, BytesAreAsDocumented) {
  const CanFrame f = protocols::encode_motor_output(MotorOutput{0x01, 3, 1500, 0x01020304});
  EXPECT_TRUE(f.extended);
  EXPECT_FALSE(f.remote);
  EXPECT_EQ(f.id, 0x03010003u);
  ASSERT_EQ(f.dlc, 6);
  const uint8_t want[6] = {0xDC, 0x05, 0x04, 0x03, 0x02, 0x01};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(f.data[i], want[i]) << i;
}

TEST(MotorOutput, EveryChannelRoundTrips) {
  for (uint8_t ch = 0; ch <= protocols::kMotorOutputMaxChannel; ++ch) {
    const MotorOutput in{0x02, ch, static_cast<uint16_t>(1000 + 111 * ch), 4000000000u};
    MotorOutput out;
    ASSERT_TRUE(protocols::parse_motor_output(protocols::encode_motor_output(in), out)) << int(ch);
    EXPECT_EQ(out.node, in.node);
    EXPECT_EQ(out.channel, in.channel);
    EXPECT_EQ(out.pulse_us, in.pulse_us);
    EXPECT_EQ(out.time_ms, in.time_ms);
  }
}

TEST(MotorOutput, MalformedFramesAreRefused) {
  const CanFrame good = protocols::encode_motor_output(MotorOutput{1, 0, 1200, 5});
  MotorOutput out;
  CanFrame f = good;
  f.extended = false;
  EXPECT_FALSE(protocols::parse_motor_output(f, out)) << "standard id";
  f = good;
  f.remote = true;
  EXPECT_FALSE(protocols::parse_motor_output(f, out)) << "remote";
  f = good;
  f.dlc = 5;
  EXPECT_FALSE(protocols::parse_motor_output(f, out)) << "short";
  f = good;
  f.id |= 0x0100;
  EXPECT_FALSE(protocols::parse_motor_output(f, out)) << "reserved byte";
  f = good;
  f.id = (f.id & ~0xFFu) | 8;
  EXPECT_FALSE(protocols::parse_motor_output(f, out)) << "channel 8";
  f = good;
  f.id = (f.id & 0x00FFFFFFu) | (0x01u << 24);
  EXPECT_FALSE(protocols::parse_motor_output(f, out)) << "a sensor-bus request's kind";
}

TEST(MotorOutput, IsNeverASensorBusFrame) {
  // The master keeps non-sensor frames for the firmware; the rig must not
  // take a motor output for a request.
  protocols::SensorCanId id;
  EXPECT_FALSE(protocols::parse_sensor_can_id(protocols::encode_motor_output(MotorOutput{1, 2, 1500, 0}), id));
}
