#pragma once
// The per-link log: one header line, then one line per write in the order
// the writes were handed in (both directions interleaved). Deterministic:
// the same scenario and seed give byte-identical logs. Format (docs/links.md):
//
//   # rig_links log v1 link=NAME a=END_A b=END_B baud=BAUD framing=8N1 latency_ns=N seed=S
//   SENT_S FROM>TO sent=HEX delivered=HEX first=FIRST_S last=LAST_S faults=LIST
//
// Times are simulated seconds with nine decimals; HEX is lower-case, two
// digits per byte, "-" when empty; first/last are the first and last
// delivery times of what this write became ("-" when nothing was delivered);
// LIST is format_fault_list() ("-" when no fault struck).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rig/links/line_model.hpp"

namespace rig::links {

std::string to_hex(const std::vector<uint8_t>& bytes);

std::string format_log_header(std::string_view link, std::string_view end_a,
                              std::string_view end_b, const LineConfig& line, uint64_t seed);
std::string format_log_line(std::string_view from, std::string_view to, const WriteRecord& write);

// A log line read back, for tests and tools (an unknown line gives nullopt
// and the column where it stopped making sense in `error_column`).
struct ParsedLogLine {
  TimeNs sent_ns = 0;
  std::string from, to;
  std::vector<uint8_t> sent, delivered;
  std::optional<TimeNs> first_ns, last_ns;
  std::string faults;
};
std::optional<ParsedLogLine> parse_log_line(std::string_view line, size_t* error_column = nullptr);

}  // namespace rig::links
