#pragma once
// Command line of lgmd-replay:
//   lgmd-replay VIDEO --csv OUT.csv [--size 99x72] [--params FILE] [--plot OUT.png]
//               [--resample area|camera]
#include <string>

#include "tools/replay/video_source.hpp"

namespace tools::replay {

// The largest model lgmd-replay builds (host only; the board's is 160x120).
inline constexpr int kReplayMaxWidth = 640;
inline constexpr int kReplayMaxHeight = 480;

struct ReplayOptions {
  std::string video;
  std::string csv_path;
  std::string params_path;  // empty: lgmd::Params{} defaults
  std::string plot_path;    // empty: no plot
  Resample resample = Resample::area;  // camera: the detector firmware's box filter
  int width = 99;
  int height = 72;
  bool help = false;
  bool all_frames = false;  // --all-frames: fewer frames than the container declares is an error
};

std::string replay_usage();

// False with `error` naming the bad argument.
bool parse_replay_options(int argc, const char* const* argv, ReplayOptions& out,
                          std::string& error);

// "WxH" with 1 <= W <= max_w, 1 <= H <= max_h.
bool parse_size(const std::string& text, int max_w, int max_h, int& w, int& h,
                std::string& error);

}  // namespace tools::replay
