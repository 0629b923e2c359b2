// tools/replay: the LGMD figure is a PNG of the stated size, deterministic.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>

#include "tools/replay/lgmd_figure.hpp"

namespace {

std::vector<tools::replay::ResultRow> rows() {
  std::vector<tools::replay::ResultRow> r(30);
  for (uint32_t i = 0; i < r.size(); ++i) {
    r[i].frame = i;
    r[i].l = float(i * i) / 4;
    r[i].kappa = r[i].l;
    r[i].spike = i > 20;
    r[i].collision = i > 24;
  }
  return r;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(LgmdFigure, IsAPngOfTheStatedSizeAndDeterministic) {
  const std::string a = testing::TempDir() + "plot_a.png", b = testing::TempDir() + "plot_b.png";
  std::string err;
  ASSERT_TRUE(tools::replay::write_lgmd_png(rows(), 60.0f, "test", a, err)) << err;
  ASSERT_TRUE(tools::replay::write_lgmd_png(rows(), 60.0f, "test", b, err)) << err;
  const cv::Mat img = cv::imread(a);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 1000);
  EXPECT_EQ(img.rows, 34 + 3 * 240);
  EXPECT_EQ(slurp(a), slurp(b));
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(LgmdFigure, NoRowsIsANamedError) {
  std::string err;
  EXPECT_FALSE(tools::replay::write_lgmd_png({}, 60.0f, "t", testing::TempDir() + "y.png", err));
  EXPECT_FALSE(err.empty());
}

}  // namespace
