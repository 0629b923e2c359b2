// Whole-model behaviour: still scenes, FFI, spikes and collisions, the
// selectivity rule, configuration errors, reset, strides, determinism.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "lgmd/model.hpp"

namespace {

using lgmd::FrameResult;
using lgmd::Model;
using lgmd::Params;

std::vector<uint8_t> textured(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> img(size_t(w) * h);
  for (auto& v : img) v = uint8_t(60 + rng() % 120);
  return img;
}

// A dark square of side `side` centred at (cx, cy) on a light background.
std::vector<uint8_t> square(int w, int h, int cx, int cy, int side) {
  std::vector<uint8_t> img(size_t(w) * h, 200);
  for (int y = cy - side / 2; y < cy - side / 2 + side; ++y)
    for (int x = cx - side / 2; x < cx - side / 2 + side; ++x)
      if (x >= 0 && x < w && y >= 0 && y < h) img[size_t(y) * w + x] = 30;
  return img;
}

TEST(LgmdModel, StillSceneGivesZeroKappaAndNoSpike) {
  Model m;
  ASSERT_TRUE(m.configure(Params{}, 99, 72)) << m.error();
  const auto img = textured(99, 72, 7);
  for (int f = 0; f < 20; ++f) {
    const FrameResult& r = m.process(img.data(), 99);
    EXPECT_EQ(r.frame, uint32_t(f));
    EXPECT_NEAR(r.kappa, 0.0f, 1e-9f);
    EXPECT_NEAR(r.k0, 0.0f, 1e-9f);
    EXPECT_FALSE(r.spike);
    EXPECT_FALSE(r.collision);
    EXPECT_EQ(r.command, lgmd::EscapeCommand::none);
  }
}

// A light switched on: every pixel +60 at once, then held. The step frame's
// own change is huge (kappa saturates) but FFI (from P_{f-1}) is active from the
// next frame on, so spikes never run for n_sp frames: no collision. Even with
// the selectivity rule off.
TEST(LgmdModel, UniformBrightnessStepIsHeldOffByFfi) {
  Params p;
  p.selectivity = lgmd::Selectivity::off;
  Model m;
  ASSERT_TRUE(m.configure(p, 99, 72));
  auto img = textured(99, 72, 3);
  for (int f = 0; f < 5; ++f) m.process(img.data(), 99);
  for (auto& v : img) v = uint8_t(v + 60);
  const FrameResult step = m.process(img.data(), 99);
  EXPECT_GT(step.kappa, p.t_s);  // the raw layers do see it
  const FrameResult after = m.process(img.data(), 99);
  EXPECT_TRUE(after.ffi_active);
  EXPECT_NEAR(after.ffi, 60.0f, 1e-3f);
  EXPECT_FALSE(after.spike);
  int spikes_in_a_row = 0, most = 0;
  spikes_in_a_row = step.spike ? 1 : 0;
  most = spikes_in_a_row;
  for (int f = 0; f < 10; ++f) {
    const FrameResult& r = m.process(img.data(), 99);
    spikes_in_a_row = r.spike ? spikes_in_a_row + 1 : 0;
    most = std::max(most, spikes_in_a_row);
    EXPECT_FALSE(r.collision);
  }
  EXPECT_LT(most, int(p.n_sp));
  // Without FFI (T_FFI at its maximum) the same step would spike again on the
  // next frame: FFI is what holds it off.
  Params no_ffi = p;
  no_ffi.t_ffi = 255.0f;
  Model m2;
  ASSERT_TRUE(m2.configure(no_ffi, 99, 72));
  auto img2 = textured(99, 72, 3);
  for (int f = 0; f < 5; ++f) m2.process(img2.data(), 99);
  for (auto& v : img2) v = uint8_t(v + 60);
  m2.process(img2.data(), 99);
  EXPECT_TRUE(m2.process(img2.data(), 99).spike);
}

// A square that grows every frame spikes; with n_sp = 4 the collision comes
// on the 4th spiking frame, and the command flees from the object. The
// frames were made for the frame-to-frame rising_potential rule (the former
// default), which is set here: the square grows linearly (no looming law)
// for 13 frames, less than the default peak_rise rule's three 5-frame
// windows need (LoomingSquareCollidesAfterNspSpikesByDefault tests the
// default).
TEST(LgmdModel, GrowingSquareCollidesAfterNspSpikes) {
  Params p;
  p.t_s = 20.0f;
  p.selectivity = lgmd::Selectivity::rising_potential;
  p.rise_window = 1;
  p.rise_smoothing = 0.5f;
  p.rise_floor = 0.0f;
  Model m;
  ASSERT_TRUE(m.configure(p, 99, 72));
  int first_spike = -1, first_collision = -1;
  lgmd::EscapeCommand cmd = lgmd::EscapeCommand::none;
  for (int f = 0; f < 16; ++f) {
    const int side = f < 3 ? 6 : int(6 * 1.25 * (f - 2) + 0.5) + 6;
    const auto img = square(99, 72, 22, 36, side);  // in the Left subfield
    const FrameResult& r = m.process(img.data(), 99);
    if (r.spike && first_spike < 0) first_spike = f;
    if (r.collision && first_collision < 0) {
      first_collision = f;
      cmd = r.command;
      EXPECT_GT(r.l, r.u);
      EXPECT_GT(r.l, r.d);
      EXPECT_GT(r.l, r.r);
    }
  }
  ASSERT_GE(first_spike, 0);
  EXPECT_EQ(first_collision, first_spike + 3);
  EXPECT_EQ(cmd, lgmd::EscapeCommand::right);
}

// The default calibration (peak_rise): a square looming at constant speed
// (side ~ 1/(time to contact), contact at frame 44) spikes, collides on its
// n_sp-th consecutive spike with its own (Left) subfield leading, and the
// command flees from it; while it is still small and far it does not spike.
TEST(LgmdModel, LoomingSquareCollidesAfterNspSpikesByDefault) {
  const Params p;
  ASSERT_EQ(p.selectivity, lgmd::Selectivity::peak_rise);
  Model m;
  ASSERT_TRUE(m.configure(p, 99, 72));
  std::vector<bool> spikes;
  int first_collision = -1;
  lgmd::EscapeCommand cmd = lgmd::EscapeCommand::none;
  for (int f = 0; f < 42 && first_collision < 0; ++f) {
    const int side = int(3.0 / (1.0 - f / 44.0) + 0.5);
    const FrameResult& r = m.process(square(99, 72, 22, 36, side).data(), 99);
    spikes.push_back(r.spike);
    if (r.collision) {
      first_collision = f;
      cmd = r.command;
      EXPECT_GT(r.l, r.u);
      EXPECT_GT(r.l, r.d);
      EXPECT_GT(r.l, r.r);
    }
  }
  ASSERT_GE(first_collision, 15);  // three 5-frame windows of history first
  // The collision is the n_sp-th spike in a row: frames c-3..c spiked, c-4 did not.
  for (int k = 0; k < p.n_sp; ++k) EXPECT_TRUE(spikes[size_t(first_collision - k)]) << k;
  EXPECT_FALSE(spikes[size_t(first_collision - p.n_sp)]);
  EXPECT_EQ(cmd, lgmd::EscapeCommand::right);
}

// peak_rise: a square sliding in from the left edge at constant speed and
// size (its potential steps up as it enters, then stays flat) never
// collides; the plain model (selectivity off) collides on the same frames.
TEST(LgmdModel, PeakRiseRejectsASquareSlidingIn) {
  for (auto sel : {lgmd::Selectivity::peak_rise, lgmd::Selectivity::off}) {
    Params p;
    p.selectivity = sel;
    Model m;
    ASSERT_TRUE(m.configure(p, 99, 72));
    bool collided = false;
    for (int f = 0; f < 40; ++f) collided |= m.process(square(99, 72, -10 + 2 * f, 36, 20).data(), 99).collision;
    EXPECT_EQ(collided, sel == lgmd::Selectivity::off) << lgmd::to_string(sel);
  }
}

// The selectivity rule: a square that shrinks (recedes) never passes it; with
// the rule off the same frames collide.
TEST(LgmdModel, SelectivityRejectsShrinking) {
  for (auto sel : {lgmd::Selectivity::rising_potential, lgmd::Selectivity::sustained_rise,
                   lgmd::Selectivity::peak_rise, lgmd::Selectivity::off}) {
    Params p;
    p.t_s = 20.0f;
    p.selectivity = sel;
    Model m;
    ASSERT_TRUE(m.configure(p, 99, 72));
    bool collided = false;
    for (int f = 0; f < 16; ++f) {
      const auto img = square(99, 72, 49, 36, 70 - 4 * f);
      collided |= m.process(img.data(), 99).collision;
    }
    EXPECT_EQ(collided, sel == lgmd::Selectivity::off) << lgmd::to_string(sel);
  }
}

// sustained_rise: a square looming at constant speed (side ~ 1/(time to
// contact)) passes both windows and collides, fleeing from it; the same
// square standing still after an onset (an edge appearing) never does.
TEST(LgmdModel, SustainedRiseLetsALoomingSquareThroughButNotAnOnset) {
  Params p;
  p.t_s = 20.0f;
  p.selectivity = lgmd::Selectivity::sustained_rise;
  p.rise_window = 4;
  p.rise_ratio = 1.15f;
  p.rise_floor = 0.02f;
  p.rise_smoothing = 0.6f;
  Model m;
  ASSERT_TRUE(m.configure(p, 99, 72));
  int first_collision = -1;
  lgmd::EscapeCommand cmd = lgmd::EscapeCommand::none;
  for (int f = 0; f < 40 && first_collision < 0; ++f) {
    const int side = int(3.0 / (1.0 - f / 44.0) + 0.5);  // contact at frame 44
    const FrameResult& r = m.process(square(99, 72, 22, 36, side).data(), 99);
    if (r.collision) {
      first_collision = f;
      cmd = r.command;
    }
  }
  ASSERT_GE(first_collision, 0);
  EXPECT_EQ(cmd, lgmd::EscapeCommand::right);
  Model still;
  ASSERT_TRUE(still.configure(p, 99, 72));
  bool collided = false;
  for (int f = 0; f < 30; ++f) collided |= still.process(square(99, 72, 22, 36, f < 5 ? 0 : 20).data(), 99).collision;
  EXPECT_FALSE(collided);
}

TEST(LgmdModel, ConfigureRejectsBadSizesAndParams) {
  Model m;
  EXPECT_FALSE(m.configure(Params{}, 0, 72));
  EXPECT_STRNE(m.error(), "");
  EXPECT_FALSE(m.configure(Params{}, 161, 72));
  EXPECT_NE(std::strstr(m.error(), "maximum"), nullptr);
  EXPECT_FALSE(m.configured());
  Params bad;
  bad.c2 = 0.0f;
  EXPECT_FALSE(m.configure(bad, 99, 72));
  EXPECT_NE(std::strstr(m.error(), "c2"), nullptr) << m.error();
  bad = Params{};
  bad.n_sp = 0;
  EXPECT_FALSE(m.configure(bad, 99, 72));
  EXPECT_NE(std::strstr(m.error(), "n_sp"), nullptr);
  EXPECT_TRUE(m.configure(Params{}, 160, 120));
  EXPECT_STREQ(m.error(), "");
}

TEST(LgmdModel, UnconfiguredOrNullInputIsCountedNotProcessed) {
  Model m;
  const auto img = textured(99, 72, 1);
  EXPECT_EQ(m.process(img.data(), 99).frame, 0u);
  EXPECT_EQ(m.faults(), 1u);
  ASSERT_TRUE(m.configure(Params{}, 99, 72));
  m.process(nullptr, 99);
  EXPECT_EQ(m.faults(), 2u);
  m.process(img.data(), 50);  // stride shorter than a row
  EXPECT_EQ(m.faults(), 3u);
}

TEST(LgmdModel, ResetForgetsThePreviousFrames) {
  Model m;
  ASSERT_TRUE(m.configure(Params{}, 99, 72));
  const auto a = textured(99, 72, 1), b = textured(99, 72, 2);
  m.process(a.data(), 99);
  EXPECT_GT(m.process(b.data(), 99).k0, 0.0f);
  m.reset();
  const FrameResult& r = m.process(b.data(), 99);
  EXPECT_EQ(r.frame, 0u);
  EXPECT_NEAR(r.k0, 0.0f, 1e-9f);
}

// YUV422 in place: the Y bytes at a pixel step of 2 give the same result as
// the packed luminance, also with a padded stride.
TEST(LgmdModel, StrideAndPixelStepReadTheSamePixels) {
  Model packed, yuv;
  ASSERT_TRUE(packed.configure(Params{}, 99, 72));
  ASSERT_TRUE(yuv.configure(Params{}, 99, 72));
  for (uint32_t f = 0; f < 6; ++f) {
    const auto img = textured(99, 72, 10 + f);
    const uint32_t stride = 99 * 2 + 6;
    std::vector<uint8_t> inter(size_t(stride) * 72, 0xAB);
    for (int y = 0; y < 72; ++y)
      for (int x = 0; x < 99; ++x) inter[size_t(y) * stride + 2 * x] = img[size_t(y) * 99 + x];
    const FrameResult a = packed.process(img.data(), 99);
    const FrameResult b = yuv.process(inter.data(), stride, 2);
    EXPECT_EQ(a.k0, b.k0);
    EXPECT_EQ(a.kappa, b.kappa);
    EXPECT_EQ(a.ffi, b.ffi);
  }
}

TEST(LgmdModel, SameInputsGiveTheSameOutputs) {
  Model m1, m2;
  ASSERT_TRUE(m1.configure(Params{}, 99, 72));
  ASSERT_TRUE(m2.configure(Params{}, 99, 72));
  for (uint32_t f = 0; f < 8; ++f) {
    const auto img = textured(99, 72, f / 2);
    const FrameResult a = m1.process(img.data(), 99);
    const FrameResult b = m2.process(img.data(), 99);
    EXPECT_EQ(std::memcmp(&a.u, &b.u, sizeof(float) * 4), 0);
    EXPECT_EQ(a.kappa, b.kappa);
    EXPECT_EQ(a.k0, b.k0);
  }
}

}  // namespace

namespace {

// Keeping S between the passes (host) changes the memory, not the results.
TEST(LgmdModel, KeepSGivesTheSameResultsAsRecompute) {
  static lgmd::Model board;
  static lgmd::HostModel host;
  ASSERT_TRUE(board.configure(Params{}, 99, 72));
  ASSERT_TRUE(host.configure(Params{}, 99, 72));
  for (int f = 0; f < 12; ++f) {
    const auto img = square(99, 72, 30 + f, 36, 6 + 3 * f);
    const FrameResult a = board.process(img.data(), 99);
    const FrameResult b = host.process(img.data(), 99);
    EXPECT_EQ(a.k0, b.k0) << f;
    EXPECT_EQ(a.u0, b.u0);
    EXPECT_EQ(a.l0, b.l0);
    EXPECT_EQ(a.kappa, b.kappa);
    EXPECT_EQ(a.ffi, b.ffi);
    EXPECT_EQ(a.spike, b.spike);
  }
}

}  // namespace
