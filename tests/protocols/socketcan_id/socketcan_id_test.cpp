#include "protocols/socketcan_id.hpp"
#include "protocols/can_record.hpp"

#include <gtest/gtest.h>

#if __has_include(<linux/can.h>)
#include <linux/can.h>
// The pure-integer constants must be Linux's, checked against its own header.
static_assert(protocols::kLinuxCanEffFlag == CAN_EFF_FLAG);
static_assert(protocols::kLinuxCanRtrFlag == CAN_RTR_FLAG);
static_assert(protocols::kLinuxCanErrFlag == CAN_ERR_FLAG);
static_assert(protocols::kLinuxCanSffMask == CAN_SFF_MASK);
static_assert(protocols::kLinuxCanEffMask == CAN_EFF_MASK);
static_assert(protocols::kLinuxCanMaxDlen == CAN_MAX_DLEN);
static_assert(sizeof(struct can_frame) == protocols::kCanRecordBytes);
#endif

namespace {

using namespace protocols;

CanFrame frame(uint32_t id, bool extended, bool remote) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.remote = remote;
  return f;
}

TEST(SocketCanId, FlagValuesAreLinuxs) {
  // <linux/can.h>: CAN_EFF_FLAG 0x80000000U, CAN_RTR_FLAG 0x40000000U,
  // CAN_ERR_FLAG 0x20000000U, CAN_SFF_MASK 0x7FF, CAN_EFF_MASK 0x1FFFFFFF.
  EXPECT_EQ(kLinuxCanEffFlag, 0x80000000u);
  EXPECT_EQ(kLinuxCanRtrFlag, 0x40000000u);
  EXPECT_EQ(kLinuxCanErrFlag, 0x20000000u);
  EXPECT_EQ(kLinuxCanSffMask, 0x7FFu);
  EXPECT_EQ(kLinuxCanEffMask, 0x1FFFFFFFu);
}

TEST(SocketCanId, ToCanIdSetsFlags) {
  EXPECT_EQ(to_socketcan_id(frame(0x123, false, false)), 0x123u);
  EXPECT_EQ(to_socketcan_id(frame(0x123, false, true)), 0x40000123u);
  EXPECT_EQ(to_socketcan_id(frame(0x01010700, true, false)), 0x81010700u);
  EXPECT_EQ(to_socketcan_id(frame(0x1FFFFFFF, true, true)), 0xDFFFFFFFu);
  // A standard frame's id is masked to 11 bits: no flag bit can leak in.
  EXPECT_EQ(to_socketcan_id(frame(0xE0000123, false, false)), 0x123u);
  EXPECT_EQ(to_socketcan_id(frame(0xFFFFFFFF, true, false)), 0x9FFFFFFFu);
}

TEST(SocketCanId, FromCanIdMasksFlags) {
  CanFrame f;
  ASSERT_EQ(from_socketcan_id(0x81010700u, f), SocketCanIdResult::ok);
  EXPECT_EQ(f.id, 0x01010700u);
  EXPECT_TRUE(f.extended);
  EXPECT_FALSE(f.remote);
  ASSERT_EQ(from_socketcan_id(0x400007FFu, f), SocketCanIdResult::ok);
  EXPECT_EQ(f.id, 0x7FFu);
  EXPECT_FALSE(f.extended);
  EXPECT_TRUE(f.remote);
  ASSERT_EQ(from_socketcan_id(0x00000000u, f), SocketCanIdResult::ok);
  EXPECT_EQ(f.id, 0u);
  EXPECT_FALSE(f.extended);
  EXPECT_FALSE(f.remote);
}

TEST(SocketCanId, ErrorFramesAndOversizedStandardIdsAreRejected) {
  CanFrame f;
  f.id = 0x55;
  EXPECT_EQ(from_socketcan_id(0x20000004u, f), SocketCanIdResult::error_frame);
  EXPECT_EQ(from_socketcan_id(0xA0000004u, f), SocketCanIdResult::error_frame);
  EXPECT_EQ(from_socketcan_id(0x00000800u, f), SocketCanIdResult::bad_std_id);
  EXPECT_EQ(f.id, 0x55u) << "out is untouched on error";
}

TEST(SocketCanId, RoundTripAtTheEdgesOfBothIdWidths) {
  for (uint32_t id : {0u, 1u, 0x7FEu, 0x7FFu}) {
    for (bool remote : {false, true}) {
      CanFrame back;
      ASSERT_EQ(from_socketcan_id(to_socketcan_id(frame(id, false, remote)), back), SocketCanIdResult::ok);
      EXPECT_EQ(back.id, id);
      EXPECT_FALSE(back.extended);
      EXPECT_EQ(back.remote, remote);
    }
  }
  for (uint32_t id : {0u, 0x7FFu, 0x800u, 0x1FFFFFFEu, 0x1FFFFFFFu}) {
    for (bool remote : {false, true}) {
      CanFrame back;
      ASSERT_EQ(from_socketcan_id(to_socketcan_id(frame(id, true, remote)), back), SocketCanIdResult::ok);
      EXPECT_EQ(back.id, id);
      EXPECT_TRUE(back.extended);
      EXPECT_EQ(back.remote, remote);
    }
  }
}

}  // namespace
