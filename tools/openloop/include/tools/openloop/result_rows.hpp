#pragma once
// A decoded detector-link result as a row of lgmd-replay's CSV.
#include <cstdint>

#include "protocols/detector_link.hpp"
#include "tools/replay/result_csv.hpp"

namespace tools::openloop {

// frame: the camera frame's index in the stimulus (0-based); fps as
// lgmd-replay stamps t_s (the video's declared rate, else the model's).
tools::replay::ResultRow to_row(const protocols::LgmdResult& r, uint32_t frame, float fps);

}  // namespace tools::openloop
