#include <iostream>
#include <string>

#include "tools/openloop/openloop_options.hpp"
#include "tools/openloop/openloop_run.hpp"

int main(int argc, char** argv) {
  tools::openloop::OpenloopOptions options;
  std::string error;
  if (!tools::openloop::parse_openloop_options(argc, argv, options, error)) {
    std::cerr << "lgmd-openloop: " << error << "\n" << tools::openloop::openloop_usage();
    return 2;
  }
  if (options.help) {
    std::cout << tools::openloop::openloop_usage();
    return 0;
  }
  return tools::openloop::run_openloop(options, std::cout, std::cerr);
}
