// How fast the link model carries bytes (simulated traffic, not a test):
// rig_links_bench prints characters per second of host time for a clean
// line, every fault on, and a baud mismatch (the waveform sampler).
#include <benchmark/benchmark.h>

#include <vector>

#include "rig/links/line_model.hpp"

namespace {

using namespace rig::links;

void carry(benchmark::State& state, const FaultConfig& faults) {
  const std::vector<uint8_t> frame(37, 0x5A);  // one detector-link frame
  for (auto _ : state) {
    LineModel line({}, faults, 1);
    TimeNs t = 0;
    for (int i = 0; i < 1000; ++i, t += 33'333'333 / 10) {
      line.send(t, frame);
      benchmark::DoNotOptimize(line.take_due(t));
    }
    benchmark::DoNotOptimize(line.take_due(~TimeNs{0}));
  }
  state.SetItemsProcessed(state.iterations() * 1000 * static_cast<int64_t>(frame.size()));
}

void BM_CleanLine(benchmark::State& state) { carry(state, {}); }

void BM_EveryFault(benchmark::State& state) {
  FaultConfig f;
  f.bit_error_rate = 1e-4;
  f.byte_drop_rate = 1e-3;
  f.garbage_rate = 1e-3;
  f.burst_rate = 1e-4;
  f.duplicate_rate = 0.01;
  f.jitter_max_ns = 20'000;
  f.outage_rate_hz = 1.0;
  f.outage_duration_ns = 1'000'000;
  carry(state, f);
}

void BM_BaudMismatch(benchmark::State& state) {
  FaultConfig f;
  f.baud_mismatch_pct = 2.0;
  carry(state, f);
}

BENCHMARK(BM_CleanLine);
BENCHMARK(BM_EveryFault);
BENCHMARK(BM_BaudMismatch);

}  // namespace

BENCHMARK_MAIN();
