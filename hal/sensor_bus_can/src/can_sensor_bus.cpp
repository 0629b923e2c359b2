#include "hal/sensor_bus_can/can_sensor_bus.hpp"

namespace hal::sensor_bus_can {

using protocols::BusReply;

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

CanSensorBus::CanSensorBus(hal::CanBus& can, hal::Clock& clock, uint8_t node, uint32_t bitrate_bps,
                           uint32_t latency_us)
    : can_(can), clock_(clock), node_(node), bitrate_bps_(bitrate_bps), latency_us_(latency_us), assembler_(node) {}

uint32_t CanSensorBus::frames_wire_us(size_t n_frames) const {
  if (bitrate_bps_ == 0) return 0;
  const uint64_t bits = static_cast<uint64_t>(n_frames) * (67u + 64u);
  return static_cast<uint32_t>((bits * 1000000u + bitrate_bps_ - 1) / bitrate_bps_);
}

bool CanSensorBus::post(const protocols::CanFrame& frame) {
  const Status s = can_.send(frame);
  if (s == Status::ok) return true;
  if (s != Status::busy) ++stats_.send_errors;
  return false;
}

BusReply CanSensorBus::transact(protocols::SensorOp op, protocols::SensorBusId bus, uint8_t address,
                                const uint8_t* tx, size_t n_tx, uint8_t* rx, size_t n_rx, uint32_t timeout_us) {
  if (n_tx > protocols::kSensorMaxDataBytes || n_rx > protocols::kSensorMaxDataBytes) return BusReply::bad_request;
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

  const TimeUs start = clock_.now_us();
  const TimeUs deadline = start + timeout_us + latency_us_ +
                          frames_wire_us(n_frames + protocols::sensor_frames_for(n_rx));
  // Armed before the first frame leaves: a stale answer to an earlier,
  // timed-out transaction that arrives meanwhile is refused, not taken.
  assembler_.expect(req);
  const uint32_t rejected_before = assembler_.stats().bad_header + assembler_.stats().bad_segment +
                                   assembler_.stats().duplicate + assembler_.stats().out_of_order +
                                   assembler_.stats().unexpected_txn;
  auto timed_out = [&]() {
    assembler_.cancel();
    ++stats_.timeouts;
    return BusReply::timeout;
  };
  for (size_t i = 0; i < n_frames; ++i) {
    for (;;) {
      const Status s = can_.send(frames[i]);
      if (s == Status::ok) break;
      if (s != Status::busy) {
        ++stats_.send_errors;
        return timed_out();
      }
      if (clock_.now_us() >= deadline) {
        ++stats_.send_timeouts;
        return timed_out();
      }
    }
  }
  for (;;) {
    protocols::CanFrame f;
    while (can_.receive(f)) {
      protocols::SensorCanId id;
      if (!protocols::parse_sensor_can_id(f, id) || id.kind != protocols::SensorFrameKind::response ||
          id.node != node_) {
        ++stats_.foreign_frames;
        continue;
      }
      if (assembler_.push(f)) {
        const protocols::SensorAssemblerStats& a = assembler_.stats();
        stats_.rejected_frames +=
            a.bad_header + a.bad_segment + a.duplicate + a.out_of_order + a.unexpected_txn - rejected_before;
        const protocols::SensorResponse& resp = assembler_.response();
        if (resp.status == BusReply::ack && rx != nullptr)
          for (size_t i = 0; i < n_rx && i < resp.rx_len; ++i) rx[i] = resp.rx[i];
        return resp.status;
      }
    }
    if (clock_.now_us() >= deadline) {
      const protocols::SensorAssemblerStats& a = assembler_.stats();
      stats_.rejected_frames +=
          a.bad_header + a.bad_segment + a.duplicate + a.out_of_order + a.unexpected_txn - rejected_before;
      return timed_out();
    }
  }
}

}  // namespace hal::sensor_bus_can
