#pragma once
// A small generic plotter: time series drawn with OpenCV into a PNG.
// Deterministic (same series, same bytes): no fonts other than OpenCV's
// Hershey set, no anti-aliasing dependence on the host.
#include <string>
#include <vector>

namespace rig::plot {

struct Color {  // 0..255 each
  unsigned char r = 0, g = 0, b = 0;
};

struct Series {
  std::string label;
  std::vector<double> x;  // same length as y
  std::vector<double> y;
  Color color{};
  int thickness_px = 1;
  bool dashed = false;
  bool points_only = false;  // small dots, no connecting line (events)
};

// A horizontal line across the panel (a threshold).
struct HLine {
  std::string label;
  double y = 0.0;
  Color color{};
  bool dashed = true;
};

// A shaded vertical band [x0, x1] (e.g. frames with a collision).
struct Band {
  double x0 = 0.0, x1 = 0.0;
  Color color{};
};

struct Panel {
  std::string title;
  std::string y_label;
  std::vector<Series> series;
  std::vector<HLine> hlines;
  std::vector<Band> bands;
  bool fixed_y = false;  // use y_min..y_max instead of the data range
  double y_min = 0.0, y_max = 1.0;
};

struct Figure {
  std::string title;
  std::string x_label;
  std::vector<Panel> panels;  // stacked top to bottom, sharing the x axis
  int width_px = 1000;
  int panel_height_px = 260;
};

// Renders and writes a PNG. False with `error` set (bad path, empty figure,
// series with mismatched x/y lengths: named by panel and label).
bool write_png(const Figure& figure, const std::string& path, std::string& error,
               const std::vector<std::string>& inputs = {});

}  // namespace rig::plot
