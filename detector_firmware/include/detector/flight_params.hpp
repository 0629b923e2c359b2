#pragma once
// The C-LGMD parameters the detector board flies with (compiled in; a set
// can be sent over the link, docs/protocols.md "LgmdParamSet").
//
// They depart from lgmd::Params{} (the peak_rise rule, calibrated on the
// generated video stimuli, docs/lgmd.md) in the selectivity rule and T_s,
// because in the rig's whole-system trials the video default does not fly:
// with it in this firmware 5 of the 12 arena trials of trial.arena_margin
// collided without a single escape (cruising at 0.5 m/s, the vehicle's own
// motion over the textured arena gives a large, noisy K on which the
// obstacle's window peaks do not rise 1.2x three windows running) and the
// hovering sweep lost trials too (docs/lgmd.md, "Evaluation").
//
// Flight rule (docs/detector.md, "Departures and limits"): rising_accelerating
// over 4-frame windows, Kbar_f >= 1.15 Kbar_{f-4} and the rise not smaller
// than 1.2x the window before (looming accelerates, an object sliding into
// view does not), with an onset floor of 0.1 per cell (a rise out of nothing
// is an edge appearing, not looming), rise_smoothing 0.3 and T_s 30. The
// ratio was 1.2: cruising at 0.5 m/s toward arena-static-right's box, the
// vehicle's own motion keeps a large K that the box's growth has to lift by
// 20 % in 4 frames, and 7 of 10 seeds confirmed only 0.37 s before the
// closest approach (0.077 m kept, seed 7); at 1.15 those seeds confirm
// about 2 s earlier (docs/scenarios.md, "Margins").
// Measured on recorded flights (scripts/lgmd-lead-time.sh; the figures are in
// docs/detector.md): collisions confirmed before contact in the hovering test
// and the arena flights, no confirmation on dr, lr, dth or grating, da/la at
// frame 24. Escape: algorithm1_ties_away, Algorithm 1 with a tie for the
// least broken away from the most excited subfield (lgmd/params.hpp): an
// unexcited subfield is exactly 0, and Algorithm 1's order sent such a tie
// to a side-step over the vertical escape away from an object pushed from
// below (hover-push-down seed 5 kept 0.132 m, docs/detector.md).
// What it gives up: big objects (0.4 of the view) sliding in from
// an edge can confirm (8 of the 16 translating distractors of
// tests/lgmd/test_distractors.cpp, which tests the library default), and on
// the evaluation's training set 10 of 34 distractors confirm.
#include "lgmd/params.hpp"

namespace detector {

constexpr lgmd::Params flight_model_params() {
  lgmd::Params p{};
  p.t_s = 30.0f;
  p.rise_smoothing = 0.3f;
  p.selectivity = lgmd::Selectivity::rising_accelerating;
  p.rise_window = 4;
  p.rise_ratio = 1.15f;
  p.accel_ratio = 1.2f;
  p.rise_floor = 0.1f;
  p.escape_policy = lgmd::EscapePolicy::algorithm1_ties_away;
  return p;
}

}  // namespace detector
