#include "rig/links/link_log.hpp"

#include <charconv>

namespace rig::links {

namespace {

std::string framing_name(const UartFraming& f) {
  std::string name = std::to_string(f.data_bits);
  name += f.parity == Parity::none ? 'N' : f.parity == Parity::even ? 'E' : 'O';
  name += std::to_string(f.stop_bits);
  return name;
}

// A small cursor over one line; each read consumes one space-separated field.
class Fields {
 public:
  explicit Fields(std::string_view line) : line_(line) {}
  // Where the field read last (the one that did not make sense) begins.
  size_t column() const { return field_start_; }
  bool next(std::string_view& field) {
    field_start_ = pos_;
    if (pos_ >= line_.size()) return false;
    const size_t end = std::min(line_.find(' ', pos_), line_.size());
    field = line_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return !field.empty();
  }
  bool keyed(std::string_view key, std::string_view& value) {
    std::string_view field;
    const size_t start = pos_;
    if (!next(field) || field.substr(0, key.size()) != key) {
      pos_ = start;
      field_start_ = start;
      return false;
    }
    value = field.substr(key.size());
    return true;
  }

 private:
  std::string_view line_;
  size_t pos_ = 0;
  size_t field_start_ = 0;
};

bool parse_seconds(std::string_view text, TimeNs& out) {
  const size_t dot = text.find('.');
  if (dot == std::string_view::npos || text.size() - dot - 1 != 9) return false;
  uint64_t whole = 0, frac = 0;
  const auto a = std::from_chars(text.data(), text.data() + dot, whole);
  const auto b = std::from_chars(text.data() + dot + 1, text.data() + text.size(), frac);
  if (a.ec != std::errc{} || a.ptr != text.data() + dot || b.ec != std::errc{} ||
      b.ptr != text.data() + text.size())
    return false;
  out = whole * kNsPerSecond + frac;
  return true;
}

bool parse_hex(std::string_view text, std::vector<uint8_t>& out) {
  out.clear();
  if (text == "-") return true;
  if (text.size() % 2 != 0) return false;
  for (size_t i = 0; i < text.size(); i += 2) {
    uint8_t value = 0;
    const auto r = std::from_chars(text.data() + i, text.data() + i + 2, value, 16);
    if (r.ec != std::errc{} || r.ptr != text.data() + i + 2) return false;
    out.push_back(value);
  }
  return true;
}

bool parse_optional_seconds(std::string_view text, std::optional<TimeNs>& out) {
  if (text == "-") {
    out.reset();
    return true;
  }
  TimeNs t = 0;
  if (!parse_seconds(text, t)) return false;
  out = t;
  return true;
}

}  // namespace

std::string to_hex(const std::vector<uint8_t>& bytes) {
  if (bytes.empty()) return "-";
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text;
  text.reserve(bytes.size() * 2);
  for (uint8_t b : bytes) {
    text += kDigits[b >> 4];
    text += kDigits[b & 0xF];
  }
  return text;
}

std::string format_log_header(std::string_view link, std::string_view end_a,
                              std::string_view end_b, const LineConfig& line, uint64_t seed) {
  std::string text = "# rig_links log v1 link=";
  text += link;
  text += " a=";
  text += end_a;
  text += " b=";
  text += end_b;
  text += " baud=" + std::to_string(line.baud) + " framing=" + framing_name(line.framing) +
          " latency_ns=" + std::to_string(line.latency_ns) +
          " paced=" + (line.pace_at_baud ? "1" : "0") + " seed=" + std::to_string(seed) + "\n";
  return text;
}

std::string format_log_line(std::string_view from, std::string_view to, const WriteRecord& write) {
  std::vector<uint8_t> delivered;
  delivered.reserve(write.delivered.size());
  for (const Delivery& d : write.delivered) delivered.push_back(d.value);
  std::string text = format_seconds(write.sent_ns);
  text += ' ';
  text += from;
  text += '>';
  text += to;
  text += " sent=" + to_hex(write.sent) + " delivered=" + to_hex(delivered);
  if (write.delivered.empty()) {
    text += " first=- last=-";
  } else {
    text += " first=" + format_seconds(write.delivered.front().at_ns) +
            " last=" + format_seconds(write.delivered.back().at_ns);
  }
  text += " faults=" + format_fault_list(write.counts) + "\n";
  return text;
}

std::optional<ParsedLogLine> parse_log_line(std::string_view line, size_t* error_column) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  Fields fields(line);
  ParsedLogLine out;
  std::string_view field;
  auto fail = [&]() -> std::optional<ParsedLogLine> {
    if (error_column != nullptr) *error_column = fields.column();
    return std::nullopt;
  };
  if (!fields.next(field) || !parse_seconds(field, out.sent_ns)) return fail();
  if (!fields.next(field)) return fail();
  const size_t arrow = field.find('>');
  if (arrow == std::string_view::npos || arrow == 0 || arrow + 1 == field.size()) return fail();
  out.from = field.substr(0, arrow);
  out.to = field.substr(arrow + 1);
  if (!fields.keyed("sent=", field) || !parse_hex(field, out.sent)) return fail();
  if (!fields.keyed("delivered=", field) || !parse_hex(field, out.delivered)) return fail();
  if (!fields.keyed("first=", field) || !parse_optional_seconds(field, out.first_ns)) return fail();
  if (!fields.keyed("last=", field) || !parse_optional_seconds(field, out.last_ns)) return fail();
  if (!fields.keyed("faults=", field)) return fail();
  out.faults = field;
  if (fields.next(field)) return fail();  // trailing fields
  return out;
}

}  // namespace rig::links
