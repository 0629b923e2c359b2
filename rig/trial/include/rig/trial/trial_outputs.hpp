#pragma once
// Every file a trial writes, with one owner: opened together at the start
// (or none, with the reason), flushed together, and the verdict written
// whole. The camera frames saved are every n-th rendered frame, indexed in
// camera/frames.csv by their VSYNC time. Logs are rig::output::LogFile:
// close-on-exec (no firmware inherits them) and never through a symlink
// planted at their name.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "rig/output/log_file.hpp"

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
  std::ostream& timeline() { return timeline_.stream(); }
  std::ostream& link_log() { return link_log_.stream(); }
  std::ostream& fc_candump() { return fc_candump_.stream(); }
  std::ostream& detector_candump() { return det_candump_.stream(); }
  std::ostream& ground_station() { return ground_station_.stream(); }
  std::ostream& console() { return console_.stream(); }

  // Frame n (0-based) of the camera, if it is one of those kept. A frame or
  // index row that cannot be written is reported by flush().
  void camera_frame(uint32_t n, double vsync_s, const cv::Mat& image);
  // False with `error` naming the file when it cannot be written whole.
  bool write_stderr(const std::string& firmware, const std::string& text, std::string& error);
  bool write_verdict(const std::string& json, std::string& error);
  // Flushes every log. False with `error` naming each file that refused a
  // write since the trial began (a full disk, a quota), so a verdict is
  // never written over logs that are silently short.
  bool flush(std::string& error);

 private:
  TrialOutputs(std::filesystem::path dir, uint32_t save_camera_every);
  bool write_text(const std::string& name, const std::string& text, std::string& error);
  struct NamedLog {
    rig::output::LogFile* file;
    const char* name;  // relative to dir_
  };
  std::vector<NamedLog> logs();  // the six opened with the trial

  std::filesystem::path dir_;
  uint32_t save_camera_every_;
  rig::output::LogFile timeline_, link_log_, fc_candump_, det_candump_, ground_station_, console_;
  rig::output::LogFile camera_index_;  // camera/frames.csv, opened with the first saved frame
  std::string camera_error_;           // the first camera frame or index that could not be written
};

}  // namespace rig::trial
