#pragma once
// lgmd-replay's work, callable from tests: video -> model -> CSV (+ plot).
#include <iosfwd>
#include <string>

#include "tools/replay/replay_options.hpp"

namespace tools::replay {

struct ReplaySummary {
  uint32_t frames = 0;
  uint32_t frames_declared = 0;  // by the container; 0: it declares none
  int first_collision_frame = -1;  // -1: none
  std::string first_command = "none";
  uint32_t collision_frames = 0;
};

// Returns the process exit code (0 ok, 1 bad input or I/O error); errors go
// to `err` and leave no CSV (and no plot) behind.
int run_replay(const ReplayOptions& options, std::ostream& out, std::ostream& err,
               ReplaySummary* summary = nullptr);

}  // namespace tools::replay
