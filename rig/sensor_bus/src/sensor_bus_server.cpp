#include "rig/sensor_bus/sensor_bus_server.hpp"

#include <iterator>
#include <stdexcept>
#include <string>

namespace rig::sensor_bus {

namespace {

using emulators::bus::Reply;
using protocols::BusReply;
using protocols::SensorBusId;
using protocols::SensorOp;

// The wire status is the emulator's reply, value for value.
static_assert(static_cast<uint8_t>(Reply::ack) == static_cast<uint8_t>(BusReply::ack));
static_assert(static_cast<uint8_t>(Reply::nack_address) == static_cast<uint8_t>(BusReply::nack_address));
static_assert(static_cast<uint8_t>(Reply::nack_data) == static_cast<uint8_t>(BusReply::nack_data));
static_assert(static_cast<uint8_t>(Reply::stuck) == static_cast<uint8_t>(BusReply::stuck));

BusReply to_wire(Reply r) {
  switch (r) {
    case Reply::ack: return BusReply::ack;
    case Reply::nack_address: return BusReply::nack_address;
    case Reply::nack_data: return BusReply::nack_data;
    case Reply::stuck: return BusReply::stuck;
  }
  return BusReply::stuck;  // an emulator returned a value outside the enum
}

bool is_spi(SensorBusId b) {
  return b == SensorBusId::spi1 || b == SensorBusId::spi2 || b == SensorBusId::spi3;
}

void add(protocols::SensorAssemblerStats& sum, const protocols::SensorAssemblerStats& s) {
  sum.completed += s.completed;
  sum.foreign += s.foreign;
  sum.bad_header += s.bad_header;
  sum.bad_segment += s.bad_segment;
  sum.duplicate += s.duplicate;
  sum.out_of_order += s.out_of_order;
  sum.unexpected_txn += s.unexpected_txn;
  sum.aborted += s.aborted;
}

}  // namespace

SensorBusServer::SensorBusServer(FrameSink& out, CandumpWriter* log) : out_(out), log_(log) {}

emulators::bus::I2cBus& SensorBusServer::i2c_bus(SensorBusId bus) {
  switch (bus) {
    case SensorBusId::i2c1: return i2c_[0];
    case SensorBusId::i2c2: return i2c_[1];
    case SensorBusId::i2c3: return i2c_[2];
    default: break;
  }
  throw std::invalid_argument("sensor bus: 0x" + std::to_string(static_cast<int>(bus)) +
                              " is not an I2C bus (i2c1..3 are 0x11..0x13)");
}

bool SensorBusServer::attach_spi(SensorBusId bus, uint8_t chip_select,
                                 emulators::bus::SpiTarget& target) {
  if (!is_spi(bus)) return false;
  return spi_.emplace(DeviceKey{bus, chip_select}, &target).second;
}

bool SensorBusServer::attach_gpio(uint8_t pin, emulators::bus::SpiTarget& device, uint8_t device_pin) {
  return gpio_.emplace(pin, GpioRoute{&device, device_pin}).second;
}

void SensorBusServer::set_fault(const DeviceKey& device, const DeviceFault& fault) {
  faults_[device] = fault;
}

void SensorBusServer::clear_fault(const DeviceKey& device) { faults_.erase(device); }

void SensorBusServer::reset_node(uint8_t node) {
  const auto it = assemblers_.find(node);
  if (it != assemblers_.end()) it->second.reset();
}

ServerStats SensorBusServer::stats() const {
  ServerStats s = stats_;
  for (const auto& [node, assembler] : assemblers_) add(s.assembly, assembler.stats());
  return s;
}

void SensorBusServer::receive(const protocols::CanFrame& frame, TimeUs now_us) {
  advance_to(now_us);  // what was due before this frame leaves first
  ++stats_.frames_in;
  if (log_ != nullptr) log_->write(frame, now_us);

  protocols::MotorReport report;
  if (protocols::decode_motor_report(frame, report)) {
    ++stats_.motor_reports;
    last_motor_report_[report.node] = report;
    return;
  }
  protocols::SensorCanId id;
  if (!protocols::parse_sensor_can_id(frame, id) || id.kind != protocols::SensorFrameKind::request) {
    ++stats_.not_sensor_bus;
    return;
  }
  protocols::SensorRequestAssembler& assembler =
      assemblers_.try_emplace(id.node, protocols::SensorRequestAssembler(id.node)).first->second;
  const uint32_t bad_headers_before = assembler.stats().bad_header;
  if (assembler.push(frame)) {
    serve(assembler.request(), now_us);
  } else if (assembler.stats().bad_header != bad_headers_before && frame.dlc == 8) {
    answer_bad_header(frame, id, now_us);
  }
}

void SensorBusServer::answer_bad_header(const protocols::CanFrame& frame,
                                        const protocols::SensorCanId& id, TimeUs now_us) {
  protocols::SensorResponse r;
  r.node = id.node;
  r.txn = id.txn;
  r.op = static_cast<SensorOp>(frame.data[0]);     // echoed as sent, known or not,
  r.bus = static_cast<SensorBusId>(frame.data[1]);  // so the master can match it
  r.address = frame.data[2];
  r.status = BusReply::bad_request;
  r.rx_len = 0;
  ++stats_.bad_requests;
  respond(r, now_us, global_delay_us_);
}

void SensorBusServer::serve(const protocols::SensorRequest& q, TimeUs now_us) {
  ++stats_.requests;
  protocols::SensorResponse r;
  r.node = q.node;
  r.txn = q.txn;
  r.op = q.op;
  r.bus = q.bus;
  r.address = q.address;

  DeviceFault fault;
  if (const auto it = faults_.find(DeviceKey{q.bus, q.address}); it != faults_.end()) {
    fault = it->second;
  } else if (transaction_faults_ != nullptr) {
    fault = transaction_faults_->fault_for(q, now_us);
  }
  if (fault.silent) {
    ++stats_.silenced;
    ++stats_.faults_applied;
    out_.no_response(q.node, q.txn, now_us);
    return;
  }

  BusReply reply;
  if (fault.nack_address || fault.nack_data || fault.stuck) {
    ++stats_.faults_applied;
    reply = fault.nack_address ? BusReply::nack_address
            : fault.nack_data  ? BusReply::nack_data
                               : BusReply::stuck;
  } else if (q.op == SensorOp::i2c_transfer) {
    reply = run_i2c(q, r, now_us);
  } else if (q.op == SensorOp::spi_transfer) {
    reply = run_spi(q, r, now_us);
  } else {
    reply = run_gpio(q, r, now_us);
  }
  r.status = reply;
  if (reply == BusReply::ack) {
    r.rx_len = q.rx_len;
  } else {
    r.rx_len = 0;
    for (uint8_t& b : r.rx) b = 0;
  }
  count_reply(reply);

  if (fault.response_delay_us > 0) ++stats_.faults_applied;
  respond(r, now_us, global_delay_us_ + fault.response_delay_us);
}

void SensorBusServer::respond(const protocols::SensorResponse& r, TimeUs now_us, uint64_t delay_us) {
  if (delay_us == 0) {
    emit(r, now_us);
    return;
  }
  ++stats_.delayed;
  const TimeUs due = now_us + delay_us;
  if (!hold_delayed_) {
    emit(r, due);
    return;
  }
  auto at = pending_.end();
  while (at != pending_.begin() && std::prev(at)->due_us > due) --at;
  pending_.insert(at, PendingResponse{due, r});
}

BusReply SensorBusServer::run_i2c(const protocols::SensorRequest& q, protocols::SensorResponse& r,
                                  TimeUs now_us) {
  ++stats_.i2c_transfers;
  return to_wire(i2c_bus(q.bus).transfer(now_us, q.address, q.tx, q.tx_len, r.rx, q.rx_len));
}

BusReply SensorBusServer::run_spi(const protocols::SensorRequest& q, protocols::SensorResponse& r,
                                  TimeUs now_us) {
  const auto it = spi_.find(DeviceKey{q.bus, q.address});
  if (it == spi_.end()) return BusReply::nack_address;  // nothing on that chip select
  ++stats_.spi_transfers;
  return to_wire(it->second->transfer(now_us, q.tx, r.rx, q.tx_len));
}

BusReply SensorBusServer::run_gpio(const protocols::SensorRequest& q, protocols::SensorResponse& r,
                                   TimeUs now_us) {
  const auto it = gpio_.find(q.address);
  if (it == gpio_.end()) return BusReply::nack_address;  // no device on that pin
  ++stats_.gpio_ops;
  const GpioRoute& route = it->second;
  if (q.op == SensorOp::gpio_write) {
    route.device->set_input_pin(route.device_pin, q.tx[0] != 0, now_us);
  } else {
    r.rx[0] = route.device->output_pin(route.device_pin) ? 1 : 0;
  }
  return BusReply::ack;
}

void SensorBusServer::count_reply(BusReply reply) {
  switch (reply) {
    case BusReply::ack: ++stats_.replies_ack; break;
    case BusReply::nack_address: ++stats_.replies_nack_address; break;
    case BusReply::nack_data: ++stats_.replies_nack_data; break;
    case BusReply::stuck: ++stats_.replies_stuck; break;
    default: break;
  }
}

void SensorBusServer::emit(const protocols::SensorResponse& response, TimeUs at_us) {
  protocols::CanFrame frames[protocols::kSensorMaxFrames];
  const size_t n = protocols::encode_sensor_response(response, frames, protocols::kSensorMaxFrames);
  if (n == 0) ++stats_.unencodable;  // a server bug, made visible rather than silent
  for (size_t i = 0; i < n; ++i) {
    out_.send(frames[i], at_us);
    if (log_ != nullptr) log_->write(frames[i], at_us);
    ++stats_.frames_out;
  }
}

void SensorBusServer::advance_to(TimeUs now_us) {
  while (!pending_.empty() && pending_.front().due_us <= now_us) {
    const PendingResponse p = pending_.front();
    pending_.pop_front();
    emit(p.response, p.due_us);
  }
}

bool SensorBusServer::next_due_us(TimeUs& out) const {
  if (pending_.empty()) return false;
  out = pending_.front().due_us;
  return true;
}

}  // namespace rig::sensor_bus
