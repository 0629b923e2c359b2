#include "tools/stimgen/stimulus.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <random>

#include "rig/output/output_file.hpp"
#include "rig/output/png_file.hpp"

namespace tools::stimgen {

namespace {

template <typename E, size_t N>
bool parse_named(const std::string& s, E& out, const E (&values)[N]) {
  for (E v : values)
    if (s == to_string(v)) {
      out = v;
      return true;
    }
  return false;
}

constexpr Kind kKinds[] = {Kind::approach, Kind::recede, Kind::translate, Kind::flicker, Kind::pan};
constexpr Where kWheres[] = {Where::centre, Where::up, Where::down, Where::left, Where::right};
constexpr Shape kShapes[] = {Shape::square, Shape::disc, Shape::pole};
constexpr Polarity kPolarities[] = {Polarity::dark, Polarity::light};
constexpr Texture kTextures[] = {Texture::none, Texture::blobs, Texture::checker};

// Sub-pixel drawing precision of cv::fillPoly / cv::circle.
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

}  // namespace

const char* to_string(Kind k) {
  switch (k) {
    case Kind::approach: return "approach";
    case Kind::recede: return "recede";
    case Kind::translate: return "translate";
    case Kind::flicker: return "flicker";
    case Kind::pan: return "pan";
  }
  return "?";
}
const char* to_string(Where w) {
  switch (w) {
    case Where::centre: return "centre";
    case Where::up: return "up";
    case Where::down: return "down";
    case Where::left: return "left";
    case Where::right: return "right";
  }
  return "?";
}
const char* to_string(Shape s) {
  return s == Shape::square ? "square" : s == Shape::disc ? "disc" : "pole";
}
const char* to_string(Polarity p) { return p == Polarity::dark ? "dark" : "light"; }
const char* to_string(Texture t) {
  return t == Texture::none ? "none" : t == Texture::blobs ? "blobs" : "checker";
}
bool parse(const std::string& s, Kind& o) { return parse_named(s, o, kKinds); }
bool parse(const std::string& s, Where& o) { return parse_named(s, o, kWheres); }
bool parse(const std::string& s, Shape& o) { return parse_named(s, o, kShapes); }
bool parse(const std::string& s, Polarity& o) { return parse_named(s, o, kPolarities); }
bool parse(const std::string& s, Texture& o) { return parse_named(s, o, kTextures); }

const char* check_spec(const StimulusSpec& s) {
  if (s.width < 8 || s.width > 4096 || s.height < 8 || s.height > 4096)
    return "size: width and height must be 8..4096 px";
  if (!(s.fps >= 1.0 && s.fps <= 1000.0)) return "fps: must be 1..1000";
  if (s.lead_in < 0 || s.hold < 0 || s.frames < 1) return "frames: need frames >= 1, lead-in and hold >= 0";
  if (s.total_frames() > 100000) return "frames: more than 100000 in total";
  if (!(s.size_start > 0.0 && s.size_start <= 4.0)) return "size-start: must be in (0, 4] (fraction of height)";
  if (!(s.size_end > 0.0 && s.size_end <= 4.0)) return "size-end: must be in (0, 4] (fraction of height)";
  if ((s.kind == Kind::approach || s.kind == Kind::recede) && s.size_end <= s.size_start)
    return "size-end: must exceed size-start for approach and recede";
  if (!(std::fabs(s.offset_x) <= 1.0 && std::fabs(s.offset_y) <= 1.0)) return "offset: must be within +-1";
  if (!(s.speed_px >= 0.0 && s.speed_px <= 1000.0)) return "speed: must be 0..1000 px per frame";
  if (s.background < 0 || s.background > 255 || s.object < 0 || s.object > 255)
    return "luminance: background and object must be 0..255";
  if (!(s.texture_contrast >= 0.0 && s.texture_contrast <= 255.0)) return "texture-contrast: must be 0..255";
  if (!(s.noise_sigma >= 0.0 && s.noise_sigma <= 100.0)) return "noise: must be 0..100";
  if (!(s.flicker_amplitude >= 0.0 && s.flicker_amplitude <= 255.0)) return "flicker-amplitude: must be 0..255";
  if (s.flicker_period < 2) return "flicker-period: must be >= 2 frames";
  if (!(s.stripe_period == 0.0 || (s.stripe_period >= 0.05 && s.stripe_period <= 100.0)))
    return "stripes: period must be 0 (plain) or 0.05..100 (fraction of the object size)";
  if (!(s.shake_px >= 0.0 && s.shake_px <= 50.0)) return "shake: must be 0..50 px";
  if (!(std::fabs(s.light_step) <= 255.0)) return "light-step: must be within +-255";
  if (s.light_step_frame < 0) return "light-step-frame: must be >= 0";
  if (s.object_m != 0.0) return "object-m: a physical approach must be resolved first (resolve_physical)";
  return nullptr;
}

const char* resolve_physical(StimulusSpec& s) {
  if (s.object_m == 0.0) return nullptr;
  if (!(s.object_m > 0.0 && s.object_m <= 100.0)) return "object-m: must be in (0, 100] m";
  if (s.kind != Kind::approach && s.kind != Kind::recede)
    return "object-m: a physical object is only for approach and recede";
  if (!(s.distance_end_m > 0.0 && s.distance_start_m > s.distance_end_m && s.distance_start_m <= 1000.0))
    return "distance: need 0 < distance-end < distance-start <= 1000 m";
  if (!(s.approach_m_s > 0.0 && s.approach_m_s <= 100.0)) return "approach-speed: must be in (0, 100] m/s";
  if (!(s.vfov_deg >= 1.0 && s.vfov_deg <= 170.0)) return "vfov: must be 1..170 degrees";
  if (!(s.fps >= 1.0 && s.fps <= 1000.0)) return "fps: must be 1..1000";
  // Image height at distance d spans 2 d tan(vfov/2) metres.
  const double span = 2.0 * std::tan(s.vfov_deg * 3.14159265358979323846 / 360.0);
  s.size_start = s.object_m / (s.distance_start_m * span);
  s.size_end = s.object_m / (s.distance_end_m * span);
  s.frames = static_cast<int>(std::lround((s.distance_start_m - s.distance_end_m) / s.approach_m_s * s.fps));
  if (s.frames < 1) return "approach-speed: the approach lasts less than one frame";
  s.object_m = 0.0;
  return nullptr;
}

double time_to_contact_s(const StimulusSpec& s, int f) {
  if (s.kind != Kind::approach) return std::numeric_limits<double>::infinity();
  const double m = std::max(0, f - s.lead_in);
  const double contact = s.frames / (1.0 - s.size_start / s.size_end);
  return (contact - m) / s.fps;
}

std::string to_args(const StimulusSpec& s) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "--kind %s --where %s --shape %s --polarity %s --texture %s --size %dx%d --fps %.17g "
                "--lead-in %d --frames %d --hold %d --size-start %.17g --size-end %.17g --offset-x %.17g "
                "--offset-y %.17g --speed %.17g%s --background %d --object %d --texture-contrast %.17g "
                "--noise %.17g --flicker-amplitude %.17g --flicker-period %d --stripes %.17g --shake %.17g "
                "--light-step %.17g --light-step-frame %d --seed %u",
                to_string(s.kind), to_string(s.where), to_string(s.shape), to_string(s.polarity),
                to_string(s.texture), s.width, s.height, s.fps, s.lead_in, s.frames, s.hold, s.size_start,
                s.size_end, s.offset_x, s.offset_y, s.speed_px, s.enter_from_edge ? "" : " --no-enter",
                s.background, s.object, s.texture_contrast, s.noise_sigma, s.flicker_amplitude,
                s.flicker_period, s.stripe_period, s.shake_px, s.light_step, s.light_step_frame, s.seed);
  std::string out = buf;
  if (s.object_m != 0.0) {
    std::snprintf(buf, sizeof buf,
                  " --object-m %.17g --distance-start %.17g --distance-end %.17g --approach-speed %.17g --vfov %.17g",
                  s.object_m, s.distance_start_m, s.distance_end_m, s.approach_m_s, s.vfov_deg);
    out += buf;
  }
  return out;
}

