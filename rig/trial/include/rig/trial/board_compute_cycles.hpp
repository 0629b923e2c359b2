#pragma once
#include <cstdint>
#include <string>

namespace rig::trial {

// The C-LGMD's compute cycles on the board image, as the detector keeps
// them (detector/detector_stats.hpp), read from the emulated RAM through
// the image's lgmd_detector_stats symbol as a debugger would.
struct BoardComputeCycles {
  bool read = false;
  std::string why_not;  // when !read
  uint32_t frames_processed = 0;
  uint32_t last = 0, max = 0;
  uint64_t total = 0;
  double mean() const { return frames_processed > 0 ? static_cast<double>(total) / frames_processed : 0.0; }
};

}  // namespace rig::trial
