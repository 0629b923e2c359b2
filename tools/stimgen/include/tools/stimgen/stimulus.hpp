#pragma once
// Synthetic LGMD stimuli, rendered deterministically (same spec and seed,
// same bytes) as 8-bit luminance frames.
//
// Kinds:
//   approach   an object looms: its image size follows s(f) = s0 / (1 - (f/N)(1 - s0/s1))
//              (a constant-speed approach: size ~ 1/distance), centred in one
//              subfield (where = up/down/left/right) or in the middle (centre)
//   recede     the same frames in reverse order (shrinking)
//   translate  the object at constant image size moves across the view in the
//              direction `where` (left: from right to left, ...), entering from
//              outside when `enter_from_edge`
//   flicker    whole-field brightness steps/sine (a light switched on and off)
//   pan        the whole textured background shifts sideways (the UAV yawing)
// Every kind is preceded by `lead_in` still frames and followed by `hold` still
// frames. Texture: a static random background pattern; noise: per-frame
// Gaussian sensor noise (seeded per frame).
//
// Shapes: square, disc, and pole (a vertical bar spanning the whole view
// height, `size` being its width: a post beside the flight line). Any shape
// can carry horizontal stripes (`stripe_period`, a fraction of its size, so
// that they expand with it as painted stripes do). On any kind: camera shake
// (a random sub-pixel shift of the whole view every frame, the airframe's
// vibration) and a lighting step (every pixel brightens or darkens by
// `light_step` from frame `light_step_frame` on).
//
// A physical approach (object_m > 0) is given in metres instead: an object
// object_m wide approaching at approach_m_s from distance_start_m to
// distance_end_m through a camera of vertical field of view vfov_deg;
// resolve_physical() turns it into size_start, size_end and frames (the same
// 1/distance law). time_to_contact_s() gives the time to contact of any
// approach frame.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace tools::stimgen {

enum class Kind : uint8_t { approach, recede, translate, flicker, pan };
enum class Where : uint8_t { centre, up, down, left, right };
enum class Shape : uint8_t { square, disc, pole };
enum class Polarity : uint8_t { dark, light };  // object darker / lighter than background
enum class Texture : uint8_t { none, blobs, checker };

const char* to_string(Kind);
const char* to_string(Where);
const char* to_string(Shape);
const char* to_string(Polarity);
const char* to_string(Texture);
bool parse(const std::string&, Kind&);
bool parse(const std::string&, Where&);
bool parse(const std::string&, Shape&);
bool parse(const std::string&, Polarity&);
bool parse(const std::string&, Texture&);

struct StimulusSpec {
  Kind kind = Kind::approach;
  Where where = Where::centre;
  Shape shape = Shape::square;
  Polarity polarity = Polarity::dark;
  Texture texture = Texture::none;
  int width = 320, height = 240;  // px
  double fps = 30.0;              // Hz (stamped into videos)
  int lead_in = 10;               // still frames before the motion
  int frames = 40;                // frames of motion
  int hold = 5;                   // still frames after
  double size_start = 0.05;       // object size at the start, fraction of height
  double size_end = 0.45;         // at the end of an approach, fraction of height
  double offset_x = 0.0;          // extra shift of the object centre, fraction of width
  double offset_y = 0.0;          // fraction of height
  double speed_px = 3.0;          // translate/pan speed, px per frame (at `width`)
  bool enter_from_edge = true;    // translate: start outside the view
  int background = 200;           // background luminance 0-255
  int object = 40;                // object luminance (polarity picks which is darker)
  double texture_contrast = 30.0; // +- luminance of the background texture
  double noise_sigma = 0.0;       // per-frame Gaussian noise, luminance units
  double flicker_amplitude = 40.0;  // flicker: luminance step
  int flicker_period = 8;         // flicker: frames per on/off cycle
  double stripe_period = 0.0;     // object stripes: period as a fraction of its size (0: plain)
  double shake_px = 0.0;          // camera shake: max shift per frame, px (at `width`)
  double light_step = 0.0;        // lighting step: luminance added from light_step_frame on
  int light_step_frame = 0;       // frame (0-based, from the first frame) of the step
  // Physical approach (0: off): object width, start/end distance, speed, camera.
  double object_m = 0.0;          // m
  double distance_start_m = 4.0;  // m
  double distance_end_m = 0.5;    // m
  double approach_m_s = 0.5;      // m/s
  double vfov_deg = 50.0;         // vertical field of view, degrees
  uint32_t seed = 1;

  int total_frames() const { return lead_in + frames + hold; }
};

// nullptr if the spec is valid, otherwise the name of the bad field and why.
const char* check_spec(const StimulusSpec& spec);

// The object's image size (fraction of height) at motion frame m in [0, frames].
double approach_size(const StimulusSpec& spec, double m);

// A physical approach (object_m > 0) into image terms: size_start, size_end
// and frames from the distances, speed, fps and field of view; object_m is
// then 0. nullptr on success, or the bad field and why. No-op when object_m is 0.
const char* resolve_physical(StimulusSpec& spec);

// Time to contact (s) at frame f (0-based) of an approach: the 1/distance law
// puts contact at motion frame frames / (1 - size_start/size_end). During the
// lead-in the object stands still, so it is the value at the motion's start.
// Infinity for the other kinds.
double time_to_contact_s(const StimulusSpec& spec, int f);

// The lgmd-stimgen options (without --out) that give `spec` back through
// parse_stimgen_options(): every field, so that a spec can be listed in a file.
std::string to_args(const StimulusSpec& spec);

// The plain shape of image size size_px centred at (cx, cy), filled with
// luminance `lum` into a CV_32F image (anti-aliased, sub-pixel).
void draw_shape(cv::Mat& img, Shape shape, double cx, double cy, double size_px, double lum);

class Generator {
 public:
  explicit Generator(const StimulusSpec& spec);
  int frame_count() const { return spec_.total_frames(); }
  // Frame f (0-based) as CV_8UC1 width x height. Deterministic.
  void render(int f, cv::Mat& out) const;

 private:
  void draw_object(cv::Mat& img, double cx, double cy, double size_px) const;

  StimulusSpec spec_;
  cv::Mat texture_;  // static background (CV_32F), wider than the view for pans
};

// Writes every frame to `path`: ".avi" (FFV1, lossless) or a pattern with
// "%" (one PNG per frame). Written to a temp name and renamed. False with
// `error` set on failure.
bool write_video(const StimulusSpec& spec, const std::string& path, std::string& error);

// All frames in memory (tests).
std::vector<cv::Mat> render_all(const StimulusSpec& spec);

}  // namespace tools::stimgen
