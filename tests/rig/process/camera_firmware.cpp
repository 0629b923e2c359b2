// Camera test firmware: starts a 16x8 gray8 camera and, for every frame it
// acquires, writes on USART1: sequence (u32), captured_us (u64), the time it
// took the frame (u64), and the sum of its pixels (u32), little-endian.
#include "hal/board.hpp"

namespace {
void put(hal::Uart& u, uint64_t v, int bytes) {
  uint8_t b[8];
  for (int i = 0; i < bytes; ++i) b[i] = static_cast<uint8_t>(v >> (8 * i));
  u.write(b, static_cast<size_t>(bytes));
}
}  // namespace

int firmware_main(hal::Board& board) {
  hal::Camera* cam = board.camera();
  hal::Uart* out = board.usart(1);
  if (cam == nullptr || out == nullptr) return 1;
  if (cam->start({16, 8, hal::PixelFormat::gray8}) != hal::Status::ok) return 2;
  while (board.running()) {
    hal::FrameView f;
    if (cam->acquire(f)) {
      uint32_t sum = 0;
      for (uint16_t y = 0; y < f.height; ++y)
        for (uint16_t x = 0; x < f.width; ++x) sum += f.data[y * f.stride_bytes + x];
      put(*out, f.sequence, 4);
      put(*out, f.captured_us, 8);
      put(*out, board.clock().now_us(), 8);
      put(*out, sum, 4);
      cam->release();
    }
    board.clock().sleep_until_us(board.clock().now_us() + 10);
  }
  return 0;
}
