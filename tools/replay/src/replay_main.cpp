// lgmd-replay: the seed paper's "video simulation" on any video.
#include <iostream>

#include "tools/replay/replay_options.hpp"
#include "tools/replay/replay_run.hpp"

int main(int argc, char** argv) {
  tools::replay::ReplayOptions options;
  std::string error;
  if (!tools::replay::parse_replay_options(argc, argv, options, error)) {
    std::cerr << "lgmd-replay: " << error << "\n" << tools::replay::replay_usage();
    return 2;
  }
  if (options.help) {
    std::cout << tools::replay::replay_usage();
    return 0;
  }
  return tools::replay::run_replay(options, std::cout, std::cerr);
}
