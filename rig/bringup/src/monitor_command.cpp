// lgmd-rig monitor: a device's frames, decoded, one line each, live.
#include <chrono>
#include <cmath>
#include <fstream>

#include "arguments.hpp"
#include "rig/bringup/commands.hpp"
#include "rig/bringup/stream_monitor.hpp"
#include "rig/device/serial_port.hpp"

namespace rig::bringup {

namespace {
constexpr int kPollMs = 50;  // how often a quiet device checks the stop flag and the limits
}

int monitor_command(const std::vector<std::string>& args, const CommandIo& io) {
  detail::Arguments a;
  std::string error;
  if (!detail::split_arguments(args, {"--as", "--baud", "--csv", "--count", "--seconds", "--reconnect-s"}, a,
                               error) ||
      a.positional.size() != 1) {
    std::fprintf(io.err, "lgmd-rig monitor: %s\n",
                 error.empty() ? "name one device: monitor DEV --as detector|telemetry|console" : error.c_str());
    return exit_code::usage;
  }
  const auto kind = parse_stream_kind(a.options.count("--as") ? a.options["--as"] : "");
  if (!kind) {
    std::fprintf(io.err, "lgmd-rig monitor: --as '%s': expected detector, telemetry or console\n",
                 a.options.count("--as") ? a.options["--as"].c_str() : "");
    return exit_code::usage;
  }
  const auto baud = detail::parse_number(a.options.count("--baud") ? a.options["--baud"] : "115200", 1, 1e7);
  const auto count =
      a.options.count("--count") ? detail::parse_number(a.options["--count"], 1, 1e12) : std::optional<double>(0);
  const auto seconds =
      a.options.count("--seconds") ? detail::parse_number(a.options["--seconds"], 0.01, 1e7) : std::optional<double>(0);
  const auto reconnect_s = a.options.count("--reconnect-s") ? detail::parse_number(a.options["--reconnect-s"], 0, 1e7)
                                                            : std::optional<double>(0);
  if (!baud || std::floor(*baud) != *baud || !count || std::floor(*count) != *count || !seconds || !reconnect_s) {
    std::fprintf(io.err, "lgmd-rig monitor: --baud and --count take whole numbers, --seconds and --reconnect-s "
                         "seconds (> 0)\n");
    return exit_code::usage;
  }
  const std::string dev = a.positional[0];
  auto port = device::SerialPort::open_stream(dev, static_cast<uint32_t>(*baud), error);
  if (!port) {
    std::fprintf(io.err, "lgmd-rig monitor: %s\n", error.c_str());
    return exit_code::failed;
  }
  std::ofstream csv;
  StreamMonitor monitor(*kind);
  if (a.options.count("--csv")) {
    csv.open(a.options["--csv"]);
    if (!csv) {
      std::fprintf(io.err, "lgmd-rig monitor: cannot write --csv %s\n", a.options["--csv"].c_str());
      return exit_code::failed;
    }
    csv << monitor.csv_header();
  }
  std::fprintf(io.err, "lgmd-rig monitor: %s (%s) at %u baud as %s\n", dev.c_str(),
               port->kind() == device::PortKind::fifo ? "FIFO" : "tty", port->baud(), to_string(*kind));

  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<Record> records;
  auto emit = [&] {
    for (const auto& r : records) {
      std::fprintf(io.out, "%s\n", format_line(r).c_str());
      if (csv.is_open()) csv << monitor.csv_row(r);
    }
    std::fflush(io.out);
    records.clear();
  };
  uint64_t hang_ups = 0;
  bool lost = false;
  uint8_t buf[512];
  for (;;) {
    if (io.stop != nullptr && *io.stop) break;
    if (*seconds > 0 && elapsed_s() >= *seconds) break;
    if (*count > 0 && static_cast<double>(monitor.counts().good) >= *count) break;
    const auto r = port->read(buf, sizeof buf, kPollMs);
    if (r.status == device::ReadStatus::data) {
      monitor.feed(buf, r.bytes, elapsed_s(), records);
      emit();
      continue;
    }
    if (r.status == device::ReadStatus::timeout) continue;
    monitor.finish(elapsed_s(), records);
    emit();
    if (r.status == device::ReadStatus::error) {
      std::fprintf(io.err, "lgmd-rig monitor: %s\n", r.error.c_str());
      lost = true;
      break;
    }
    if (port->kind() == device::PortKind::fifo) break;  // the writer closed: end of the stream
    ++hang_ups;
    std::fprintf(io.err, "lgmd-rig monitor: %s\n", r.error.c_str());
    if (*reconnect_s <= 0 || !port->wait_reconnect(static_cast<int>(*reconnect_s * 1000), 200, error)) {
      if (*reconnect_s > 0) std::fprintf(io.err, "lgmd-rig monitor: %s\n", error.c_str());
      lost = true;
      break;
    }
    std::fprintf(io.err, "lgmd-rig monitor: %s reopened after a hang-up\n", dev.c_str());
  }
  monitor.finish(elapsed_s(), records);
  emit();
  const auto c = monitor.counts();
  std::fprintf(io.out, "# %s: %llu good, %llu bad frames, %llu garbage bytes, %llu bytes, %llu hang-ups in %.1f s\n",
               to_string(*kind), static_cast<unsigned long long>(c.good), static_cast<unsigned long long>(c.bad),
               static_cast<unsigned long long>(c.garbage_bytes), static_cast<unsigned long long>(c.bytes),
               static_cast<unsigned long long>(hang_ups), elapsed_s());
  std::fflush(io.out);
  if (lost) return exit_code::hung_up;
  return c.bad == 0 ? exit_code::ok : exit_code::bad_frames;
}

}  // namespace rig::bringup
