#pragma once
// The paper's "video simulation" figure: the four C-LGMD potentials, kappa
// and the spike threshold over time, with collision frames shaded and the
// commands marked. Built from the rows of the result CSV (result_csv.hpp).
#include <string>
#include <vector>

#include "rig/plot/time_series_plot.hpp"
#include "tools/replay/result_csv.hpp"

namespace tools::replay {

rig::plot::Figure lgmd_figure(const std::vector<ResultRow>& rows, float spike_threshold,
                   const std::string& title);

// lgmd_figure() then write_png().
bool write_lgmd_png(const std::vector<ResultRow>& rows, float spike_threshold,
                    const std::string& title, const std::string& path, std::string& error,
                    const std::vector<std::string>& inputs = {});

}  // namespace tools::replay
