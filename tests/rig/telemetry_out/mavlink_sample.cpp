// mavlink_sample PORT: sends a fixed set of telemetry messages through
// MavlinkStream to 127.0.0.1:PORT, for mavlink_decode_test.cjs to decode
// with an independent MAVLink library. The values here are repeated in the
// script, which converts them to NED itself.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "rig/telemetry_out/mavlink_stream.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mavlink_sample PORT\n");
    return 2;
  }
  std::string error;
  auto stream = rig::telemetry_out::MavlinkStream::open(static_cast<uint16_t>(std::atoi(argv[1])), error);
  if (!stream) {
    std::fprintf(stderr, "mavlink_sample: %s\n", error.c_str());
    return 1;
  }
  using protocols::TelemetryId;
  protocols::TelemetryMessage m;
  m.id = TelemetryId::status;
  m.status = {1234, protocols::FlightMode::hover, true, 0, 11100, 1500};
  stream->on_telemetry(0.0, m);
  m.id = TelemetryId::attitude;
  m.attitude = {1240, 1500, -2200, 3000, 100, -200, 4500};
  stream->on_telemetry(0.01, m);
  m.id = TelemetryId::position;
  m.position = {1250, 1500, -250, 1200, 300, -40, 10};
  stream->on_telemetry(0.02, m);
  m.id = TelemetryId::faults;
  m.faults = {};
  m.faults.link_crc_errors = 3;
  m.faults.link_framing_errors = 4;
  stream->on_telemetry(0.03, m);
  m.id = TelemetryId::lgmd;
  m.lgmd = {1260, protocols::EscapeCommand::none, 0, 0, 12.5f, 0.0f, 180.25f, -1.0f};
  stream->on_telemetry(0.04, m);
  m.id = TelemetryId::status;
  m.status = {1300, protocols::FlightMode::failsafe, false, 1, 10500, 2400};
  stream->on_telemetry(0.05, m);
  std::printf("%llu frames, %llu dropped\n", static_cast<unsigned long long>(stream->stats().frames),
              static_cast<unsigned long long>(stream->stats().dropped));
  return stream->stats().dropped == 0 ? 0 : 1;
}
