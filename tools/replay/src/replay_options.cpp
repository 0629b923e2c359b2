#include "tools/replay/replay_options.hpp"

#include <cstdlib>

namespace tools::replay {

std::string replay_usage() {
  return "usage: lgmd-replay VIDEO --csv OUT.csv [--size 99x72] [--params FILE.yaml] "
         "[--plot OUT.png] [--resample area|camera] [--all-frames]\n"
         "  VIDEO: anything OpenCV reads (avi, mp4, an image pattern like dir/%04d.png)\n"
         "  --resample camera: the detector firmware's box filter (frames up to 160 px wide,\n"
         "    e.g. a trial's camera/ frames), so they replay as the board saw them\n"
         "  --all-frames: fail (no CSV) when fewer frames can be read than the video declares\n"
         "    (a truncated file); without it that is a warning\n"
         "  writes one row per frame: frame,t_s,U,D,L,R,kappa,ffi,spike,collision,command\n";
}

bool parse_size(const std::string& text, int max_w, int max_h, int& w, int& h,
                std::string& error) {
  const size_t x = text.find('x');
  char* end = nullptr;
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) {
    error = "--size '" + text + "': expected WIDTHxHEIGHT, e.g. 99x72";
    return false;
  }
  const std::string ws = text.substr(0, x), hs = text.substr(x + 1);
  const long wv = std::strtol(ws.c_str(), &end, 10);
  if (*end != '\0') {
    error = "--size '" + text + "': width '" + ws + "' is not a number";
    return false;
  }
  const long hv = std::strtol(hs.c_str(), &end, 10);
  if (*end != '\0') {
    error = "--size '" + text + "': height '" + hs + "' is not a number";
    return false;
  }
  if (wv < 1 || wv > max_w || hv < 1 || hv > max_h) {
    error = "--size '" + text + "': must be between 1x1 and " + std::to_string(max_w) + "x" +
            std::to_string(max_h);
    return false;
  }
  w = static_cast<int>(wv);
  h = static_cast<int>(hv);
  return true;
}

bool parse_replay_options(int argc, const char* const* argv, ReplayOptions& out,
                          std::string& error) {
  ReplayOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](std::string& dst) {
      if (i + 1 >= argc) {
        error = a + ": needs a value";
        return false;
      }
      dst = argv[++i];
      return true;
    };
    if (a == "-h" || a == "--help") {
      o.help = true;
    } else if (a == "--all-frames") {
      o.all_frames = true;
    } else if (a == "--csv") {
      if (!value(o.csv_path)) return false;
    } else if (a == "--plot") {
      if (!value(o.plot_path)) return false;
    } else if (a == "--params") {
      if (!value(o.params_path)) return false;
    } else if (a == "--resample") {
      std::string r;
      if (!value(r)) return false;
      if (r == "area") o.resample = Resample::area;
      else if (r == "camera") o.resample = Resample::camera;
      else {
        error = "--resample: '" + r + "' is not one of area, camera";
        return false;
      }
    } else if (a == "--size") {
      std::string s;
      if (!value(s) || !parse_size(s, kReplayMaxWidth, kReplayMaxHeight, o.width, o.height, error))
        return false;
    } else if (!a.empty() && a[0] == '-') {
      error = "unknown option '" + a + "'";
      return false;
    } else if (o.video.empty()) {
      o.video = a;
    } else {
      error = "more than one VIDEO given ('" + o.video + "', '" + a + "')";
      return false;
    }
  }
  if (!o.help) {
    if (o.video.empty()) {
      error = "no VIDEO given";
      return false;
    }
    if (o.csv_path.empty()) {
      error = "--csv OUT.csv is required";
      return false;
    }
  }
  out = o;
  return true;
}

}  // namespace tools::replay
