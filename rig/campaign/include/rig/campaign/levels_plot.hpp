#pragma once
// levels.png: for each matrix key (and per scenario), the pass rate and the
// clearance (the worst and the median over the level's trials) at each of
// its values, drawn with rig/plot.
#include <string>

#include "rig/campaign/summary.hpp"

namespace rig::campaign {

bool write_levels_png(const Summary& s, const std::string& path, std::string& error);

}  // namespace rig::campaign
