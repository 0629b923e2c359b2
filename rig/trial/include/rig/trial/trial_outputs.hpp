#pragma once
// Every file a trial writes, with one owner: opened together at the start
// (or none, with the reason), flushed together, and the verdict written
// whole. The camera frames saved are every n-th rendered frame, indexed in
// camera/frames.csv by their VSYNC time.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

namespace rig::trial {

class TrialOutputs {
 public:
  // Creates `dir` if missing and removes what an earlier trial wrote there
  // (verdict, plots, stderr files, camera frames; logs are rewritten);
  // nullptr with `error` when it cannot, or when a log cannot be opened
  // there. save_camera_every 0: no camera frames.
  static std::unique_ptr<TrialOutputs> open(const std::string& dir, uint32_t save_camera_every,
                                            std::string& error);

  const std::filesystem::path& dir() const { return dir_; }
  std::ostream& timeline() { return timeline_; }
  std::ostream& link_log() { return link_log_; }
  std::ostream& fc_candump() { return fc_candump_; }
  std::ostream& detector_candump() { return det_candump_; }
  std::ostream& ground_station() { return ground_station_; }
  std::ostream& console() { return console_; }

  // Frame n (0-based) of the camera, if it is one of those kept.
  void camera_frame(uint32_t n, double vsync_s, const cv::Mat& image);
  void write_stderr(const std::string& firmware, const std::string& text);
  void write_verdict(const std::string& json);
  void flush();

 private:
  TrialOutputs(std::filesystem::path dir, uint32_t save_camera_every);
  void write_text(const std::string& name, const std::string& text);

  std::filesystem::path dir_;
  uint32_t save_camera_every_;
  std::ofstream timeline_, link_log_, fc_candump_, det_candump_, ground_station_, console_;
  std::ofstream camera_index_;  // camera/frames.csv, opened with the first saved frame
};

}  // namespace rig::trial
