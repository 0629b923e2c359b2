#pragma once
// The paper's "video simulation" figure: the four C-LGMD potentials, kappa
// and the spike threshold over time, with collision frames shaded and the
// commands marked. Built from the rows of the result CSV (replay/result_csv.hpp).
#include <string>
#include <vector>

#include "plot/time_series_plot.hpp"
#include "replay/result_csv.hpp"

namespace plot {

Figure lgmd_figure(const std::vector<replay::ResultRow>& rows, float spike_threshold,
                   const std::string& title);

// lgmd_figure() then write_png().
bool write_lgmd_png(const std::vector<replay::ResultRow>& rows, float spike_threshold,
                    const std::string& title, const std::string& path, std::string& error);

}  // namespace plot