double approach_size(const StimulusSpec& s, double m) {
  const double t = std::clamp(m / s.frames, 0.0, 1.0);
  return s.size_start / (1.0 - t * (1.0 - s.size_start / s.size_end));
}

Generator::Generator(const StimulusSpec& spec) : spec_(spec) {
  // The background is wider than the view so that a pan never runs out.
  const int extra = spec_.kind == Kind::pan
                        ? static_cast<int>(std::ceil(spec_.speed_px * spec_.frames)) + 2
                        : 0;
  texture_ = cv::Mat(spec_.height, spec_.width + extra, CV_32F, cv::Scalar(spec_.background));
  if (spec_.texture == Texture::none) return;
  std::mt19937 rng(spec_.seed * 2654435761u + 17u);
  if (spec_.texture == Texture::checker) {
    const int cell = std::max(4, spec_.height / 8);
    for (int y = 0; y < texture_.rows; ++y)
      for (int x = 0; x < texture_.cols; ++x)
        texture_.at<float>(y, x) += static_cast<float>(((x / cell + y / cell) % 2 ? 1 : -1) * spec_.texture_contrast);
    return;
  }
  // Blobs: low-pass filtered white noise, scaled to +-contrast.
  cv::Mat noise(texture_.size(), CV_32F);
  std::normal_distribution<float> n01(0.0f, 1.0f);
  for (int y = 0; y < noise.rows; ++y)
    for (int x = 0; x < noise.cols; ++x) noise.at<float>(y, x) = n01(rng);
  const double sigma = std::max(1.5, spec_.height / 30.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT);
  double lo = 0, hi = 0;
  cv::minMaxLoc(noise, &lo, &hi);
  const double m = std::max(std::fabs(lo), std::fabs(hi));
  if (m > 0) texture_ += noise * (spec_.texture_contrast / m);
}

