// The detector board's entry point (the port's main() calls it), with the
// compiled-in parameters (DetectorParams defaults: 99x72, flight_model_params()).
#include "detector/detector.hpp"
#include "hal/board.hpp"

int firmware_main(hal::Board& board) {
  // Static, not on the stack: the model and frame buffers (~50 KB) would not
  // fit a board's stack. One board, one detector.
  static detector::Detector detector(board, detector::DetectorParams{});
  return detector.run();
}
