// The detector board's entry point (the port's main() calls it), with the
// compiled-in parameters (DetectorParams defaults: 99x72, flight_model_params()).
#include "detector/detector.hpp"
#include "hal/board.hpp"

// The detector's statistics, found by this symbol in a board image's RAM by
// a debugger or the rig's STM32F407 emulator (detector/detector_stats.hpp):
// the C-LGMD's cycles per frame on the M4 are read there, not sent on the link.
extern "C" {
const detector::DetectorStats* volatile lgmd_detector_stats = nullptr;
}

int firmware_main(hal::Board& board) {
  // Static, not on the stack: the model and frame buffers (~50 KB) would not
  // fit a board's stack. One board, one detector.
  static detector::Detector detector(board, detector::DetectorParams{});
  lgmd_detector_stats = &detector.stats();
  return detector.run();
}
