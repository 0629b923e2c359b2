#include "rig/campaign/levels_plot.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "rig/plot/time_series_plot.hpp"

namespace rig::campaign {

bool write_levels_png(const Summary& s, const std::string& path, std::string& error) {
  plot::Figure fig;
  fig.title = "campaign " + s.plan + ": pass rate and clearance per fault level";
  fig.x_label = "level (index of the value in the plan; the values are in each panel's title)";
  fig.panel_height_px = 200;
  std::vector<std::string> axes = s.matrix_keys;
  axes.push_back("scenario");
  for (const auto& key : axes) {
    const std::vector<Level> levels = levels_of(s, key);
    plot::Series pass{"pass rate", {}, {}, {0, 140, 0}, 2};
    plot::Series worst{"worst", {}, {}, {200, 0, 0}, 2};
    plot::Series median{"median", {}, {}, {0, 0, 200}, 1, true};
    std::string values;
    for (size_t i = 0; i < levels.size(); ++i) {
      const std::vector<double>& clear = levels[i].clearances_m;
      const double x = static_cast<double>(i);
      pass.x.push_back(x);
      pass.y.push_back(static_cast<double>(levels[i].passed) / static_cast<double>(levels[i].trials));
      if (!clear.empty()) {
        worst.x.push_back(x);
        worst.y.push_back(clear.front());
        median.x.push_back(x);
        median.y.push_back(clear[clear.size() / 2]);
      }
      values += (i ? ", " : "") + std::to_string(i) + "=" + levels[i].value;
    }
    if (levels.size() == 1) {  // a single level: draw it as a point, not a line of no length
      pass.points_only = worst.points_only = median.points_only = true;
    }
    double top_m = 0.05;
    for (const double y : median.y) top_m = std::max(top_m, y);
    for (const double y : worst.y) top_m = std::max(top_m, y);
    plot::Panel rate{"            " + key + ": " + values, "pass rate", {pass}, {}, {}, true, 0.0, 1.05};
    plot::Panel clearance{"", "clearance (m)", {worst, median}, {{"contact", 0.0, {90, 90, 90}}}, {},
                          true, std::min(0.0, worst.y.empty() ? 0.0 : *std::min_element(worst.y.begin(), worst.y.end())),
                          top_m * 1.15};
    fig.panels.push_back(rate);
    fig.panels.push_back(clearance);
  }
  return plot::write_png(fig, path, error);
}

}  // namespace rig::campaign
