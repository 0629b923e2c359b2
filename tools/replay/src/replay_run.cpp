#include "tools/replay/replay_run.hpp"

#include <cstdio>
#include <memory>
#include <ostream>
#include <vector>

#include "lgmd/model.hpp"
#include "lgmd/yaml/params_yaml.hpp"
#include "tools/replay/lgmd_figure.hpp"
#include "tools/replay/result_csv.hpp"
#include "tools/replay/video_source.hpp"

namespace tools::replay {

using ReplayModel = lgmd::BasicModel<kReplayMaxWidth, kReplayMaxHeight>;

int run_replay(const ReplayOptions& o, std::ostream& out, std::ostream& err,
               ReplaySummary* summary_out) {
  lgmd::Params params{};
  std::string error;
  if (!o.params_path.empty() && !lgmd::load_params_yaml(o.params_path, params, error)) {
    err << "lgmd-replay: " << error << "\n";
    return 1;
  }
  auto model = std::make_unique<ReplayModel>();  // ~0.6 MB: not on the stack
  if (!model->configure(params, static_cast<uint16_t>(o.width), static_cast<uint16_t>(o.height))) {
    err << "lgmd-replay: model: " << model->error() << "\n";
    return 1;
  }
  VideoSource video;
  if (!video.open(o.video, o.width, o.height, error, o.resample)) {
    err << "lgmd-replay: " << error << "\n";
    return 1;
  }
  // t_s follows the video's own frame rate when it states one.
  const float fps = video.fps() > 0.0 ? static_cast<float>(video.fps()) : params.frame_rate_hz;
  ResultCsvWriter csv;
  if (!csv.open(o.csv_path, error)) {
    err << "lgmd-replay: " << error << "\n";
    return 1;
  }
  std::vector<ResultRow> rows;
  ReplaySummary summary;
  cv::Mat lum;
  while (video.next(lum)) {
    const lgmd::FrameResult& r = model->process(lum.ptr<uint8_t>(0), static_cast<uint32_t>(lum.step[0]));
    const ResultRow row = to_row(r, fps);
    if (!csv.write(row, error)) {
      err << "lgmd-replay: " << error << "\n";
      return 1;  // the writer's destructor removes the temp file
    }
    rows.push_back(row);
    if (r.collision) {
      ++summary.collision_frames;
      if (summary.first_collision_frame < 0) {
        summary.first_collision_frame = static_cast<int>(r.frame);
        summary.first_command = lgmd::to_string(r.command);
      }
    }
  }
  if (!video.error().empty()) {
    err << "lgmd-replay: " << o.video << ": " << video.error() << "\n";
    return 1;  // the writer's destructor removes the temp file
  }

  summary.frames = static_cast<uint32_t>(rows.size());
  if (rows.empty()) {
    err << "lgmd-replay: " << o.video << ": no frames could be read (empty or unreadable video)\n";
    return 1;
  }
  if (!o.plot_path.empty()) {
    if (!tools::replay::write_lgmd_png(rows, params.t_s, "lgmd-replay: " + o.video, o.plot_path, error)) {
      err << "lgmd-replay: " << error << "\n";
      return 1;
    }
  }
  if (!csv.commit(error)) {
    err << "lgmd-replay: " << error << "\n";
    if (!o.plot_path.empty()) std::remove(o.plot_path.c_str());
    return 1;
  }
  out << "lgmd-replay: " << summary.frames << " frames at " << o.width << "x" << o.height
      << " -> " << o.csv_path;
  if (!o.plot_path.empty()) out << ", " << o.plot_path;
  out << "\n";
  if (summary.first_collision_frame >= 0) {
    out << "lgmd-replay: first collision at frame " << summary.first_collision_frame
        << ", command " << summary.first_command << " (" << summary.collision_frames
        << " collision frames)\n";
  } else {
    out << "lgmd-replay: no collision\n";
  }
  if (summary_out) *summary_out = summary;
  return 0;
}

}  // namespace tools::replay
