// lgmd-replay: the seed paper's "video simulation" on any video.
#include <iostream>

#include "replay/replay_options.hpp"
#include "replay/replay_run.hpp"

int main(int argc, char** argv) {
  replay::ReplayOptions options;
  std::string error;
  if (!replay::parse_replay_options(argc, argv, options, error)) {
    std::cerr << "lgmd-replay: " << error << "\n" << replay::replay_usage();
    return 2;
  }
  if (options.help) {
    std::cout << replay::replay_usage();
    return 0;
  }
  return replay::run_replay(options, std::cout, std::cerr);
}
