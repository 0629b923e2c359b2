#pragma once
// The C-LGMD parameters the detector board flies with (compiled in: no
// message carries parameters to the board).
//
// They depart from lgmd::Params{} (calibrated on video stimuli, docs/lgmd.md)
// in the selectivity rule and T_s only, because the video calibration cannot
// fly. Its rule, Kbar_f >= 1.2 Kbar_{f-1} for n_sp = 4 frames, is a
// time-to-contact threshold: an object approaching at constant speed excites
// K ~ 1/tau^3, so the frame-to-frame ratio is about 1 + 3/(fps tau), and 1.2
// at 30 fps needs tau < 0.5 s (camera to object). In the rig's hovering and
// arena flights that confirmed every collision after contact, or never.
//
// Flight rule (docs/detector.md, "Departures and limits"): rising_accelerating
// over 4-frame windows, Kbar_f >= 1.2 Kbar_{f-4} and the rise not smaller
// than 1.2x the window before (looming accelerates, an object sliding into
// view does not), with an onset floor of 0.1 per cell (a rise out of nothing
// is an edge appearing, not looming), rise_smoothing 0.3 and T_s 30.
// Measured on recorded flights (scripts/lgmd-lead-time.sh; the figures are in
// docs/detector.md): collisions confirmed before contact in the hovering test
// and the arena flights, no confirmation on dr, lr, dth or grating, da/la at
// frame 24. What it gives
// up: big objects (0.4 of the view) sliding in from an edge can confirm
// (8 of the 16 translating distractors of tests/lgmd/test_distractors.cpp,
// which tests the video defaults).
#include "lgmd/params.hpp"

namespace detector {

constexpr lgmd::Params flight_model_params() {
  lgmd::Params p{};
  p.t_s = 30.0f;
  p.rise_smoothing = 0.3f;
  p.selectivity = lgmd::Selectivity::rising_accelerating;
  p.rise_window = 4;
  p.rise_ratio = 1.2f;
  p.accel_ratio = 1.2f;
  p.rise_floor = 0.1f;
  return p;
}

}  // namespace detector
