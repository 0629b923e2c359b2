#pragma once
// hal::Camera on the DCMI with DMA2 stream 1 (channel 1) into a pool of frame
// buffers (2..4, carved from the image's .frame_buffers section). Each frame
// is a snapshot capture into a buffer that is neither ready nor held by the
// firmware, re-armed from the DMA transfer-complete interrupt in the vertical
// blanking, so a frame the firmware holds is never written to (no tearing),
// and the newest complete frame replaces an older unread one (counted as
// dropped). With two buffers, capture pauses while one is held and the other
// is ready, and resumes on release().
#include <cstddef>
#include <cstdint>

#include "hal/camera.hpp"
#include "hal/stm32f4/frame_slots.hpp"
#include "hal/stm32f4/systick_clock.hpp"

namespace hal::stm32f4 {

class DcmiCamera final : public hal::Camera {
 public:
  static constexpr uint8_t kMaxBuffers = FrameSlots::kMaxBuffers;

  explicit DcmiCamera(const SysTickClock& clock) : clock_(clock) {}
  // Memory the DMA may reach (SRAM, not CCM); the image sets its size with
  // rig_board_image(... FRAME_BUFFER_BYTES n).
  void attach_buffers(uint8_t* memory, size_t bytes);

  hal::Status start(const hal::CameraFormat& format) override;
  void stop() override;
  bool acquire(hal::FrameView& out) override;
  void release() override;
  hal::CameraStats stats() const override;

  void on_dma_irq();   // DMA2 stream 1: a frame has landed
  void on_dcmi_irq();  // overrun, sync error, frame end (short-frame check)
  uint8_t buffer_count() const { return slots_.count(); }

 private:
  void arm(int8_t index);  // kNone: capture pauses
  void abort_dma();

  const SysTickClock& clock_;
  uint8_t* memory_ = nullptr;
  size_t memory_bytes_ = 0;
  hal::CameraFormat format_{};
  uint32_t frame_bytes_ = 0;
  bool running_ = false;
  FrameSlots slots_;  // changed by the handlers and, with interrupts masked, by the thread
  uint32_t sequence_[kMaxBuffers] = {};
  hal::TimeUs captured_us_[kMaxBuffers] = {};
  volatile uint32_t frames_ = 0, errors_ = 0;
};

}  // namespace hal::stm32f4
