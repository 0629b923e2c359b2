// rig-render-bench: the renderer's cost per frame for the typical arena,
// at the detector's 99x72 and at 160x120 (QQVGA), per supersampling factor.
#include <benchmark/benchmark.h>

#include <time.h>

#include "rig/render/renderer.hpp"
#include "typical_scene.hpp"

namespace {

void BM_RenderFrame(benchmark::State& state) {
  rig::world::World world(rig::render::testing::typical_arena());
  const double h = world.spec().vehicle.hover_thrust_per_rotor_n(world.spec().gravity_mps2);
  world.set_rotor_thrusts({h, h, h, h});
  for (int i = 0; i < 1500; ++i) world.step();  // the intruder is in view by now
  rig::render::CameraParams cam;
  cam.width_px = static_cast<int>(state.range(0));
  cam.height_px = static_cast<int>(state.range(1));
  cam.supersampling = static_cast<int>(state.range(2));
  const rig::render::Renderer renderer(world, cam);
  const auto s = world.true_state();
  const rig::render::Pose pose{s.position_m, s.attitude};
  cv::Mat img;
  // CPU of the whole process (the caller and the renderer's helper thread):
  // on a shared machine it varies less than wall time, which includes
  // waiting for a core, and than the caller's CPU alone, which depends on
  // how the rows happened to be split between the threads.
  auto process_cpu_s = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  const double cpu0_s = process_cpu_s();
  for (auto _ : state) {
    renderer.render_into(pose, img);  // includes reading the scene from the World
    benchmark::DoNotOptimize(img.data);
  }
  state.counters["all_threads_cpu_us"] =
      benchmark::Counter(1e6 * (process_cpu_s() - cpu0_s), benchmark::Counter::kAvgIterations);
  state.counters["px"] = static_cast<double>(cam.width_px * cam.height_px);
  state.counters["samples_per_px"] = static_cast<double>(cam.supersampling * cam.supersampling);
}
BENCHMARK(BM_RenderFrame)
    ->ArgNames({"w", "h", "ss"})
    ->Args({99, 72, 1})
    ->Args({99, 72, 2})
    ->Args({99, 72, 3})
    ->Args({160, 120, 1})
    ->Args({160, 120, 2})
    ->Args({160, 120, 3})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
