#pragma once
// The C-LGMD model's parameters: the one table of this module.
//
// Every field carries its unit, its valid range (checked by check_params()
// and by the YAML loader, both from kFloatParams / kIntParams below) and its
// source. docs/lgmd_model.md is the specification (equations, defaults and
// their sources in the paper); docs/lgmd.md records what was calibrated away
// from its defaults, and why.
//
// Portable: no heap, no exceptions, no RTTI (builds for the STM32F4 board).
#include <cstdint>

namespace lgmd {

// How K_f0 is mapped to kappa_f in [0, 255] (seed eq. 10).
enum class Normalisation : uint8_t {
  // A bounded, monotone reading of seed eq. 10 (as printed it is unbounded):
  //   kappa = 255 * max(0, tanh((sqrt(K0) - C1*sqrt(n_cell)) / (C2*sqrt(n_cell))))
  tanh_reading = 0,
  // Yue & Rind 2006: kappa = 255 * 1 / (1 + exp(-K0 / n_cell)) (C1, C2 unused;
  // note that a still scene maps to 127.5, not 0).
  sigmoid_classic = 1,
};

// Which subfield the escape command flees from (DCMD).
enum class EscapePolicy : uint8_t {
  // Seed Algorithm 1: move toward the least excited C-LGMD; the comparison
  // order is U, D, L, R with ">=" so that ties go to the later one.
  algorithm1_least = 0,
  // For comparison: move away from the most excited C-LGMD (strongest L ->
  // right, R -> left, U -> down, D -> up). Ties go to the earlier of U, D, L, R.
  opposite_of_strongest = 1,
  // Algorithm 1, except for a tie for the least: when the most excited C-LGMD
  // is unique and the direction away from it (its opposite) is among those
  // tied for the least, fly that one; otherwise Algorithm 1's order. Why: an
  // unexcited subfield's potential is exactly 0, so ties are common, and
  // Algorithm 1's order gives them to L and R over U and D. For an object
  // growing in one subfield, the escape away from it is the shortest path off
  // its edge; a side-step has to clear half its width and half the vehicle's
  // as well (docs/lgmd_model.md, "Spikes, collision, escape").
  algorithm1_ties_away = 2,
};
inline constexpr uint8_t kEscapePolicyCount = 3;

// The selectivity rule that separates approach from recession, translation
// and onsets (docs/lgmd_model.md, "Known limits"). Both rules look at a
// smoothed potential Kbar_f = Kbar_{f-1} + rise_smoothing * (K_f0 - Kbar_{f-1}),
// because at 99x72 a small object's edges move less than a pixel per frame and
// the raw K_f0 saw-tooths from frame to frame.
enum class Selectivity : uint8_t {
  off = 0,  // the plain model: a spike is kappa >= T_s (and FFI quiet)
  // A spike counts only while the potential keeps rising:
  // Kbar_f >= rise_ratio * Kbar_{f-w} (w = rise_window) and
  // Kbar_{f-w} >= rise_floor * n_cell. Source: the "potential keeps rising
  // across the n_sp frames" rule of docs/lgmd_model.md, "Known limits".
  rising_potential = 1,
  // Rising as above, and not decelerating over two windows:
  // Kbar_f - Kbar_{f-w} >= accel_ratio * (Kbar_{f-w} - Kbar_{f-2w}).
  // An approaching object's edges accelerate (image size ~ 1/distance, so the
  // excitation ~ size * edge speed grows like 1/(t_c - t)^3: Gabbiani et al.
  // 2002, the LGMD tracks the accelerating angular expansion), while an
  // object entering the view at constant speed, or any onset, rises ever more
  // slowly. This rejects translating discs entering the view, which the
  // rising rule alone accepts.
  rising_accelerating = 2,
  // Rising over each of two consecutive windows, from a potential that was
  // already there: Kbar_f >= rise_ratio * Kbar_{f-w} >= rise_ratio^2 *
  // Kbar_{f-2w} and Kbar_{f-2w} >= rise_floor * n_cell. A constant-speed
  // approach (K ~ 1/tau^n, n = 2 for a pole, 3 for a compact object) rises
  // ever faster, so both windows pass for every tau up to a bound set by w
  // and rise_ratio (docs/lgmd.md derives it); an edge appearing (a rise out of
  // nothing), a step (an object's second edge entering) or a chord that
  // grows ever more slowly (a disc sliding in) does not rise over two windows
  // running. Unlike rising_accelerating it compares no differences of
  // differences, which the sub-pixel saw-tooth of small objects breaks.
  sustained_rise = 3,
  // sustained_rise on window peaks: with P0, P1, P2 the largest Kbar of the
  // current, previous and third w-frame window (w = rise_window),
  // P0 >= rise_ratio * P1, P1 >= rise_ratio * P2, P2 >= rise_floor * n_cell,
  // and, unless accel_ratio is 0, P0 * P2 >= accel_ratio * P1^2 (the window
  // ratio does not shrink by more than accel_ratio). A window's peak follows
  // the envelope of K, so the frame-to-frame saw-tooth of a small object's
  // K (its edges move less than a pixel a frame at 99x72, and a rendered
  // camera adds +-30 %) does not break the rise; an object sliding in from an
  // edge plateaus (its window peaks stop rising) or rises ever more slowly
  // (the ratio test), while a looming one's ratio grows. docs/lgmd.md derives
  // the time to contact it guarantees.
  peak_rise = 4,
};
inline constexpr uint8_t kSelectivityCount = 5;

constexpr const char* to_string(Normalisation n) {
  return n == Normalisation::tanh_reading ? "tanh_reading" : "sigmoid_classic";
}
constexpr const char* to_string(EscapePolicy p) {
  return p == EscapePolicy::algorithm1_least        ? "algorithm1_least"
         : p == EscapePolicy::opposite_of_strongest ? "opposite_of_strongest"
                                                    : "algorithm1_ties_away";
}
constexpr const char* to_string(Selectivity s) {
  return s == Selectivity::off                   ? "off"
         : s == Selectivity::rising_potential    ? "rising_potential"
         : s == Selectivity::rising_accelerating ? "rising_accelerating"
         : s == Selectivity::sustained_rise      ? "sustained_rise"
                                                 : "peak_rise";
}

struct Params {
  // -- S layer ---------------------------------------------------------------
  // W_I: weight of the delayed inhibition, S = E - W_I * I.  [-], 0..5.
  // Source: public LGMD code of Fu et al. (0.3-0.8); docs/lgmd_model.md default 0.3.
  float w_i = 0.3f;

