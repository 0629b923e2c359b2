#pragma once
// The detector's own statistics (Detector::stats()), and where a debugger
// finds them in a board image's RAM: the image exports the pointer
// `lgmd_detector_stats` (app/firmware_main.cpp), and the offsets below are
// checked here, so the board build (arm-none-eabi) and a host reader agree
// on them. The rig's STM32F407 emulator reads the C-LGMD's cycles per frame
// this way (rig/trial/board_detector.hpp), as one would over SWD.
#include <cstddef>
#include <cstdint>

#include "detector/ov7670_setup.hpp"

namespace detector {

struct DetectorStats {
  uint32_t frames_captured = 0;    // frames taken from the camera port
  uint32_t frames_processed = 0;   // frames that produced a result
  uint32_t frames_rejected = 0;    // wrong size/format from the port
  uint32_t results_sent = 0;
  uint32_t heartbeats_sent = 0;
  uint32_t link_tx_dropped = 0;    // frames the TX queue could not take
  uint32_t camera_setups = 0;      // set-up attempts
  uint32_t camera_setup_failures = 0;
  uint32_t stalls = 0;             // times the camera went quiet
  CameraSetupResult last_setup{};
  uint32_t param_sets_received = 0;   // LgmdParamSet frames decoded on RX
  uint32_t param_sets_applied = 0;    // accepted and applied (a model reset each)
  uint32_t param_sets_rejected = 0;   // refused: the parameters in force stayed
  uint32_t param_acks_sent = 0;
  uint32_t last_compute_cycles = 0;
  uint32_t max_compute_cycles = 0;
  // Sum of every frame's compute cycles since boot: the mean per frame is
  // this over frames_processed.
  uint64_t total_compute_cycles = 0;
};

// Byte offsets of the figures a debugger reads (the same on the board and
// the host: every field before them is 32-bit or a struct of them).
namespace stats_layout {
constexpr uint32_t kFramesCaptured = 0;
constexpr uint32_t kFramesProcessed = 4;
constexpr uint32_t kLastComputeCycles = 60;
constexpr uint32_t kMaxComputeCycles = 64;
constexpr uint32_t kTotalComputeCycles = 72;
constexpr uint32_t kBytes = 80;
}  // namespace stats_layout
static_assert(offsetof(DetectorStats, frames_captured) == stats_layout::kFramesCaptured);
static_assert(offsetof(DetectorStats, frames_processed) == stats_layout::kFramesProcessed);
static_assert(offsetof(DetectorStats, last_compute_cycles) == stats_layout::kLastComputeCycles);
static_assert(offsetof(DetectorStats, max_compute_cycles) == stats_layout::kMaxComputeCycles);
static_assert(offsetof(DetectorStats, total_compute_cycles) == stats_layout::kTotalComputeCycles);
static_assert(sizeof(DetectorStats) == stats_layout::kBytes);

}  // namespace detector
