#include "tools/stimgen/stimgen_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace tools::stimgen {

std::string stimgen_usage() {
  return "usage: lgmd-stimgen --out FILE.avi|PATTERN%04d.png [options]\n"
         "  --kind approach|recede|translate|flicker|pan   (approach)\n"
         "  --where centre|up|down|left|right   subfield of the object, or translate direction\n"
         "  --shape square|disc|pole (pole: a vertical bar through the whole view; size = its width)\n"
         "  --polarity dark|light   --texture none|blobs|checker\n"
         "  --size WxH (320x240)  --fps HZ (30)  --lead-in N (10)  --frames N (40)  --hold N (5)\n"
         "  --size-start F (0.05) --size-end F (0.45)   object size, fraction of image height\n"
         "  --offset-x F --offset-y F   shift of the object centre (fractions of width/height)\n"
         "  --speed PX (3)   translate/pan speed per frame   --no-enter (translate starts inside)\n"
         "  --background L (200) --object L (40) --texture-contrast L (30) --noise SIGMA (0)\n"
         "  --flicker-amplitude L (40) --flicker-period N (8)   --seed N (1)\n"
         "  --stripes P (0)   horizontal stripes on the object, period P x its size\n"
         "  --shake PX (0)    camera shake: random shift of the view up to PX per frame\n"
         "  --light-step L (0) --light-step-frame F (0)   lighting step of L from frame F on\n"
         "  physical approach (replaces --size-start/--size-end/--frames):\n"
         "  --object-m W --distance-start M (4) --distance-end M (0.5) --approach-speed M/S (0.5)\n"
         "  --vfov DEG (50)   an object W metres wide approaching at constant speed\n";
}

namespace {

bool to_double(const std::string& s, double& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && errno == 0 && *end == '\0' && std::isfinite(v);
}

bool to_int(const std::string& s, int& v) {
  char* end = nullptr;
  errno = 0;
  const long l = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || errno != 0 || *end != '\0' || l < -1000000 || l > 1000000) return false;
  v = static_cast<int>(l);
  return true;
}

}  // namespace

bool parse_stimgen_options(int argc, const char* const* argv, StimgenOptions& out, std::string& error) {
  StimgenOptions o;
  StimulusSpec& s = o.spec;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      o.help = true;
      continue;
    }
    if (a == "--no-enter") {
      s.enter_from_edge = false;
      continue;
    }
    if (i + 1 >= argc) {
      error = a + ": needs a value";
      return false;
    }
    const std::string v = argv[++i];
    const auto bad = [&](const char* what) {
      error = a + " '" + v + "': " + what;
      return false;
    };
    double d = 0;
    int n = 0;
    if (a == "--out") o.out = v;
    else if (a == "--kind") { if (!parse(v, s.kind)) return bad("not one of approach, recede, translate, flicker, pan"); }
    else if (a == "--where") { if (!parse(v, s.where)) return bad("not one of centre, up, down, left, right"); }
    else if (a == "--shape") { if (!parse(v, s.shape)) return bad("not one of square, disc, pole"); }
    else if (a == "--polarity") { if (!parse(v, s.polarity)) return bad("not one of dark, light"); }
    else if (a == "--texture") { if (!parse(v, s.texture)) return bad("not one of none, blobs, checker"); }
    else if (a == "--size") {
      const size_t x = v.find('x');
      if (x == std::string::npos || !to_int(v.substr(0, x), s.width) || !to_int(v.substr(x + 1), s.height))
        return bad("expected WIDTHxHEIGHT");
    }
    else if (a == "--fps") { if (!to_double(v, s.fps)) return bad("not a number"); }
    else if (a == "--lead-in") { if (!to_int(v, s.lead_in)) return bad("not an integer"); }
    else if (a == "--frames") { if (!to_int(v, s.frames)) return bad("not an integer"); }
    else if (a == "--hold") { if (!to_int(v, s.hold)) return bad("not an integer"); }
    else if (a == "--size-start") { if (!to_double(v, s.size_start)) return bad("not a number"); }
    else if (a == "--size-end") { if (!to_double(v, s.size_end)) return bad("not a number"); }
    else if (a == "--offset-x") { if (!to_double(v, s.offset_x)) return bad("not a number"); }
    else if (a == "--offset-y") { if (!to_double(v, s.offset_y)) return bad("not a number"); }
    else if (a == "--speed") { if (!to_double(v, s.speed_px)) return bad("not a number"); }
    else if (a == "--background") { if (!to_int(v, s.background)) return bad("not an integer"); }
    else if (a == "--object") { if (!to_int(v, s.object)) return bad("not an integer"); }
    else if (a == "--texture-contrast") { if (!to_double(v, s.texture_contrast)) return bad("not a number"); }
    else if (a == "--noise") { if (!to_double(v, s.noise_sigma)) return bad("not a number"); }
    else if (a == "--flicker-amplitude") { if (!to_double(v, s.flicker_amplitude)) return bad("not a number"); }
    else if (a == "--flicker-period") { if (!to_int(v, s.flicker_period)) return bad("not an integer"); }
    else if (a == "--stripes") { if (!to_double(v, s.stripe_period)) return bad("not a number"); }
    else if (a == "--shake") { if (!to_double(v, s.shake_px)) return bad("not a number"); }
    else if (a == "--light-step") { if (!to_double(v, s.light_step)) return bad("not a number"); }
    else if (a == "--light-step-frame") { if (!to_int(v, s.light_step_frame)) return bad("not an integer"); }
    else if (a == "--object-m") { if (!to_double(v, s.object_m)) return bad("not a number"); }
    else if (a == "--distance-start") { if (!to_double(v, s.distance_start_m)) return bad("not a number"); }
    else if (a == "--distance-end") { if (!to_double(v, s.distance_end_m)) return bad("not a number"); }
    else if (a == "--approach-speed") { if (!to_double(v, s.approach_m_s)) return bad("not a number"); }
    else if (a == "--vfov") { if (!to_double(v, s.vfov_deg)) return bad("not a number"); }
    else if (a == "--seed") { if (!to_int(v, n) || n < 0) return bad("not a non-negative integer"); s.seed = static_cast<uint32_t>(n); }
    else {
      error = "unknown option '" + a + "'";
      return false;
    }
    (void)d;
  }
  if (!o.help && o.out.empty()) {
    error = "--out FILE is required";
    return false;
  }
  if (const char* why = resolve_physical(s)) {
    error = why;
    return false;
  }
  if (const char* why = check_spec(s)) {
    error = why;
    return false;
  }
  out = o;
  return true;
}

}  // namespace tools::stimgen