  // -- G layer (Yue & Rind 2006) ---------------------------------------------
  // C_w: divisor of max|Ce| in omega = delta_c + max|Ce| / C_w.  [-], 0.01..1000.
  float c_w = 4.0f;
  // delta_c: floor of omega (avoids division by zero).  [-], 1e-6..1000.
  float delta_c = 0.01f;
  // C_de: decay coefficient in the grouping threshold G*C_de >= T_de.  [-], 0.001..100.
  float c_de = 0.5f;
  // T_de: grouping threshold.  [luminance units], 0..10000.
  float t_de = 15.0f;

  // -- FFI (Yue & Rind 2006; Colias board code) --------------------------------
  // T_FFI: no spike while sum|P_{f-1}| / n_cell > T_FFI.  [luminance units per
  // cell], 0..255.
  float t_ffi = 10.0f;

  // -- Normalisation (seed eq. 10, read as a bounded tanh) ---------------------
  Normalisation normalisation = Normalisation::tanh_reading;
  // C1: offset of the tanh reading, in sqrt(K0 / n_cell) units.  [sqrt(lum)], 0..100.
  // Calibrated (docs/lgmd.md): the level of sqrt(K0/n) below which nothing registers.
  float c1 = 0.5f;
  // C2: gain (width) of the tanh reading, in sqrt(K0 / n_cell) units.  [sqrt(lum)], 0.001..100.
  // Calibrated (docs/lgmd.md).
  float c2 = 4.0f;

  // -- Spikes and collision (seed eq. 15-16) -----------------------------------
  // T_s: spike threshold on kappa.  [kappa units, 0-255 scale], 0..255.
  // Calibrated with the selectivity rule on the training set (docs/lgmd.md).
  float t_s = 15.0f;
  // n_sp: a collision needs this many consecutive spiking frames.  [frames], 1..32.
  // Source: Colias board code.
  uint8_t n_sp = 4;

