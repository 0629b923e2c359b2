#include "tools/replay/lgmd_figure.hpp"

namespace tools::replay {

using rig::plot::Band;
using rig::plot::Color;
using rig::plot::Figure;
using rig::plot::Panel;
using rig::plot::Series;
using rig::plot::write_png;

Figure lgmd_figure(const std::vector<ResultRow>& rows, float spike_threshold,
                   const std::string& title) {
  Figure fig;
  fig.title = title;
  fig.x_label = "frame";
  std::vector<double> x, u, d, l, r, kappa, ffi;
  for (const ResultRow& row : rows) {
    x.push_back(row.frame);
    u.push_back(row.u);
    d.push_back(row.d);
    l.push_back(row.l);
    r.push_back(row.r);
    kappa.push_back(row.kappa);
    ffi.push_back(row.ffi);
  }
  // Collision frames shaded, one band per run of consecutive frames.
  std::vector<Band> bands;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].collision) continue;
    const double x0 = rows[i].frame - 0.5;
    size_t j = i;
    while (j + 1 < rows.size() && rows[j + 1].collision) ++j;
    bands.push_back({x0, rows[j].frame + 0.5, Color{255, 215, 215}});
    i = j;
  }
  Panel pot;
  pot.title = "C-LGMD potentials (eq. 11-14); shaded: collision";
  pot.y_label = "0-255";
  pot.series = {{"U (up)", x, u, Color{31, 119, 180}, 2, false},
                {"D (down)", x, d, Color{255, 127, 14}, 2, false},
                {"L (left)", x, l, Color{44, 160, 44}, 2, false},
                {"R (right)", x, r, Color{214, 39, 40}, 2, false}};
  pot.bands = bands;
  Panel kap;
  kap.title = "kappa (eq. 10) and spike threshold T_s";
  kap.y_label = "0-255";
  kap.series = {{"kappa", x, kappa, Color{20, 20, 20}, 2, false}};
  std::vector<double> sx, sy;
  for (const ResultRow& row : rows)
    if (row.spike) {
      sx.push_back(row.frame);
      sy.push_back(row.kappa);
    }
  kap.hlines = {{"T_s", spike_threshold, Color{200, 0, 0}, true}};
  kap.bands = bands;
  kap.fixed_y = true;
  kap.y_min = 0.0;
  kap.y_max = 260.0;
  if (!sx.empty()) {
    Series spikes{"spike", sx, sy, Color{200, 0, 0}, 1, false};
    spikes.points_only = true;
    kap.series.push_back(spikes);
  }
  Panel ffi_panel;
  ffi_panel.title = "FFI = sum|P_{f-1}| / n_cell";
  ffi_panel.y_label = "lum/cell";
  ffi_panel.series = {{"FFI", x, ffi, Color{148, 103, 189}, 1, false}};
  fig.panels = {pot, kap, ffi_panel};
  fig.panel_height_px = 240;
  return fig;
}

bool write_lgmd_png(const std::vector<ResultRow>& rows, float spike_threshold,
                    const std::string& title, const std::string& path, std::string& error,
                    const std::vector<std::string>& inputs) {
  if (rows.empty()) {
    error = path + ": no frames to plot";
    return false;
  }
  return write_png(lgmd_figure(rows, spike_threshold, title), path, error, inputs);
}

}  // namespace tools::replay
