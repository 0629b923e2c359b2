#include "tools/eval/eval_sets.hpp"

#include <cctype>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>

#include "tools/stimgen/stimgen_options.hpp"

namespace tools::eval {

namespace {

using tools::stimgen::Kind;
using tools::stimgen::Polarity;
using tools::stimgen::Shape;
using tools::stimgen::StimulusSpec;
using tools::stimgen::Texture;
using tools::stimgen::Where;

// Uniform draws from a 32-bit Mersenne Twister, mapped by hand so that the
// sets do not depend on the standard library's distributions.
class Draw {
 public:
  explicit Draw(uint32_t seed) : g_(seed) {}
  double uni(double lo, double hi) { return lo + (hi - lo) * (double(g_()) / 4294967296.0); }
  int integer(int lo, int hi) { return lo + int(uni(0.0, double(hi - lo + 1))); }  // [lo, hi]
  bool chance(double p) { return uni(0.0, 1.0) < p; }
  template <typename T, size_t N>
  T pick(const T (&v)[N]) { return v[size_t(integer(0, int(N) - 1))]; }

 private:
  std::mt19937 g_;
};

constexpr Where kSides[] = {Where::up, Where::down, Where::left, Where::right};
constexpr Texture kTextures[] = {Texture::none, Texture::blobs, Texture::checker};

// Contrast of object and background for a polarity: background and object
// luminance ranges.
struct Contrast {
  int bg_lo, bg_hi, obj_lo, obj_hi;
};

void colours(Draw& d, StimulusSpec& s, const Contrast& dark, const Contrast& light) {
  s.polarity = d.chance(0.5) ? Polarity::dark : Polarity::light;
  const Contrast& c = s.polarity == Polarity::dark ? dark : light;
  s.background = d.integer(c.bg_lo, c.bg_hi);
  s.object = d.integer(c.obj_lo, c.obj_hi);
}

// Ends the approach no nearer than where the object fills `max_size` of the
// view height (a big object stops before it covers the view), then resolves it.
void physical(StimulusSpec& s, double max_size) {
  const double span = 2.0 * std::tan(s.vfov_deg * 3.14159265358979323846 / 360.0);
  s.distance_end_m = std::max(s.distance_end_m, s.object_m / (span * max_size));
  tools::stimgen::resolve_physical(s);
}

std::string name_of(const char* what, Where w, int i) {
  return std::string(what) + "-" + tools::stimgen::to_string(w) + "-" + std::to_string(i);
}

// TRAINING. Approaches: 12 per side; shape by i % 4 (square, disc, pole on
// the left/right sides else disc, striped square); odd i physical (object
// 0.08-0.5 m, poles 0.03-0.10 m, from 3-6 m at 0.4-1.5 m/s until 0.15-0.4 s before contact
// or 0.9 of the view height,
// vfov 50 deg), even i in image terms (size 0.03-0.08 to 0.35-0.6 of the
// height over 24-48 frames); 320x240; offsets +-0.05; noise 0-4; texture
// contrast 10-35; shake 0.3-1.5 px on a third; a lighting step (+-10..25)
// on an eighth. Distractors: 8 receding, 12 translating (squares, discs,
// poles; 0.1-0.45 of the height, 2-10 px/frame), 3 flicker, 2 lighting
// steps, 6 pans (1-12 px/frame), 2 camera shake alone, 1 sensor noise alone.
std::vector<SetItem> training() {
  std::vector<SetItem> set;
  Draw d(20261218u);
  const Contrast dark{120, 230, 10, 80}, light{30, 120, 170, 250};
  for (Where w : kSides) {
    for (int i = 0; i < 12; ++i) {
      StimulusSpec s;
      s.kind = Kind::approach;
      s.where = w;
      const bool lateral = w == Where::left || w == Where::right;
      const int k = i % 4;
      s.shape = k == 0 || k == 3 ? Shape::square : (k == 2 && lateral ? Shape::pole : Shape::disc);
      if (k == 3 || s.shape == Shape::pole) s.stripe_period = d.uni(0.5, 3.0);
      colours(d, s, dark, light);
      s.texture = d.pick(kTextures);
      s.texture_contrast = d.uni(10, 35);
      s.noise_sigma = d.uni(0, 4);
      if (d.chance(1.0 / 3.0)) s.shake_px = d.uni(0.3, 1.5);
      s.lead_in = d.integer(6, 10);
      s.hold = 4;
      s.offset_x = d.uni(-0.05, 0.05);
      s.offset_y = d.uni(-0.05, 0.05);
      if (i % 2) {
        s.object_m = s.shape == Shape::pole ? d.uni(0.03, 0.10) : d.uni(0.08, 0.5);
        s.distance_start_m = d.uni(3, 6);
        s.approach_m_s = d.uni(0.4, 1.5);
        s.distance_end_m = s.approach_m_s * d.uni(0.15, 0.4);  // 0.15-0.4 s before contact
        s.vfov_deg = 50;
        physical(s, 0.9);
      } else {
        s.size_start = d.uni(0.03, 0.08);
        s.size_end = d.uni(0.35, 0.6);
        s.frames = d.integer(24, 48);
      }
      if (d.chance(0.125)) {
        s.light_step = d.uni(10, 25) * (d.chance(0.5) ? 1 : -1);
        s.light_step_frame = s.lead_in + d.integer(0, s.frames / 2);
      }
      s.seed = 1000u + uint32_t(set.size());
      set.push_back({name_of("approach", w, i), s});
    }
  }
  for (int i = 0; i < 8; ++i) {
    StimulusSpec s;
    s.kind = Kind::recede;
    s.where = i < 4 ? kSides[i] : Where::centre;
    s.shape = i % 2 ? Shape::disc : Shape::square;
    colours(d, s, dark, light);
    s.texture = d.pick(kTextures);
    s.noise_sigma = d.uni(0, 3);
    s.size_start = d.uni(0.03, 0.08);
    s.size_end = d.uni(0.4, 0.8);
    s.frames = d.integer(25, 45);
    s.seed = 1000u + uint32_t(set.size());
    set.push_back({name_of("recede", s.where, i), s});
  }
  for (int i = 0; i < 12; ++i) {
    StimulusSpec s;
    s.kind = Kind::translate;
    s.where = kSides[i % 4];
    const bool lateral = s.where == Where::left || s.where == Where::right;
    s.shape = i % 3 == 2 && lateral ? Shape::pole : (i % 2 ? Shape::disc : Shape::square);
    if (s.shape == Shape::pole) s.stripe_period = d.uni(0.5, 3.0);
    colours(d, s, dark, light);
    s.texture = d.pick(kTextures);
    s.noise_sigma = d.uni(0, 3);
    s.size_start = s.shape == Shape::pole ? d.uni(0.03, 0.12) : d.uni(0.1, 0.45);
    s.speed_px = d.uni(2, 10);
    s.frames = int(1.3 * 320 / s.speed_px);
    s.seed = 1000u + uint32_t(set.size());
    set.push_back({name_of("translate", s.where, i), s});
  }
  for (int i = 0; i < 3; ++i) {
    StimulusSpec s;
    s.kind = Kind::flicker;
    s.texture = Texture::blobs;
    s.flicker_period = d.integer(2, 12);
    s.flicker_amplitude = d.uni(20, 60);
    s.frames = 60;
    s.seed = 1000u + uint32_t(set.size());
    set.push_back({name_of("flicker", Where::centre, i), s});
  }
  for (int i = 0; i < 2; ++i) {
    StimulusSpec s;
    s.kind = Kind::flicker;
    s.flicker_amplitude = 0;
    s.texture = Texture::checker;
    s.light_step = d.uni(40, 80) * (i ? -1 : 1);
    s.light_step_frame = 20;
    s.frames = 40;
    s.seed = 1000u + uint32_t(set.size());
    set.push_back({name_of("lightstep", Where::centre, i), s});
  }
  for (int i = 0; i < 6; ++i) {
    StimulusSpec s;
    s.kind = Kind::pan;
    s.texture = i % 2 ? Texture::checker : Texture::blobs;
    s.texture_contrast = d.uni(20, 45);
    s.speed_px = d.uni(1, 12);
    s.frames = 50;
    s.noise_sigma = d.uni(0, 2);
    s.seed = 1000u + uint32_t(set.size());
    set.push_back({name_of("pan", Where::centre, i), s});
  }
  for (int i = 0; i < 3; ++i) {
    StimulusSpec s;
    s.kind = Kind::flicker;
    s.flicker_amplitude = 0;
    s.texture = i == 2 ? Texture::blobs : kTextures[1 + i];
    s.texture_contrast = d.uni(20, 40);
    s.shake_px = i == 2 ? 0.0 : d.uni(1, 2);
    s.noise_sigma = i == 2 ? 6.0 : 1.0;
    s.frames = 80;
    s.seed = 1000u + uint32_t(set.size());
    set.push_back({name_of(i == 2 ? "noise" : "shake", Where::centre, i), s});
  }
  return set;
}

// VALIDATION. Approaches: 10 per side; i = 0, 1 on the left/right sides a
// striped pole (0.04-0.08 m) at a steady 0.5 m/s from 5 m to 0.1 m (the
// flight case), else shape by i % 3 (disc, square, striped disc); even i
// physical (object 0.05-0.8 m, from 4-8 m at 0.3-2.0 m/s until 0.1-0.35 s before contact or 1.1 of the
// view height,
// vfov 45-60 deg), odd i in image terms (size 0.02-0.10 to 0.3-0.7 over
// 20-60 frames); 400x300 or 320x240; offsets +-0.08; noise 0-6; texture
// contrast 20-45; shake 0.5-2.5 px on half; a lighting step (+-15..30)
// during the approach on a fifth. Distractors: 3 receding (one physical),
// 5 translating (one a pole crossing the view, one slow and big), 2 flicker,
// 3 pans (one fast with shake), 1 lighting step, 2 camera shake alone.
std::vector<SetItem> validation() {
  std::vector<SetItem> set;
  Draw d(7001u);
  const Contrast dark{100, 250, 0, 90}, light{20, 100, 150, 255};
  for (Where w : kSides) {
    for (int i = 0; i < 10; ++i) {
      StimulusSpec s;
      s.kind = Kind::approach;
      s.where = w;
      const bool lateral = w == Where::left || w == Where::right;
      const bool pole = lateral && i < 2;
      const int k = i % 3;
      s.shape = pole ? Shape::pole : (k == 1 ? Shape::square : Shape::disc);
      if (pole || k == 2) s.stripe_period = d.uni(0.3, 2.0);
      colours(d, s, dark, light);
      if (d.chance(0.5)) {
        s.width = 400;
        s.height = 300;
      }
      s.texture = d.pick(kTextures);
      s.texture_contrast = d.uni(20, 45);
      s.noise_sigma = d.uni(0, 6);
      if (d.chance(0.5)) s.shake_px = d.uni(0.5, 2.5);
      s.lead_in = d.integer(5, 12);
      s.hold = 3;
      s.offset_x = d.uni(-0.08, 0.08);
      s.offset_y = d.uni(-0.08, 0.08);
      if (pole) {
        s.object_m = d.uni(0.04, 0.08);
        s.distance_start_m = 5;
        s.distance_end_m = 0.1;
        s.approach_m_s = 0.5;
        s.vfov_deg = 50;
        physical(s, 0.9);
      } else if (i % 2 == 0) {
        s.object_m = d.uni(0.05, 0.8);
        s.distance_start_m = d.uni(4, 8);
        s.approach_m_s = d.uni(0.3, 2.0);
        s.distance_end_m = s.approach_m_s * d.uni(0.1, 0.35);  // 0.1-0.35 s before contact
        s.vfov_deg = d.uni(45, 60);
        physical(s, 1.1);
      } else {
        s.size_start = d.uni(0.02, 0.10);
        s.size_end = d.uni(0.3, 0.7);
        s.frames = d.integer(20, 60);
      }
      if (d.chance(0.2)) {
        s.light_step = d.uni(15, 30) * (d.chance(0.5) ? 1 : -1);
        s.light_step_frame = s.lead_in + d.integer(0, s.frames - 1);
      }
      s.seed = 5000u + uint32_t(set.size());
      set.push_back({name_of(pole ? "pole" : "approach", w, i), s});
    }
  }
  for (int i = 0; i < 3; ++i) {
    StimulusSpec s;
    s.kind = Kind::recede;
    s.where = kSides[i + 1];
    s.shape = i == 1 ? Shape::disc : Shape::square;
    colours(d, s, dark, light);
    s.texture = d.pick(kTextures);
    s.noise_sigma = d.uni(0, 5);
    s.shake_px = i == 2 ? d.uni(0.5, 2) : 0.0;
    if (i == 0) {
      s.object_m = d.uni(0.2, 0.6);
      s.distance_start_m = 6;
      s.distance_end_m = 0.5;
      s.approach_m_s = 1.0;
      tools::stimgen::resolve_physical(s);
    } else {
      s.size_start = d.uni(0.02, 0.1);
      s.size_end = d.uni(0.3, 0.7);
      s.frames = d.integer(20, 60);
    }
    s.seed = 5000u + uint32_t(set.size());
    set.push_back({name_of("recede", s.where, i), s});
  }
  for (int i = 0; i < 5; ++i) {
    StimulusSpec s;
    s.kind = Kind::translate;
    s.where = kSides[(i + 1) % 4];
    s.shape = i == 0 ? Shape::pole : (i % 2 ? Shape::disc : Shape::square);
    if (i == 0) s.where = Where::right;
    if (s.shape == Shape::pole) s.stripe_period = 1.0;
    colours(d, s, dark, light);
    s.texture = d.pick(kTextures);
    s.noise_sigma = d.uni(0, 5);
    s.size_start = i == 0 ? 0.06 : (i == 4 ? 0.5 : d.uni(0.08, 0.4));
    s.speed_px = i == 4 ? 1.5 : d.uni(3, 12);
    s.frames = int(1.2 * 320 / s.speed_px);
    s.seed = 5000u + uint32_t(set.size());
    set.push_back({name_of("translate", s.where, i), s});
  }
  for (int i = 0; i < 2; ++i) {
    StimulusSpec s;
    s.kind = Kind::flicker;
    s.texture = i ? Texture::checker : Texture::none;
    s.flicker_period = i ? 3 : 16;
    s.flicker_amplitude = d.uni(30, 70);
    s.frames = 64;
    s.seed = 5000u + uint32_t(set.size());
    set.push_back({name_of("flicker", Where::centre, i), s});
  }
  for (int i = 0; i < 3; ++i) {
    StimulusSpec s;
    s.kind = Kind::pan;
    s.texture = i == 1 ? Texture::checker : Texture::blobs;
    s.texture_contrast = d.uni(25, 50);
    s.speed_px = i == 2 ? 15 : d.uni(2, 8);
    s.shake_px = i == 2 ? 1.0 : 0.0;
    s.frames = 45;
    s.noise_sigma = d.uni(0, 4);
    s.seed = 5000u + uint32_t(set.size());
    set.push_back({name_of("pan", Where::centre, i), s});
  }
  {
    StimulusSpec s;
    s.kind = Kind::flicker;
    s.flicker_amplitude = 0;
    s.texture = Texture::blobs;
    s.light_step = -60;
    s.light_step_frame = 25;
    s.frames = 45;
    s.seed = 5000u + uint32_t(set.size());
    set.push_back({name_of("lightstep", Where::centre, 0), s});
  }
  for (int i = 0; i < 2; ++i) {
    StimulusSpec s;
    s.kind = Kind::flicker;
    s.flicker_amplitude = 0;
    s.texture = i ? Texture::checker : Texture::blobs;
    s.texture_contrast = d.uni(25, 45);
    s.shake_px = d.uni(1.5, 3);
    s.noise_sigma = 2;
    s.frames = 90;
    s.seed = 5000u + uint32_t(set.size());
    set.push_back({name_of("shake", Where::centre, i), s});
  }
  return set;
}

}  // namespace

const char* to_string(SetKind k) { return k == SetKind::training ? "training" : "validation"; }
bool parse(const std::string& s, SetKind& k) {
  if (s == "training") k = SetKind::training;
  else if (s == "validation") k = SetKind::validation;
  else return false;
  return true;
}

std::vector<SetItem> make_set(SetKind kind) { return kind == SetKind::training ? training() : validation(); }

std::string manifest_text(const std::vector<SetItem>& set) {
  std::string out;
  for (const SetItem& it : set) out += it.name + "\t" + tools::stimgen::to_args(it.spec) + "\n";
  return out;
}

bool read_manifest(const std::string& path, std::vector<SetItem>& set, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot read the set manifest";
    return false;
  }
  std::vector<SetItem> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    const auto where = [&](const std::string& what) {
      error = path + ":" + std::to_string(n) + ": " + what;
      return false;
    };
    const size_t tab = line.find('\t');
    if (tab == std::string::npos || tab == 0) return where("expected NAME<tab>lgmd-stimgen options");
    SetItem it;
    it.name = line.substr(0, tab);
    for (char c : it.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
        return where("name '" + it.name + "' may hold only letters, digits, '-' and '_'");
    for (const SetItem& o : out)
      if (o.name == it.name) return where("name '" + it.name + "' appears twice");
    std::vector<std::string> words{"lgmd-stimgen"};
    std::istringstream ws(line.substr(tab + 1));
    for (std::string w; ws >> w;) words.push_back(w);
    words.push_back("--out");
    words.push_back(it.name + ".avi");
    std::vector<const char*> argv;
    for (const auto& w : words) argv.push_back(w.c_str());
    tools::stimgen::StimgenOptions o;
    std::string why;
    if (!tools::stimgen::parse_stimgen_options(int(argv.size()), argv.data(), o, why)) return where(why);
    it.spec = o.spec;
    out.push_back(it);
  }
  if (out.empty()) {
    error = path + ": no stimuli listed";
    return false;
  }
  set = out;
  return true;
}

}  // namespace tools::eval
