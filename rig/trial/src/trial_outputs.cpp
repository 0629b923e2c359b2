#include "rig/trial/trial_outputs.hpp"

#include "rig/output/output_file.hpp"
#include "rig/output/png_file.hpp"

#include <cstdio>

#include <opencv2/imgcodecs.hpp>

namespace rig::trial {

namespace fs = std::filesystem;

TrialOutputs::TrialOutputs(fs::path dir, uint32_t save_camera_every)
    : dir_(std::move(dir)), save_camera_every_(save_camera_every) {}

std::unique_ptr<TrialOutputs> TrialOutputs::open(const std::string& dir, uint32_t save_camera_every,
                                                 std::string& error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    error = "cannot create the output folder " + dir + ": " + ec.message();
    return nullptr;
  }
  // What an earlier trial left here would sit beside this one's logs and be
  // read as this trial's (a PASS of another scenario): it goes first. Only
  // the files a trial writes are removed, nothing else in the folder.
  for (const char* stale : {"verdict.json", "trajectory.png", "potentials.png", "fc-firmware.stderr",
                            "lgmd-detector.stderr"}) {
    fs::remove(fs::path(dir) / stale, ec);
    if (ec) {
      error = "cannot remove the earlier " + (fs::path(dir) / stale).string() + ": " + ec.message();
      return nullptr;
    }
  }
  fs::remove_all(fs::path(dir) / "camera", ec);
  if (ec) {
    error = "cannot remove the earlier camera frames in " + (fs::path(dir) / "camera").string() + ": " + ec.message();
    return nullptr;
  }
  std::unique_ptr<TrialOutputs> o(new TrialOutputs(dir, save_camera_every));
  for (const auto& log : o->logs())
    if (!log.file->open((o->dir_ / log.name).string(), error)) return nullptr;
  return o;
}

std::vector<TrialOutputs::NamedLog> TrialOutputs::logs() {
  return {{&timeline_, "timeline.csv"},
          {&link_log_, "link_detector_fc.log"},
          {&fc_candump_, "sensor_bus_fc.candump"},
          {&det_candump_, "sensor_bus_detector.candump"},
          {&ground_station_, "ground_station.csv"},
          {&console_, "console_fc.log"}};
}

void TrialOutputs::camera_frame(uint32_t n, double vsync_s, const cv::Mat& image) {
  if (save_camera_every_ == 0 || n % save_camera_every_ != 0) return;
  char name[48];
  std::snprintf(name, sizeof name, "frame_%05u.png", n);
  std::string error;
  if (!camera_index_.is_open()) {
    std::error_code ec;
    fs::create_directories(dir_ / "camera", ec);
    if (!camera_index_.open((dir_ / "camera" / "frames.csv").string(), error)) {
      if (camera_error_.empty()) camera_error_ = error;
      return;
    }
    camera_index_.stream() << "frame,vsync_s,file\n";
  }
  if (!rig::output::write_png((dir_ / "camera" / name).string(), image, error)) {
    if (camera_error_.empty()) camera_error_ = error;
    return;  // the index names only frames that are there
  }
  char row[96];
  std::snprintf(row, sizeof row, "%u,%.6f,%s\n", n, vsync_s, name);
  camera_index_.stream() << row;
}

bool TrialOutputs::write_text(const std::string& name, const std::string& text, std::string& error) {
  // Through rig/output: a temporary renamed into place, never a planted symlink.
  return rig::output::write_file((dir_ / name).string(), text, error);
}

bool TrialOutputs::write_stderr(const std::string& firmware, const std::string& text, std::string& error) {
  return write_text(firmware + ".stderr", text, error);
}

bool TrialOutputs::write_verdict(const std::string& json, std::string& error) {
  return write_text("verdict.json", json, error);
}

bool TrialOutputs::flush(std::string& error) {
  std::string failed;
  auto all = logs();
  all.push_back({&camera_index_, "camera/frames.csv"});
  for (const auto& log : all) {
    if (!log.file->is_open() || log.file->flush()) continue;
    failed += (failed.empty() ? "" : "; ") + (dir_ / log.name).string() + ": a write failed, the file is short";
  }
  if (!camera_error_.empty()) failed += (failed.empty() ? "" : "; ") + camera_error_;
  if (failed.empty()) return true;
  error = failed;
  return false;
}

}  // namespace rig::trial
