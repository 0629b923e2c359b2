#include "protocols/sensor_bus.hpp"

namespace protocols {

namespace {

bool is_i2c(SensorBusId b) {
  return b == SensorBusId::i2c1 || b == SensorBusId::i2c2 || b == SensorBusId::i2c3;
}
bool is_spi(SensorBusId b) {
  return b == SensorBusId::spi1 || b == SensorBusId::spi2 || b == SensorBusId::spi3;
}

// The op/bus/address/length rules both directions share.
bool request_shape_ok(SensorOp op, SensorBusId bus, uint8_t address, size_t tx_len, size_t rx_len) {
  if (tx_len > kSensorMaxDataBytes || rx_len > kSensorMaxDataBytes) return false;
  switch (op) {
    case SensorOp::i2c_transfer: return is_i2c(bus) && address <= 0x7F;
    case SensorOp::spi_transfer: return is_spi(bus) && tx_len == rx_len && tx_len > 0;
    case SensorOp::gpio_write: return bus == SensorBusId::gpio && tx_len == 1 && rx_len == 0;
    case SensorOp::gpio_read: return bus == SensorBusId::gpio && tx_len == 0 && rx_len == 1;
  }
  return false;
}

bool known_op(uint8_t v) { return v >= 1 && v <= 4; }

constexpr size_t header_bytes_of(size_t len) {
  return len < kSensorHeaderDataBytes ? len : kSensorHeaderDataBytes;
}

// Writes the data bytes beyond the header's 3 into continuation frames.
size_t encode_segments(SensorFrameKind kind, uint8_t node, uint8_t txn, const uint8_t* data,
                       size_t len, CanFrame* out) {
  size_t frames = 1;
  for (size_t offset = kSensorHeaderDataBytes; offset < len; offset += kSensorSegmentDataBytes) {
    CanFrame& f = out[frames];
    f = CanFrame{};
    f.extended = true;
    f.id = sensor_can_id(kind, node, txn, static_cast<uint8_t>(frames));
    const size_t chunk = len - offset < kSensorSegmentDataBytes ? len - offset : kSensorSegmentDataBytes;
    f.dlc = static_cast<uint8_t>(chunk);
    for (size_t i = 0; i < chunk; ++i) f.data[i] = data[offset + i];
    ++frames;
  }
  return frames;
}

// Appends a continuation frame's bytes; the checks shared by both assemblers.
enum class SegmentVerdict : uint8_t { accepted, duplicate, out_of_order, bad_dlc };

SegmentVerdict take_segment(const CanFrame& f, uint8_t segment, uint8_t& next_segment,
                            uint8_t& received, uint8_t total, uint8_t* dest) {
  if (segment + 1 == next_segment) return SegmentVerdict::duplicate;
  if (segment != next_segment) return SegmentVerdict::out_of_order;
  const size_t remaining = static_cast<size_t>(total - received);
  const size_t expected = remaining < kSensorSegmentDataBytes ? remaining : kSensorSegmentDataBytes;
  if (f.dlc != expected) return SegmentVerdict::bad_dlc;
  for (size_t i = 0; i < expected; ++i) dest[received + i] = f.data[i];
  received = static_cast<uint8_t>(received + expected);
  ++next_segment;
  return SegmentVerdict::accepted;
}

bool same_data(const uint8_t* a, const CanFrame& f) {
  if (f.dlc != 8) return false;
  for (int i = 0; i < 8; ++i)
    if (a[i] != f.data[i]) return false;
  return true;
}

void keep_data(uint8_t* dest, const CanFrame& f) {
  for (int i = 0; i < 8; ++i) dest[i] = f.data[i];
}

void count(SensorAssemblerStats& s, SegmentVerdict v) {
  switch (v) {
    case SegmentVerdict::duplicate: ++s.duplicate; break;
    case SegmentVerdict::out_of_order: ++s.out_of_order; break;
    case SegmentVerdict::bad_dlc: ++s.bad_segment; break;
    case SegmentVerdict::accepted: break;
  }
}

}  // namespace

bool parse_sensor_can_id(const CanFrame& f, SensorCanId& out) {
  if (!f.extended || f.remote || f.id > kCanExtIdMask) return false;
  const uint8_t kind = static_cast<uint8_t>(f.id >> 24);
  if (kind != static_cast<uint8_t>(SensorFrameKind::request) &&
      kind != static_cast<uint8_t>(SensorFrameKind::response))
    return false;
  out.kind = static_cast<SensorFrameKind>(kind);
  out.node = static_cast<uint8_t>(f.id >> 16);
  out.txn = static_cast<uint8_t>(f.id >> 8);
  out.segment = static_cast<uint8_t>(f.id);
  return true;
}

bool is_valid(const SensorRequest& r) {
  if (!request_shape_ok(r.op, r.bus, r.address, r.tx_len, r.rx_len)) return false;
  if (r.op == SensorOp::gpio_write && r.tx[0] > 1) return false;
  return true;
}

bool is_valid(const SensorResponse& r) {
  if (!is_wire_reply(static_cast<uint8_t>(r.status))) return false;
  if (r.rx_len > kSensorMaxDataBytes) return false;
  if (r.status != BusReply::ack) return r.rx_len == 0;
  // An ack carries what the request asked for; the op fixes the shape.
  const size_t tx_len = r.op == SensorOp::spi_transfer ? r.rx_len : r.op == SensorOp::gpio_write ? 1 : 0;
  if (!request_shape_ok(r.op, r.bus, r.address, tx_len, r.rx_len)) return false;
  if (r.op == SensorOp::gpio_read && r.rx[0] > 1) return false;
  return true;
}

size_t encode_sensor_request(const SensorRequest& r, CanFrame* out, size_t max_frames) {
  if (!is_valid(r) || out == nullptr || max_frames < sensor_frames_for(r.tx_len)) return 0;
  CanFrame& h = out[0];
  h = CanFrame{};
  h.extended = true;
  h.id = sensor_can_id(SensorFrameKind::request, r.node, r.txn, 0);
  h.dlc = 8;
  h.data[0] = static_cast<uint8_t>(r.op);
  h.data[1] = static_cast<uint8_t>(r.bus);
  h.data[2] = r.address;
  h.data[3] = r.tx_len;
  h.data[4] = r.rx_len;
  for (size_t i = 0; i < header_bytes_of(r.tx_len); ++i) h.data[5 + i] = r.tx[i];
  return encode_segments(SensorFrameKind::request, r.node, r.txn, r.tx, r.tx_len, out);
}

size_t encode_sensor_response(const SensorResponse& r, CanFrame* out, size_t max_frames) {
  if (!is_valid(r) || out == nullptr || max_frames < sensor_frames_for(r.rx_len)) return 0;
  CanFrame& h = out[0];
  h = CanFrame{};
  h.extended = true;
  h.id = sensor_can_id(SensorFrameKind::response, r.node, r.txn, 0);
  h.dlc = 8;
  h.data[0] = static_cast<uint8_t>(r.op);
  h.data[1] = static_cast<uint8_t>(r.bus);
  h.data[2] = r.address;
  h.data[3] = static_cast<uint8_t>(r.status);
  h.data[4] = r.rx_len;
  for (size_t i = 0; i < header_bytes_of(r.rx_len); ++i) h.data[5 + i] = r.rx[i];
  return encode_segments(SensorFrameKind::response, r.node, r.txn, r.rx, r.rx_len, out);
}

// ---------------------------------------------------------------- requests

void SensorRequestAssembler::reset() {
  in_progress_ = false;
  have_completed_ = false;
}

bool SensorRequestAssembler::push(const CanFrame& f) {
  SensorCanId id;
  if (!parse_sensor_can_id(f, id) || id.kind != SensorFrameKind::request ||
      (node_filter_ != 0 && id.node != node_filter_)) {
    ++stats_.foreign;
    return false;
  }
  const bool same_as_current = in_progress_ && id.node == request_.node && id.txn == request_.txn;
  const bool same_as_completed = have_completed_ && id.node == completed_node_ && id.txn == completed_txn_;

  if (id.segment != 0) {
    if (same_as_current) {
      const SegmentVerdict v = take_segment(f, id.segment, next_segment_, received_, request_.tx_len, request_.tx);
      count(stats_, v);
      if (v == SegmentVerdict::duplicate) return false;
      if (v != SegmentVerdict::accepted) {
        in_progress_ = false;  // a gap or a bad segment: this request can never complete
        return false;
      }
    } else {
      if (same_as_completed) ++stats_.duplicate;
      else ++stats_.out_of_order;  // no header for it (lost, or another transaction's)
      return false;
    }
  } else {
    if ((same_as_current && same_data(header_, f)) ||
        (!in_progress_ && same_as_completed && same_data(completed_header_, f))) {
      ++stats_.duplicate;
      return false;
    }
    if (in_progress_) {
      ++stats_.aborted;
      in_progress_ = false;
    }
    SensorRequest r;
    r.node = id.node;
    r.txn = id.txn;
    r.address = f.data[2];
    r.tx_len = f.data[3];
    r.rx_len = f.data[4];
    if (f.dlc != 8 || !known_op(f.data[0])) {
      ++stats_.bad_header;
      return false;
    }
    r.op = static_cast<SensorOp>(f.data[0]);
    r.bus = static_cast<SensorBusId>(f.data[1]);
    if (!request_shape_ok(r.op, r.bus, r.address, r.tx_len, r.rx_len)) {
      ++stats_.bad_header;
      return false;
    }
    const size_t first = header_bytes_of(r.tx_len);
    for (size_t i = 0; i < first; ++i) r.tx[i] = f.data[5 + i];
    if (r.op == SensorOp::gpio_write && r.tx[0] > 1) {
      ++stats_.bad_header;
      return false;
    }
    request_ = r;
    keep_data(header_, f);
    received_ = static_cast<uint8_t>(first);
    next_segment_ = 1;
    in_progress_ = true;
  }

  if (received_ < request_.tx_len) return false;
  in_progress_ = false;
  have_completed_ = true;
  completed_node_ = request_.node;
  completed_txn_ = request_.txn;
  for (int i = 0; i < 8; ++i) completed_header_[i] = header_[i];
  ++stats_.completed;
  return true;
}

// --------------------------------------------------------------- responses

void SensorResponseAssembler::expect(const SensorRequest& sent) {
  expected_ = sent;
  waiting_ = true;
  in_progress_ = false;
}

bool SensorResponseAssembler::push(const CanFrame& f) {
  SensorCanId id;
  if (!parse_sensor_can_id(f, id) || id.kind != SensorFrameKind::response || id.node != node_) {
    ++stats_.foreign;
    return false;
  }
  if (!waiting_ || id.txn != expected_.txn) {
    if (have_completed_ && id.txn == completed_txn_) ++stats_.duplicate;
    else ++stats_.unexpected_txn;
    return false;
  }

  if (id.segment != 0) {
    if (!in_progress_) {
      ++stats_.out_of_order;
      return false;
    }
    const SegmentVerdict v = take_segment(f, id.segment, next_segment_, received_, response_.rx_len, response_.rx);
    count(stats_, v);
    if (v == SegmentVerdict::duplicate) return false;
    if (v != SegmentVerdict::accepted) {
      in_progress_ = false;  // the master will time out; a new header may still come
      return false;
    }
  } else {
    if (in_progress_) {
      if (same_data(header_, f)) {
        ++stats_.duplicate;
        return false;
      }
      ++stats_.aborted;  // a different header for the same transaction: start over
      in_progress_ = false;
    }
    SensorResponse r;
    r.node = id.node;
    r.txn = id.txn;
    r.address = f.data[2];
    r.rx_len = f.data[4];
    const bool echo_ok = f.dlc == 8 && f.data[0] == static_cast<uint8_t>(expected_.op) &&
                         f.data[1] == static_cast<uint8_t>(expected_.bus) &&
                         f.data[2] == expected_.address && is_wire_reply(f.data[3]);
    if (!echo_ok) {
      ++stats_.bad_header;
      return false;
    }
    r.op = expected_.op;
    r.bus = expected_.bus;
    r.status = static_cast<BusReply>(f.data[3]);
    const uint8_t wanted_rx = r.status == BusReply::ack ? expected_.rx_len : 0;
    if (r.rx_len != wanted_rx) {
      ++stats_.bad_header;
      return false;
    }
    const size_t first = header_bytes_of(r.rx_len);
    for (size_t i = 0; i < first; ++i) r.rx[i] = f.data[5 + i];
    if (r.op == SensorOp::gpio_read && r.status == BusReply::ack && r.rx[0] > 1) {
      ++stats_.bad_header;
      return false;
    }
    response_ = r;
    keep_data(header_, f);
    received_ = static_cast<uint8_t>(first);
    next_segment_ = 1;
    in_progress_ = true;
  }

  if (received_ < response_.rx_len) return false;
  in_progress_ = false;
  waiting_ = false;
  have_completed_ = true;
  completed_txn_ = response_.txn;
  ++stats_.completed;
  return true;
}

CanFrame encode_motor_report(const MotorReport& r) {
  CanFrame f;
  f.extended = true;
  f.id = (static_cast<uint32_t>(kMotorReportKind) << 24) | (static_cast<uint32_t>(r.node) << 16) |
         (static_cast<uint32_t>(r.sequence) << 8);
  f.dlc = 8;
  for (size_t i = 0; i < kMotorReportChannels; ++i) {
    f.data[2 * i] = static_cast<uint8_t>(r.pulse_us[i] & 0xFFu);
    f.data[2 * i + 1] = static_cast<uint8_t>(r.pulse_us[i] >> 8);
  }
  return f;
}

bool decode_motor_report(const CanFrame& f, MotorReport& out) {
  if (!f.extended || f.remote || f.dlc != 8 || f.id > kCanExtIdMask) return false;
  if ((f.id >> 24) != kMotorReportKind || (f.id & 0xFFu) != 0) return false;
  out.node = static_cast<uint8_t>(f.id >> 16);
  out.sequence = static_cast<uint8_t>(f.id >> 8);
  for (size_t i = 0; i < kMotorReportChannels; ++i)
    out.pulse_us[i] = static_cast<uint16_t>(f.data[2 * i] | (f.data[2 * i + 1] << 8));
  return true;
}

}  // namespace protocols
