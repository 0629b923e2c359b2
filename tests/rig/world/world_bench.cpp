// rig-world-bench: the cost of one World::step (1 ms of simulated time) with
// the vehicle hovering among obstacles and an intruder, with and without
// contact, so the trial's real-time factor can be split into its parts.
#include <benchmark/benchmark.h>

#include "test_worlds.hpp"

namespace {
using namespace rig::world;

WorldSpec cluttered(int obstacles) {
  WorldSpec s = testing::hover_spec();
  for (int i = 0; i < obstacles; ++i) {
    ObstacleSpec o = testing::box("box" + std::to_string(i), {-4.0 + i * 0.8, 2.0, 1.0}, {0.3, 0.3, 1.0});
    if (i % 2) o.shape = ShapeKind::cylinder;
    s.obstacles.push_back(o);
  }
  IntruderSpec in;
  in.name = "intruder";
  in.size_m = {0.3, 0.3, 0.3};
  in.path = PathSpec::constant_velocity({2.0, -2.0, 1.0}, {0.0, 0.5, 0.0}, 0.0, 1e6);
  s.intruders.push_back(in);
  return s;
}

void BM_WorldStepHovering(benchmark::State& state) {
  World w(cluttered(static_cast<int>(state.range(0))));
  testing::hold_hover(w);
  for (auto _ : state) {
    w.step();
    benchmark::DoNotOptimize(w.true_state().position_m);
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * w.spec().step_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldStepHovering)->ArgName("obstacles")->Arg(0)->Arg(5)->Arg(10)->Unit(benchmark::kMicrosecond);

void BM_WorldStepResting(benchmark::State& state) {
  WorldSpec s = cluttered(5);
  s.start.position_m.z() = 0.05;  // on the floor: one persistent contact
  World w(s);
  for (auto _ : state) {
    w.step();
    benchmark::DoNotOptimize(w.true_state().position_m);
  }
}
BENCHMARK(BM_WorldStepResting)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
