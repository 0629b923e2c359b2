#pragma once
// An image as a PNG output file: encoded in memory, then written through
// OutputFile (so a device, a FIFO, a symlink or an input at the name is
// treated as output_file.hpp says, and a failed write leaves the name as it was).
#include <opencv2/core/mat.hpp>

#include <string>
#include <vector>

namespace rig::output {

bool write_png(const std::string& path, const cv::Mat& image, std::string& error,
               const std::vector<std::string>& inputs = {});

}  // namespace rig::output
