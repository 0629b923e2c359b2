#include "rig/trial/plots.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rig/plot/time_series_plot.hpp"
#include "rig/output/png_file.hpp"

namespace rig::trial {

namespace {

// Maps world metres of one view (two axes) onto a pixel panel.
struct View {
  cv::Rect panel;
  double u0, u1, v0, v1;  // world extent shown (u right, v up)
  cv::Point px(double u, double v) const {
    const double sx = panel.width / (u1 - u0);
    const double sy = panel.height / (v1 - v0);
    const double s = std::min(sx, sy);
    return {panel.x + static_cast<int>(std::lround((u - u0) * s)),
            panel.y + panel.height - static_cast<int>(std::lround((v - v0) * s))};
  }
};

const cv::Scalar kObstacle(90, 90, 200), kIntruder(40, 140, 230), kPath(160, 60, 20),
    kEscape(30, 160, 30), kCollision(0, 0, 220), kGrid(225, 225, 225), kText(40, 40, 40);

void draw_box(cv::Mat& img, const View& v, double cu, double cv_, double su, double sv,
              const cv::Scalar& color, bool round) {
  if (round) {
    const cv::Point c = v.px(cu, cv_);
    const int r = std::max(1, v.px(cu + su / 2, cv_).x - c.x);
    cv::circle(img, c, r, color, cv::FILLED, cv::LINE_AA);
  } else {
    cv::rectangle(img, v.px(cu - su / 2, cv_ - sv / 2), v.px(cu + su / 2, cv_ + sv / 2), color,
                  cv::FILLED);
  }
}

// axis: 1 = top view (x, y), 2 = side view (x, z)
void draw_view(cv::Mat& img, const View& v, int axis, const scenario::Scenario& s,
               const Timeline& t, const TrialOutcome& o, const std::string& title) {
  const auto& a = s.arena.size_m;
  cv::rectangle(img, v.px(-a[0] / 2, axis == 1 ? -a[1] / 2 : 0.0),
                v.px(a[0] / 2, axis == 1 ? a[1] / 2 : a[2]), kText, 1);
  for (double g = std::ceil(v.u0); g <= v.u1; g += 1.0)
    cv::line(img, v.px(g, v.v0), v.px(g, v.v1), kGrid, 1);
  for (const auto& ob : s.obstacles) {
    const bool round = ob.shape == scenario::ObstacleShape::cylinder && axis == 1;
    draw_box(img, v, ob.center_m[0], ob.center_m[axis], ob.size_m[0], ob.size_m[axis], kObstacle,
             round);
  }
  for (const auto& in : s.intruders) {
    for (size_t i = 1; i < in.path.size(); ++i) {
      cv::line(img, v.px(in.path[i - 1].position_m[0], in.path[i - 1].position_m[axis]),
               v.px(in.path[i].position_m[0], in.path[i].position_m[axis]), kIntruder, 1,
               cv::LINE_AA);
    }
    const auto& last = in.path.back().position_m;
    draw_box(img, v, last[0], last[axis], in.size_m[0], in.size_m[axis], kIntruder, false);
  }
  for (size_t i = 1; i < t.size(); ++i) {
    cv::line(img, v.px(t[i - 1].pos_m[0], t[i - 1].pos_m[axis]),
             v.px(t[i].pos_m[0], t[i].pos_m[axis]), kPath, 2, cv::LINE_AA);
  }
  auto at_time = [&](double ts) -> const TimelineRow* {
    if (t.empty()) return nullptr;
    auto it = std::lower_bound(t.begin(), t.end(), ts,
                               [](const TimelineRow& r, double x) { return r.t_s < x; });
    return it == t.end() ? &t.back() : &*it;
  };
  for (const auto& e : o.escapes) {
    if (const TimelineRow* r = at_time(e.t_s)) {
      const cv::Point p = v.px(r->pos_m[0], r->pos_m[axis]);
      cv::circle(img, p, 5, kEscape, 2, cv::LINE_AA);
      cv::putText(img, protocols::to_string(e.command), p + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.4, kEscape, 1,
                  cv::LINE_AA);
    }
  }
  for (const auto& c : o.collisions) {
    if (const TimelineRow* r = at_time(c.t_s)) {
      const cv::Point p = v.px(r->pos_m[0], r->pos_m[axis]);
      cv::drawMarker(img, p, kCollision, cv::MARKER_TILTED_CROSS, 14, 2);
    }
  }
  cv::putText(img, title, {v.panel.x, v.panel.y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kText, 1,
              cv::LINE_AA);
}

}  // namespace

bool write_trajectory_png(const scenario::Scenario& s, const Timeline& timeline,
                          const TrialOutcome& outcome, const std::string& path,
                          std::string& error) {
  const auto& a = s.arena.size_m;
  const int w = 1000, margin = 40;
  const double scale = (w - 2 * margin) / a[0];
  const int top_h = static_cast<int>(a[1] * scale), side_h = static_cast<int>(a[2] * scale);
  cv::Mat img(top_h + side_h + 4 * margin, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const View top{cv::Rect(margin, margin, w - 2 * margin, top_h), -a[0] / 2, a[0] / 2, -a[1] / 2,
                 a[1] / 2};
  const View side{cv::Rect(margin, top_h + 3 * margin, w - 2 * margin, side_h), -a[0] / 2,
                  a[0] / 2, 0.0, a[2]};
  draw_view(img, top, 1, s, timeline, outcome,
            s.name + ": seen from above (x right, y up), 1 m grid");
  draw_view(img, side, 2, s, timeline, outcome, "seen from the side (x right, z up)");
  return rig::output::write_png(path, img, error);
}

bool write_potentials_png(const scenario::Scenario& s, const Timeline& timeline,
                          const TrialOutcome& outcome, float spike_threshold,
                          const std::string& path, std::string& error) {
  rig::plot::Figure fig;
  fig.title = s.name + ": C-LGMD potentials on the detector link";
  fig.x_label = "simulated time [s]";
  rig::plot::Panel pot;
  pot.title = "U, D, L, R and kappa";
  pot.fixed_y = true;
  pot.y_min = 0;
  pot.y_max = 255;
  rig::plot::Series u{"U", {}, {}, {200, 40, 40}}, d{"D", {}, {}, {40, 40, 200}},
      l{"L", {}, {}, {40, 160, 40}}, r{"R", {}, {}, {200, 140, 0}},
      k{"kappa", {}, {}, {0, 0, 0}, 2};
  for (const auto& row : timeline) {
    for (auto* sr : {&u, &d, &l, &r, &k}) sr->x.push_back(row.t_s);
    u.y.push_back(row.u);
    d.y.push_back(row.d);
    l.y.push_back(row.l);
    r.y.push_back(row.r);
    k.y.push_back(row.kappa);
  }
  pot.series = {u, d, l, r, k};
  pot.hlines.push_back({"T_s", static_cast<double>(spike_threshold), {120, 120, 120}, true});
  for (const auto& c : outcome.collisions) pot.bands.push_back({c.t_s - 0.05, c.t_s + 0.05, {255, 200, 200}});

  rig::plot::Panel cmd;
  cmd.title = "escape commands (1 up, 2 down, 3 left, 4 right)";
  cmd.fixed_y = true;
  cmd.y_min = 0;
  cmd.y_max = 5;
  rig::plot::Series cs{"command", {}, {}, {30, 160, 30}, 3, false, true};
  for (const auto& e : outcome.escapes) {
    cs.x.push_back(e.t_s);
    cs.y.push_back(static_cast<double>(e.command));  // the wire values 1..4
  }
  if (!cs.x.empty()) cmd.series.push_back(cs);
  fig.panels = {pot, cmd};
  return rig::plot::write_png(fig, path, error);
}

}  // namespace rig::trial
