#include "protocols/candump_log.hpp"

#include "protocols/socketcan_id.hpp"

namespace protocols {

namespace {

constexpr char kHexDigits[] = "0123456789ABCDEF";

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// Appends with a bound; ok() says whether everything fitted.
class Writer {
 public:
  Writer(char* out, size_t cap) : out_(out), cap_(cap) {}
  void put(char c) {
    if (n_ + 1 < cap_) out_[n_] = c;
    ++n_;
  }
  void put_hex(uint32_t v, int digits) {
    for (int d = digits - 1; d >= 0; --d) put(kHexDigits[(v >> (4 * d)) & 0xFu]);
  }
  void put_decimal(uint64_t v, int min_digits) {
    char tmp[20];
    int len = 0;
    do {
      tmp[len++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    for (int i = len; i < min_digits; ++i) put('0');
    while (len > 0) put(tmp[--len]);
  }
  bool ok() const { return out_ != nullptr && n_ + 1 <= cap_; }
  size_t finish() {
    if (!ok()) return 0;
    out_[n_] = '\0';
    return n_;
  }

 private:
  char* out_;
  size_t cap_;
  size_t n_ = 0;
};

// Interface names are printable ASCII without spaces (Linux also forbids
// '/' and ':', which candump logs never contain either).
bool iface_char_ok(char c) { return c > ' ' && c <= '~'; }

bool iface_ok(const char* iface, size_t& len) {
  if (iface == nullptr) return false;
  len = 0;
  while (iface[len] != '\0') {
    if (!iface_char_ok(iface[len])) return false;
    if (++len > kCandumpMaxIfaceBytes) return false;
  }
  return len > 0;
}

}  // namespace

const char* to_string(CandumpError e) {
  switch (e) {
    case CandumpError::ok: return "ok";
    case CandumpError::bad_timestamp: return "bad timestamp (expected \"(seconds.micro)\")";
    case CandumpError::bad_iface: return "bad interface name";
    case CandumpError::bad_id: return "bad CAN id (3 or 8 hex digits)";
    case CandumpError::error_frame: return "error frame (CAN_ERR_FLAG) not supported";
    case CandumpError::fd_frame: return "CAN FD frame (##) not supported";
    case CandumpError::bad_data: return "bad data (pairs of hex digits, at most 8 bytes)";
    case CandumpError::bad_remote_dlc: return "bad remote-frame dlc (R followed by 0..8)";
    case CandumpError::trailing: return "unexpected characters after the frame";
  }
  return "?";
}

size_t format_candump_line(const CanFrame& f, uint64_t time_us, const char* iface, char* out,
                           size_t cap) {
  size_t iface_len = 0;
  if (!is_valid(f) || !iface_ok(iface, iface_len)) return 0;
  Writer w(out, cap);
  w.put('(');
  w.put_decimal(time_us / 1000000u, 10);  // candump prints %010llu.%06llu
  w.put('.');
  w.put_decimal(time_us % 1000000u, 6);
  w.put(')');
  w.put(' ');
  for (size_t i = 0; i < iface_len; ++i) w.put(iface[i]);
  w.put(' ');
  if (f.extended) w.put_hex(f.id, 8);
  else w.put_hex(f.id, 3);
  w.put('#');
  if (f.remote) {
    w.put('R');
    if (f.dlc != 0) w.put(static_cast<char>('0' + f.dlc));
  } else {
    for (uint8_t i = 0; i < f.dlc; ++i) w.put_hex(f.data[i], 2);
  }
  return w.finish();
}

CandumpParse parse_candump_line(const char* line, size_t n, CandumpRecord& out) {
  // Strip one trailing newline (and a CR before it).
  if (line == nullptr) n = 0;
  if (n > 0 && line[n - 1] == '\n') --n;
  if (n > 0 && line[n - 1] == '\r') --n;
  size_t i = 0;
  auto fail = [&](CandumpError e) { return CandumpParse{e, i}; };

  CandumpRecord r;
  // "(seconds.micro)"
  if (i >= n || line[i] != '(') return fail(CandumpError::bad_timestamp);
  ++i;
  uint64_t seconds = 0;
  size_t digits = 0;
  while (i < n && line[i] >= '0' && line[i] <= '9') {
    if (++digits > 20) return fail(CandumpError::bad_timestamp);
    const uint64_t d = static_cast<uint64_t>(line[i] - '0');
    // time_us = seconds * 1e6 + micro must fit in 64 bits.
    if (seconds > (UINT64_MAX / 1000000u - d) / 10u) return fail(CandumpError::bad_timestamp);
    seconds = seconds * 10 + d;
    ++i;
  }
  if (digits == 0 || i >= n || line[i] != '.') return fail(CandumpError::bad_timestamp);
  ++i;
  uint64_t micro = 0;
  for (int k = 0; k < 6; ++k, ++i) {
    if (i >= n || line[i] < '0' || line[i] > '9') return fail(CandumpError::bad_timestamp);
    micro = micro * 10 + static_cast<uint64_t>(line[i] - '0');
  }
  if (i >= n || line[i] != ')') return fail(CandumpError::bad_timestamp);
  ++i;
  if (seconds * 1000000u > UINT64_MAX - micro) return fail(CandumpError::bad_timestamp);
  r.time_us = seconds * 1000000u + micro;

  // " iface "
  if (i >= n || line[i] != ' ') return fail(CandumpError::bad_iface);
  ++i;
  size_t iface_len = 0;
  while (i < n && line[i] != ' ') {
    if (iface_len == kCandumpMaxIfaceBytes || !iface_char_ok(line[i])) return fail(CandumpError::bad_iface);
    r.iface[iface_len++] = line[i++];
  }
  r.iface[iface_len] = '\0';
  if (iface_len == 0 || i >= n) return fail(CandumpError::bad_iface);
  ++i;

  // "ID#"
  const size_t id_start = i;
  uint32_t id = 0;
  while (i < n && line[i] != '#') {
    const int v = hex_value(line[i]);
    if (v < 0 || i - id_start >= 8) return fail(CandumpError::bad_id);
    id = (id << 4) | static_cast<uint32_t>(v);
    ++i;
  }
  const size_t id_digits = i - id_start;
  if (i >= n || (id_digits != 3 && id_digits != 8)) return fail(CandumpError::bad_id);
  if (id_digits == 3) {
    if (id > kCanStdIdMask) {
      i = id_start;
      return fail(CandumpError::bad_id);
    }
    r.frame.extended = false;
  } else {
    if (id & kLinuxCanErrFlag) {
      i = id_start;
      return fail(CandumpError::error_frame);
    }
    if (id > kCanExtIdMask) {
      i = id_start;
      return fail(CandumpError::bad_id);
    }
    r.frame.extended = true;
  }
  r.frame.id = id;
  ++i;  // '#'

  if (i < n && line[i] == '#') return fail(CandumpError::fd_frame);
  if (i < n && (line[i] == 'R' || line[i] == 'r')) {
    ++i;
    r.frame.remote = true;
    r.frame.dlc = 0;
    if (i < n) {
      if (line[i] < '0' || line[i] > '8') return fail(CandumpError::bad_remote_dlc);
      r.frame.dlc = static_cast<uint8_t>(line[i] - '0');
      ++i;
    }
    if (i < n) return fail(CandumpError::trailing);
  } else {
    uint8_t dlc = 0;
    while (i < n) {
      if (line[i] == '.') {  // cansend's optional byte separator
        ++i;
        continue;
      }
      if (line[i] == ' ' || line[i] == '\t') break;
      const int hi = hex_value(line[i]);
      const int lo = i + 1 < n ? hex_value(line[i + 1]) : -1;
      if (hi < 0 || lo < 0 || dlc == 8) return fail(CandumpError::bad_data);
      r.frame.data[dlc++] = static_cast<uint8_t>((hi << 4) | lo);
      i += 2;
    }
    r.frame.dlc = dlc;
    if (i < n) return fail(CandumpError::trailing);
  }
  out = r;
  return CandumpParse{CandumpError::ok, i};
}

}  // namespace protocols
