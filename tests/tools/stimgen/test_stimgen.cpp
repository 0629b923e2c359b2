// lgmd-stimgen: determinism, the looming law, where the object sits, spec
// errors, and lossless videos.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tools/stimgen/stimgen_options.hpp"
#include "tools/stimgen/stimulus.hpp"

namespace {

using namespace tools::stimgen;

TEST(Stimgen, SameSpecAndSeedSameBytesOtherSeedOtherNoise) {
  StimulusSpec s;
  s.texture = Texture::blobs;
  s.noise_sigma = 3;
  const auto a = render_all(s), b = render_all(s);
  s.seed = 2;
  const auto c = render_all(s);
  ASSERT_EQ(a.size(), size_t(s.total_frames()));
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(cv::norm(a[i], b[i], cv::NORM_INF), 0.0) << i;
  EXPECT_GT(cv::norm(a[20], c[20], cv::NORM_INF), 0.0);
}

TEST(Stimgen, ApproachFollowsTheLoomingLaw) {
  StimulusSpec s;
  s.size_start = 0.05;
  s.size_end = 0.5;
  EXPECT_NEAR(approach_size(s, 0), 0.05, 1e-12);
  EXPECT_NEAR(approach_size(s, s.frames), 0.5, 1e-12);
  // size ~ 1/distance with distance linear in time: halfway is 2*s0/(1 + s0/s1).
  EXPECT_NEAR(approach_size(s, s.frames / 2.0), 2 * 0.05 / (1 + 0.1), 1e-12);
}

TEST(Stimgen, ObjectSitsInItsSubfield) {
  for (Where w : {Where::up, Where::down, Where::left, Where::right}) {
    StimulusSpec s;
    s.where = w;
    s.width = 100;
    s.height = 100;
    s.lead_in = 0;
    cv::Mat f;
    Generator(s).render(s.frames, f);
    const cv::Moments m = cv::moments(f < 120, true);  // the dark object only
    const double cx = m.m10 / m.m00, cy = m.m01 / m.m00;
    const double along = (w == Where::left || w == Where::right) ? cx : cy;
    const bool low_side = w == Where::left || w == Where::up;
    EXPECT_TRUE(low_side ? along < 30 : along > 70) << to_string(w) << " centroid " << cx << "," << cy;
  }
}

TEST(Stimgen, BadSpecsAndOptionsAreNamed) {
  StimulusSpec s;
  s.size_end = 0.01;
  ASSERT_NE(check_spec(s), nullptr);
  EXPECT_NE(std::string(check_spec(s)).find("size-end"), std::string::npos);
  StimgenOptions o;
  std::string err;
  const char* bad[] = {"lgmd-stimgen", "--out", "x.avi", "--where", "behind"};
  EXPECT_FALSE(parse_stimgen_options(5, bad, o, err));
  EXPECT_NE(err.find("behind"), std::string::npos);
  const char* no_out[] = {"lgmd-stimgen", "--kind", "pan"};
  EXPECT_FALSE(parse_stimgen_options(3, no_out, o, err));
  std::string werr;
  EXPECT_FALSE(write_video(StimulusSpec{}, testing::TempDir() + "x.mp4", werr));
  EXPECT_NE(werr.find(".avi"), std::string::npos);
}

TEST(Stimgen, AviIsLossless) {
  StimulusSpec s;
  s.width = 96;
  s.height = 64;
  s.texture = Texture::checker;
  s.frames = 6;
  s.lead_in = 1;
  s.hold = 1;
  const std::string path = testing::TempDir() + "stimgen_test.avi";
  std::string err;
  ASSERT_TRUE(write_video(s, path, err)) << err;
  cv::VideoCapture cap(path);
  ASSERT_TRUE(cap.isOpened());
  const auto frames = render_all(s);
  cv::Mat f, gray;
  size_t n = 0;
  while (cap.read(f)) {
    cv::extractChannel(f, gray, 0);
    ASSERT_LT(n, frames.size());
    EXPECT_EQ(cv::norm(gray, frames[n], cv::NORM_INF), 0.0) << "frame " << n;
    ++n;
  }
  EXPECT_EQ(n, frames.size());
  std::filesystem::remove(path);
}

TEST(Stimgen, APoleSpansTheViewAndItsWidthFollowsTheLoomingLaw) {
  StimulusSpec s;
  s.shape = Shape::pole;
  s.where = Where::left;
  s.width = 160;
  s.height = 120;
  s.lead_in = 0;
  s.size_start = 0.05;
  s.size_end = 0.2;
  for (int m : {0, s.frames}) {
    cv::Mat f;
    Generator(s).render(m, f);
    const cv::Mat dark = f < 120;
    // Every row holds the pole, as wide as approach_size() says (anti-aliased edges: +-1 px).
    for (int y : {0, 60, 119}) {
      const double width = cv::countNonZero(dark.row(y));
      EXPECT_NEAR(width, approach_size(s, m) * s.height, 1.01) << "frame " << m << " row " << y;
    }
    const cv::Moments mo = cv::moments(dark, true);
    EXPECT_NEAR(mo.m10 / mo.m00, 0.2 * s.width, 1.0);
  }
}

TEST(Stimgen, StripesAlternateAcrossTheObject) {
  StimulusSpec s;
  s.shape = Shape::pole;
  s.stripe_period = 1.0;  // a dark and a light band per pole width
  s.where = Where::centre;
  s.width = 160;
  s.height = 120;
  s.lead_in = 0;
  s.frames = 1;
  s.size_start = 0.2;
  s.size_end = 0.4;
  s.background = 128;
  s.object = 28;
  cv::Mat f;
  Generator(s).render(0, f);
  // 24 px wide, bands 12 px high from the centre row: dark (28), then its mirror (228).
  EXPECT_EQ(f.at<uint8_t>(65, 80), 28);
  EXPECT_EQ(f.at<uint8_t>(55, 80), 228);
  EXPECT_EQ(f.at<uint8_t>(78, 80), 228);
  EXPECT_EQ(f.at<uint8_t>(65, 10), 128);  // background beside it
}

TEST(Stimgen, ShakeMovesTheWholeViewDeterministically) {
  StimulusSpec s;
  s.kind = Kind::flicker;
  s.flicker_amplitude = 0;
  s.texture = Texture::checker;
  s.width = 96;
  s.height = 64;
  const auto still = render_all(s);
  s.shake_px = 2.0;
  const auto a = render_all(s), b = render_all(s);
  int moved = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(cv::norm(a[i], b[i], cv::NORM_INF), 0.0) << i;
    moved += cv::norm(a[i], still[i], cv::NORM_INF) > 0 ? 1 : 0;
    // A shift, not a change of brightness: the mean stays (the checker is balanced).
    EXPECT_NEAR(cv::mean(a[i])[0], cv::mean(still[i])[0], 3.0) << i;
  }
  EXPECT_GT(moved, int(a.size()) - 2);
}

