#include "rig/output/png_file.hpp"

#include <opencv2/imgcodecs.hpp>

#include "rig/output/output_file.hpp"

namespace rig::output {

bool write_png(const std::string& path, const cv::Mat& image, std::string& error,
               const std::vector<std::string>& inputs) {
  std::vector<uchar> bytes;
  try {
    if (!cv::imencode(".png", image, bytes)) {
      error = path + ": cannot encode the image as PNG";
      return false;
    }
  } catch (const cv::Exception& e) {
    error = path + ": cannot encode the image as PNG: " + e.what();
    return false;
  }
  return write_file(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                    error, inputs);
}

}  // namespace rig::output
