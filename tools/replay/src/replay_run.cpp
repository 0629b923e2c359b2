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
#include "rig/output/output_file.hpp"

namespace tools::replay {

using ReplayModel = lgmd::BasicModel<kReplayMaxWidth, kReplayMaxHeight>;

int run_replay(const ReplayOptions& o, std::ostream& out, std::ostream& err,
               ReplaySummary* summary_out) {
  lgmd::Params params{};
  std::string error;
  // Outputs are checked before any work: neither may be an input or the
  // other output, nor a folder or other node that cannot take a file.
  const std::vector<std::string> inputs{o.video, o.params_path};
  const std::vector<std::string> plot_inputs{o.video, o.params_path, o.csv_path};
  if (const std::string why = rig::output::refuse_outputs({o.csv_path, o.plot_path}, inputs); !why.empty()) {
    err << "lgmd-replay: " << why << "\n";
    return 1;
  }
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
  if (!csv.open(o.csv_path, error, inputs)) {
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

  if (const std::string short_by = video.shortfall(); !short_by.empty()) {
    err << "lgmd-replay: " << (o.all_frames ? "" : "warning: ") << o.video << ": " << short_by << "\n";
    if (o.all_frames) return 1;  // the writer's destructor removes the temp file
  }
  summary.frames = static_cast<uint32_t>(rows.size());
  summary.frames_declared = video.frames_declared();
  if (rows.empty()) {
    err << "lgmd-replay: " << o.video << ": no frames could be read (empty or unreadable video)\n";
    return 1;
  }
  if (!csv.commit(error)) {
    err << "lgmd-replay: " << error << "\n";
    return 1;
  }
  // After the CSV, so that a plot that cannot be written costs only itself.
  if (!o.plot_path.empty() &&
      !tools::replay::write_lgmd_png(rows, params.t_s, "lgmd-replay: " + o.video, o.plot_path, error, plot_inputs)) {
    err << "lgmd-replay: " << error << " (the CSV " << o.csv_path << " was written)\n";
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
