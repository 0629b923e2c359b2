// The CAN interface check on vcan0 (label socketcan: run where vcan0 exists,
// inside User-Mode Linux in CI).
#include <gtest/gtest.h>

#include "rig/device/can_interface.hpp"

namespace rig::device {
namespace {

TEST(CanInterfaceSocketCan, Vcan0IsUpAndUsableWithoutAControllerState) {
  std::string error;
  const auto st = read_can_interface("vcan0", error);
  ASSERT_TRUE(st) << error;
  EXPECT_EQ(st->kind, "vcan");
  EXPECT_TRUE(st->is_can());
  EXPECT_TRUE(st->admin_up);
  EXPECT_GT(st->index, 0);
  EXPECT_FALSE(st->can_state.has_value());  // vcan has no controller, so no bus-off either
  EXPECT_TRUE(st->usable()) << st->problem();
  EXPECT_NE(st->operstate, "unreadable");
  EXPECT_NE(st->summary().find("vcan0: up, kind vcan"), std::string::npos) << st->summary();
}

}  // namespace
}  // namespace rig::device
