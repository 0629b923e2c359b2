// Byte encoding of the lockstep messages (layout in lockstep.hpp).
#include "protocols/lockstep.hpp"

namespace protocols::lockstep {
namespace {

// Sequential little-endian writer; `ok` turns false on the first overflow.
struct Writer {
  uint8_t* out;
  size_t cap;
  size_t pos = 0;
  bool ok = true;

  void u8(uint8_t v) {
    if (pos >= cap) {
      ok = false;
      return;
    }
    out[pos++] = v;
  }
  void u16(uint16_t v) {
    u8(static_cast<uint8_t>(v));
    u8(static_cast<uint8_t>(v >> 8));
  }
  void u32(uint32_t v) {
    u16(static_cast<uint16_t>(v));
    u16(static_cast<uint16_t>(v >> 16));
  }
  void u64(uint64_t v) {
    u32(static_cast<uint32_t>(v));
    u32(static_cast<uint32_t>(v >> 32));
  }
};

// Sequential reader; records the first error and where it happened.
struct Reader {
  const uint8_t* in;
  size_t n;
  size_t pos = 0;
  DecodeResult result{};

  bool failed() const { return !result.ok(); }
  void fail(DecodeError e, size_t at) {
    if (result.ok()) result = DecodeResult{e, at};
  }
  uint8_t u8() {
    if (failed()) return 0;
    if (pos >= n) {
      fail(DecodeError::truncated, pos);
      return 0;
    }
    return in[pos++];
  }
  uint16_t u16() {
    const uint16_t lo = u8();
    const uint16_t hi = u8();
    return static_cast<uint16_t>(lo | (hi << 8));
  }
  uint32_t u32() {
    const uint32_t lo = u16();
    const uint32_t hi = u16();
    return lo | (hi << 16);
  }
  uint64_t u64() {
    const uint64_t lo = u32();
    const uint64_t hi = u32();
    return lo | (hi << 32);
  }
  void reserved8() {
    const size_t at = pos;
    if (u8() != 0) fail(DecodeError::reserved_nonzero, at);
  }
  void reserved16() {
    const size_t at = pos;
    if (u16() != 0) fail(DecodeError::reserved_nonzero, at);
  }
  void reserved32() {
    const size_t at = pos;
    if (u32() != 0) fail(DecodeError::reserved_nonzero, at);
  }
};

void write_header(Writer& w, MessageType type) {
  w.u8(static_cast<uint8_t>(type));
  w.u8(kLockstepVersion);
  w.u16(0);  // body length, patched by finish()
}

size_t finish(Writer& w) {
  if (!w.ok || w.pos - kHeaderBytes > 0xFFFFu) return 0;
  const size_t body = w.pos - kHeaderBytes;
  w.out[2] = static_cast<uint8_t>(body);
  w.out[3] = static_cast<uint8_t>(body >> 8);
  return w.pos;
}

void read_header(Reader& r, MessageType want) {
  if (r.n < kHeaderBytes) {
    r.fail(DecodeError::truncated, r.n);
    return;
  }
  const uint8_t type = r.u8();
  const uint8_t version = r.u8();
  const uint16_t body = r.u16();
  if (version != kLockstepVersion) {
    r.fail(DecodeError::bad_version, 1);
  } else if (type != static_cast<uint8_t>(want)) {
    r.fail(DecodeError::bad_type, 0);
  } else if (static_cast<size_t>(body) + kHeaderBytes != r.n) {
    r.fail(DecodeError::bad_length, 2);
  }
}

// Trailing bytes after everything the counts describe are a length error.
DecodeResult finish(Reader& r) {
  if (!r.failed() && r.pos != r.n) r.fail(DecodeError::bad_length, r.pos);
  return r.result;
}

// An encoder refuses runs whose line_flags the decoder would reject.
bool flags_fit(const ByteRun* runs, size_t n, uint8_t allowed_flags) {
  for (size_t i = 0; i < n; ++i)
    if ((runs[i].line_flags & ~allowed_flags) != 0) return false;
  return true;
}

void write_run(Writer& w, const ByteRun& run) {
  w.u8(run.usart);
  w.u8(run.line_flags);
  w.u16(run.count);
  w.u32(run.spacing_ns);
  w.u64(run.first_us);
}

// allowed_flags: the line_flags bits this message may carry (Grant rx runs:
// kLineFlagsMask; Done tx runs: none, so the byte reads as reserved).
void read_run(Reader& r, ByteRun& run, uint8_t allowed_flags) {
  const size_t at = r.pos;
  run.usart = r.u8();
  run.line_flags = r.u8();
  if (!r.failed() && (run.line_flags & ~allowed_flags) != 0)
    r.fail(allowed_flags == 0 ? DecodeError::reserved_nonzero : DecodeError::bad_field, at + 1);
  run.count = r.u16();
  run.spacing_ns = r.u32();
  run.first_us = r.u64();
  if (r.failed()) return;
  if (run.usart < 1 || run.usart > kMaxUsarts) r.fail(DecodeError::bad_field, at);
  else if (run.count == 0) r.fail(DecodeError::bad_field, at + 2);
}

void write_pin(Writer& w, const PinEvent& e) {
  w.u8(e.pin);
  w.u8(e.high ? 1 : 0);
  w.u16(0);
  w.u64(e.time_us);
}

void read_pin(Reader& r, PinEvent& e) {
  e.pin = r.u8();
  const size_t level_at = r.pos;
  const uint8_t level = r.u8();
  r.reserved16();
  e.time_us = r.u64();
  if (!r.failed() && level > 1) r.fail(DecodeError::bad_field, level_at);
  e.high = level == 1;
}

bool check_count(Reader& r, size_t count, size_t max, size_t at) {
  if (r.failed()) return false;
  if (count > max) {
    r.fail(DecodeError::too_many, at);
    return false;
  }
  return true;
}

}  // namespace

const char* to_string(DecodeError e) {
  switch (e) {
    case DecodeError::none: return "none";
    case DecodeError::truncated: return "truncated";
    case DecodeError::bad_version: return "bad version";
    case DecodeError::bad_type: return "unexpected message type";
    case DecodeError::bad_length: return "body length disagrees with packet";
    case DecodeError::too_many: return "count above maximum";
    case DecodeError::bad_field: return "field out of range";
    case DecodeError::reserved_nonzero: return "reserved byte not zero";
  }
  return "?";
}

bool peek_type(const uint8_t* packet, size_t n, MessageType& out) {
  if (n < kHeaderBytes) return false;
  out = static_cast<MessageType>(packet[0]);
  return true;
}

size_t encode(const Hello& m, uint8_t* out, size_t cap) {
  Writer w{out, cap};
  write_header(w, MessageType::hello);
  w.u16(m.node_id);
  w.u16(0);
  w.u32(m.pid);
  return finish(w);
}

DecodeResult decode(const uint8_t* packet, size_t n, Hello& out) {
  Reader r{packet, n};
  read_header(r, MessageType::hello);
  out.node_id = r.u16();
  r.reserved16();
  out.pid = r.u32();
  return finish(r);
}

size_t encode(const Grant& m, uint8_t* out, size_t cap) {
  if (m.n_rx_runs > kMaxByteRuns || m.n_frames > kMaxFrameEvents ||
      m.n_pin_events > kMaxPinEvents || !flags_fit(m.rx_runs, m.n_rx_runs, kLineFlagsMask))
    return 0;
  Writer w{out, cap};
  write_header(w, MessageType::grant);
  w.u32(m.sequence);
  w.u32(0);
  w.u64(m.end_us);
  w.u8(m.n_rx_runs);
  w.u8(m.n_frames);
  w.u8(m.n_pin_events);
  w.u8(0);
  for (uint16_t due : m.can_rx_due) w.u16(due);
  for (size_t i = 0; i < m.n_rx_runs; ++i) write_run(w, m.rx_runs[i]);
  for (size_t i = 0; i < m.n_frames; ++i) {
    w.u32(m.frames[i].sequence);
    w.u8(m.frames[i].slot);
    w.u8(0);
    w.u16(0);
    w.u64(m.frames[i].captured_us);
  }
  for (size_t i = 0; i < m.n_pin_events; ++i) write_pin(w, m.pin_events[i]);
  return finish(w);
}

DecodeResult decode(const uint8_t* packet, size_t n, Grant& out) {
  Reader r{packet, n};
  read_header(r, MessageType::grant);
  out.sequence = r.u32();
  r.reserved32();
  out.end_us = r.u64();
  const size_t counts_at = r.pos;
  out.n_rx_runs = r.u8();
  out.n_frames = r.u8();
  out.n_pin_events = r.u8();
  r.reserved8();
  for (uint16_t& due : out.can_rx_due) due = r.u16();
  if (!check_count(r, out.n_rx_runs, kMaxByteRuns, counts_at) ||
      !check_count(r, out.n_frames, kMaxFrameEvents, counts_at + 1) ||
      !check_count(r, out.n_pin_events, kMaxPinEvents, counts_at + 2))
    return r.result;
  for (size_t i = 0; i < out.n_rx_runs && !r.failed(); ++i) read_run(r, out.rx_runs[i], kLineFlagsMask);
  for (size_t i = 0; i < out.n_frames && !r.failed(); ++i) {
    out.frames[i].sequence = r.u32();
    out.frames[i].slot = r.u8();
    r.reserved8();
    r.reserved16();
    out.frames[i].captured_us = r.u64();
  }
  for (size_t i = 0; i < out.n_pin_events && !r.failed(); ++i) read_pin(r, out.pin_events[i]);
  return finish(r);
}

size_t encode(const Done& m, uint8_t* out, size_t cap) {
  if (m.n_tx_runs > kMaxByteRuns || m.n_pin_events > kMaxPinEvents ||
      m.n_pwm_events > kMaxPwmEvents || !flags_fit(m.tx_runs, m.n_tx_runs, 0))
    return 0;
  Writer w{out, cap};
  write_header(w, MessageType::done);
  w.u32(m.sequence);
  w.u8(m.flags);
  w.u8(m.n_tx_runs);
  w.u8(m.n_pin_events);
  // n_pwm_events can exceed 255, so it sits in the u32 that follows can_tx
  // (low 16 bits) rather than in this byte, which stays 0.
  w.u8(0);
  w.u64(m.now_us);
  for (uint16_t tx : m.can_tx) w.u16(tx);
  w.u32(m.n_pwm_events);
  for (size_t i = 0; i < m.n_tx_runs; ++i) write_run(w, m.tx_runs[i]);
  for (size_t i = 0; i < m.n_pin_events; ++i) write_pin(w, m.pin_events[i]);
  for (size_t i = 0; i < m.n_pwm_events; ++i) {
    w.u8(m.pwm_events[i].channel);
    w.u8(0);
    w.u16(m.pwm_events[i].pulse_us);
    w.u64(m.pwm_events[i].time_us);
  }
  return finish(w);
}

DecodeResult decode(const uint8_t* packet, size_t n, Done& out) {
  Reader r{packet, n};
  read_header(r, MessageType::done);
  out.sequence = r.u32();
  out.flags = r.u8();
  const size_t counts_at = r.pos;
  out.n_tx_runs = r.u8();
  out.n_pin_events = r.u8();
  r.reserved8();
  out.now_us = r.u64();
  for (uint16_t& tx : out.can_tx) tx = r.u16();
  const size_t pwm_count_at = r.pos;
  const uint32_t n_pwm = r.u32();
  if (!check_count(r, out.n_tx_runs, kMaxByteRuns, counts_at) ||
      !check_count(r, out.n_pin_events, kMaxPinEvents, counts_at + 1) ||
      !check_count(r, n_pwm, kMaxPwmEvents, pwm_count_at))
    return r.result;
  out.n_pwm_events = static_cast<uint16_t>(n_pwm);
  for (size_t i = 0; i < out.n_tx_runs && !r.failed(); ++i) read_run(r, out.tx_runs[i], 0);
  for (size_t i = 0; i < out.n_pin_events && !r.failed(); ++i) read_pin(r, out.pin_events[i]);
  for (size_t i = 0; i < out.n_pwm_events && !r.failed(); ++i) {
    out.pwm_events[i].channel = r.u8();
    r.reserved8();
    out.pwm_events[i].pulse_us = r.u16();
    out.pwm_events[i].time_us = r.u64();
  }
  return finish(r);
}

size_t encode_shutdown(uint8_t* out, size_t cap) {
  Writer w{out, cap};
  write_header(w, MessageType::shutdown);
  return finish(w);
}

DecodeResult decode_shutdown(const uint8_t* packet, size_t n) {
  Reader r{packet, n};
  read_header(r, MessageType::shutdown);
  return finish(r);
}

size_t encode(const Fault& m, uint8_t* out, size_t cap) {
  if (m.text_bytes > kMaxFaultText) return 0;
  Writer w{out, cap};
  write_header(w, MessageType::fault);
  w.u16(static_cast<uint16_t>(m.code));
  w.u16(m.text_bytes);
  for (size_t i = 0; i < m.text_bytes; ++i) w.u8(static_cast<uint8_t>(m.text[i]));
  return finish(w);
}

DecodeResult decode(const uint8_t* packet, size_t n, Fault& out) {
  Reader r{packet, n};
  read_header(r, MessageType::fault);
  out.code = static_cast<FaultCode>(r.u16());
  const size_t len_at = r.pos;
  out.text_bytes = r.u16();
  if (!check_count(r, out.text_bytes, kMaxFaultText, len_at)) return r.result;
  for (size_t i = 0; i < out.text_bytes && !r.failed(); ++i)
    out.text[i] = static_cast<char>(r.u8());
  return finish(r);
}

size_t encode(const BusTime& m, uint8_t* out, size_t cap) {
  Writer w{out, cap};
  write_header(w, MessageType::bus_time);
  w.u64(m.now_us);
  return finish(w);
}

DecodeResult decode(const uint8_t* packet, size_t n, BusTime& out) {
  Reader r{packet, n};
  read_header(r, MessageType::bus_time);
  out.now_us = r.u64();
  return finish(r);
}

size_t encode(const BusReplyDue& m, uint8_t* out, size_t cap) {
  Writer w{out, cap};
  write_header(w, MessageType::bus_reply);
  w.u64(m.due_us);
  return finish(w);
}

DecodeResult decode(const uint8_t* packet, size_t n, BusReplyDue& out) {
  Reader r{packet, n};
  read_header(r, MessageType::bus_reply);
  out.due_us = r.u64();
  return finish(r);
}

Fault make_fault(FaultCode code, const char* text) {
  Fault f;
  f.code = code;
  size_t n = 0;
  while (text != nullptr && text[n] != '\0' && n < kMaxFaultText) {
    f.text[n] = text[n];
    ++n;
  }
  f.text_bytes = static_cast<uint16_t>(n);
  return f;
}

}  // namespace protocols::lockstep
