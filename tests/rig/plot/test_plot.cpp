// rig/plot: named errors for figures that cannot be drawn.
#include <gtest/gtest.h>

#include "rig/plot/time_series_plot.hpp"

namespace {

TEST(Plot, MismatchedSeriesAndEmptyFiguresAreNamedErrors) {
  rig::plot::Figure f;
  std::string err;
  EXPECT_FALSE(rig::plot::write_png(f, testing::TempDir() + "x.png", err));
  rig::plot::Panel p;
  p.title = "potentials";
  p.series.push_back({"U", {1, 2, 3}, {1, 2}, {}, 1, false});
  f.panels.push_back(p);
  EXPECT_FALSE(rig::plot::write_png(f, testing::TempDir() + "x.png", err));
  EXPECT_NE(err.find("'potentials', series 'U'"), std::string::npos) << err;
}

}  // namespace
