#include <iostream>
#include <string>

#include "openloop/openloop_options.hpp"
#include "openloop/openloop_run.hpp"

int main(int argc, char** argv) {
  openloop::OpenloopOptions options;
  std::string error;
  if (!openloop::parse_openloop_options(argc, argv, options, error)) {
    std::cerr << "lgmd-openloop: " << error << "\n" << openloop::openloop_usage();
    return 2;
  }
  if (options.help) {
    std::cout << openloop::openloop_usage();
    return 0;
  }
  return openloop::run_openloop(options, std::cout, std::cerr);
}