TEST(Stimgen, LightingStepFromItsFrameOn) {
  StimulusSpec s;
  s.texture = Texture::blobs;
  s.light_step = -30;
  s.light_step_frame = 12;
  StimulusSpec plain = s;
  plain.light_step = 0;
  const auto a = render_all(s), b = render_all(plain);
  for (int f : {0, 11}) EXPECT_EQ(cv::norm(a[size_t(f)], b[size_t(f)], cv::NORM_INF), 0.0) << f;
  for (int f : {12, 30}) {
    cv::Mat diff;
    cv::subtract(b[size_t(f)], a[size_t(f)], diff, cv::noArray(), CV_32F);
    EXPECT_NEAR(cv::mean(diff)[0], 30.0, 0.5) << f;
  }
}

TEST(Stimgen, PhysicalApproachAndTimeToContact) {
  StimulusSpec s;
  s.object_m = 0.1;
  s.distance_start_m = 5.0;
  s.distance_end_m = 0.5;
  s.approach_m_s = 0.5;
  s.vfov_deg = 90.0;  // the view spans 2 d metres at distance d
  ASSERT_EQ(resolve_physical(s), nullptr);
  EXPECT_EQ(s.object_m, 0.0);
  EXPECT_NEAR(s.size_start, 0.1 / 10.0, 1e-12);
  EXPECT_NEAR(s.size_end, 0.1 / 1.0, 1e-12);
  EXPECT_EQ(s.frames, 270);  // 4.5 m at 0.5 m/s, 30 fps
  // Distance / speed: 10 s at the start, 1 s at the end of the motion.
  EXPECT_NEAR(time_to_contact_s(s, s.lead_in), 10.0, 1e-9);
  EXPECT_NEAR(time_to_contact_s(s, s.lead_in + s.frames), 1.0, 1e-9);
  EXPECT_NEAR(time_to_contact_s(s, 0), 10.0, 1e-9);  // still during the lead-in
  StimulusSpec recede = s;
  recede.kind = Kind::recede;
  EXPECT_TRUE(std::isinf(time_to_contact_s(recede, 20)));
  StimulusSpec bad;
  bad.object_m = 0.1;
  bad.distance_end_m = 6.0;
  ASSERT_NE(resolve_physical(bad), nullptr);
  EXPECT_NE(std::string(resolve_physical(bad)).find("distance"), std::string::npos);
  EXPECT_NE(check_spec(bad), nullptr);  // unresolved
}

TEST(Stimgen, ToArgsGivesTheSpecBack) {
  StimulusSpec s;
  s.kind = Kind::translate;
  s.where = Where::down;
  s.shape = Shape::pole;
  s.polarity = Polarity::light;
  s.texture = Texture::checker;
  s.width = 400;
  s.height = 300;
  s.size_start = 0.0731;
  s.offset_x = -0.0123456789;
  s.enter_from_edge = false;
  s.stripe_period = 1.5;
  s.shake_px = 0.75;
  s.light_step = -12.5;
  s.light_step_frame = 9;
  s.seed = 4242;
  std::vector<std::string> words{"lgmd-stimgen"};
  std::istringstream in(to_args(s));
  for (std::string w; in >> w;) words.push_back(w);
  words.push_back("--out");
  words.push_back("x.avi");
  std::vector<const char*> argv;
  for (const auto& w : words) argv.push_back(w.c_str());
  StimgenOptions o;
  std::string err;
  ASSERT_TRUE(parse_stimgen_options(int(argv.size()), argv.data(), o, err)) << err;
  EXPECT_EQ(to_args(o.spec), to_args(s));
  const auto a = render_all(s), b = render_all(o.spec);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(cv::norm(a[i], b[i], cv::NORM_INF), 0.0) << i;
}

}  // namespace
