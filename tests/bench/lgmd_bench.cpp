// lgmd-bench: ns per frame and per pixel of the library beside a plain
// OpenCV version of the same equations, at 99x72 and 640x480, single thread,
// on the same frames (a looming textured disc from stimgen). Before timing,
// both run the whole sequence and must agree to 1e-4 relative on K0, the four
// subfield sums and kappa; a disagreement aborts that benchmark with an error.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "lgmd/model.hpp"
#include "opencv_lgmd.hpp"
#include "tools/stimgen/stimulus.hpp"

namespace {

// The library as host tools run it (S kept between the passes) and as the
// board runs it (S recomputed: 2 bytes per pixel), both up to 640x480 here.
using BenchModel = lgmd::BasicModel<640, 480, lgmd::FrameStorage::keep_s>;
using BoardModel = lgmd::BasicModel<640, 480, lgmd::FrameStorage::recompute_s>;

std::vector<cv::Mat> frames_at(int w, int h) {
  tools::stimgen::StimulusSpec s;
  s.width = w;
  s.height = h;
  s.shape = tools::stimgen::Shape::disc;
  s.texture = tools::stimgen::Texture::blobs;
  s.noise_sigma = 2.0;
  s.lead_in = 2;
  s.frames = 30;
  s.hold = 0;
  s.size_end = 0.8;
  s.seed = 7;
  return tools::stimgen::render_all(s);
}

bool close(double a, double b) { return std::fabs(a - b) <= 1e-4 * std::max({std::fabs(a), std::fabs(b), 1.0}); }

// Runs both over the sequence; returns an error text or "".
template <typename ModelT>
std::string agreement(const std::vector<cv::Mat>& frames, int w, int h) {
  auto model = std::make_unique<ModelT>();
  if (!model->configure(lgmd::Params{}, uint16_t(w), uint16_t(h))) return model->error();
  bench::OpencvLgmd ref(lgmd::Params{}, w, h);
  double worst = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    const lgmd::FrameResult& a = model->process(frames[f].ptr<uint8_t>(0), uint32_t(frames[f].step[0]));
    const bench::OpencvResult& b = ref.process(frames[f]);
    const double lib[6] = {a.u0, a.d0, a.l0, a.r0, a.k0, a.kappa};
    const double cv6[6] = {b.sub[0], b.sub[1], b.sub[2], b.sub[3], b.k0, b.kappa};
    for (int i = 0; i < 6; ++i) {
      worst = std::max(worst, std::fabs(lib[i] - cv6[i]) / std::max({std::fabs(lib[i]), std::fabs(cv6[i]), 1.0}));
      if (!close(lib[i], cv6[i])) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "frame %zu, value %d: library %.7g vs OpenCV %.7g (more than 1e-4 relative)", f,
                      i, lib[i], cv6[i]);
        return buf;
      }
    }
  }
  // stderr: stdout is the benchmark report (--benchmark_format=json must stay JSON).
  std::fprintf(stderr, "lgmd-bench: %dx%d library (%s) and OpenCV agree over %zu frames (worst relative difference %.2e)\n", w, h,
              ModelT::frame_storage == lgmd::FrameStorage::keep_s ? "keep_s" : "recompute_s", frames.size(), worst);
  return "";
}

template <typename ModelT>
void run_model(benchmark::State& state, int w, int h) {
  cv::setNumThreads(1);
  const auto frames = frames_at(w, h);
  const std::string err = agreement<ModelT>(frames, w, h);
  if (!err.empty()) {
    state.SkipWithError(err.c_str());
    return;
  }
  auto model = std::make_unique<ModelT>();
  model->configure(lgmd::Params{}, uint16_t(w), uint16_t(h));
  size_t f = 0;
  for (auto _ : state) {
    const cv::Mat& m = frames[f++ % frames.size()];
    benchmark::DoNotOptimize(model->process(m.ptr<uint8_t>(0), uint32_t(m.step[0])).kappa);
  }
  state.counters["ns_per_frame"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_pixel"] = benchmark::Counter(double(state.iterations()) * w * h, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void run_opencv(benchmark::State& state, int w, int h) {
  cv::setNumThreads(1);
  const auto frames = frames_at(w, h);
  bench::OpencvLgmd ref(lgmd::Params{}, w, h);
  size_t f = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ref.process(frames[f++ % frames.size()]).kappa);
  }
  state.counters["ns_per_frame"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_pixel"] = benchmark::Counter(double(state.iterations()) * w * h, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void run_host(benchmark::State& state, int w, int h) { run_model<BenchModel>(state, w, h); }
void run_board(benchmark::State& state, int w, int h) { run_model<BoardModel>(state, w, h); }

}  // namespace

BENCHMARK_CAPTURE(run_host, 99x72, 99, 72)->Name("lgmd/99x72")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_opencv, 99x72, 99, 72)->Name("opencv/99x72")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_host, 640x480, 640, 480)->Name("lgmd/640x480")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_opencv, 640x480, 640, 480)->Name("opencv/640x480")->Unit(benchmark::kMicrosecond);
// The board's storage mode (lgmd::Model), for reference.
BENCHMARK_CAPTURE(run_board, 99x72, 99, 72)->Name("lgmd_board/99x72")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(run_board, 640x480, 640, 480)->Name("lgmd_board/640x480")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
