// rig::endpoint::FcDeviceEndpoint: what it refuses, before any CAN is
// needed (label unit). Its service on vcan0: fc_device_endpoint_vcan_test.cpp.
#include <string>

#include "board_side.hpp"

namespace {

using rig::endpoint::FcDeviceEndpoint;
using rig::endpoint::testing::Pty;
using rig::endpoint::testing::wiring;

TEST(FcDeviceEndpoint, TheSameDeviceForBothUsartsIsRefused) {
  Pty a;
  std::string error;
  EXPECT_EQ(FcDeviceEndpoint::open("fc-firmware", wiring(a.path, a.path, "vcan0"), error), nullptr);
  EXPECT_NE(error.find("both " + a.path), std::string::npos) << error;
}

TEST(FcDeviceEndpoint, EachWireThatCannotBeOpenedIsNamed) {
  Pty a, b;
  std::string error;
  EXPECT_EQ(FcDeviceEndpoint::open("fc-firmware", wiring("/dev/null", b.path, "vcan0"), error), nullptr);
  EXPECT_NE(error.find("detector link (USART2)"), std::string::npos) << error;
  EXPECT_NE(error.find("/dev/null"), std::string::npos) << error;
  EXPECT_EQ(FcDeviceEndpoint::open("fc-firmware", wiring(a.path, "/nonexistent/tty", "vcan0"), error), nullptr);
  EXPECT_NE(error.find("console (USART3)"), std::string::npos) << error;
  EXPECT_NE(error.find("/nonexistent/tty"), std::string::npos) << error;
  EXPECT_EQ(FcDeviceEndpoint::open("fc-firmware", wiring(a.path, b.path, "nosuchcan9"), error), nullptr);
  EXPECT_NE(error.find("sensor bus"), std::string::npos) << error;
  EXPECT_NE(error.find("nosuchcan9"), std::string::npos) << error;
}

}  // namespace
