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
  const struct {
    std::ofstream* stream;
    const char* name;
  } logs[] = {{&o->timeline_, "timeline.csv"},
              {&o->link_log_, "link_detector_fc.log"},
              {&o->fc_candump_, "sensor_bus_fc.candump"},
              {&o->det_candump_, "sensor_bus_detector.candump"},
              {&o->ground_station_, "ground_station.csv"},
              {&o->console_, "console_fc.log"}};
  for (const auto& log : logs) {
    log.stream->open(o->dir_ / log.name, std::ios::binary);
    if (!*log.stream) {
      error = "cannot write " + (o->dir_ / log.name).string();
      return nullptr;
    }
  }
  return o;
}

void TrialOutputs::camera_frame(uint32_t n, double vsync_s, const cv::Mat& image) {
  if (save_camera_every_ == 0 || n % save_camera_every_ != 0) return;
  char name[48];
  std::snprintf(name, sizeof name, "frame_%05u.png", n);
  if (!camera_index_.is_open()) {
    std::error_code ec;
    fs::create_directories(dir_ / "camera", ec);
    camera_index_.open(dir_ / "camera" / "frames.csv", std::ios::binary);
    camera_index_ << "frame,vsync_s,file\n";
  }
  std::string error;  // a frame that cannot be written is missing from camera/, as before
  rig::output::write_png((dir_ / "camera" / name).string(), image, error);
  char row[96];
  std::snprintf(row, sizeof row, "%u,%.6f,%s\n", n, vsync_s, name);
  camera_index_ << row;
}

void TrialOutputs::write_text(const std::string& name, const std::string& text) {
  // Through rig/output: a temporary renamed into place, never a planted symlink.
  std::string error;
  rig::output::write_file((dir_ / name).string(), text, error);
}

void TrialOutputs::write_stderr(const std::string& firmware, const std::string& text) {
  write_text(firmware + ".stderr", text);
}

void TrialOutputs::write_verdict(const std::string& json) { write_text("verdict.json", json); }

void TrialOutputs::flush() {
  for (std::ofstream* s : {&timeline_, &link_log_, &fc_candump_, &det_candump_, &ground_station_, &console_,
                           &camera_index_})
    if (s->is_open()) s->flush();
}

}  // namespace rig::trial