void Generator::draw_object(cv::Mat& img, double cx, double cy, double size_px) const {
  const double lum = spec_.polarity == Polarity::dark ? std::min(spec_.object, spec_.background)
                                                      : std::max(spec_.object, spec_.background);
  if (spec_.stripe_period > 0.0) {
    // Striped: draw the outline into a coverage mask, then paint the bands
    // (object luminance, and its mirror about the background between them).
    cv::Mat cover(img.size(), CV_32F, cv::Scalar(0));
    draw_shape(cover, spec_.shape, cx, cy, size_px, 1.0);
    const double other = std::clamp(2.0 * spec_.background - lum, 0.0, 255.0);
    const double band = std::max(0.5, spec_.stripe_period * size_px / 2.0);
    for (int y = 0; y < img.rows; ++y) {
      const bool first = static_cast<long>(std::floor((y + 0.5 - cy) / band)) % 2 == 0;
      const float paint = static_cast<float>(first ? lum : other);
      float* row = img.ptr<float>(y);
      const float* a = cover.ptr<float>(y);
      for (int x = 0; x < img.cols; ++x) row[x] += a[x] * (paint - row[x]);
    }
    return;
  }
  draw_shape(img, spec_.shape, cx, cy, size_px, lum);
}

void draw_shape(cv::Mat& img, Shape shape, double cx, double cy, double size_px, double lum) {
  const cv::Scalar colour(lum);
  const double half = size_px / 2.0;
  if (shape == Shape::pole) {
    // Spans the view top to bottom (and beyond: no visible ends).
    const double top = -2.0, bottom = img.rows + 2.0;
    const cv::Point pts[4] = {
        {static_cast<int>(std::lround((cx - half) * kScale)), static_cast<int>(std::lround(top * kScale))},
        {static_cast<int>(std::lround((cx + half) * kScale)), static_cast<int>(std::lround(top * kScale))},
        {static_cast<int>(std::lround((cx + half) * kScale)), static_cast<int>(std::lround(bottom * kScale))},
        {static_cast<int>(std::lround((cx - half) * kScale)), static_cast<int>(std::lround(bottom * kScale))}};
    cv::fillConvexPoly(img, pts, 4, colour, cv::LINE_AA, kShift);
  } else if (shape == Shape::disc) {
    cv::circle(img, cv::Point(static_cast<int>(std::lround(cx * kScale)), static_cast<int>(std::lround(cy * kScale))),
               std::max(1, static_cast<int>(std::lround(half * kScale))), colour, cv::FILLED, cv::LINE_AA, kShift);
  } else {
    const cv::Point pts[4] = {
        {static_cast<int>(std::lround((cx - half) * kScale)), static_cast<int>(std::lround((cy - half) * kScale))},
        {static_cast<int>(std::lround((cx + half) * kScale)), static_cast<int>(std::lround((cy - half) * kScale))},
        {static_cast<int>(std::lround((cx + half) * kScale)), static_cast<int>(std::lround((cy + half) * kScale))},
        {static_cast<int>(std::lround((cx - half) * kScale)), static_cast<int>(std::lround((cy + half) * kScale))}};
    cv::fillConvexPoly(img, pts, 4, colour, cv::LINE_AA, kShift);
  }
}

