// Fuzzes both sensor-bus assemblers with arbitrary CAN frames. The input is
// cut into 14-byte records: flags (bit0 extended, bit1 remote, bit2 "make it
// a sensor-bus id of node 1" to reach deep states), 4 id bytes, dlc, 8 data.
// Properties: no crash or UB; a completed request or response is valid and
// re-encodes into frames that a fresh assembler completes identically.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "protocols/sensor_bus.hpp"

using namespace protocols;

namespace {

void check_request(const SensorRequest& r) {
  FUZZ_CHECK(is_valid(r));
  CanFrame frames[kSensorMaxFrames];
  const size_t n = encode_sensor_request(r, frames, kSensorMaxFrames);
  FUZZ_CHECK(n == sensor_frames_for(r.tx_len));
  SensorRequestAssembler again;
  for (size_t i = 0; i < n; ++i) FUZZ_CHECK(again.push(frames[i]) == (i + 1 == n));
  const SensorRequest& b = again.request();
  FUZZ_CHECK(b.node == r.node && b.txn == r.txn && b.op == r.op && b.bus == r.bus);
  FUZZ_CHECK(b.address == r.address && b.tx_len == r.tx_len && b.rx_len == r.rx_len);
  for (int i = 0; i < r.tx_len; ++i) FUZZ_CHECK(b.tx[i] == r.tx[i]);
}

void check_response(const SensorResponse& r, const SensorRequest& asked) {
  FUZZ_CHECK(is_valid(r));
  FUZZ_CHECK(r.txn == asked.txn && r.op == asked.op && r.bus == asked.bus);
  FUZZ_CHECK(r.rx_len == (r.status == BusReply::ack ? asked.rx_len : 0));
  CanFrame frames[kSensorMaxFrames];
  const size_t n = encode_sensor_response(r, frames, kSensorMaxFrames);
  FUZZ_CHECK(n == sensor_frames_for(r.rx_len));
  SensorResponseAssembler again(r.node);
  again.expect(asked);
  for (size_t i = 0; i < n; ++i) FUZZ_CHECK(again.push(frames[i]) == (i + 1 == n));
  for (int i = 0; i < r.rx_len; ++i) FUZZ_CHECK(again.response().rx[i] == r.rx[i]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  constexpr size_t kRecord = 14;
  SensorRequestAssembler server;
  SensorResponseAssembler fc(sensor_node::flight_controller);
  SensorRequest awaited;  // what the FC waits for: the last FC request the server completed
  uint32_t requests = 0, responses = 0;
  for (size_t at = 0; at + kRecord <= size; at += kRecord) {
    const uint8_t* r = data + at;
    CanFrame f;
    f.extended = (r[0] & 1) != 0;
    f.remote = (r[0] & 2) != 0;
    f.id = static_cast<uint32_t>(r[1]) | (static_cast<uint32_t>(r[2]) << 8) |
           (static_cast<uint32_t>(r[3]) << 16) | (static_cast<uint32_t>(r[4]) << 24);
    if (r[0] & 4) {
      f.extended = true;
      f.remote = false;
      f.id = sensor_can_id((r[4] & 1) ? SensorFrameKind::response : SensorFrameKind::request,
                           sensor_node::flight_controller, r[2] & 0x03, r[1] & 0x0F);
    }
    f.id &= f.extended ? kCanExtIdMask : kCanStdIdMask;
    f.dlc = r[5] % 9;
    for (int i = 0; i < 8; ++i) f.data[i] = r[6 + i];
    if (server.push(f)) {
      ++requests;
      check_request(server.request());
      if (server.request().node == sensor_node::flight_controller) {
        awaited = server.request();
        fc.expect(awaited);
      }
    }
    if (fc.push(f)) {
      ++responses;
      check_response(fc.response(), awaited);
    }
    // A motor report is never a transaction frame, and re-encodes to itself.
    MotorReport report;
    if (decode_motor_report(f, report)) {
      SensorCanId id;
      FUZZ_CHECK(!parse_sensor_can_id(f, id));
      FUZZ_CHECK(encode_motor_report(report) == f);
    }
  }
  FUZZ_CHECK(server.stats().completed == requests);
  FUZZ_CHECK(fc.stats().completed == responses);
  return 0;
}
