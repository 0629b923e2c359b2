// The CAN interface check where no CAN interface is needed: a missing
// interface and a non-CAN one (lo) are refused with their names.
#include "rig/device/can_interface.hpp"

#include <gtest/gtest.h>

namespace rig::device {
namespace {

TEST(CanInterface, AMissingInterfaceIsNamed) {
  std::string error;
  EXPECT_FALSE(read_can_interface("nocan7", error));
  EXPECT_NE(error.find("nocan7"), std::string::npos) << error;
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
}

TEST(CanInterface, AnInvalidNameIsRefused) {
  std::string error;
  EXPECT_FALSE(read_can_interface("a-name-longer-than-ifnamsiz", error));
  EXPECT_NE(error.find("a-name-longer-than-ifnamsiz"), std::string::npos) << error;
}

TEST(CanInterface, LoopbackExistsButIsNotCan) {
  std::string error;
  const auto st = read_can_interface("lo", error);
  ASSERT_TRUE(st) << error;
  EXPECT_TRUE(st->admin_up);
  EXPECT_FALSE(st->is_can());
  EXPECT_FALSE(st->usable());
  EXPECT_NE(st->problem().find("lo is not a CAN interface"), std::string::npos) << st->problem();
  EXPECT_FALSE(st->can_state.has_value());
}

TEST(CanInterface, BusOffIsAProblemNamingTheInterface) {
  CanInterfaceStatus st;
  st.name = "can0";
  st.kind = "can";
  st.admin_up = true;
  st.can_state = CanState::error_active;
  EXPECT_TRUE(st.usable()) << st.problem();
  st.can_state = CanState::error_passive;
  EXPECT_TRUE(st.usable());
  st.can_state = CanState::bus_off;
  EXPECT_TRUE(st.bus_off());
  EXPECT_FALSE(st.usable());
  EXPECT_NE(st.problem().find("can0 is bus-off"), std::string::npos) << st.problem();
  EXPECT_NE(st.summary().find("bus-off"), std::string::npos) << st.summary();
  st.can_state = CanState::error_active;
  st.admin_up = false;
  EXPECT_NE(st.problem().find("can0 is down"), std::string::npos) << st.problem();
}

}  // namespace
}  // namespace rig::device
