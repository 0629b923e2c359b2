#include "rig/plot/time_series_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rig/output/png_file.hpp"

namespace rig::plot {

namespace {

constexpr int kMarginLeft = 80;
constexpr int kMarginRight = 170;  // legend
constexpr int kMarginTop = 34;
constexpr int kMarginBottom = 40;
constexpr int kTitleHeight = 34;
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);

cv::Scalar bgr(Color c) { return cv::Scalar(c.b, c.g, c.r); }

// 1, 2 or 5 times a power of ten, giving about `target` ticks over the span.
double nice_step(double span, int target) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

void dashed_line(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& c, int thick) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int dash = 8;
  for (double s = 0; s < len; s += 2 * dash) {
    const double e = std::min(len, s + dash);
    cv::Point p(a.x + static_cast<int>((b.x - a.x) * s / len), a.y + static_cast<int>((b.y - a.y) * s / len));
    cv::Point q(a.x + static_cast<int>((b.x - a.x) * e / len), a.y + static_cast<int>((b.y - a.y) * e / len));
    cv::line(img, p, q, c, thick, cv::LINE_AA);
  }
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& c) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
}

}  // namespace

bool write_png(const Figure& fig, const std::string& path, std::string& error,
               const std::vector<std::string>& inputs) {
  if (fig.panels.empty()) {
    error = path + ": figure has no panels";
    return false;
  }
  double x_min = INFINITY, x_max = -INFINITY;
  for (const Panel& p : fig.panels) {
    for (const Series& s : p.series) {
      if (s.x.size() != s.y.size()) {
        error = "plot panel '" + p.title + "', series '" + s.label + "': " +
                std::to_string(s.x.size()) + " x values but " + std::to_string(s.y.size()) +
                " y values";
        return false;
      }
      for (double x : s.x) {
        if (std::isfinite(x)) {
          x_min = std::min(x_min, x);
          x_max = std::max(x_max, x);
        }
      }
    }
  }
  if (!std::isfinite(x_min)) {
    error = path + ": figure has no data points";
    return false;
  }
  if (x_max <= x_min) x_max = x_min + 1.0;

  const int width = std::max(fig.width_px, kMarginLeft + kMarginRight + 100);
  const int ph = std::max(fig.panel_height_px, kMarginTop + kMarginBottom + 40);
  const int height = kTitleHeight + ph * static_cast<int>(fig.panels.size());
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, fig.title, cv::Point(kMarginLeft, 24), 0.65, kInk);

  const int plot_w = width - kMarginLeft - kMarginRight;
  const auto px_x = [&](double x) {
    return kMarginLeft + static_cast<int>(std::lround((x - x_min) / (x_max - x_min) * plot_w));
  };

  for (size_t pi = 0; pi < fig.panels.size(); ++pi) {
    const Panel& p = fig.panels[pi];
    const int top = kTitleHeight + static_cast<int>(pi) * ph + kMarginTop;
    const int plot_h = ph - kMarginTop - kMarginBottom;
    double y_min = p.y_min, y_max = p.y_max;
    if (!p.fixed_y) {
      y_min = INFINITY;
      y_max = -INFINITY;
      for (const Series& s : p.series)
        for (double y : s.y)
          if (std::isfinite(y)) {
            y_min = std::min(y_min, y);
            y_max = std::max(y_max, y);
          }
      for (const HLine& h : p.hlines) {
        y_min = std::min(y_min, h.y);
        y_max = std::max(y_max, h.y);
      }
      if (!std::isfinite(y_min)) y_min = 0.0, y_max = 1.0;
      if (y_max <= y_min) y_max = y_min + 1.0;
      const double pad = 0.05 * (y_max - y_min);
      y_max += pad;
      if (y_min != 0.0) y_min -= pad;
    }
    const auto px_y = [&](double y) {
      const double c = std::clamp((y - y_min) / (y_max - y_min), -0.02, 1.02);
      return top + plot_h - static_cast<int>(std::lround(c * plot_h));
    };
    for (const Band& b : p.bands) {
      cv::rectangle(img, cv::Point(px_x(b.x0), top), cv::Point(std::max(px_x(b.x1), px_x(b.x0) + 1), top + plot_h),
                    bgr(b.color), cv::FILLED);
    }
    const double ys = nice_step(y_max - y_min, 5);
    for (double y = std::ceil(y_min / ys) * ys; y <= y_max + ys * 1e-9; y += ys) {
      cv::line(img, cv::Point(kMarginLeft, px_y(y)), cv::Point(kMarginLeft + plot_w, px_y(y)), kGrid, 1);
      text(img, tick_label(y, ys), cv::Point(8, px_y(y) + 5), 0.4, kInk);
    }
    const double xs = nice_step(x_max - x_min, 10);
    for (double x = std::ceil(x_min / xs) * xs; x <= x_max + xs * 1e-9; x += xs) {
      cv::line(img, cv::Point(px_x(x), top), cv::Point(px_x(x), top + plot_h), kGrid, 1);
      text(img, tick_label(x, xs), cv::Point(px_x(x) - 10, top + plot_h + 16), 0.4, kInk);
    }
    cv::rectangle(img, cv::Point(kMarginLeft, top), cv::Point(kMarginLeft + plot_w, top + plot_h), kInk, 1);
    text(img, p.title, cv::Point(kMarginLeft, top - 8), 0.5, kInk);
    text(img, p.y_label, cv::Point(8, top - 8), 0.4, kInk);
    if (pi + 1 == fig.panels.size())
      text(img, fig.x_label, cv::Point(kMarginLeft + plot_w / 2 - 30, top + plot_h + 34), 0.45, kInk);

    int legend_y = top + 12;
    for (const HLine& h : p.hlines) {
      const cv::Point a(kMarginLeft, px_y(h.y)), b(kMarginLeft + plot_w, px_y(h.y));
      if (h.dashed) dashed_line(img, a, b, bgr(h.color), 1); else cv::line(img, a, b, bgr(h.color), 1, cv::LINE_AA);
      dashed_line(img, cv::Point(width - kMarginRight + 10, legend_y - 4), cv::Point(width - kMarginRight + 40, legend_y - 4), bgr(h.color), 1);
      text(img, h.label, cv::Point(width - kMarginRight + 46, legend_y), 0.4, kInk);
      legend_y += 16;
    }
    for (const Series& s : p.series) {
      std::vector<cv::Point> pts;
      pts.reserve(s.x.size());
      for (size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) pts.emplace_back(px_x(s.x[i]), px_y(s.y[i]));
      const int t = std::max(1, s.thickness_px);
      if (s.points_only) {
        for (const cv::Point& q : pts) cv::circle(img, q, 3, bgr(s.color), cv::FILLED, cv::LINE_AA);
      } else if (s.dashed) {
        for (size_t i = 1; i < pts.size(); ++i) dashed_line(img, pts[i - 1], pts[i], bgr(s.color), t);
      } else if (pts.size() > 1) {
        cv::polylines(img, pts, false, bgr(s.color), t, cv::LINE_AA);
      } else if (pts.size() == 1) {
        cv::circle(img, pts[0], 2, bgr(s.color), cv::FILLED);
      }
      cv::line(img, cv::Point(width - kMarginRight + 10, legend_y - 4), cv::Point(width - kMarginRight + 40, legend_y - 4), bgr(s.color), t, cv::LINE_AA);
      text(img, s.label, cv::Point(width - kMarginRight + 46, legend_y), 0.4, kInk);
      legend_y += 16;
    }
  }
  return rig::output::write_png(path, img, error, inputs);
}

}  // namespace rig::plot