void Generator::render(int f, cv::Mat& out) const {
  const StimulusSpec& s = spec_;
  const double w = s.width, h = s.height;
  // Motion frame m: 0 during the lead-in, `frames` during the hold.
  const double m = std::clamp<double>(f - s.lead_in, 0.0, s.frames);
  cv::Mat img;
  if (s.kind == Kind::pan) {
    const int shift = static_cast<int>(std::lround(m * s.speed_px));
    texture_(cv::Rect(std::min(shift, texture_.cols - s.width), 0, s.width, s.height)).copyTo(img);
  } else {
    texture_(cv::Rect(0, 0, s.width, s.height)).copyTo(img);
  }
  // Object centre for each subfield: well inside its triangle.
  double cx = w / 2, cy = h / 2;
  switch (s.where) {
    case Where::up: cy = 0.2 * h; break;
    case Where::down: cy = 0.8 * h; break;
    case Where::left: cx = 0.2 * w; break;
    case Where::right: cx = 0.8 * w; break;
    case Where::centre: break;
  }
  cx += s.offset_x * w;
  cy += s.offset_y * h;
  if (s.kind == Kind::approach) {
    draw_object(img, cx, cy, approach_size(s, m) * h);
  } else if (s.kind == Kind::recede) {
    draw_object(img, cx, cy, approach_size(s, s.frames - m) * h);
  } else if (s.kind == Kind::translate) {
    const double size = s.size_start * h;
    double dx = 0, dy = 0;
    switch (s.where) {
      case Where::left: dx = -1; break;
      case Where::right: dx = 1; break;
      case Where::up: dy = -1; break;
      case Where::down: dy = 1; break;
      case Where::centre: dx = 1; break;
    }
    // Start: just outside the edge it enters from, or at the centre line.
    double x0 = w / 2 + s.offset_x * w, y0 = h / 2 + s.offset_y * h;
    if (s.enter_from_edge) {
      if (dx != 0) x0 = dx > 0 ? -size / 2 - 1 : w + size / 2 + 1;
      if (dy != 0) y0 = dy > 0 ? -size / 2 - 1 : h + size / 2 + 1;
    }
    draw_object(img, x0 + dx * s.speed_px * m, y0 + dy * s.speed_px * m, size);
  } else if (s.kind == Kind::flicker) {
    if (f >= s.lead_in && f < s.lead_in + s.frames) {
      const int phase = (f - s.lead_in) % s.flicker_period;
      if (phase < s.flicker_period / 2) img += s.flicker_amplitude;
    }
  }
  if (s.light_step != 0.0 && f >= s.light_step_frame) img += s.light_step;
  if (s.shake_px > 0.0) {
    // The whole view shifted by a fresh random sub-pixel offset every frame.
    std::mt19937 rng(s.seed * 2246822519u + static_cast<uint32_t>(f) * 3266489917u + 7u);
    std::uniform_real_distribution<double> shift(-s.shake_px, s.shake_px);
    const double dx = shift(rng) * s.width / 320.0, dy = shift(rng) * s.width / 320.0;
    const cv::Matx23d shift_by(1, 0, dx, 0, 1, dy);
    cv::Mat moved;
    cv::warpAffine(img, moved, shift_by, img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT101);
    img = moved;
  }
  if (s.noise_sigma > 0.0) {
    std::mt19937 rng(s.seed * 747796405u + static_cast<uint32_t>(f) * 2891336453u + 1u);
    std::normal_distribution<float> noise(0.0f, static_cast<float>(s.noise_sigma));
    for (int y = 0; y < img.rows; ++y) {
      float* row = img.ptr<float>(y);
      for (int x = 0; x < img.cols; ++x) row[x] += noise(rng);
    }
  }
  img.convertTo(out, CV_8U);  // rounds and saturates
}

std::vector<cv::Mat> render_all(const StimulusSpec& spec) {
  Generator g(spec);
  std::vector<cv::Mat> frames(static_cast<size_t>(g.frame_count()));
  for (int f = 0; f < g.frame_count(); ++f) g.render(f, frames[static_cast<size_t>(f)]);
  return frames;
}

bool write_video(const StimulusSpec& spec, const std::string& path, std::string& error) {
  if (const char* bad = check_spec(spec)) {
    error = std::string("stimulus: ") + bad;
    return false;
  }
  Generator g(spec);
  cv::Mat frame;
  if (path.find('%') != std::string::npos) {
    // Image sequence: each PNG written under a temp name and renamed.
    for (int f = 0; f < g.frame_count(); ++f) {
      g.render(f, frame);
      char name[4096];
      std::snprintf(name, sizeof name, path.c_str(), f);
      if (!rig::output::write_png(name, frame, error)) {
        error += " (frame " + std::to_string(f) + ")";
        return false;
      }
    }
    return true;
  }
  const std::filesystem::path p(path);
  if (p.extension() != ".avi") {
    error = path + ": output must end in .avi (FFV1, lossless) or be a PNG pattern with %";
    return false;
  }
  rig::output::NamedTemporary tmp;
  if (!tmp.open(path, ".avi", error)) return false;
  {
    cv::VideoWriter writer(tmp.name(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), spec.fps,
                           cv::Size(spec.width, spec.height), false);
    if (!writer.isOpened()) {
      error = path + ": cannot open an FFV1 video writer (OpenCV/FFmpeg)";
      return false;
    }
    for (int f = 0; f < g.frame_count(); ++f) {
      g.render(f, frame);
      writer.write(frame);
    }
  }
  return tmp.commit(error);
}

}  // namespace tools::stimgen
