// lgmd-rig probe: what talks on a serial device, and at which baud.
//
// At each rate (device::probe_bauds()) the port listens --listen-ms and
// feeds every byte to all three decoders. What counts as found:
//   detector   at least 2 detector frames (results or heartbeats) with CRC
//   telemetry  at least 2 telemetry frames with CRC
//   console    at least 2 clean text lines and more clean lines than bad
// The first rate where something is found ends the probe. Two CRC-valid
// frames in random bytes at a wrong rate are a ~1-in-2^32 event, which is
// why framed links need two and not one.
#include <chrono>

#include "arguments.hpp"
#include "rig/bringup/commands.hpp"
#include "rig/bringup/stream_monitor.hpp"
#include "rig/device/baud.hpp"
#include "rig/device/serial_port.hpp"

namespace rig::bringup {

int probe_command(const std::vector<std::string>& args, const CommandIo& io) {
  detail::Arguments a;
  std::string error;
  if (!detail::split_arguments(args, {"--listen-ms"}, a, error) || a.positional.size() != 1) {
    std::fprintf(io.err, "lgmd-rig probe: %s\n", error.empty() ? "name one device: probe DEV" : error.c_str());
    return exit_code::usage;
  }
  const auto listen_ms = detail::parse_number(a.options.count("--listen-ms") ? a.options["--listen-ms"] : "1500",
                                              10, 600000);
  if (!listen_ms) {
    std::fprintf(io.err, "lgmd-rig probe: --listen-ms '%s': expected milliseconds in [10, 600000]\n",
                 a.options["--listen-ms"].c_str());
    return exit_code::usage;
  }
  const std::string dev = a.positional[0];
  const auto bauds = device::probe_bauds();
  auto port = device::SerialPort::open(dev, bauds[0], error);
  if (!port) {
    std::fprintf(io.err, "lgmd-rig probe: %s\n", error.c_str());
    return exit_code::failed;
  }
  uint8_t buf[512];
  std::vector<Record> ignored;
  for (const uint32_t baud : bauds) {
    if (!port->set_baud(baud, error)) {
      std::fprintf(io.err, "lgmd-rig probe: %s\n", error.c_str());
      return exit_code::failed;
    }
    port->discard_input();  // bytes received at the previous rate
    StreamMonitor detector(StreamKind::detector), telemetry(StreamKind::telemetry), console(StreamKind::console);
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<int>(*listen_ms));
    while (std::chrono::steady_clock::now() < until) {
      const auto r = port->read(buf, sizeof buf, 20);
      if (r.status == device::ReadStatus::hung_up || r.status == device::ReadStatus::error) {
        std::fprintf(io.err, "lgmd-rig probe: %s\n", r.error.c_str());
        return exit_code::failed;
      }
      if (r.status != device::ReadStatus::data) continue;
      detector.feed(buf, r.bytes, 0, ignored);
      telemetry.feed(buf, r.bytes, 0, ignored);
      console.feed(buf, r.bytes, 0, ignored);
      ignored.clear();
    }
    const auto d = detector.counts(), t = telemetry.counts(), c = console.counts();
    std::fprintf(io.out, "%7u baud: %llu bytes; detector %llu good/%llu bad, telemetry %llu good/%llu bad, "
                         "console %llu lines/%llu bad\n",
                 baud, static_cast<unsigned long long>(d.bytes), static_cast<unsigned long long>(d.good),
                 static_cast<unsigned long long>(d.bad), static_cast<unsigned long long>(t.good),
                 static_cast<unsigned long long>(t.bad), static_cast<unsigned long long>(c.good),
                 static_cast<unsigned long long>(c.bad));
    std::fflush(io.out);
    if (d.good >= 2) {
      std::fprintf(io.out, "%s: detector link (results and heartbeats) at %u baud\n", dev.c_str(), baud);
      return exit_code::found_detector;
    }
    if (t.good >= 2) {
      std::fprintf(io.out, "%s: FC telemetry frames at %u baud\n", dev.c_str(), baud);
      return exit_code::found_telemetry;
    }
    if (c.good >= 2 && c.good > c.bad) {
      std::fprintf(io.out, "%s: console text at %u baud\n", dev.c_str(), baud);
      return exit_code::found_console;
    }
  }
  std::fprintf(io.out, "%s: nothing recognised at any of %zu rates\n", dev.c_str(), bauds.size());
  return exit_code::nothing_found;
}

}  // namespace rig::bringup
