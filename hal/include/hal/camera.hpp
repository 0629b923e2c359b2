#pragma once
// A DCMI-like camera port: the sensor (configured separately over SCCB/I2C)
// streams frames into a ring of buffers owned by the port; the firmware takes
// the newest complete frame, processes it in place, and gives it back.
#include <cstddef>
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/status.hpp"

namespace hal {

enum class PixelFormat : uint8_t {
  yuv422 = 0,  // Y0 U0 Y1 V0 ... (OV7670 TSLB/COM13 defaults), 2 bytes/px
  rgb565,      // 2 bytes/px, big-endian as the OV7670 sends it
  gray8,       // 1 byte/px (not an OV7670 mode; host-only test input)
};

struct CameraFormat {
  uint16_t width = 0;   // pixels per line as captured
  uint16_t height = 0;  // lines per frame
  PixelFormat format = PixelFormat::yuv422;
};

struct FrameView {
  const uint8_t* data = nullptr;
  uint16_t width = 0;
  uint16_t height = 0;
  uint32_t stride_bytes = 0;
  PixelFormat format = PixelFormat::yuv422;
  uint32_t sequence = 0;   // frames counted by the port since start()
  TimeUs captured_us = 0;  // end-of-frame (VSYNC) time
};

struct CameraStats {
  uint32_t frames = 0;
  uint32_t dropped = 0;   // complete frames overwritten before acquire()
  uint32_t errors = 0;    // sync or overrun errors reported by the port
};

class Camera {
 public:
  virtual ~Camera() = default;
  virtual Status start(const CameraFormat& format) = 0;
  virtual void stop() = 0;
  // Newest complete frame not yet taken; false if none since the last take.
  virtual bool acquire(FrameView& out) = 0;
  virtual void release() = 0;
  virtual CameraStats stats() const = 0;
};

}  // namespace hal
