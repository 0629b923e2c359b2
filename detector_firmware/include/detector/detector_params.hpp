#pragma once
// The detector firmware's parameter table (one per module): each with its
// unit, range and source. The model's own parameters are lgmd::Params.
#include <cstdint>

#include "detector/board_pinout.hpp"
#include "detector/flight_params.hpp"
#include "detector/ov7670_setup.hpp"
#include "lgmd/model.hpp"
#include "lgmd/params.hpp"

namespace detector {

struct DetectorParams {
  // Model size.  [px], 1..128 x 1..96 (box down-sampled from the camera's
  // 160x120), or exactly 160x120 (the frame read in place).
  // Source: Colias LGMD board code, 99x72 (docs/lgmd_model.md, "Defaults").
  uint16_t model_width = lgmd::kDefaultWidth;
  uint16_t model_height = lgmd::kDefaultHeight;
  // The flight-tuned C-LGMD parameters (flight_params.hpp says why they differ).
  lgmd::Params model = flight_model_params();

  // Pin-out (board_pinout.hpp): result link and SCCB bus.
  uint8_t link_usart = pinout::kLinkUsart;
  uint8_t sccb_i2c = pinout::kSccbI2c;

  // Main-loop poll period: bounds the capture-to-result latency.  [us], 100..10000.
  // 1 ms keeps it far below the 33.3 ms frame period.
  uint32_t poll_us = 1'000;
  // No frame-complete for this long after the last one (or after start):
  // camera_stalled.  [us]. Source: protocols/detector_link.hpp, 2 frame periods.
  uint32_t stall_after_us = 2 * kCameraFramePeriodUs;
  // A camera that is not configured, or stalled this long, is set up again
  // from reset.  [us], >= stall_after_us. Chosen: 1 s (one heartbeat).
  uint32_t camera_retry_us = 1'000'000;
  // Heartbeat period.  [us]. Source: protocols/detector_link.hpp, 1 Hz.
  uint32_t heartbeat_us = 1'000'000;
};

}  // namespace detector
