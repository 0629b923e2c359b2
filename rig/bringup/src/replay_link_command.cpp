// lgmd-rig replay-link: a recorded link log's bytes into a device, at their
// recorded times.
//
// The log is rig_links' per-link log (docs/links.md). Played are the bytes
// one end's writes became at the receiver (`delivered=`, faults included:
// what the receiving board got in the trial), from the end named by --from
// (default: the header's end a, the detector in link_detector_fc.log). Each
// byte's time is its delivery time: a write's bytes spread evenly between its
// `first=` and `last=`. Times are made relative to the first byte and
// divided by --speed; a byte written more than --late-ms after its time is
// late (counted and reported, the largest lateness too).
#include <chrono>
#include <fstream>
#include <thread>

#include "arguments.hpp"
#include "rig/bringup/commands.hpp"
#include "rig/device/serial_port.hpp"
#include "rig/links/link_log.hpp"

namespace rig::bringup {

namespace {

struct TimedByte {
  int64_t t_ns;
  uint8_t value;
};

std::string header_field(const std::string& header, const std::string& key) {
  const auto at = header.find(" " + key + "=");
  if (at == std::string::npos) return "";
  const auto from = at + key.size() + 2;
  return header.substr(from, header.find(' ', from) - from);
}

}  // namespace

int replay_link_command(const std::vector<std::string>& args, const CommandIo& io) {
  detail::Arguments a;
  std::string error;
  if (!detail::split_arguments(args, {"--from", "--speed", "--baud", "--late-ms"}, a, error) ||
      a.positional.size() != 2) {
    std::fprintf(io.err, "lgmd-rig replay-link: %s\n", error.empty() ? "usage: replay-link LOG DEV" : error.c_str());
    return exit_code::usage;
  }
  const auto speed = detail::parse_number(a.options.count("--speed") ? a.options["--speed"] : "1", 0.01, 100);
  const auto late_ms = detail::parse_number(a.options.count("--late-ms") ? a.options["--late-ms"] : "2", 0, 1e6);
  if (!speed || !late_ms) {
    std::fprintf(io.err, "lgmd-rig replay-link: --speed takes a factor in [0.01, 100], --late-ms milliseconds\n");
    return exit_code::usage;
  }
  const std::string log_path = a.positional[0], dev = a.positional[1];
  std::ifstream log(log_path);
  std::string header;
  if (!log || !std::getline(log, header)) {
    std::fprintf(io.err, "lgmd-rig replay-link: cannot read %s\n", log_path.c_str());
    return exit_code::failed;
  }
  if (header.rfind("# rig_links log v1 ", 0) != 0) {
    std::fprintf(io.err, "lgmd-rig replay-link: %s:1: not a rig_links log v1 header\n", log_path.c_str());
    return exit_code::usage;
  }
  const std::string from = a.options.count("--from") ? a.options["--from"] : header_field(header, "a");
  const std::string baud_text = a.options.count("--baud") ? a.options["--baud"] : header_field(header, "baud");
  const auto baud = detail::parse_number(baud_text, 1, 1e7);
  if (!baud) {
    std::fprintf(io.err, "lgmd-rig replay-link: baud '%s' (from %s) is not a number\n", baud_text.c_str(),
                 a.options.count("--baud") ? "--baud" : "the log header");
    return exit_code::usage;
  }
  std::vector<TimedByte> bytes;
  std::string line;
  size_t line_no = 1, writes = 0;
  while (std::getline(log, line)) {
    ++line_no;
    if (line.empty()) continue;
    size_t column = 0;
    const auto w = links::parse_log_line(line, &column);
    if (!w) {
      std::fprintf(io.err, "lgmd-rig replay-link: %s:%zu:%zu: not a link log line\n", log_path.c_str(), line_no,
                   column + 1);
      return exit_code::usage;
    }
    if (w->from != from || w->delivered.empty() || !w->first_ns || !w->last_ns) continue;
    ++writes;
    const size_t n = w->delivered.size();
    for (size_t k = 0; k < n; ++k) {
      const int64_t span = static_cast<int64_t>(*w->last_ns - *w->first_ns);
      const int64_t t = static_cast<int64_t>(*w->first_ns) +
                        (n > 1 ? span * static_cast<int64_t>(k) / static_cast<int64_t>(n - 1) : 0);
      bytes.push_back({t, w->delivered[k]});
    }
  }
  if (bytes.empty()) {
    std::fprintf(io.err, "lgmd-rig replay-link: %s has no bytes delivered from '%s'\n", log_path.c_str(),
                 from.c_str());
    return exit_code::usage;
  }
  auto port = device::SerialPort::open(dev, static_cast<uint32_t>(*baud), error);
  if (!port) {
    std::fprintf(io.err, "lgmd-rig replay-link: %s\n", error.c_str());
    return exit_code::failed;
  }
  std::fprintf(io.err, "lgmd-rig replay-link: %zu bytes in %zu writes from '%s' into %s at %u baud, speed %.3gx\n",
               bytes.size(), writes, from.c_str(), dev.c_str(), port->baud(), *speed);

  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const int64_t t0 = bytes.front().t_ns;
  auto due = [&](size_t i) {
    return start + std::chrono::nanoseconds(static_cast<int64_t>(static_cast<double>(bytes[i].t_ns - t0) / *speed));
  };
  const auto late_bound = std::chrono::nanoseconds(static_cast<int64_t>(*late_ms * 1e6));
  size_t late = 0;
  clock::duration worst{0};
  std::vector<uint8_t> batch;
  for (size_t i = 0; i < bytes.size();) {
    std::this_thread::sleep_until(due(i));
    const auto now = clock::now();
    const size_t first = i;
    batch.clear();
    for (; i < bytes.size() && due(i) <= now && batch.size() < 256; ++i) batch.push_back(bytes[i].value);
    if (!port->write_all(batch.data(), batch.size(), 1000, error)) {
      std::fprintf(io.err, "lgmd-rig replay-link: %s (after %zu of %zu bytes)\n", error.c_str(), first,
                   bytes.size());
      return exit_code::failed;
    }
    const auto written = clock::now();
    for (size_t k = first; k < i; ++k) {
      const auto lateness = written - due(k);
      if (lateness > late_bound) ++late;
      if (lateness > worst) worst = lateness;
    }
  }
  std::fprintf(io.out, "replay-link: %zu bytes written in %.3f s; %zu late by more than %.3g ms (worst %.3f ms)\n",
               bytes.size(), std::chrono::duration<double>(clock::now() - start).count(), late, *late_ms,
               std::chrono::duration<double, std::milli>(worst).count());
  return exit_code::ok;
}

}  // namespace rig::bringup
