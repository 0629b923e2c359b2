// The paper's hovering test in video form: objects pushed toward the camera
// from four directions, ten varied stimuli each (shape, polarity, size,
// speed, texture, noise, offset, contrast). At the first collision frame the
// stimulus's own C-LGMD must lead the other three (in at least 39 of 40), and
// Algorithm 1 must never command a move toward the stimulus.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "stimulus_runner.hpp"

namespace {

using tools::stimgen::Where;

tools::stimgen::StimulusSpec varied(Where where, int i) {
  tools::stimgen::StimulusSpec s;
  s.kind = tools::stimgen::Kind::approach;
  s.where = where;
  s.width = 320;
  s.height = 240;
  s.shape = i % 2 ? tools::stimgen::Shape::disc : tools::stimgen::Shape::square;
  s.polarity = (i / 2) % 2 ? tools::stimgen::Polarity::light : tools::stimgen::Polarity::dark;
  const tools::stimgen::Texture textures[] = {tools::stimgen::Texture::none, tools::stimgen::Texture::blobs, tools::stimgen::Texture::checker};
  s.texture = textures[i % 3];
  s.texture_contrast = 15.0 + 5.0 * (i % 4);
  s.noise_sigma = (i % 4) * 1.5;
  s.size_start = 0.03 + 0.01 * (i % 5);
  s.size_end = 0.40 + 0.05 * (i % 4);
  s.frames = 24 + 4 * (i % 6);
  s.lead_in = 6 + i % 3;
  s.hold = 4;
  s.background = s.polarity == tools::stimgen::Polarity::dark ? 170 + 6 * i : 50 + 5 * i;
  s.object = s.polarity == tools::stimgen::Polarity::dark ? 30 + 5 * i : 200 + 4 * i;
  // Off the subfield's centre line, along and across it.
  const double along = 0.04 * ((i % 3) - 1), across = 0.05 * (((i + 1) % 3) - 1);
  const bool horizontal = where == Where::left || where == Where::right;
  s.offset_x = horizontal ? along : across;
  s.offset_y = horizontal ? across : along;
  s.seed = 100u + uint32_t(i);
  return s;
}

float own(const lgmd::FrameResult& r, Where w) {
  switch (w) {
    case Where::up: return r.u;
    case Where::down: return r.d;
    case Where::left: return r.l;
    case Where::right: return r.r;
    case Where::centre: break;
  }
  return 0.0f;
}

bool toward(lgmd::EscapeCommand c, Where w) {
  using lgmd::EscapeCommand;
  return (w == Where::left && c != EscapeCommand::right) || (w == Where::right && c != EscapeCommand::left) ||
         (w == Where::up && c == EscapeCommand::up) || (w == Where::down && c == EscapeCommand::down);
}

TEST(LgmdDirectional, HoveringTestFourDirectionsTenStimuliEach) {
  int led = 0, collided = 0;
  for (Where where : {Where::up, Where::down, Where::left, Where::right}) {
    for (int i = 0; i < 10; ++i) {
      const tools::stimgen::StimulusSpec spec = varied(where, i);
      const lgmd_test::Run run = lgmd_test::run_stimulus(spec);
      const std::string name = std::string(tools::stimgen::to_string(where)) + "#" + std::to_string(i);
      if (run.first_collision < 0) {
        ADD_FAILURE() << name << ": no collision (max kappa " << run.max_kappa << ")";
        continue;
      }
      ++collided;
      EXPECT_GE(run.first_collision, spec.lead_in) << name << ": collision in the still lead-in";
      const lgmd::FrameResult& r = run.frames[size_t(run.first_collision)];
      const float mine = own(r, where);
      float others = 0.0f;
      if (where != Where::up) others = std::max(others, r.u);
      if (where != Where::down) others = std::max(others, r.d);
      if (where != Where::left) others = std::max(others, r.l);
      if (where != Where::right) others = std::max(others, r.r);
      const bool leads = mine > others;
      led += leads ? 1 : 0;
      EXPECT_FALSE(toward(r.command, where)) << name << ": commanded " << lgmd::to_string(r.command);
      std::cout << "[directional] " << name << " collision at frame " << run.first_collision << "/"
                << spec.total_frames() << " (motion " << spec.lead_in << ".." << spec.lead_in + spec.frames
                << ") U=" << r.u << " D=" << r.d << " L=" << r.l << " R=" << r.r << " -> "
                << lgmd::to_string(r.command) << (leads ? "" : "  (own subfield does not lead)") << "\n";
    }
  }
  EXPECT_EQ(collided, 40);
  EXPECT_GE(led, 39);
}

}  // namespace
