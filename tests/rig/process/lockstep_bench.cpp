// What one lockstep quantum costs in wall time: the echo firmware as a
// process, granted 1 ms quanta with and without traffic (a byte each way,
// an I2C transaction each quantum), one process and two at once. Prints
// quanta per wall second; the real-time factor at 1 ms quanta is that / 1000.
//   build-*/bin/rig_process_bench
#include <benchmark/benchmark.h>

#include <memory>

#include "rig/process/firmware_process.hpp"
#include "test_sensor_server.hpp"

namespace rp = rig::process;
using rig::process::testing::SensorServer;

namespace {

std::unique_ptr<rp::FirmwareProcess> echo(const char* name) {
  rp::FirmwareSpec s;
  s.name = name;
  s.executable = ECHO_FIRMWARE;
  s.usarts = {{1, 115200}, {3, 115200}};
  s.cans = {{1, ""}};
  s.node_id = 1;
  s.extra_args = {"--i2c1=can1"};
  std::string error;
  auto p = rp::FirmwareProcess::launch(s, error);
  if (!p) std::fprintf(stderr, "%s\n", error.c_str());
  return p;
}

// Wall-clock rates (UseRealTime): quanta per second and simulated seconds
// per wall second at 1 ms quanta.
void report(benchmark::State& state) {
  const auto n = static_cast<double>(state.iterations());
  state.counters["quanta_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(n * 1e-3, benchmark::Counter::kIsRate);
}

void BM_IdleQuantum(benchmark::State& state) {
  auto fw = echo("bench-idle");
  uint64_t t = 0;
  for (auto _ : state) {
    t += 1000;
    if (!fw->run_until(t).ok()) state.SkipWithError("quantum failed");
  }
  report(state);
}
BENCHMARK(BM_IdleQuantum)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_QuantumWithUartAndI2c(benchmark::State& state) {
  auto fw = echo("bench-traffic");
  auto server = std::make_shared<SensorServer>();
  fw->set_bus_handler([server](uint8_t bus, uint64_t now, const protocols::CanFrame& in,
                               rp::BusReplies& out) { (*server)(bus, now, in, out); });
  uint64_t t = 0;
  std::string error;
  for (auto _ : state) {
    const uint8_t byte = 'x', cmd = 'I';
    fw->deliver_usart(1, &byte, 1, t + 100, 86805, error);
    fw->deliver_usart(3, &cmd, 1, t + 200, 86805, error);
    t += 1000;
    if (!fw->run_until(t).ok()) state.SkipWithError("quantum failed");
  }
  report(state);
}
BENCHMARK(BM_QuantumWithUartAndI2c)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_TwoProcessesPerQuantum(benchmark::State& state) {
  auto a = echo("bench-a");
  auto b = echo("bench-b");
  rp::Lockstep step;
  step.add(*a);
  step.add(*b);
  uint64_t t = 0;
  for (auto _ : state) {
    t += 1000;
    for (const auto& r : step.run_until(t))
      if (!r.ok()) state.SkipWithError("quantum failed");
  }
  report(state);
}
BENCHMARK(BM_TwoProcessesPerQuantum)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
