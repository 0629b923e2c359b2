// lgmd-stimgen: directional LGMD stimuli and distractors as videos.
#include <iostream>

#include "tools/stimgen/stimgen_options.hpp"

int main(int argc, char** argv) {
  tools::stimgen::StimgenOptions o;
  std::string error;
  if (!tools::stimgen::parse_stimgen_options(argc, argv, o, error)) {
    std::cerr << "lgmd-stimgen: " << error << "\n" << tools::stimgen::stimgen_usage();
    return 2;
  }
  if (o.help) {
    std::cout << tools::stimgen::stimgen_usage();
    return 0;
  }
  if (!tools::stimgen::write_video(o.spec, o.out, error)) {
    std::cerr << "lgmd-stimgen: " << error << "\n";
    return 1;
  }
  std::cout << "lgmd-stimgen: " << o.spec.total_frames() << " frames (" << to_string(o.spec.kind) << ", "
            << to_string(o.spec.where) << ", " << to_string(o.spec.shape) << ", " << to_string(o.spec.polarity)
            << ") -> " << o.out << "\n";
  return 0;
}
