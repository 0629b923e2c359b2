#pragma once
// What the OV7670 puts on its eight data lines for one frame, byte for byte:
// YUV422 in the byte order TSLB/COM13 select, or RGB565 high byte first.
// The input is the image as focused on the sensor at its output size.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "emulators/camera/ov7670.hpp"

namespace emulators::camera {

// image: CV_8UC1 (grey: Y = grey, U = V = 128) or CV_8UC3 (BGR: Y as
// cv::COLOR_BGR2GRAY, U and V as cv::COLOR_BGR2YUV averaged over each pixel
// pair), exactly mode.width x mode.height. Output: width*2 bytes per line,
// lines back to back. Throws std::invalid_argument on a size or type mismatch.
void encode_frame(const cv::Mat& image, const SensorMode& mode, std::vector<uint8_t>& out);

}  // namespace emulators::camera