  // -- Selectivity (docs/lgmd_model.md "Known limits"; docs/lgmd.md) ----------
  Selectivity selectivity = Selectivity::peak_rise;
  // rise_ratio: a frame spikes only if Kbar_f >= rise_ratio * Kbar_{f-w}
  // (sustained_rise: over each of the two last windows).  [-], 1..10.
  float rise_ratio = 1.2f;
  // rise_smoothing: weight of the newest K_f0 in Kbar (1: no smoothing; peak_rise's
  // window peaks already follow the envelope of K).  [-], 0.05..1.
  float rise_smoothing = 1.0f;
  // rise_window: the rise is measured over this many frames,
  // Kbar_f >= rise_ratio * Kbar_{f-rise_window} (1: frame to frame; peak_rise:
  // the length of each of its three windows).  [frames], 1..16.
  uint8_t rise_window = 5;
  // rise_floor: the potential the rise starts from (Kbar_{f-w}; sustained_rise:
  // Kbar_{f-2w}) must be at least rise_floor * n_cell, so that a rise out of
  // nothing (an onset: a bar entering the view) does not count as looming;
  // 0 accepts onsets.  [luminance units per cell], 0..1000.
  float rise_floor = 0.02f;
  // accel_ratio: rising_accelerating needs the rise of Kbar to be at least this
  // share of the previous rise; peak_rise: P0 * P2 >= accel_ratio * P1^2
  // (0 turns the acceleration test off).  [-], 0..10.
  float accel_ratio = 0.0f;

  // -- Escape (seed Algorithm 1) -----------------------------------------------
  EscapePolicy escape_policy = EscapePolicy::algorithm1_least;
  // speed_0: magnitude of the commanded body velocity.  [m/s], 0..5.
  // Chosen for the 33 cm quadcopter (docs/lgmd_model.md, "Defaults").
  float speed0_m_s = 0.5f;

  // -- Timing ----------------------------------------------------------------
  // Camera frame rate; used only to stamp t_s in outputs.  [Hz], 1..1000.
  // Source: Colias LGMD board code (OV7670 at 30 Hz).
  float frame_rate_hz = 30.0f;
};

// Range table, shared by check_params() and the YAML loader (lgmd/yaml).
struct FloatParamSpec {
  const char* name;  // key in YAML files and CSV headers
  float Params::*member;
  float min;
  float max;
  const char* unit;
};

inline constexpr FloatParamSpec kFloatParams[] = {
    {"w_i", &Params::w_i, 0.0f, 5.0f, "-"},
    {"c_w", &Params::c_w, 0.01f, 1000.0f, "-"},
    {"delta_c", &Params::delta_c, 1e-6f, 1000.0f, "-"},
    {"c_de", &Params::c_de, 0.001f, 100.0f, "-"},
    {"t_de", &Params::t_de, 0.0f, 10000.0f, "luminance units"},
    {"t_ffi", &Params::t_ffi, 0.0f, 255.0f, "luminance units per cell"},
    {"c1", &Params::c1, 0.0f, 100.0f, "sqrt(luminance units)"},
    {"c2", &Params::c2, 0.001f, 100.0f, "sqrt(luminance units)"},
    {"t_s", &Params::t_s, 0.0f, 255.0f, "kappa units"},
    {"rise_ratio", &Params::rise_ratio, 1.0f, 10.0f, "-"},
    {"rise_smoothing", &Params::rise_smoothing, 0.05f, 1.0f, "-"},
    {"rise_floor", &Params::rise_floor, 0.0f, 1000.0f, "luminance units per cell"},
    {"accel_ratio", &Params::accel_ratio, 0.0f, 10.0f, "-"},
    {"speed0_m_s", &Params::speed0_m_s, 0.0f, 5.0f, "m/s"},
    {"frame_rate_hz", &Params::frame_rate_hz, 1.0f, 1000.0f, "Hz"},
};

struct IntParamSpec {
  const char* name;
  uint8_t Params::*member;
  uint8_t min;
  uint8_t max;
  const char* unit;
};

inline constexpr uint8_t kMaxSpikeHistory = 32;
inline constexpr uint8_t kMaxRiseWindow = 16;
// peak_rise looks 3 windows back: the model keeps this many frames of Kbar.
inline constexpr uint8_t kKbarHistory = 3 * kMaxRiseWindow;

inline constexpr IntParamSpec kIntParams[] = {
    {"n_sp", &Params::n_sp, 1, kMaxSpikeHistory, "frames"},
    {"rise_window", &Params::rise_window, 1, kMaxRiseWindow, "frames"},
};

// nullptr when every field is in range (and finite); otherwise a static
// message naming the first bad field, e.g. "c2 out of range [0.001, 100]".
const char* check_params(const Params& p);

}  // namespace lgmd
