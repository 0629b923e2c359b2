// How fast the decoders run on the host, per byte / frame, so the FC's
// per-byte cost on the board can be estimated (the FC sees 1563 bytes/s of
// detector link). Clean streams and streams with 25 % garbage.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "protocols/candump_log.hpp"
#include "protocols/detector_link.hpp"
#include "protocols/sensor_bus.hpp"
#include "protocols/telemetry.hpp"

namespace {

using namespace protocols;

std::vector<uint8_t> detector_stream(bool with_garbage) {
  std::mt19937 rng(1);
  std::vector<uint8_t> out;
  uint8_t buf[kDetectorLinkMaxFrameBytes];
  for (uint32_t i = 0; i < 1000; ++i) {
    LgmdResult r;
    r.seq = i;
    r.kappa = static_cast<float>(i % 255);
    const size_t n = encode_lgmd_result(r, buf, sizeof buf);
    out.insert(out.end(), buf, buf + n);
    if (with_garbage)
      for (size_t k = 0; k < n / 3; ++k) out.push_back(static_cast<uint8_t>(rng()));
  }
  return out;
}

void BM_DetectorLinkDecoder(benchmark::State& state) {
  const auto stream = detector_stream(state.range(0) != 0);
  uint64_t frames = 0;
  for (auto _ : state) {
    DetectorLinkDecoder d;
    for (uint8_t b : stream)
      if (d.push(b) != DetectorLinkDecoder::Event::none) ++frames;
    benchmark::DoNotOptimize(frames);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DetectorLinkDecoder)->Arg(0)->Arg(1)->ArgName("garbage");

void BM_TelemetryDecoder(benchmark::State& state) {
  std::vector<uint8_t> stream;
  uint8_t buf[kNrf24MaxPayloadBytes];
  for (uint32_t i = 0; i < 1000; ++i) {
    AttitudeTelemetry a;
    a.time_ms = i;
    const size_t n = encode_telemetry(a, buf, sizeof buf);
    stream.insert(stream.end(), buf, buf + n);
  }
  for (auto _ : state) {
    TelemetryDecoder d;
    for (uint8_t b : stream) benchmark::DoNotOptimize(d.push(b));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
}
BENCHMARK(BM_TelemetryDecoder);

void BM_SensorBusNrfWriteRoundTrip(benchmark::State& state) {
  SensorRequest r;
  r.node = sensor_node::flight_controller;
  r.op = SensorOp::spi_transfer;
  r.bus = SensorBusId::spi1;
  r.tx_len = r.rx_len = 33;
  CanFrame frames[kSensorMaxFrames];
  SensorRequestAssembler server;
  for (auto _ : state) {
    ++r.txn;
    const size_t n = encode_sensor_request(r, frames, kSensorMaxFrames);
    for (size_t i = 0; i < n; ++i) benchmark::DoNotOptimize(server.push(frames[i]));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_SensorBusNrfWriteRoundTrip);

void BM_CandumpFormatAndParse(benchmark::State& state) {
  CanFrame f;
  f.extended = true;
  f.id = 0x01010700;
  f.dlc = 8;
  char line[kCandumpMaxLineBytes];
  CandumpRecord rec;
  uint64_t t = 1700000000000000ull;
  for (auto _ : state) {
    const size_t n = format_candump_line(f, ++t, "vcan0", line, sizeof line);
    benchmark::DoNotOptimize(parse_candump_line(line, n, rec));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_CandumpFormatAndParse);

}  // namespace

BENCHMARK_MAIN();
