#pragma once
// Command line of lgmd-stimgen (see stimgen_usage()).
#include <string>

#include "tools/stimgen/stimulus.hpp"

namespace tools::stimgen {

struct StimgenOptions {
  StimulusSpec spec;
  std::string out;  // .avi or a PNG pattern with %
  bool help = false;
};

std::string stimgen_usage();
// False with `error` naming the bad option or value.
bool parse_stimgen_options(int argc, const char* const* argv, StimgenOptions& out, std::string& error);

}  // namespace tools::stimgen
