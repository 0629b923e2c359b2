// The camera shared-memory layout: a written header reads back, and every
// inconsistency is named.
#include "protocols/camera_shm.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace cs = protocols::camera_shm;

TEST(CameraShm, LayoutOfTheDetectorMode) {
  cs::Layout l;
  ASSERT_TRUE(cs::make_layout(0, 99, 72, 4, l));
  EXPECT_EQ(l.stride_bytes, 198u);
  EXPECT_EQ(l.frame_bytes, 198u * 72);
  EXPECT_EQ(l.slot_pitch_bytes % 64, 0u);
  EXPECT_GE(l.slot_pitch_bytes, 32u + 198u * 72);
  EXPECT_EQ(cs::slot_offset(l, 0), 64u);
  EXPECT_EQ(cs::slot_pixels_offset(l, 1), 64u + l.slot_pitch_bytes + 32u);
  EXPECT_EQ(cs::total_bytes(l), 64u + 4u * l.slot_pitch_bytes);
}

TEST(CameraShm, HeaderRoundTrips) {
  cs::Layout l;
  ASSERT_TRUE(cs::make_layout(2, 160, 120, 3, l));
  std::vector<uint8_t> shm(cs::total_bytes(l));
  ASSERT_TRUE(cs::write_header(l, shm.data(), shm.size()));
  EXPECT_EQ(shm[0], 'L');
  EXPECT_EQ(shm[3], 'M');
  cs::Layout back;
  ASSERT_EQ(cs::read_header(shm.data(), shm.size(), back), cs::LayoutError::none);
  EXPECT_EQ(back.width, 160);
  EXPECT_EQ(back.height, 120);
  EXPECT_EQ(back.slot_count, 3);
  EXPECT_EQ(back.stride_bytes, 160u);

  cs::write_slot_header({17, 566666}, shm.data() + cs::slot_offset(l, 2));
  const cs::SlotHeader h = cs::read_slot_header(shm.data() + cs::slot_offset(l, 2));
  EXPECT_EQ(h.sequence, 17u);
  EXPECT_EQ(h.captured_us, 566666u);

  cs::write_latest(17, 2, shm.data());
  uint32_t seq = 0, slot = 0;
  cs::read_latest(shm.data(), seq, slot);
  EXPECT_EQ(seq, 17u);
  EXPECT_EQ(slot, 2u);
}

TEST(CameraShm, BadHeadersAreNamed) {
  cs::Layout l;
  ASSERT_TRUE(cs::make_layout(0, 99, 72, 2, l));
  std::vector<uint8_t> shm(cs::total_bytes(l));
  ASSERT_TRUE(cs::write_header(l, shm.data(), shm.size()));
  cs::Layout out;
  EXPECT_EQ(cs::read_header(shm.data(), shm.size() - 1, out), cs::LayoutError::too_small);
  EXPECT_EQ(cs::read_header(shm.data(), 10, out), cs::LayoutError::too_small);
  auto magic = shm;
  magic[0] = 'X';
  EXPECT_EQ(cs::read_header(magic.data(), magic.size(), out), cs::LayoutError::bad_magic);
  auto version = shm;
  version[4] = 9;
  EXPECT_EQ(cs::read_header(version.data(), version.size(), out), cs::LayoutError::bad_version);
  auto format = shm;
  format[5] = 3;
  EXPECT_EQ(cs::read_header(format.data(), format.size(), out), cs::LayoutError::bad_format);
  auto stride = shm;
  stride[12] = 1;  // stride below width * 2
  stride[13] = 0;
  EXPECT_EQ(cs::read_header(stride.data(), stride.size(), out), cs::LayoutError::bad_geometry);
  EXPECT_FALSE(cs::make_layout(0, 0, 72, 2, out));
  EXPECT_FALSE(cs::make_layout(0, 99, 72, cs::kMaxSlots + 1, out));
  std::vector<uint8_t> small(100);
  EXPECT_FALSE(cs::write_header(l, small.data(), small.size()));
}
