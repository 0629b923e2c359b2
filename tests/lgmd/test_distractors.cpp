// Stimuli a sound LGMD must not call a collision: receding, translating
// (entering from an edge, bars and discs, four directions), whole-field
// flicker and pans; and approaching ones it must, at the size the paper's
// board runs (99x72).
#include <gtest/gtest.h>

#include <iostream>

#include "stimulus_runner.hpp"

namespace {

using tools::stimgen::Kind;
using tools::stimgen::Shape;
using tools::stimgen::StimulusSpec;
using tools::stimgen::Texture;
using tools::stimgen::Where;

void expect_no_collision(const StimulusSpec& s, const std::string& name) {
  const lgmd_test::Run run = lgmd_test::run_stimulus(s);
  std::cout << "[distractor] " << name << ": max kappa " << run.max_kappa << ", first collision "
            << run.first_collision << "\n";
  EXPECT_LT(run.first_collision, 0) << name << ": collision at frame " << run.first_collision;
}

TEST(LgmdDistractors, RecedingObjectsNeverCollide) {
  int i = 0;
  for (Where w : {Where::centre, Where::left, Where::right, Where::up, Where::down}) {
    for (Shape shape : {Shape::square, Shape::disc}) {
      StimulusSpec s;
      s.kind = Kind::recede;
      s.where = w;
      s.shape = shape;
      s.size_start = 0.05;
      s.size_end = w == Where::centre ? 0.9 : 0.4;
      s.frames = 30 + 5 * (i % 3);
      s.texture = i % 2 ? Texture::blobs : Texture::none;
      s.noise_sigma = 2.0 * (i % 3);
      s.seed = 200u + uint32_t(i);
      expect_no_collision(s, std::string("recede ") + to_string(w) + " " + to_string(shape));
      ++i;
    }
  }
}

TEST(LgmdDistractors, TranslatingObjectsNeverCollide) {
  int i = 0;
  for (Where w : {Where::left, Where::right, Where::up, Where::down}) {
    for (Shape shape : {Shape::square, Shape::disc}) {
      for (double size : {0.15, 0.4}) {
        StimulusSpec s;
        s.kind = Kind::translate;
        s.where = w;
        s.shape = shape;
        s.size_start = size;
        s.speed_px = 2.0 + 2.0 * (i % 4);
        s.frames = int(1.3 * 320 / s.speed_px);
        s.texture = i % 3 == 0 ? Texture::blobs : Texture::none;
        s.noise_sigma = 1.5 * (i % 3);
        s.seed = 300u + uint32_t(i);
        expect_no_collision(s, std::string("translate ") + to_string(w) + " " + to_string(shape) +
                                   " size " + std::to_string(size) + " speed " + std::to_string(s.speed_px));
        ++i;
      }
    }
  }
}

TEST(LgmdDistractors, WholeFieldFlickerAndPansNeverCollide) {
  for (int period : {2, 6, 12}) {
    StimulusSpec s;
    s.kind = Kind::flicker;
    s.texture = Texture::blobs;
    s.flicker_period = period;
    s.flicker_amplitude = 50;
    s.frames = 60;
    expect_no_collision(s, "flicker period " + std::to_string(period));
  }
  int i = 0;
  for (Texture t : {Texture::blobs, Texture::checker}) {
    for (double speed : {1.0, 4.0, 12.0}) {
      StimulusSpec s;
      s.kind = Kind::pan;
      s.texture = t;
      s.texture_contrast = 40;
      s.speed_px = speed;
      s.frames = 50;
      s.noise_sigma = 1.0;
      s.seed = 400u + uint32_t(i++);
      expect_no_collision(s, std::string("pan ") + to_string(t) + " speed " + std::to_string(speed));
    }
  }
}

TEST(LgmdDistractors, SensorNoiseAloneNeverCollides) {
  for (double sigma : {2.0, 5.0, 8.0}) {
    StimulusSpec s;
    s.kind = Kind::flicker;
    s.flicker_amplitude = 0;
    s.texture = Texture::blobs;
    s.noise_sigma = sigma;
    s.frames = 120;
    expect_no_collision(s, "noise sigma " + std::to_string(sigma));
  }
}

TEST(LgmdDistractors, CentredApproachesCollideDuringTheApproach) {
  int i = 0;
  for (Shape shape : {Shape::square, Shape::disc}) {
    for (auto pol : {tools::stimgen::Polarity::dark, tools::stimgen::Polarity::light}) {
      StimulusSpec s;
      s.kind = Kind::approach;
      s.shape = shape;
      s.polarity = pol;
      s.background = pol == tools::stimgen::Polarity::dark ? 200 : 40;
      s.object = pol == tools::stimgen::Polarity::dark ? 40 : 210;
      s.size_end = 0.9;
      s.texture = i % 2 ? Texture::blobs : Texture::none;
      s.seed = 500u + uint32_t(i++);
      const lgmd_test::Run run = lgmd_test::run_stimulus(s);
      std::cout << "[approach] centre " << to_string(shape) << " " << to_string(pol) << ": first collision "
                << run.first_collision << " (motion " << s.lead_in << ".." << s.lead_in + s.frames << ")\n";
      EXPECT_GE(run.first_collision, s.lead_in);
      EXPECT_LE(run.first_collision, s.lead_in + s.frames);
    }
  }
}

}  // namespace
