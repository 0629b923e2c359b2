#pragma once
// The layout of the POSIX shared-memory object through which the rig's video
// injector hands camera frames to a host firmware's DCMI-like port
// (`--camera-shm=NAME`). The rig creates and sizes the object; the port maps
// it read-only. All fields little-endian, read and written byte by byte.
//
//   offset 0, header (kHeaderBytes = 64):
//     [0:4]   magic "LGCM"
//     [4]     version (kCameraShmVersion)
//     [5]     pixel format (values of hal::PixelFormat: 0 yuv422, 1 rgb565, 2 gray8)
//     [6:8]   slot_count u16 (1..kMaxSlots)
//     [8:10]  width u16 (pixels)
//     [10:12] height u16 (lines)
//     [12:16] stride_bytes u32 (bytes per line, >= width * bytes per pixel)
//     [16:20] frame_bytes u32 (= stride_bytes * height)
//     [20:24] slot_pitch_bytes u32 (slot header + frame, rounded up to 64)
//     [24:28] latest_sequence u32 (free-running mode: last frame published, 0 none)
//     [28:32] latest_slot u32
//     [32:64] reserved (0)
//   offset 64 + k * slot_pitch_bytes, slot k:
//     [0:4]   sequence u32 (0 while the writer fills the slot)
//     [4:8]   reserved
//     [8:16]  captured_us u64 (VSYNC time, simulated us)
//     [16:32] reserved
//     [32:..] frame_bytes of pixels, line after line at stride_bytes
//
// In lockstep the Grant's FrameEvent names the slot and sequence, and the
// socket's ordering makes the writes visible; the port copies the frame out
// when the grant arrives, so the rig may reuse every slot after the Done.
#include <cstddef>
#include <cstdint>

namespace protocols::camera_shm {

constexpr uint8_t kCameraShmVersion = 1;
constexpr size_t kHeaderBytes = 64;
constexpr size_t kSlotHeaderBytes = 32;
constexpr uint16_t kMaxSlots = 8;
constexpr uint16_t kMaxWidth = 640;
constexpr uint16_t kMaxHeight = 480;

struct Layout {
  uint8_t pixel_format = 0;
  uint16_t slot_count = 0;
  uint16_t width = 0;
  uint16_t height = 0;
  uint32_t stride_bytes = 0;
  uint32_t frame_bytes = 0;
  uint32_t slot_pitch_bytes = 0;
};

struct SlotHeader {
  uint32_t sequence = 0;
  uint64_t captured_us = 0;
};

enum class LayoutError : uint8_t {
  none = 0,
  too_small,     // buffer shorter than the header or than the slots it declares
  bad_magic,
  bad_version,
  bad_format,    // pixel format unknown
  bad_geometry,  // width/height/stride/slot count out of range or inconsistent
};
const char* to_string(LayoutError e);

constexpr uint32_t bytes_per_pixel(uint8_t pixel_format) { return pixel_format == 2 ? 1u : 2u; }

// Fills in stride, frame_bytes and slot_pitch for a tight layout; false if out of range.
bool make_layout(uint8_t pixel_format, uint16_t width, uint16_t height, uint16_t slot_count,
                 Layout& out);
// Bytes the whole object needs.
size_t total_bytes(const Layout& layout);
size_t slot_offset(const Layout& layout, uint16_t slot);
size_t slot_pixels_offset(const Layout& layout, uint16_t slot);

// Writes the header (latest_sequence = 0) into the first kHeaderBytes.
bool write_header(const Layout& layout, uint8_t* shm, size_t n);
// Reads and checks the header; `n` is the mapped size.
LayoutError read_header(const uint8_t* shm, size_t n, Layout& out);

void write_slot_header(const SlotHeader& h, uint8_t* slot);
SlotHeader read_slot_header(const uint8_t* slot);
void write_latest(uint32_t sequence, uint32_t slot, uint8_t* shm);
void read_latest(const uint8_t* shm, uint32_t& sequence, uint32_t& slot);

}  // namespace protocols::camera_shm
