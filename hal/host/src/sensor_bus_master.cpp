#include "sensor_bus_master.hpp"

#include "seqpacket_io.hpp"

namespace hal::host {

using protocols::BusReply;
using protocols::SensorOp;

hal::Status to_status(BusReply r) {
  switch (r) {
    case BusReply::ack: return Status::ok;
    case BusReply::nack_address:
    case BusReply::nack_data: return Status::nack;
    case BusReply::stuck:
    case BusReply::timeout: return Status::timeout;
    case BusReply::bad_request: return Status::bad_arg;
  }
  return Status::error;
}

uint32_t i2c_duration_us(size_t n_tx, size_t n_rx, uint32_t clock_hz) {
  uint64_t bits = 2;  // start + stop
  if (n_tx > 0 || n_rx == 0) bits += 9 * (1 + n_tx);
  if (n_rx > 0) bits += 9 * (1 + n_rx) + (n_tx > 0 ? 1 : 0);
  return static_cast<uint32_t>((bits * 1000000ull + clock_hz - 1) / clock_hz);
}

uint32_t spi_duration_us(size_t n, uint32_t clock_hz) {
  return static_cast<uint32_t>((8ull * n * 1000000ull + clock_hz - 1) / clock_hz);
}

SensorBusMaster::SensorBusMaster(HostCan& can, HostClock& clock, uint8_t node,
                                 uint32_t bus_timeout_ms)
    : can_(can), clock_(clock), node_(node), bus_timeout_ms_(bus_timeout_ms), assembler_(node) {}

BusReply SensorBusMaster::transact(SensorOp op, protocols::SensorBusId bus, uint8_t address,
                                   const uint8_t* tx, size_t n_tx, uint8_t* rx, size_t n_rx,
                                   TimeUs& due_us) {
  due_us = 0;
  if (n_tx > protocols::kSensorMaxDataBytes || n_rx > protocols::kSensorMaxDataBytes)
    return BusReply::bad_request;
  // After Shutdown (or with the rig gone) nobody serves the bus: a request
  // now would wait out the whole wall bound before the firmware could see
  // running() and return.
  if (clock_.lockstep() && !clock_.running()) return BusReply::timeout;
  protocols::SensorRequest req;
  req.node = node_;
  req.txn = next_txn_++;
  req.op = op;
  req.bus = bus;
  req.address = address;
  req.tx_len = static_cast<uint8_t>(n_tx);
  req.rx_len = static_cast<uint8_t>(n_rx);
  for (size_t i = 0; i < n_tx; ++i) req.tx[i] = tx != nullptr ? tx[i] : 0;
  protocols::CanFrame frames[protocols::kSensorMaxFrames];
  const size_t n_frames = protocols::encode_sensor_request(req, frames, protocols::kSensorMaxFrames);
  if (n_frames == 0) return BusReply::bad_request;
  ++stats_.transactions;
  const uint32_t rejected_before = assembler_.stats().bad_header + assembler_.stats().bad_segment;
  if (can_.carries_packets()) {
    if (!transact_packet(req, frames, n_frames, due_us)) return BusReply::timeout;
    return finish(rx, n_rx, rejected_before);
  }
  clock_.stamp_bus_request();
  for (size_t i = 0; i < n_frames; ++i)
    if (can_.send(frames[i]) != Status::ok) return BusReply::timeout;
  assembler_.expect(req);
  const int lockstep_fd = clock_.lockstep() ? clock_.channel_fd() : -1;
  for (;;) {
    const int ready = wait_readable(can_.poll_fd(), lockstep_fd, static_cast<int>(bus_timeout_ms_));
    if (ready == 0) {
      assembler_.cancel();
      ++stats_.wall_timeouts;
      return BusReply::timeout;
    }
    if (ready & 2) {
      TimeUs due = 0;
      if (clock_.take_bus_reply(due)) {
        if (due == protocols::lockstep::kBusReplyNever) {
          assembler_.cancel();
          ++stats_.silent;
          due_us = due;
          return BusReply::timeout;
        }
        due_us = due;
        ++stats_.late_replies;
      } else if (!clock_.running()) {
        assembler_.cancel();
        return BusReply::timeout;  // the rig is gone
      }
    }
    if (!(ready & 1)) continue;
    protocols::CanFrame f;
    const LinkRecv r = can_.wait_frame(f, 0);
    if (r == LinkRecv::timeout || r == LinkRecv::rejected) continue;
    if (r == LinkRecv::closed) {
      assembler_.cancel();
      ++stats_.wall_timeouts;
      return BusReply::timeout;
    }
    protocols::SensorCanId id;
    if (!protocols::parse_sensor_can_id(f, id)) {
      can_.keep_for_firmware(f);  // not sensor-bus traffic: the firmware may read it
      continue;
    }
    if (id.kind != protocols::SensorFrameKind::response || id.node != node_) {
      ++stats_.other_nodes;  // another node's transaction on a shared bus
      continue;
    }
    if (assembler_.push(f)) break;
  }
  // A BusReply is sent before the response frames, so it is waiting by now.
  TimeUs due = 0;
  if (due_us == 0 && clock_.take_bus_reply(due)) {
    due_us = due;
    ++stats_.late_replies;
  }
  return finish(rx, n_rx, rejected_before);
}

BusReply SensorBusMaster::finish(uint8_t* rx, size_t n_rx, uint32_t rejected_before) {
  stats_.bad_responses +=
      assembler_.stats().bad_header + assembler_.stats().bad_segment - rejected_before;
  const protocols::SensorResponse& resp = assembler_.response();
  if (resp.status == BusReply::ack && rx != nullptr) {
    for (size_t i = 0; i < n_rx && i < resp.rx_len; ++i) rx[i] = resp.rx[i];
  }
  return resp.status;
}

bool SensorBusMaster::transact_packet(const protocols::SensorRequest& req,
                                      const protocols::CanFrame* frames, size_t n_frames,
                                      TimeUs& due_us) {
  // The request's frames and its simulated start (what BusTime says on the
  // SocketCAN path) in one packet; the rig answers with one packet holding
  // the response frames and, for a late or absent reply, when it is due.
  BusPacket out;
  out.kind = BusPacket::Kind::request;
  out.time_us = clock_.lockstep() ? clock_.now_us() : 0;
  out.count = static_cast<uint8_t>(n_frames);
  for (size_t i = 0; i < n_frames; ++i) out.frames[i] = frames[i];
  if (can_.send_packet(out) != Status::ok) return false;
  assembler_.expect(req);
  BusPacket in;
  for (;;) {
    const LinkRecv r = can_.wait_packet(in, static_cast<int>(bus_timeout_ms_));
    if (r == LinkRecv::rejected) continue;
    if (r != LinkRecv::frame) {  // no answer in wall time, or the rig is gone
      assembler_.cancel();
      ++stats_.wall_timeouts;
      return false;
    }
    if (in.kind == BusPacket::Kind::response && in.time_us != 0) {
      due_us = in.time_us;
      if (in.time_us == protocols::lockstep::kBusReplyNever) {
        assembler_.cancel();
        ++stats_.silent;
        return false;
      }
      ++stats_.late_replies;
    }
    for (size_t i = 0; i < in.count; ++i) {
      const protocols::CanFrame& f = in.frames[i];
      protocols::SensorCanId id;
      if (!protocols::parse_sensor_can_id(f, id)) {
        can_.keep_for_firmware(f);  // not sensor-bus traffic: the firmware may read it
        continue;
      }
      if (id.kind != protocols::SensorFrameKind::response || id.node != node_) {
        ++stats_.other_nodes;
        continue;
      }
      if (assembler_.push(f)) return true;
    }
  }
}

BusTiming bus_timing(TimeUs start_us, uint32_t bus_us, TimeUs due_us, uint32_t timeout_us) {
  if (due_us == protocols::lockstep::kBusReplyNever) return {timeout_us, true};
  TimeUs busy = bus_us;
  if (due_us > start_us + busy) busy = due_us - start_us;
  if (due_us != 0 && busy > timeout_us) return {timeout_us, true};
  return {busy, false};
}

Status SensorBusI2c::transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                              size_t n_rx, uint32_t timeout_us) {
  if (addr7 > 0x7F || (n_tx > 0 && tx == nullptr) || (n_rx > 0 && rx == nullptr))
    return Status::bad_arg;
  const TimeUs start = master_.clock().now_us();
  TimeUs due = 0;
  const BusReply r =
      master_.transact(SensorOp::i2c_transfer, bus_, addr7, tx, n_tx, rx, n_rx, due);
  uint32_t bus_us = i2c_duration_us(n_tx, n_rx, clock_hz_);
  if (r == BusReply::nack_address) bus_us = i2c_duration_us(0, 0, clock_hz_);
  if (r == BusReply::stuck || r == BusReply::timeout) {
    master_.clock().advance_us(timeout_us);
    return Status::timeout;
  }
  const BusTiming t = bus_timing(start, bus_us, due, timeout_us);
  master_.clock().advance_us(t.busy_us);
  return t.timed_out ? Status::timeout : to_status(r);
}

Status SensorBusSpi::transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) {
  uint8_t scratch[protocols::kSensorMaxDataBytes];
  const TimeUs start = master_.clock().now_us();
  TimeUs due = 0;
  const BusReply r = master_.transact(SensorOp::spi_transfer, bus_, cs, tx, n,
                                      rx != nullptr ? rx : scratch, n, due);
  // SPI has no timeout of its own: a late reply holds the master until due,
  // bounded by 1 ms (no SPI device here answers slower).
  constexpr uint32_t kSpiTimeoutUs = 1000;
  const BusTiming t = bus_timing(start, spi_duration_us(n, clock_hz_), due, kSpiTimeoutUs);
  master_.clock().advance_us(t.busy_us);
  return t.timed_out ? Status::timeout : to_status(r);
}

}  // namespace hal::host
