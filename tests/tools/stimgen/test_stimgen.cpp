// lgmd-stimgen: determinism, the looming law, where the object sits, spec
// errors, and lossless videos.
#include <gtest/gtest.h>

#include <filesystem>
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

}  // namespace
