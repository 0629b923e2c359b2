// Byte layout of the camera shared-memory object (camera_shm.hpp).
#include "protocols/camera_shm.hpp"

namespace protocols::camera_shm {
namespace {

constexpr uint8_t kMagic[4] = {'L', 'G', 'C', 'M'};
constexpr uint32_t kSlotAlignBytes = 64;

void put16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void put32(uint8_t* p, uint32_t v) {
  put16(p, static_cast<uint16_t>(v));
  put16(p + 2, static_cast<uint16_t>(v >> 16));
}
void put64(uint8_t* p, uint64_t v) {
  put32(p, static_cast<uint32_t>(v));
  put32(p + 4, static_cast<uint32_t>(v >> 32));
}
uint16_t get16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint32_t get32(const uint8_t* p) {
  return static_cast<uint32_t>(get16(p)) | (static_cast<uint32_t>(get16(p + 2)) << 16);
}
uint64_t get64(const uint8_t* p) {
  return static_cast<uint64_t>(get32(p)) | (static_cast<uint64_t>(get32(p + 4)) << 32);
}

bool geometry_ok(const Layout& l) {
  if (l.pixel_format > 2) return false;
  if (l.width == 0 || l.width > kMaxWidth || l.height == 0 || l.height > kMaxHeight) return false;
  if (l.slot_count == 0 || l.slot_count > kMaxSlots) return false;
  if (l.stride_bytes < l.width * bytes_per_pixel(l.pixel_format)) return false;
  if (l.frame_bytes != l.stride_bytes * l.height) return false;
  if (l.slot_pitch_bytes < kSlotHeaderBytes + l.frame_bytes) return false;
  return l.slot_pitch_bytes % kSlotAlignBytes == 0;
}

}  // namespace

const char* to_string(LayoutError e) {
  switch (e) {
    case LayoutError::none: return "none";
    case LayoutError::too_small: return "shared memory smaller than its layout";
    case LayoutError::bad_magic: return "bad magic (expected LGCM)";
    case LayoutError::bad_version: return "bad version";
    case LayoutError::bad_format: return "unknown pixel format";
    case LayoutError::bad_geometry: return "inconsistent geometry";
  }
  return "?";
}

bool make_layout(uint8_t pixel_format, uint16_t width, uint16_t height, uint16_t slot_count,
                 Layout& out) {
  Layout l;
  l.pixel_format = pixel_format;
  l.width = width;
  l.height = height;
  l.slot_count = slot_count;
  l.stride_bytes = static_cast<uint32_t>(width) * bytes_per_pixel(pixel_format);
  l.frame_bytes = l.stride_bytes * height;
  const uint32_t raw = static_cast<uint32_t>(kSlotHeaderBytes) + l.frame_bytes;
  l.slot_pitch_bytes = (raw + kSlotAlignBytes - 1) / kSlotAlignBytes * kSlotAlignBytes;
  if (!geometry_ok(l)) return false;
  out = l;
  return true;
}

size_t total_bytes(const Layout& layout) {
  return kHeaderBytes + static_cast<size_t>(layout.slot_count) * layout.slot_pitch_bytes;
}

size_t slot_offset(const Layout& layout, uint16_t slot) {
  return kHeaderBytes + static_cast<size_t>(slot) * layout.slot_pitch_bytes;
}

size_t slot_pixels_offset(const Layout& layout, uint16_t slot) {
  return slot_offset(layout, slot) + kSlotHeaderBytes;
}

bool write_header(const Layout& layout, uint8_t* shm, size_t n) {
  if (!geometry_ok(layout) || n < total_bytes(layout)) return false;
  for (size_t i = 0; i < kHeaderBytes; ++i) shm[i] = 0;
  for (size_t i = 0; i < 4; ++i) shm[i] = kMagic[i];
  shm[4] = kCameraShmVersion;
  shm[5] = layout.pixel_format;
  put16(shm + 6, layout.slot_count);
  put16(shm + 8, layout.width);
  put16(shm + 10, layout.height);
  put32(shm + 12, layout.stride_bytes);
  put32(shm + 16, layout.frame_bytes);
  put32(shm + 20, layout.slot_pitch_bytes);
  return true;
}

LayoutError read_header(const uint8_t* shm, size_t n, Layout& out) {
  if (n < kHeaderBytes) return LayoutError::too_small;
  for (size_t i = 0; i < 4; ++i)
    if (shm[i] != kMagic[i]) return LayoutError::bad_magic;
  if (shm[4] != kCameraShmVersion) return LayoutError::bad_version;
  Layout l;
  l.pixel_format = shm[5];
  if (l.pixel_format > 2) return LayoutError::bad_format;
  l.slot_count = get16(shm + 6);
  l.width = get16(shm + 8);
  l.height = get16(shm + 10);
  l.stride_bytes = get32(shm + 12);
  l.frame_bytes = get32(shm + 16);
  l.slot_pitch_bytes = get32(shm + 20);
  if (!geometry_ok(l)) return LayoutError::bad_geometry;
  if (n < total_bytes(l)) return LayoutError::too_small;
  out = l;
  return LayoutError::none;
}

void write_slot_header(const SlotHeader& h, uint8_t* slot) {
  for (size_t i = 0; i < kSlotHeaderBytes; ++i) slot[i] = 0;
  put32(slot, h.sequence);
  put64(slot + 8, h.captured_us);
}

SlotHeader read_slot_header(const uint8_t* slot) {
  SlotHeader h;
  h.sequence = get32(slot);
  h.captured_us = get64(slot + 8);
  return h;
}

void write_latest(uint32_t sequence, uint32_t slot, uint8_t* shm) {
  put32(shm + 28, slot);
  put32(shm + 24, sequence);
}

void read_latest(const uint8_t* shm, uint32_t& sequence, uint32_t& slot) {
  sequence = get32(shm + 24);
  slot = get32(shm + 28);
}

}  // namespace protocols::camera_shm
