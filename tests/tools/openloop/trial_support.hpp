#pragma once
// Shared by the open-loop trials: run lgmd-openloop's work and lgmd-replay's
// on the same video and check that they agree frame by frame.
#include <string>

#include "tools/openloop/openloop_run.hpp"

namespace openloop_test {

// Runs the open-loop trial (through the lgmd-detector process) and
// lgmd-replay on `video` at 99x72, into `dir`; EXPECTs, frame by frame:
// the CSVs are the same text, and every decoded float is bit-equal to the
// model's output on lgmd-replay's frames. Returns the open-loop summary.
// Without params_path both run the detector's flight set (lgmd-replay
// --params detector-flight.yaml, lgmd-openloop the compiled-in set); with it,
// both get `--params params_path` (lgmd-openloop sends it to the firmware,
// which must acknowledge exactly that set). With board_image the detector
// is that board image in the STM32F407 emulator instead of its host build.
tools::openloop::OpenloopSummary expect_equal_to_replay(const std::string& video, const std::string& dir,
                                                        const std::string& params_path = "",
                                                        const std::string& board_image = "");

tools::openloop::OpenloopOptions trial_options(const std::string& video, const std::string& csv);

std::string read_text(const std::string& path);

}  // namespace openloop_test
